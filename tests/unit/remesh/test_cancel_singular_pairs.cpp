// cancel_singular_pairs on a flat quad grid with planted valence 3-5 pairs: every pair cancels,
// the mesh stays a valid, convex, pure-quad mesh with its topology and its border in place.
// Through remesh_to_quads on generated surfaces and every triangle mesh of the data folder:
// test_remesh_to_quads.cpp (`cancelling_singular_pairs_*`).
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "core/mesh/models.h"
#include "core/remesh/internal/cancel_singular_pairs.h"
#include "core/remesh/internal/relax_quads.h"
#include "core/remesh/internal/surface_projection.h"
#include "core/remesh/internal/triangulate.h"
#include "core/remesh/quad_mesh_quality.h"
#include "io/write_mesh.h"
#include "tests/support/expectations.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

namespace auxmesh {
namespace {

// Turns the edge a-b between the quads (a, b, x1, x2) and (b, a, y1, y2) of the soup to the
// diagonal x1-y1 of their hexagon: a and b lose an edge (valence 3), x1 and y1 gain one (5).
void rotate_edge(PolygonSoup& soup, std::size_t a, std::size_t b) {
  std::vector<std::size_t>*first = nullptr, *second = nullptr;
  const auto starting_with = [](std::vector<std::size_t>& f, std::size_t u, std::size_t w) {
    const auto at = std::find(f.begin(), f.end(), u);
    if (at == f.end()) return false;
    std::rotate(f.begin(), at, f.end());
    return f[1] == w;
  };
  for (auto& f : soup.faces) {
    if (starting_with(f, a, b))
      first = &f;
    else if (starting_with(f, b, a))
      second = &f;
  }
  ASSERT_TRUE(first && second) << "no inner edge " << a << "-" << b;
  const std::size_t x1 = (*first)[2], x2 = (*first)[3], y1 = (*second)[2], y2 = (*second)[3];
  *first = {x1, x2, a, y1};
  *second = {y1, y2, b, x1};
}

// Inner vertices moved to their neighbours' mean, so that the planted quads are convex again.
void smooth_inside(Mesh& m, int sweeps) {
  for (int sweep = 0; sweep < sweeps; ++sweep)
    for (Vertex v : m.vertices()) {
      if (m.is_border(v)) continue;
      Vector sum(0, 0, 0);
      int n = 0;
      for (Vertex w : CGAL::vertices_around_target(m.halfedge(v), m)) sum = sum + (m.point(w) - CGAL::ORIGIN), ++n;
      m.point(v) = CGAL::ORIGIN + sum / n;
    }
}

TEST(CancelSingularPairs, planted_pairs_on_a_grid_cancel) {
  const int n = 24;
  Mesh plane = make_grid(n, n, 1.0);
  PolygonSoup soup = polygon_soup_of(plane);
  internal::triangulate_polygons(plane);
  const internal::SurfaceProjection surface(plane);
  // The point at (i, j) of the grid.
  std::map<std::pair<int, int>, std::size_t> at;
  for (std::size_t i = 0; i < soup.points.size(); ++i)
    at[{int(std::lround(soup.points[i][0])), int(std::lround(soup.points[i][1]))}] = i;
  ASSERT_EQ(at.size(), std::size_t((n + 1) * (n + 1)));
  // Each rotation plants two 3-5 pairs, apart from the others; the last two rotations, a quad
  // apart, make a wider cluster whose pairs must move to meet.
  const std::vector<std::array<int, 4>> plants = {{4, 4, 5, 4}, {14, 5, 14, 6}, {6, 15, 7, 15}, {17, 17, 17, 18}};
  for (const auto& e : plants) rotate_edge(soup, at[{e[0], e[1]}], at[{e[2], e[3]}]);
  rotate_edge(soup, at[{10, 11}], at[{11, 11}]);
  rotate_edge(soup, at[{11, 12}], at[{11, 13}]);
  Mesh quads = build_checked_mesh(soup, "planted grid", {});
  smooth_inside(quads, 30);
  const Mesh planted = quads;
  const QuadMeshQuality before = measure_quad_mesh(quads);
  ASSERT_EQ(before.non_convex_faces, 0u) << "the planted grid must be a valid input";
  ASSERT_GE(before.irregular_vertices, 20u);

  std::vector<bool> fixed(quads.number_of_vertices(), false);
  for (Vertex v : quads.vertices()) fixed[v.idx()] = quads.is_border(v);
  const internal::CancelSingularPairsResult r = internal::cancel_singular_pairs(quads, fixed, plane, surface);

  const QuadMeshQuality after = measure_quad_mesh(quads);
  EXPECT_EQ(after.irregular_vertices, 0u) << "of " << before.irregular_vertices;
  EXPECT_EQ(r.energy_after, 0);
  EXPECT_GT(r.energy_before, 0);
  EXPECT_GE(r.rotations, plants.size() + 2);
  ASSERT_NO_THROW(build_checked_mesh(polygon_soup_of(quads), "cancelled grid", {})) << "not a valid pure-quad mesh";
  test::expect_same_topology(planted, quads);
  EXPECT_EQ(after.non_convex_faces, 0u);
  EXPECT_EQ(fixed.size(), quads.number_of_vertices());
  for (Face f : quads.faces()) EXPECT_GT(vector_area(quads, f).z(), 0) << "face " << f.idx() << " turned over";
  // The border is where it was, vertex for vertex, and still marked.
  std::size_t border = 0;
  for (Vertex v : quads.vertices()) {
    if (!quads.is_border(v)) continue;
    ++border;
    EXPECT_TRUE(fixed[v.idx()]);
    const Point p = quads.point(v);
    EXPECT_TRUE(p.x() == 0 || p.x() == n || p.y() == 0 || p.y() == n) << p;
  }
  EXPECT_EQ(border, std::size_t(4 * n));
}

// A tip of the input under a vertex next to a planted 3-5 pair (a cell high, on a grid of unit
// cells): rotating the pair away and smoothing the vertices around pulls that vertex down the
// tip, and every shape check holds (the faces get flatter, their centres closer to the surface).
// Without the input-side guard the tip is cut by 0.85 cells; with it, it stays on the quads.
TEST(CancelSingularPairs, input_guard_keeps_a_tip_the_smoothing_would_cut) {
  const int n = 12;
  PolygonSoup soup = polygon_soup_of(make_grid(n, n, 1.0));
  std::map<std::pair<int, int>, std::size_t> at;
  for (std::size_t i = 0; i < soup.points.size(); ++i)
    at[{int(std::lround(soup.points[i][0])), int(std::lround(soup.points[i][1]))}] = i;
  rotate_edge(soup, at[{5, 5}], at[{6, 5}]);
  Mesh planted = build_checked_mesh(soup, "planted grid", {});
  smooth_inside(planted, 30);
  // The tip: the vertex nearest (4, 5), beside the pair, lifted a cell, on the input and the quads alike.
  Vertex apex;
  for (Vertex v : planted.vertices())
    if (apex == Vertex() || CGAL::squared_distance(planted.point(v), Point(4, 5, 0)) <
                                CGAL::squared_distance(planted.point(apex), Point(4, 5, 0)))
      apex = v;
  planted.point(apex) = Point(planted.point(apex).x(), planted.point(apex).y(), 1);
  const Point tip = planted.point(apex);
  Mesh input = planted;
  internal::triangulate_polygons(input);
  const internal::SurfaceProjection surface(input);
  ASSERT_GT(measure_quad_mesh(planted).irregular_vertices, 0u);

  // How far the input's tip ends from the quads.
  const auto tip_distance = [&](const internal::CancelSingularPairsOptions& options,
                                internal::CancelSingularPairsResult& r) {
    Mesh quads = planted;
    std::vector<bool> fixed(quads.number_of_vertices(), false);
    for (Vertex v : quads.vertices()) fixed[v.idx()] = quads.is_border(v);
    r = internal::cancel_singular_pairs(quads, fixed, input, surface, options);
    internal::triangulate_polygons(quads);
    return std::sqrt(internal::SurfaceProjection(quads).squared_distance(tip));
  };
  internal::CancelSingularPairsOptions unguarded;
  unguarded.input_slack = std::numeric_limits<double>::infinity();
  const internal::CancelSingularPairsOptions guarded;
  internal::CancelSingularPairsResult without, with;
  const double cut = tip_distance(unguarded, without), kept = tip_distance(guarded, with);
  EXPECT_GT(without.rotations, 0u);
  EXPECT_GT(cut, 0.5) << "without the guard the smoothing must cut the tip (else this test shows nothing)";
  EXPECT_GT(with.kept_off_input, 0u);
  EXPECT_LE(kept, guarded.input_slack) << "the tip is cut with the guard too (cut without it: " << cut << ")";
}

TEST(CancelSingularPairs, regular_grid_is_left_as_it_is) {
  Mesh quads = make_grid(8, 6, 0.5);
  Mesh plane = quads;
  internal::triangulate_polygons(plane);
  const internal::SurfaceProjection surface(plane);
  const Mesh before = quads;
  std::vector<bool> fixed(quads.number_of_vertices(), false);
  const internal::CancelSingularPairsResult r = internal::cancel_singular_pairs(quads, fixed, plane, surface);
  EXPECT_EQ(r.rotations + r.collapses, 0u);
  ASSERT_EQ(quads.number_of_vertices(), before.number_of_vertices());
  for (Vertex v : quads.vertices()) EXPECT_EQ(quads.point(v), before.point(v));
}

}  // namespace
}  // namespace auxmesh
