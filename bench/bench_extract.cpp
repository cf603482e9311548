// Benchmarks of the extraction (pairing search plus bow tie mesh), per restart, on generated
// torus grids from 10^3 to 10^6 quads and on the real meshes in ../shared/data; the pairing
// alone, greedy against global, on the real meshes and on a real mesh refined 1 to 4 times.
//   ./build/auxmesh_bench --benchmark_filter=Extract
//   ./build/auxmesh_bench --benchmark_filter=Pairing
#include "core/extract/check_bow_tie_geometry.h"
#include "core/extract/extract_bow_ties.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "io/read_mesh.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

namespace auxmesh {
namespace {

// quads_per_second: quads processed per CPU second (1 / that = seconds per quad).
void report_per_quad(benchmark::State& state, std::size_t quads) {
  state.counters["quads"] = double(quads);
  state.counters["quads_per_second"] = benchmark::Counter(double(quads), benchmark::Counter::kIsIterationInvariantRate);
}

// One restart of the search on a square-ish torus grid of about state.range(0) quads.
void BM_ExtractPairing(benchmark::State& state) {
  const int side = 2 * int(std::lround(std::sqrt(double(state.range(0))) / 2));
  Mesh quads = make_torus(side, side);
  PairingOptions options;
  options.restarts = 1;
  for (auto _ : state) benchmark::DoNotOptimize(find_bow_tie_pairing(quads, options));
  report_per_quad(state, quads.number_of_faces());
}
BENCHMARK(BM_ExtractPairing)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

// The bow tie mesh of a paired grid.
void BM_ExtractBowTieMesh(benchmark::State& state) {
  const int side = 2 * int(std::lround(std::sqrt(double(state.range(0))) / 2));
  Mesh quads = make_torus(side, side);
  PairingOptions options;
  options.restarts = 1;
  const Pairing pairing = find_bow_tie_pairing(quads, options);
  for (auto _ : state) benchmark::DoNotOptimize(build_bow_tie_mesh(quads, pairing));
  report_per_quad(state, quads.number_of_faces());
}
BENCHMARK(BM_ExtractBowTieMesh)->RangeMultiplier(10)->Range(1000, 1000000)->Unit(benchmark::kMillisecond);

// The geometry check of a paired grid's bow tie mesh: every face's and fan's defects, as
// adjust_bow_tie_corners counts them before it moves anything (range(1) = 0), or the whole check
// with its lists, as the report of `extract` takes them (range(1) = 1).
void BM_CheckBowTieGeometry(benchmark::State& state) {
  const int side = 2 * int(std::lround(std::sqrt(double(state.range(0))) / 2));
  const Mesh quads = make_torus(side, side);
  PairingOptions options;
  options.restarts = 1;
  const Mesh bow_ties = build_bow_tie_mesh(quads, find_bow_tie_pairing(quads, options));
  for (auto _ : state) {
    if (state.range(1) == 0) {
      std::size_t defects = 0;
      for (Face f : bow_ties.faces()) defects += face_defects(bow_ties, f);
      for (Vertex v : bow_ties.vertices()) defects += vertex_defects(bow_ties, v);
      benchmark::DoNotOptimize(defects);
    } else {
      benchmark::DoNotOptimize(check_bow_tie_geometry(bow_ties));
    }
  }
  report_per_quad(state, quads.number_of_faces());
}
BENCHMARK(BM_CheckBowTieGeometry)->ArgsProduct({{10000, 1000000}, {0, 1}})->Unit(benchmark::kMillisecond);

// The whole extraction with the default 16 restarts, on the shared real meshes.
void BM_ExtractRealMesh(benchmark::State& state, const std::string& name) {
  const std::filesystem::path file = std::filesystem::path(AUXMESH_SHARED_DATA) / name;
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("missing " + file.string()).c_str());
    return;
  }
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), name);
  for (auto _ : state) benchmark::DoNotOptimize(extract_bow_ties(quads));
  report_per_quad(state, quads.number_of_faces());
}
BENCHMARK_CAPTURE(BM_ExtractRealMesh, blub, std::string("blub_quadrangulated.obj"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractRealMesh, horse, std::string("horse_quad.obj"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractRealMesh, bamboo_pen, std::string("bamboo_pen.obj"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractRealMesh, fandisk, std::string("fandisk_quads.off"))->Unit(benchmark::kMillisecond);

// Each quad split into four through its edge midpoints and centre: the same singular vertices,
// seams four times as long in quads, so that the pairing's time can be followed as the mesh grows.
PolygonSoup split_quads(const PolygonSoup& soup) {
  PolygonSoup out{soup.points, {}};
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> midpoint;
  auto middle = [&](std::size_t a, std::size_t b) {
    const auto key = std::minmax(a, b);
    const auto [at, added] = midpoint.try_emplace(key, out.points.size());
    if (added) {
      const auto &p = soup.points[a], &q = soup.points[b];
      out.points.push_back({(p[0] + q[0]) / 2, (p[1] + q[1]) / 2, (p[2] + q[2]) / 2});
    }
    return at->second;
  };
  for (const auto& f : soup.faces) {
    if (f.size() != 4) {
      out.faces.push_back(f);
      continue;
    }
    std::array<double, 3> centre{0, 0, 0};
    for (std::size_t v : f)
      for (int k = 0; k < 3; ++k) centre[k] += soup.points[v][k] / 4;
    const std::size_t c = out.points.size();
    out.points.push_back(centre);
    for (std::size_t i = 0; i < 4; ++i)
      out.faces.push_back({f[i], middle(f[i], f[(i + 1) % 4]), c, middle(f[(i + 3) % 4], f[i])});
  }
  return out;
}

// The pairing search alone (16 restarts, the default), greedy or global (4 starts, the default, or
// 1 for the _starts1 variants), on a shared mesh split state.range(0) times; counters: the counts
// and the bound.
void BM_Pairing(benchmark::State& state, const std::string& name, PairingMethod method, std::size_t starts = 4) {
  const std::filesystem::path file = std::filesystem::path(AUXMESH_SHARED_DATA) / name;
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("missing " + file.string()).c_str());
    return;
  }
  PolygonSoup soup = read_polygon_soup(file);
  for (int k = 0; k < state.range(0); ++k) soup = split_quads(soup);
  Mesh quads = build_checked_mesh(soup, name);
  PairingOptions options;
  options.method = method;
  options.starts = starts;
  PairingResult counts;
  // Every run overwrites the property maps the first one added.
  for (auto _ : state) counts = find_bow_tie_pairing(quads, options).counts();
  report_per_quad(state, quads.number_of_faces());
  state.counters["paired"] = double(counts.paired_quads);
  state.counters["internally_paired"] = double(counts.internally_paired_quads);
  state.counters["bound"] = double(counts.internally_paired_upper_bound);
}
BENCHMARK_CAPTURE(BM_Pairing, horse_greedy, std::string("horse_quad.obj"), PairingMethod::greedy)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pairing, horse_global, std::string("horse_quad.obj"), PairingMethod::global)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pairing, horse_global_starts1, std::string("horse_quad.obj"), PairingMethod::global, 1)
    ->DenseRange(0, 3)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pairing, blub_greedy, std::string("blub_quadrangulated.obj"), PairingMethod::greedy)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pairing, blub_global, std::string("blub_quadrangulated.obj"), PairingMethod::global)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Pairing, blub_global_starts1, std::string("blub_quadrangulated.obj"), PairingMethod::global, 1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond);

