// SurfaceProjection::nearest_by_walk must give exactly the tree's answer (the same point, bit
// for bit, and the same face) from any start face: the remesher's output depends on it. Queried
// at points where the walk settles alone (near a face's inside) and where it must leave the
// answer to the tree: exact corners and edge points of the surface (ties between faces), points
// above corners and edges, points far off the surface, starts far from the answer.
#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "core/remesh/internal/surface_projection.h"
#include "core/remesh/internal/triangulate.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "tests/support/files.h"
#include "tests/support/meshes.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace auxmesh {
namespace {

using internal::SurfaceProjection;

std::vector<Point> corners_of(const Mesh& m, Face f) {
  std::vector<Point> c;
  for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) c.push_back(m.point(v));
  return c;
}

// Checks every query against the tree from three starts (the face it was made from, a
// neighbour, a random face), with and without the tree's own hint; returns how many queries.
int expect_walks_match_tree(const Mesh& triangles, const std::string& name) {
  const SurfaceProjection surface(triangles);
  SurfaceProjection::WalkMemory memory;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0, 1);
  const std::size_t face_count = triangles.number_of_faces();
  int queries = 0, mismatches = 0;
  const auto check = [&](const Point& p, Face from) {
    const Face neighbour = triangles.face(triangles.opposite(triangles.halfedge(from))) != Mesh::null_face()
                               ? triangles.face(triangles.opposite(triangles.halfedge(from)))
                               : from;
    const Face far{std::uint32_t(random() % face_count)};
    const SurfaceProjection::Nearest tree = surface.nearest(p);
    for (Face start : {from, neighbour, far}) {
      const SurfaceProjection::Nearest walk = surface.nearest_by_walk(p, start, Face(), memory);
      const SurfaceProjection::Nearest hinted_tree = surface.nearest(p, start);
      const SurfaceProjection::Nearest hinted_walk = surface.nearest_by_walk(p, start, start, memory);
      ++queries;
      const bool same = walk.face == tree.face && walk.point == tree.point && hinted_walk.face == hinted_tree.face &&
                        hinted_walk.point == hinted_tree.point;
      if (!same && ++mismatches <= 5)
        ADD_FAILURE() << name << ": query (" << p << ") from face " << start.idx() << ": walk " << walk.face.idx()
                      << " (" << walk.point << "), tree " << tree.face.idx() << " (" << tree.point << ")";
    }
  };
  const std::size_t step = std::max<std::size_t>(1, face_count / 800);
  for (std::size_t i = 0; i < face_count; i += step) {
    const Face f{std::uint32_t(i)};
    const std::vector<Point> c = corners_of(triangles, f);
    const Vector normal = CGAL::unit_normal(c[0], c[1], c[2]);
    const double edge = std::sqrt(CGAL::squared_distance(c[0], c[1]));
    double a = unit(random), b = unit(random);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const Point inside = c[0] + a * (c[1] - c[0]) + b * (c[2] - c[0]);
    for (double height : {0.0, 1e-9, 0.01, 0.07, -0.07, 0.3, -0.3, 2.0}) check(inside + height * edge * normal, f);
    // Ties: a corner, an edge's midpoint, and points above them.
    const Point middle = CGAL::midpoint(c[0], c[1]);
    for (const Point& tie : {c[0], middle, c[0] + 0.1 * edge * normal, middle + 0.1 * edge * normal}) check(tie, f);
  }
  EXPECT_EQ(mismatches, 0) << name;
  return queries;
}

Mesh triangulated(Mesh m) {
  internal::triangulate_polygons(m);
  return m;
}

TEST(SurfaceProjection, walk_gives_the_trees_point_and_face_on_a_torus) {
  EXPECT_GT(expect_walks_match_tree(triangulated(make_torus(60, 24, 2.0, 0.75)), "torus"), 5000);
}

TEST(SurfaceProjection, walk_gives_the_trees_point_and_face_on_a_thin_torus) {
  // Tube radius a fifth of a face: the other side of the tube is nearer than the ring's edge.
  EXPECT_GT(expect_walks_match_tree(triangulated(make_torus(120, 8, 2.0, 0.02)), "thin torus"), 5000);
}

TEST(SurfaceProjection, walk_gives_the_trees_point_and_face_between_two_close_sheets) {
  // Two 12 x 12 grids of unit squares 0.1 apart: a point 0.07 above one is nearer the other,
  // whose faces share no corner with the start (only the clearance check sees them).
  const PolygonSoup grid = polygon_soup_of(make_grid(12, 12, 1.0));
  PolygonSoup sheets;
  for (double z : {0.0, 0.1}) {
    const std::size_t first = sheets.points.size();
    for (const auto& p : grid.points) sheets.points.push_back({p[0], p[1], p[2] + z});
    for (const auto& f : grid.faces) {
      sheets.faces.push_back({first + f[0], first + f[1], first + f[2]});
      sheets.faces.push_back({first + f[0], first + f[2], first + f[3]});
    }
  }
  const Mesh mesh = build_checked_mesh(sheets, "two sheets", {.allow_non_quads = true, .require_quads = false});
  EXPECT_GT(expect_walks_match_tree(mesh, "two sheets"), 1000);
}

TEST(SurfaceProjection, walk_gives_the_trees_point_and_face_on_the_shared_triangle_meshes) {
  const std::vector<std::string> meshes = test::shared_meshes({"triangle"});
  if (meshes.empty()) GTEST_SKIP() << "no shared test data folder " << AUXMESH_SHARED_DATA;
  for (const std::string& name : meshes) {
    AUXMESH_SHARED_FILE_OR_SKIP(file, name);
    const Mesh input =
        build_checked_mesh(read_polygon_soup(file), name, {.allow_non_quads = true, .require_quads = false});
    expect_walks_match_tree(triangulated(input), name);
  }
}

TEST(SurfaceProjection, closest_by_walk_gives_the_normal_of_the_face_found) {
  const Mesh torus = triangulated(make_torus(30, 12));
  const SurfaceProjection surface(torus);
  SurfaceProjection::WalkMemory memory;
  for (Face f : torus.faces()) {
    const std::vector<Point> c = corners_of(torus, f);
    const Point p = CGAL::centroid(c[0], c[1], c[2]) + 0.05 * CGAL::unit_normal(c[0], c[1], c[2]);
    const SurfaceProjection::Hit tree = surface.closest(p), walk = surface.closest_by_walk(p, f, memory);
    ASSERT_EQ(walk.face, tree.face);
    EXPECT_EQ(walk.point, tree.point);
    EXPECT_EQ(walk.normal, tree.normal);
    EXPECT_EQ(tree.face, f);
  }
}

}  // namespace
}  // namespace auxmesh
