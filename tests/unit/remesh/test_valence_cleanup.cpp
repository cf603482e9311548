// The clean-ups of the quad-dominant mesh before its split into quads (merge_lone_triangles,
// rotate_quad_edges): on flat patches where the answer is known, and on paired triangles of
// generated surfaces (torus, sphere, open tube), where each change must keep a valid mesh with
// its vertices, topology and feature edges, and leave neither more irregular vertices after the
// split nor valences further from 4.
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/models.h"
#include "core/remesh/internal/cross_field.h"
#include "core/remesh/internal/merge_lone_triangles.h"
#include "core/remesh/internal/pair_triangles.h"
#include "core/remesh/internal/relax_quads.h"
#include "core/remesh/internal/rotate_quad_edges.h"
#include "core/remesh/internal/surface_projection.h"
#include "core/remesh/internal/triangulate.h"
#include "io/write_mesh.h"
#include "tests/support/expectations.h"
#include "tests/support/meshes.h"

#include <gtest/gtest.h>

#include <iostream>
#include <set>

namespace auxmesh {
namespace {

Mesh polygons(const PolygonSoup& soup) {
  return build_checked_mesh(soup, "test", {.allow_non_quads = true, .require_quads = false});
}

Mesh triangulated(const Mesh& mesh) {
  Mesh t = mesh;
  internal::triangulate_polygons(t);
  return t;
}

// Irregular vertices the split into quads will leave (a vertex keeps its valence; each triangle
// leaves a valence-3 centre), and the sum of (valence - 4)^2 (3 on the boundary), counted here
// on their own.
struct SplitIrregularity {
  std::size_t vertices = 0;
  long squared = 0;
};
SplitIrregularity split_irregularity(const Mesh& m) {
  SplitIrregularity s;
  for (Vertex v : m.vertices()) {
    const long valence = long(m.degree(v)), ideal = m.is_border(v) ? 3 : 4;
    s.vertices += (m.is_border(v) ? valence == 2 || valence == 3 : valence == 4) ? 0 : 1;
    s.squared += (valence - ideal) * (valence - ideal);
  }
  for (Face f : m.faces())
    if (m.degree(f) == 3) ++s.vertices, ++s.squared;
  return s;
}

std::size_t triangles_of(const Mesh& m) {
  std::size_t n = 0;
  for (Face f : m.faces()) n += m.degree(f) == 3 ? 1 : 0;
  return n;
}

const auto no_feature = [](std::size_t, std::size_t) { return false; };

// A flat 3 x 3 grid of unit squares with its centre square cut into two triangles.
TEST(ValenceCleanup, two_triangles_of_a_square_become_the_square_again) {
  const PolygonSoup grid = polygon_soup_of(make_grid(3, 3, 1.0));
  PolygonSoup cut{grid.points, {}};
  std::size_t centre = 0;
  for (std::size_t i = 0; i < grid.faces.size(); ++i) {
    const auto& f = grid.faces[i];
    double x = 0, y = 0;
    for (std::size_t v : f) x += grid.points[v][0] / 4, y += grid.points[v][1] / 4;
    if (std::abs(x - 1.5) < 1e-9 && std::abs(y - 1.5) < 1e-9) {
      centre = i;
      cut.faces.push_back({f[0], f[1], f[2]});
      cut.faces.push_back({f[0], f[2], f[3]});
    } else {
      cut.faces.push_back(f);
    }
  }
  Mesh m = polygons(cut);
  const Mesh reference = triangulated(polygons(grid));
  const internal::SurfaceProjection surface(reference);
  const internal::LoneTriangleMerges merges = internal::merge_lone_triangles(m, no_feature, surface);
  EXPECT_EQ(merges.into_a_quad, 1u);
  EXPECT_EQ(merges.across_a_quad, 0u);
  m.collect_garbage();
  ASSERT_EQ(m.number_of_faces(), 9u);
  EXPECT_EQ(triangles_of(m), 0u);
  // The square itself: the face holding the centre square's four corners.
  std::set<std::size_t> square(grid.faces[centre].begin(), grid.faces[centre].end()), found;
  for (Face f : m.faces()) {
    std::set<std::size_t> corners;
    for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) corners.insert(v.idx());
    if (corners == square) found = corners;
  }
  EXPECT_EQ(found, square);
  EXPECT_EQ(split_irregularity(m).vertices, 0u);
}

// A hexagon (a flat 2 x 1 rectangle with its long sides' midpoints pushed out) cut into a
// triangle, a quad and a triangle.
PolygonSoup triangle_quad_triangle() {
  PolygonSoup hexagon;
  hexagon.points = {{0, 0, 0}, {1, -0.2, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1.2, 0}, {0, 1, 0}};
  hexagon.faces = {{0, 1, 5}, {1, 3, 4, 5}, {1, 2, 3}};
  return hexagon;
}

// Merged into two quads.
TEST(ValenceCleanup, triangles_on_two_sides_of_a_quad_become_two_quads) {
  const PolygonSoup hexagon = triangle_quad_triangle();
  Mesh m = polygons(hexagon);
  const Mesh reference = triangulated(m);
  const internal::SurfaceProjection surface(reference);
  const internal::LoneTriangleMerges merges = internal::merge_lone_triangles(m, no_feature, surface);
  EXPECT_EQ(merges.across_a_quad, 1u);
  m.collect_garbage();
  ASSERT_EQ(m.number_of_faces(), 2u);
  for (Face f : m.faces()) {
    EXPECT_EQ(m.degree(f), 4u);
    EXPECT_TRUE(internal::is_convex_face(m, f));
    EXPECT_GT(vector_area(m, f).z(), 0) << "turned over";
  }
  test::expect_same_topology(polygons(hexagon), m);
}

// The same, with the quad's edge to one triangle a feature: no merge, and the edge stays.
TEST(ValenceCleanup, feature_edges_are_never_removed) {
  Mesh m = polygons(triangle_quad_triangle());
  const Mesh reference = triangulated(m);
  const internal::SurfaceProjection surface(reference);
  const auto feature = [](std::size_t a, std::size_t b) { return std::min(a, b) == 1 && std::max(a, b) == 5; };
  const internal::LoneTriangleMerges merges = internal::merge_lone_triangles(m, feature, surface);
  EXPECT_EQ(merges.into_a_quad + merges.across_a_quad, 0u);
  internal::rotate_quad_edges(m, feature, surface);  // may turn the other edge
  EXPECT_TRUE(CGAL::halfedge(Vertex(1), Vertex(5), m).second);
  EXPECT_EQ(m.number_of_faces(), 3u);
}

struct Case {
  std::string name;
  Mesh triangles;
  bool irregular = false;  // the pairing leaves irregular vertices (else: nothing to clean up)
};

// The sphere's triangles with a centre above z = 0.3: an open cap.
Mesh sphere_without_cap(int levels) {
  PolygonSoup s = test::sphere_soup(levels, 1.0), open{s.points, {}};
  for (const auto& f : s.faces)
    if (s.points[f[0]][2] + s.points[f[1]][2] + s.points[f[2]][2] < 0.9) open.faces.push_back(f);
  return polygons(open);
}

// Triangles cut from quads along alternating diagonals (valences 4 to 8), so the pairing leaves
// irregular vertices and lone triangles to clean up.
Mesh cut_along_alternating_diagonals(const Mesh& quads) {
  const PolygonSoup soup = polygon_soup_of(quads);
  PolygonSoup t{soup.points, {}};
  for (std::size_t i = 0; i < soup.faces.size(); ++i) {
    const auto& f = soup.faces[i];
    const std::size_t apex = i % 3 ? 0 : 1;
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      t.faces.push_back({f[apex], f[(apex + k) % f.size()], f[(apex + k + 1) % f.size()]});
  }
  return polygons(t);
}

TEST(ValenceCleanup, paired_triangles_of_generated_surfaces_get_no_more_irregular_and_stay_valid) {
  for (const Case& c :
       {Case{"sphere", polygons(test::sphere_soup(3, 1.0)), true}, Case{"open sphere", sphere_without_cap(3), true},
        Case{"torus", cut_along_alternating_diagonals(make_torus(30, 14, 2.0, 0.75))},
        Case{"open tube", cut_along_alternating_diagonals(make_cylinder(24, 10, 1.0, 2.0))},
        Case{"flat grid", cut_along_alternating_diagonals(make_grid(12, 9, 1.0))}}) {
    SCOPED_TRACE(c.name);
    const std::vector<bool> sharp(c.triangles.number_of_edges(), false);
    const internal::CrossField field = internal::smooth_cross_field(c.triangles, sharp);
    const internal::TrianglePairing pairing = internal::pair_triangles(c.triangles, field, sharp, 1);
    PolygonSoup soup = polygon_soup_of(c.triangles);
    soup.faces = pairing.faces;
    const Mesh paired = polygons(soup);
    // Features: every edge of the pairing with both ends in the lower half (z < 0, or y < 2 on the grid).
    const auto low = [&](std::size_t v) {
      const Point& p = paired.point(Vertex(v));
      return c.name == "flat grid" ? p.y() < 2 : p.z() < 0;
    };
    const auto feature = [&](std::size_t a, std::size_t b) { return low(a) && low(b); };
    std::set<std::pair<std::size_t, std::size_t>> feature_edges;
    for (Edge e : paired.edges()) {
      const std::size_t a = paired.vertex(e, 0).idx(), b = paired.vertex(e, 1).idx();
      if (feature(a, b)) feature_edges.insert({std::min(a, b), std::max(a, b)});
    }
    const internal::SurfaceProjection surface(c.triangles);
    Mesh m = paired;
    const internal::LoneTriangleMerges merges = internal::merge_lone_triangles(m, feature, surface);
    const std::size_t rotations = internal::rotate_quad_edges(m, feature, surface);
    m.collect_garbage();
    const PolygonSoup result = polygon_soup_of(m);
    ASSERT_NO_THROW(polygons(result));
    test::expect_same_topology(paired, m);
    EXPECT_EQ(m.number_of_vertices(), paired.number_of_vertices());
    for (Vertex v : m.vertices()) EXPECT_EQ(m.point(v), paired.point(v));
    const std::size_t merged = merges.into_a_quad + merges.across_a_quad;
    EXPECT_EQ(triangles_of(m), triangles_of(paired) - 2 * merged);
    EXPECT_EQ(m.number_of_faces(), paired.number_of_faces() - merged);
    for (const auto& [a, b] : feature_edges)
      EXPECT_TRUE(CGAL::halfedge(Vertex(a), Vertex(b), m).second) << a << "-" << b;
    std::size_t non_convex_before = 0, non_convex_after = 0;
    for (Face f : paired.faces()) non_convex_before += internal::is_convex_face(paired, f) ? 0 : 1;
    for (Face f : m.faces()) non_convex_after += internal::is_convex_face(m, f) ? 0 : 1;
    EXPECT_LE(non_convex_after, non_convex_before);
    const SplitIrregularity before = split_irregularity(paired), after = split_irregularity(m);
    EXPECT_LE(after.squared, before.squared);
    EXPECT_LE(after.vertices, before.vertices);
    if (c.irregular) {
      EXPECT_LT(after.vertices, before.vertices) << "nothing cleaned up";
    }
    std::cout << c.name << ": irregular after the split " << before.vertices << " -> " << after.vertices << " ("
              << merged << " merges, " << rotations << " rotations)\n";
  }
}

}  // namespace
}  // namespace auxmesh
