// libFuzzer target: the lattice of the bow tie mesh of small quad meshes decoded from the bytes,
// checked exactly again (see tests/fuzz/README.md and fuzz_checks.h).
#include "tests/fuzz/fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auxmesh::fuzzing;
  return abort_on_problem("fuzz_lattice", check_lattice(bytes_of(data, size)));
}
