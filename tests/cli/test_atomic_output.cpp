// What auxmesh writes: an existing output is replaced only by a complete new file (a failed or
// killed run leaves it byte for byte); the same input and seed give the same bytes, so that
// reading a written file and writing it again gives the file back.
#include "core/mesh/mesh_check.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "tests/support/bad_input_corpus.h"
#include "tests/support/commands.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

namespace auxmesh {
namespace {

using test::extract_arguments;
using test::file_bytes;
using test::folder_listing;
using test::model_file;
using test::run_auxmesh;
using test::ScratchFolder;
using test::shell_quoted;

const std::string precious = "an earlier result the user wants to keep\n";

TEST(AtomicOutput, an_existing_output_survives_every_failed_run) {
  ScratchFolder folder;
  const auto out = folder.write("out.ply", precious);
  const auto report = folder.write("report.json", precious);
  const auto broken = folder.write("broken.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3 4\n");
  const std::string failing[] = {
      extract_arguments(broken, out),
      extract_arguments(broken, out, " --report " + shell_quoted(report)),
      extract_arguments(model_file("goblet.obj"), out, " --shared-attraction 0.5 --report " + shell_quoted(report)),
      extract_arguments(model_file("goblet.obj"), out, " --start-face 5000 --report " + shell_quoted(report)),
      extract_arguments(model_file("goblet.obj"), out, " --report " + shell_quoted(folder.file("missing") / "r.json")),
      "model grid --width 0 -o " + shell_quoted(out),
      "model teapot -o " + shell_quoted(out),
  };
  for (const std::string& arguments : failing) {
    const auto result = run_auxmesh(arguments);
    EXPECT_EQ(result.exit_code, 1) << arguments << ": " << result.output;
    EXPECT_TRUE(file_bytes(out) == precious) << arguments;  // not EXPECT_EQ: it would print a whole mesh
    EXPECT_TRUE(file_bytes(report) == precious) << arguments;
  }
  EXPECT_EQ(folder_listing(folder.path()), (std::vector<std::string>{"broken.obj", "out.ply", "report.json"}));
}

// auxmesh with `arguments` under RLIMIT_FSIZE, which makes the write fail part way (EFBIG) while
// the file system has room.
test::CommandResult run_with_file_size_limit(const std::string& arguments, bool ignore_signal) {
  return test::run_command(std::string("sh -c \"") + (ignore_signal ? "trap '' XFSZ; " : "") +
                           "exec prlimit --fsize=4096 " + test::auxmesh_command(arguments) + "\"");
}

TEST(AtomicOutput, a_write_that_fails_half_way_keeps_the_old_file_and_leaves_no_temporary) {
  ScratchFolder folder;
  const auto out = folder.write("vase.ply", precious);
  const auto result = run_with_file_size_limit(extract_arguments(model_file("vase.obj"), out), true);
  EXPECT_EQ(result.exit_code, 1) << result.output;
  EXPECT_NE(result.output.find("auxmesh: " + out.string() + ": writing failed"), std::string::npos) << result.output;
  EXPECT_TRUE(file_bytes(out) == precious);
  EXPECT_EQ(folder_listing(folder.path()), std::vector<std::string>{"vase.ply"});
}

TEST(AtomicOutput, a_run_killed_while_writing_keeps_the_old_file) {
  ScratchFolder folder;
  const auto out = folder.write("vase.ply", precious);
  // SIGXFSZ kills the process in the middle of the write, as a crash or a power cut would.
  const auto result = run_with_file_size_limit(extract_arguments(model_file("vase.obj"), out), false);
  EXPECT_NE(result.exit_code, 0) << result.output;
  EXPECT_TRUE(file_bytes(out) == precious);
  // What may be left is the hidden, partial temporary file beside it, never a partial vase.ply.
  for (const std::string& name : folder_listing(folder.path()))
    EXPECT_TRUE(name == "vase.ply" || name.rfind(".vase.ply.tmp", 0) == 0) << name;
}

TEST(AtomicOutput, a_successful_run_replaces_a_longer_old_file_completely) {
  ScratchFolder folder;
  const auto out = folder.write("goblet.obj", std::string(10'000'000, '#'));
  const auto fresh = folder.file("fresh.obj");
  ASSERT_EQ(run_auxmesh(extract_arguments(model_file("goblet.obj"), out)).exit_code, 0);
  ASSERT_EQ(run_auxmesh(extract_arguments(model_file("goblet.obj"), fresh)).exit_code, 0);
  EXPECT_TRUE(file_bytes(out) == file_bytes(fresh));
  EXPECT_EQ(folder_listing(folder.path()), (std::vector<std::string>{"fresh.obj", "goblet.obj"}));
}

// ---------------------------------------------------------------- determinism and idempotence

// The report without its timings ("seconds", "build_seconds", ...), which vary from run to run.
// Without the keys that hold times, at any depth ("seconds", "build_seconds", "remesh.seconds").
void erase_times(nlohmann::json& report) {
  for (auto it = report.begin(); it != report.end();) {
    if (it.key().find("seconds") != std::string::npos) {
      it = report.erase(it);
      continue;
    }
    if (it->is_object()) erase_times(*it);
    ++it;
  }
}

nlohmann::json report_without_time(const std::filesystem::path& file) {
  nlohmann::json report = nlohmann::json::parse(file_bytes(file));
  erase_times(report);
  return report;
}

// Over the good-mesh corpus: extraction twice with one seed, then its output read and written.
TEST(Determinism, extract_gives_the_same_bytes_and_report_for_the_same_seed) {
  for (const std::filesystem::path& mesh : test::good_meshes()) {
    SCOPED_TRACE(mesh.filename().string());
    ScratchFolder folder;
    const auto a = folder.file("a.ply"), b = folder.file("b.ply");
    const auto report_a = folder.file("a.json"), report_b = folder.file("b.json");
    const auto run_a =
        run_auxmesh(extract_arguments(mesh, a, " --seed 11 --restarts 4 --report " + shell_quoted(report_a)));
    ASSERT_EQ(run_a.exit_code, 0) << run_a.output;
    ASSERT_EQ(
        run_auxmesh(extract_arguments(mesh, b, " --seed 11 --restarts 4 --report " + shell_quoted(report_b))).exit_code,
        0);
    EXPECT_TRUE(file_bytes(a) == file_bytes(b));
    EXPECT_EQ(report_without_time(report_a), report_without_time(report_b));
    EXPECT_GT(report_without_time(report_a)["paired_quads"].get<int>(), 0);
  }
}

TEST(Determinism, writing_a_bow_tie_mesh_that_was_read_gives_the_same_bytes) {
  for (const std::filesystem::path& mesh : test::good_meshes()) {
    SCOPED_TRACE(mesh.filename().string());
    ScratchFolder folder;
    const auto bow_ties = folder.file("bow_ties.off");
    ASSERT_EQ(run_auxmesh(extract_arguments(mesh, bow_ties)).exit_code, 0);
    const Mesh read = build_checked_mesh(read_polygon_soup(bow_ties), "bow_ties.off", {.require_quads = false});
    const auto again = folder.file("again.off");
    write_mesh(read, again);
    EXPECT_TRUE(file_bytes(again) == file_bytes(bow_ties));
  }
}

TEST(Determinism, every_model_is_written_with_the_same_bytes_and_reads_back_to_them) {
  ScratchFolder folder;
  for (const char* name : {"grid", "cylinder", "torus", "goblet", "vase"})
    for (const char* extension : {".obj", ".off", ".ply"}) {
      const auto a = folder.file(std::string("a") + extension), b = folder.file(std::string("b") + extension);
      ASSERT_EQ(run_auxmesh(std::string("model ") + name + " -o " + shell_quoted(a)).exit_code, 0);
      ASSERT_EQ(run_auxmesh(std::string("model ") + name + " -o " + shell_quoted(b)).exit_code, 0);
      EXPECT_TRUE(file_bytes(a) == file_bytes(b)) << name << extension;
      write_mesh(build_checked_mesh(read_polygon_soup(a), a.string()), b);
      EXPECT_TRUE(file_bytes(a) == file_bytes(b)) << name << extension << " read and written again";
    }
}

// ---------------------------------------------------------------- lattice determinism
// (test_lattice.cpp checks the lattice of every good mesh.)

test::CommandResult run_lattice(const std::filesystem::path& in, const std::filesystem::path& out,
                                const std::string& flags) {
  return run_auxmesh("lattice " + shell_quoted(in) + " -o " + shell_quoted(out) + " --size 80" + flags);
}

// The bytes of a 3MF package's model, without the UUIDs lib3mf draws at random for every
// object (CGAL's write_3MF gives no way to set them).
std::string model_of_3mf(const std::filesystem::path& file) {
  const auto unzipped = test::run_command("unzip -p " + shell_quoted(file) + " 3D/3dmodel.model");
  EXPECT_EQ(unzipped.exit_code, 0) << unzipped.output;
  return std::regex_replace(unzipped.output, std::regex(R"(p:UUID="[-0-9a-f]+")"), "p:UUID");
}

TEST(Determinism, lattice_gives_the_same_bytes_and_report_for_the_same_seed) {
  ScratchFolder folder;
  for (const char* name : {"goblet.obj", "torus.obj", "vase.obj"}) {
    SCOPED_TRACE(name);
    // The vase's faces are all narrow at 100 mm: its corner moves would cost minutes under the sanitizers.
    const std::string options = std::string(" --seed 3") + (std::string(name) == "vase.obj" ? " --keep-corners" : "");
    for (const char* extension : {".stl", ".ply", ".3mf"}) {
      const auto a = folder.file(std::string("a") + extension), b = folder.file(std::string("b") + extension);
      const auto report_a = folder.file("a.json"), report_b = folder.file("b.json");
      ASSERT_EQ(run_lattice(model_file(name), a, options + " --report " + shell_quoted(report_a)).exit_code, 0);
      ASSERT_EQ(run_lattice(model_file(name), b, options + " --report " + shell_quoted(report_b)).exit_code, 0);
      EXPECT_EQ(report_without_time(report_a), report_without_time(report_b));
      if (std::string(extension) != ".3mf") {
        EXPECT_TRUE(file_bytes(a) == file_bytes(b)) << extension;
      } else {
        EXPECT_TRUE(model_of_3mf(a) == model_of_3mf(b)) << "3MF models differ beyond their UUIDs";
      }
    }
  }
}

}  // namespace
}  // namespace auxmesh
