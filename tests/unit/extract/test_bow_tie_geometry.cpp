// The geometric invariants of bow tie meshes (check_bow_tie_geometry): folds and needle corners
// are found, regular grids have none, and adjust_bow_tie_corners lowers them on every quad mesh of
// ../shared/data and on random meshes with singular vertices, without changing the topology.
#include "core/extract/adjust_bow_tie_corners.h"
#include "core/extract/check_bow_tie_geometry.h"

#include "core/extract/extract_bow_ties.h"
#include "core/lattice/lattice.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "core/mesh/models.h"
#include "core/mesh/self_intersections.h"
#include "core/remesh/internal/triangulate.h"
#include "io/read_mesh.h"
#include "tests/support/expectations.h"
#include "tests/support/files.h"
#include "tests/support/random_quad_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

namespace auxmesh {
namespace {

// Pairs of faces that cross (exactly, after triangulating every face), not counting the
// triangles without area that a flat corner makes.
std::size_t overlapping_face_pairs(Mesh bow_ties) {
  internal::triangulate_polygons(bow_ties);
  std::size_t crossing = 0;
  for (const auto& [f, g] : find_self_intersections(bow_ties)) crossing += f != g ? 1 : 0;
  return crossing;
}

TEST(BowTieGeometry, regular_grids_are_fold_free) {
  for (const Mesh& quads : {make_grid(8, 6), make_torus(8, 6)}) {
    const Mesh bow_ties = extract_bow_ties(quads).bow_tie_mesh;
    const BowTieGeometryCheck check = check_bow_tie_geometry(bow_ties);
    EXPECT_TRUE(check.fold_free());
    EXPECT_TRUE(check.closed_corners.empty());
    EXPECT_EQ(overlapping_face_pairs(bow_ties), 0u);
  }
}

TEST(BowTieGeometry, plane_grid_corners_are_the_method_angles) {
  // Bow ties and internal bow ties of the unit grid: walls (0, 3/4) and (1, 1/4), so corners
  // of atan(4) = 75.96 degrees and waists of 180 + 2 atan(1/4) = 208.07 degrees.
  const Mesh quads = make_grid(8, 6);
  const Mesh& out = extract_bow_ties(quads).bow_tie_mesh;
  const auto kind = out.property_map<Face, FaceKind>(prop::face_kind).first;
  const double corner = std::atan(4.0) * 180 / std::numbers::pi,
               waist = 180 + 2 * std::atan(0.25) * 180 / std::numbers::pi;
  std::size_t checked = 0;
  for (Face f : out.faces()) {
    if (kind[f] == FaceKind::gap) continue;
    for (Halfedge h : CGAL::halfedges_around_face(out.halfedge(f), out)) {
      const double angle = corner_angle(out, h, Vector(0, 0, 1)) * 180 / std::numbers::pi;
      EXPECT_TRUE(std::abs(angle - corner) < 1e-9 || std::abs(angle - waist) < 1e-9) << angle;
      ++checked;
    }
  }
  EXPECT_GT(checked, 100u);
}

TEST(BowTieGeometry, detects_a_folded_fan) {
  // Four quads around a vertex; the centre pulled across an edge of its fan (a quad turns over),
  // or a neighbour pulled across the centre (a corner becomes reflex: the fan winds twice).
  Mesh mesh = make_grid(2, 2);
  const Vertex centre(4), right(5);
  EXPECT_TRUE(fan_winds_once(mesh, centre));
  mesh.point(centre) = Point(2.5, 1.2, 0);
  EXPECT_FALSE(fan_winds_once(mesh, centre));
  mesh.point(centre) = Point(1, 1, 0);
  mesh.point(right) = Point(0.5, 1.1, 0);
  EXPECT_FALSE(fan_winds_once(mesh, centre));
  EXPECT_FALSE(check_bow_tie_geometry(mesh).fold_free());
}

TEST(BowTieGeometry, own_plane_finds_a_needle_the_mean_normal_hides) {
  // fandisk's gap 877 in its plane: a vertex gap whose two last corners slid along collinear
  // edges on either side of its vertex (0, 0), so its edge runs back over it: a 360 degree corner.
  Mesh mesh;
  const Vertex v = mesh.add_vertex(Point(0, 0, 0)), a = mesh.add_vertex(Point(-0.05, -0.31, 0)),
               b = mesh.add_vertex(Point(0.61, 0, 0)), c = mesh.add_vertex(Point(-0.57, -0.01, 0));
  const Face f = mesh.add_face(v, a, b, c);
  ASSERT_NE(f, Face());
  EXPECT_FALSE(face_winds_once(mesh, f));
  Halfedge at_c = mesh.halfedge(f);
  while (mesh.target(at_c) != c) at_c = mesh.next(at_c);
  EXPECT_GT(face_corner_angle(mesh, at_c) * 180 / std::numbers::pi, 359.0);
  const BowTieGeometryCheck check = check_bow_tie_geometry(mesh);
  EXPECT_EQ(check.overlapping_faces.size(), 1u);
  EXPECT_FALSE(check.fold_free());
  bool needle = false;
  for (Halfedge h : check.closed_corners) needle = needle || mesh.target(h) == c;
  EXPECT_TRUE(needle);
  EXPECT_EQ(face_defects(mesh, f), 2u);  // overlapping, and the needle
  // Tilted out of the plane (as the mean normal sees it at a crease) it stays a needle in its own.
  mesh.point(a) = Point(-0.05, -0.31, 0.1);
  EXPECT_FALSE(face_winds_once(mesh, f));
  // The vertex moved into the face clears it (adjust_bow_tie_corners' nudge).
  mesh.point(a) = Point(-0.05, -0.31, 0);
  mesh.point(v) = Point(-0.02, -0.03, 0);
  EXPECT_TRUE(face_winds_once(mesh, f));
  EXPECT_EQ(face_defects(mesh, f), 0u);
}

// Positions of two meshes of the same topology, vertex by vertex.
bool same_points(const Mesh& a, const Mesh& b) {
  if (a.number_of_vertices() != b.number_of_vertices()) return false;
  for (Vertex v : a.vertices())
    if (a.point(v) != b.point(v)) return false;
  return true;
}

// The adjusted and the fixed-attraction bow tie mesh: same faces of the same kinds, corner for corner.
void expect_same_faces(const Mesh& adjusted, const Mesh& fixed) {
  ASSERT_EQ(adjusted.number_of_faces(), fixed.number_of_faces());
  ASSERT_EQ(adjusted.number_of_vertices(), fixed.number_of_vertices());
  const auto kind_a = adjusted.property_map<Face, FaceKind>(prop::face_kind).first;
  const auto kind_f = fixed.property_map<Face, FaceKind>(prop::face_kind).first;
  std::size_t differ = 0;
  for (Face f : fixed.faces()) {
    differ += kind_a[f] != kind_f[f] ? 1 : 0;
    Halfedge h = adjusted.halfedge(f), g = fixed.halfedge(f);
    for (std::size_t k = 0; k < fixed.degree(f); ++k, h = adjusted.next(h), g = fixed.next(g))
      differ += adjusted.target(h) != fixed.target(g) ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u);
}

TEST(BowTieGeometry, regular_grids_have_nothing_to_adjust) {
  ExtractOptions fixed;
  fixed.merge.adjust_corners = false;
  ExtractOptions general;
  general.merge.shared_attraction = 0.3;
  general.merge.opposite_attraction = 0.2;
  ExtractOptions general_fixed = general;
  general_fixed.merge.adjust_corners = false;
  for (const Mesh& quads : {make_grid(8, 6), make_torus(8, 6), make_torus(4, 4), make_goblet()}) {
    for (const auto& [options, reference] : {std::pair{ExtractOptions{}, fixed}, std::pair{general, general_fixed}}) {
      const ExtractResult adjusted = extract_bow_ties(quads, options);
      EXPECT_EQ(adjusted.corners.adjusted_corners, 0u);
      EXPECT_TRUE(same_points(adjusted.bow_tie_mesh, extract_bow_ties(quads, reference).bow_tie_mesh));
    }
  }
}

// Faces whose normal is against every input face at their corners' origins.
std::size_t faces_against_input(const Mesh& quads, const Mesh& bow_ties) {
  const auto origin = bow_ties.property_map<Vertex, Vertex>(prop::origin_vertex).first;
  std::size_t against = 0;
  for (Face f : bow_ties.faces()) {
    const Vector n = vector_area(bow_ties, f);
    bool agrees = false;
    for (Vertex u : CGAL::vertices_around_face(bow_ties.halfedge(f), bow_ties))
      for (Face g : CGAL::faces_around_target(quads.halfedge(origin[u]), quads))
        agrees = agrees || (g != Face() && n * vector_area(quads, g) > 0);
    against += agrees ? 0 : 1;
  }
  return against;
}

// Fixed attractions against adjusted corners on one quad mesh: same topology and faces, never more
// defects, and nothing moved where nothing was broken. Returns the adjusted result.
ExtractResult expect_adjustment_keeps_topology(const Mesh& quads, const std::string& name) {
  ExtractOptions fixed;
  fixed.merge.adjust_corners = false;
  const ExtractResult before = extract_bow_ties(quads, fixed);
  ExtractResult after = extract_bow_ties(quads);
  expect_same_faces(after.bow_tie_mesh, before.bow_tie_mesh);
  test::expect_same_topology(quads, after.bow_tie_mesh);
  // The fixed attractions already turn a few faces of some random meshes against the input (a
  // limitation of the merging operator there); a move never turns one more.
  EXPECT_LE(faces_against_input(quads, after.bow_tie_mesh), faces_against_input(quads, before.bow_tie_mesh)) << name;
  EXPECT_EQ(after.bow_tie_faces, before.bow_tie_faces) << name;
  EXPECT_EQ(after.gap_faces, before.gap_faces) << name;
  EXPECT_LE(after.corners.defects_after, after.corners.defects_before) << name;
  if (after.corners.defects_before == 0) {
    EXPECT_EQ(after.corners.adjusted_corners, 0u) << name;
  }
  if (after.corners.adjusted_corners == 0) {
    EXPECT_TRUE(same_points(after.bow_tie_mesh, before.bow_tie_mesh)) << name;
  }
  return after;
}

// Random meshes with singular vertices (valence 3, 5, ...), holes and thin parts.
TEST(BowTieGeometry, adjustment_lowers_defects_on_random_meshes_with_singularities) {
  std::size_t before = 0, after = 0, adjusted = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const test::RandomQuadMesh random = test::random_quad_mesh(seed, 200);
    const Mesh quads = build_checked_mesh(random.soup, random.description);
    const ExtractResult r = expect_adjustment_keeps_topology(quads, random.description);
    before += r.corners.defects_before;
    after += r.corners.defects_after;
    adjusted += r.corners.adjusted_corners;
  }
  std::cerr << "40 random meshes: defects " << before << " -> " << after << ", " << adjusted << " corners moved\n";
  EXPECT_LT(after, before);
}

// What is left on the meshes of ../shared/data after the adjustment, as docs/method.md lists it.
class BowTieGeometryRealMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(BowTieGeometryRealMesh, adjustment_keeps_topology_and_lowers_defects) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  MeshCheckOptions non_quads;
  non_quads.allow_non_quads = true;  // quad_dominant: the others become gaps, as extract --allow-non-quads takes them
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string(), non_quads);
  const ExtractResult r = expect_adjustment_keeps_topology(quads, GetParam());
  const Mesh& bow_ties = r.bow_tie_mesh;
  const BowTieGeometryCheck check = check_bow_tie_geometry(bow_ties);
  std::size_t interior_folds = 0;
  for (Vertex v : check.folded_vertices) interior_folds += bow_ties.is_border(v) ? 0 : 1;
  std::cerr << GetParam() << ": " << r.corners.adjusted_corners << " corners moved, defects "
            << r.corners.defects_before << " -> " << r.corners.defects_after << "; " << check.folded_vertices.size()
            << " folded vertices (" << interior_folds << " interior) of " << bow_ties.number_of_vertices() << ", "
            << check.overlapping_faces.size() << " overlapping faces, " << check.flat_corners.size() << " flat and "
            << check.closed_corners.size() << " closed corners, " << overlapping_face_pairs(bow_ties)
            << " crossing face pairs\n";
  // The coarse control meshes (quad_dominant) fold about a third of their fans: their faces bend
  // more than the mean normal can see; the finer quad meshes fold fewer than 5%.
  if (bow_ties.number_of_vertices() > 1000) {
    EXPECT_LT(check.folded_vertices.size(), bow_ties.number_of_vertices() / 20);
  }
  EXPECT_LE(check.overlapping_faces.size(), 1u);  // skull's bow tie 1428, on an input fold
}

