// The bad-input corpus: files auxmesh must refuse with a one-line message naming the problem,
// and files with harmless quirks (CRLF, a BOM, very long lines) it must read. The tests write
// the files; the broken meshes in ../shared/data and the fuzzing regressions are added when
// present. Also: running a command while measuring its peak memory.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace auxmesh::robustness {

struct BadInput {
  std::string name;                     // file name; its extension picks the reader
  std::string contents;                 // the file's bytes (unless existing is set)
  std::vector<std::string> message;     // fragments the error line must contain ("line 4", ...)
  std::optional<std::filesystem::path> existing;  // a file to use as it is (shared data)
};

// Every case refused by `auxmesh extract`, in a fixed order; the shared broken meshes are
// included when AUXMESH_SHARED_DATA exists.
std::vector<BadInput> bad_inputs();

// size printable bytes without a line end, which no reader accepts ("!?!?...").
std::string garbage_line(std::size_t size);

struct QuirkyInput {
  std::string name;      // file name
  std::string contents;  // the file with a quirk that must be read fine
  std::string plain;     // the same mesh without the quirk: must give the same output
  std::string flags;     // extra `auxmesh extract` flags
};

std::vector<QuirkyInput> quirky_inputs();

// The fuzz targets' corpus (tests/fuzz/corpus/TARGET/*: seeds and the inputs that once failed),
// with the target each belongs to ("read_obj", ..., "extract").
struct CorpusFile {
  std::string target;
  std::filesystem::path file;
};
std::vector<CorpusFile> fuzz_corpus();

// The good-mesh corpus: the sample models (models/*.obj) and the valid pure-quad meshes of
// ../shared/data when present; auxmesh must process every one.
std::vector<std::filesystem::path> good_meshes();

struct MeasuredRun {
  int exit_code = -1;         // -1 when killed by a signal
  int signal = 0;             // the signal that killed it, or 0
  std::string output;         // stdout and stderr together
  long peak_memory_kib = 0;   // largest resident set of the command and what it waited for
};

// Runs a shell command line and measures it (wait4's resource usage covers the children the
// shell and `timeout` wait for). The peak includes the forked copy of the calling test process
// before exec (a few MiB): an upper bound on the command's own peak.
MeasuredRun run_measured(const std::string& command);

// True when this build (and so the auxmesh binary built beside it) uses AddressSanitizer,
// which reserves terabytes of address space: address-space limits cannot be used then.
bool built_with_address_sanitizer();

// A path in single quotes for a shell command line (paths here hold no quotes).
std::string shell_quoted(const std::filesystem::path& path);

// Names of the files in folder, sorted (hidden temporary files included).
std::vector<std::string> folder_listing(const std::filesystem::path& folder);

}  // namespace auxmesh::robustness
