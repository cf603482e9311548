// The position field and the collapse to its lattice on a flat, triangulated square, where the
// answer is known: with the cross field along x, every vertex's lattice point is a point of one
// square lattice of the given spacing, neighbours' points are the same or one step (side or
// diagonal) apart, and the collapsed mesh keeps the topology with its free vertices on that lattice.
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/models.h"
#include "core/remesh/internal/collapse_to_lattice.h"
#include "core/remesh/internal/cross_field.h"
#include "core/remesh/internal/position_field.h"
#include "core/remesh/internal/surface_projection.h"
#include "io/write_mesh.h"
#include "tests/support/meshes.h"

#include <gtest/gtest.h>

#include <cmath>

namespace auxmesh {
namespace {

// A 24 x 24 grid of unit quads, each cut along a diagonal, with the field along x everywhere.
struct FlatSquare {
  Mesh triangles;
  internal::CrossField field;
  std::vector<bool> border_edge;
};

FlatSquare flat_square() {
  const PolygonSoup grid = polygon_soup_of(make_grid(24, 24, 1.0));
  PolygonSoup soup{grid.points, {}};
  for (const auto& f : grid.faces) {
    soup.faces.push_back({f[0], f[1], f[2]});
    soup.faces.push_back({f[0], f[2], f[3]});
  }
  FlatSquare s{build_checked_mesh(soup, "flat square", {.allow_non_quads = true, .require_quads = false}), {}, {}};
  s.field.direction.assign(s.triangles.number_of_faces(), Vector(1, 0, 0));
  for (Edge e : s.triangles.edges()) s.border_edge.push_back(s.triangles.is_border(e));
  return s;
}

constexpr double spacing = 2.5;  // not a multiple of the grid's step: lattice points fall between vertices

TEST(PositionField, flat_square_gets_one_lattice_and_unit_steps) {
  const FlatSquare s = flat_square();
  const internal::PositionField field = internal::smooth_position_field(
      s.triangles, s.field, std::vector<bool>(s.triangles.number_of_vertices(), false), {.spacing = spacing});
  const Point& origin = field.lattice_point[0];
  for (Vertex v : s.triangles.vertices()) {
    const Point& p = field.lattice_point[v.idx()];
    EXPECT_NEAR(p.z(), 0, 1e-9);
    // On the lattice through the first point, axis-aligned (the field's directions are x and y).
    const double steps_x = (p.x() - origin.x()) / spacing, steps_y = (p.y() - origin.y()) / spacing;
    EXPECT_NEAR(steps_x, std::round(steps_x), 1e-6) << v;
    EXPECT_NEAR(steps_y, std::round(steps_y), 1e-6) << v;
    // The lattice point nearest the vertex: within half a step along each direction.
    EXPECT_LE(std::abs(p.x() - s.triangles.point(v).x()), spacing / 2 + 1e-9) << v;
    EXPECT_LE(std::abs(p.y() - s.triangles.point(v).y()), spacing / 2 + 1e-9) << v;
  }
  for (Edge e : s.triangles.edges()) {
    const auto step =
        internal::lattice_step(s.triangles, field, s.triangles.vertex(e, 0).idx(), s.triangles.vertex(e, 1).idx());
    EXPECT_LE(std::abs(step[0]), 1) << e;
    EXPECT_LE(std::abs(step[1]), 1) << e;
  }
}

TEST(CollapseToLattice, flat_square_collapses_onto_its_lattice_keeping_the_topology) {
  const FlatSquare s = flat_square();
  std::vector<bool> on_border(s.triangles.number_of_vertices(), false);
  for (Vertex v : s.triangles.vertices()) on_border[v.idx()] = s.triangles.is_border(v);
  const internal::PositionField field =
      internal::smooth_position_field(s.triangles, s.field, on_border, {.spacing = spacing});
  const internal::SurfaceProjection surface(s.triangles);
  const auto lattice = internal::collapse_to_lattice(s.triangles, s.border_edge, field,
                                                     internal::edge_lattice_steps(s.triangles, field), surface);
  ASSERT_TRUE(lattice.has_value());
  const Mesh& m = lattice->triangles;
  ASSERT_NO_THROW(
      build_checked_mesh(polygon_soup_of(m), "collapsed", {.allow_non_quads = true, .require_quads = false}));
  const TopologyStats before = topology_stats(s.triangles), after = topology_stats(m);
  EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
  EXPECT_EQ(after.boundary_loops, before.boundary_loops);
  // The border stays on the border, with its four corners; its vertices only merge along it.
  std::size_t border_vertices = 0, corners = 0;
  for (Vertex v : m.vertices()) {
    if (!m.is_border(v)) continue;
    ++border_vertices;
    const Point& p = m.point(v);
    const bool on_x = p.x() == 0 || p.x() == 24, on_y = p.y() == 0 || p.y() == 24;
    EXPECT_TRUE(on_x || on_y) << p;
    corners += on_x && on_y;
  }
  EXPECT_EQ(corners, 4u);
  EXPECT_GE(border_vertices, 4u * 24 / 2.5);
  // About one free vertex per lattice point inside the border (24 / 2.5 = 9.6 per side).
  const std::size_t free_vertices = m.number_of_vertices() - border_vertices;
  EXPECT_GT(free_vertices, 8u * 8);
  EXPECT_LT(free_vertices, 10u * 10);
  const Point& origin = field.lattice_point[0];
  std::size_t on_lattice = 0, diagonals = 0;
  for (Vertex v : m.vertices()) {
    if (m.is_border(v)) continue;
    const Point& p = m.point(v);
    const double sx = (p.x() - origin.x()) / spacing, sy = (p.y() - origin.y()) / spacing;
    on_lattice += std::abs(sx - std::round(sx)) < 1e-6 && std::abs(sy - std::round(sy)) < 1e-6;
  }
  for (Edge e : m.edges()) diagonals += lattice->diagonal[e.idx()];
  EXPECT_GE(on_lattice, free_vertices * 9 / 10);
  // The squares between free vertices: (free side - 1)^2 of them at least, one diagonal each.
  EXPECT_GE(diagonals, 7u * 7);
  EXPECT_EQ(lattice->feature_edge.size(), m.number_of_edges());
  for (Edge e : m.edges()) EXPECT_EQ(bool(lattice->feature_edge[e.idx()]), m.is_border(e)) << e;
}

}  // namespace
}  // namespace auxmesh
