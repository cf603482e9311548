// libFuzzer target: the SVG outline reader of `auxmesh sheet --outline` on any text (see
// tests/fuzz/README.md).
#include "tests/fuzz/fuzz_checks.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace auxmesh::fuzzing;
  return abort_on_problem("fuzz_read_svg", check_svg_outline(bytes_of(data, size)));
}