INSTANTIATE_TEST_SUITE_P(SharedData, BowTieGeometryRealMesh,
                         ::testing::ValuesIn(test::shared_meshes({"quad", "quad_dominant"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BowTieGeometryRealMesh);

// fandisk and hand needed a local wrap at 100 mm with the fixed attractions (gaps running back
// over their own vertex at a crease); with the corners moved back, the local repairs suffice.
// inspired's needle gaps sit at border vertices: their slid corners move off the input edges.
class BowTieGeometryLatticeWithoutUnion : public ::testing::TestWithParam<std::string> {};

TEST_P(BowTieGeometryLatticeWithoutUnion, at_100_mm) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  Mesh bow_ties = extract_bow_ties(build_checked_mesh(read_polygon_soup(file), file.string())).bow_tie_mesh;
  scale_about_origin(bow_ties, 100 / longest_side(bow_ties));  // as `lattice --size 100` scales
  LatticeOptions local_repairs_only;
  local_repairs_only.allow_autorefine = false;
  local_repairs_only.allow_local_wrap = false;
  local_repairs_only.allow_wrap = false;
  const LatticeResult lattice = build_lattice(bow_ties, local_repairs_only);  // throws if they do not suffice
  EXPECT_TRUE(lattice.check.printable());
  EXPECT_FALSE(lattice.autorefined || lattice.locally_wrapped || lattice.wrapped);
}

INSTANTIATE_TEST_SUITE_P(SharedData, BowTieGeometryLatticeWithoutUnion,
                         ::testing::Values("fandisk_quads.off", "hand_lowres_quadriflow.obj",
                                           "inspired_mesh_quads_Conjugate.off"));

}  // namespace
}  // namespace auxmesh
