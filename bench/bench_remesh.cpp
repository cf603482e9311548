// Benchmarks of the remeshing: a triangulated torus of about 2 x N triangles (its quad grid cut
// along alternating diagonals) remeshed to N / 5 quads (a tenth of the triangles), as a triangle STL of a printable
// design would be. The target is 10^6 triangles to 10^5 quads in under 60 s and 4 GB:
//   ./build/auxmesh_bench --benchmark_filter=Remesh
#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "core/remesh/remesh_to_quads.h"
#include "io/write_mesh.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace auxmesh {
namespace {

Mesh triangle_torus(std::int64_t quads) {
  const int tube = 2 * int(std::lround(std::sqrt(double(quads) / 2.0) / 2));
  const int around = 2 * int(std::lround(double(quads) / tube / 2));
  const PolygonSoup grid = polygon_soup_of(make_torus(around, tube, 60, 20));
  PolygonSoup triangles{grid.points, {}};
  for (std::size_t i = 0; i < grid.faces.size(); ++i) {
    const auto& f = grid.faces[i];
    const std::size_t a = i % 2;  // alternate diagonals: valences 4 to 8, as in scanned meshes
    triangles.faces.push_back({f[a], f[a + 1], f[(a + 2) % 4]});
    triangles.faces.push_back({f[a], f[(a + 2) % 4], f[(a + 3) % 4]});
  }
  return build_checked_mesh(triangles, "torus", {.allow_non_quads = true, .require_quads = false});
}

void BM_RemeshTriangleTorus(benchmark::State& state) {
  const Mesh input = triangle_torus(state.range(0));
  RemeshOptions options;
  options.quads = std::size_t(state.range(0) / 5);  // 2N triangles -> N/5 quads: a tenth of the triangles
  for (auto _ : state) {
    const RemeshResult result = remesh_to_quads(input, options);
    state.counters["input_triangles"] = double(input.number_of_faces());
    state.counters["quads"] = double(result.quads.number_of_faces());
    state.counters["regular_fraction"] = result.regular_fraction;
  }
}
BENCHMARK(BM_RemeshTriangleTorus)->Arg(50'000)->Arg(500'000)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace auxmesh
