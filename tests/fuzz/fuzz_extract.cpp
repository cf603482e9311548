// libFuzzer target: the extraction on small quad meshes decoded from the bytes, with the
// invariants the bow tie mesh must keep (see tests/fuzz/README.md and fuzz_checks.h).
#include "tests/fuzz/fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auxmesh::fuzzing;
  return abort_on_problem("fuzz_extract", check_extraction(bytes_of(data, size)));
}