// Issue 11's time target: search (16 restarts, the default) plus bow tie mesh, i.e.
// extract_bow_ties, greedy or global, on torus grids of state.range(0) quads.
//   ./build/auxmesh_bench --benchmark_filter=BM_ExtractTorus
void BM_ExtractTorus(benchmark::State& state, PairingMethod method) {
  const int side = int(std::lround(std::sqrt(double(state.range(0)))));
  const Mesh quads = make_torus(side, side);
  ExtractOptions options;
  options.pairing.method = method;
  for (auto _ : state) benchmark::DoNotOptimize(extract_bow_ties(quads, options));
  report_per_quad(state, quads.number_of_faces());
}
BENCHMARK_CAPTURE(BM_ExtractTorus, greedy, PairingMethod::greedy)
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractTorus, global, PairingMethod::global)
    ->RangeMultiplier(10)
    ->Range(10000, 1000000)
    ->Unit(benchmark::kMillisecond);

// The same on an irregular mesh: horse split state.range(0) times (9 592 to 613 888 quads).
//   ./build/auxmesh_bench --benchmark_filter=BM_ExtractHorse
void BM_ExtractHorse(benchmark::State& state, PairingMethod method) {
  const std::filesystem::path file = std::filesystem::path(AUXMESH_SHARED_DATA) / "horse_quad.obj";
  if (!std::filesystem::exists(file)) {
    state.SkipWithError(("missing " + file.string()).c_str());
    return;
  }
  PolygonSoup soup = read_polygon_soup(file);
  for (int k = 0; k < state.range(0); ++k) soup = split_quads(soup);
  const Mesh quads = build_checked_mesh(soup, "horse");
  ExtractOptions options;
  options.pairing.method = method;
  for (auto _ : state) benchmark::DoNotOptimize(extract_bow_ties(quads, options));
  report_per_quad(state, quads.number_of_faces());
}
BENCHMARK_CAPTURE(BM_ExtractHorse, greedy, PairingMethod::greedy)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ExtractHorse, global, PairingMethod::global)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace auxmesh

BENCHMARK_MAIN();
