// open_faces_by_moving_corners: narrow faces of a bow tie mesh opened by moving their corners
// along their input edges, while every face around keeps its invariants; nothing moves where
// nothing is narrow. On generated meshes and on every quad mesh of ../shared/data.
#include "core/lattice/open_faces_by_moving_corners.h"

#include "core/extract/extract_bow_ties.h"
#include "core/lattice/internal/construction.h"
#include "core/lattice/lattice.h"
#include "core/lattice/lattice_of_bow_ties.h"
#include "core/mesh/errors.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "core/mesh/models.h"
#include "io/read_mesh.h"
#include "tests/support/expectations.h"
#include "tests/support/files.h"
#include "tests/support/random_quad_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

namespace auxmesh {
namespace {

// By face: flat and its hole opens at half the strut width (the lattice's test).
std::vector<bool> open_faces(const Mesh& bow_ties, double strut_width) {
  const internal::Frame frame = internal::make_frame(bow_ties);
  std::vector<bool> opens(bow_ties.num_faces(), false);
  for (Face f : bow_ties.faces())
    opens[f.idx()] = frame.face_is_flat[f.idx()] && internal::face_hole_opens(bow_ties, f, strut_width / 2);
  return opens;
}

// A bow tie's waist (its two corners on one input edge, opposite in the hexagon) shorter than its ends.
bool reentrant(const Mesh& quads, const Mesh& bow_ties, Face f) {
  const auto kind = bow_ties.property_map<Face, FaceKind>(prop::face_kind).first;
  const auto along = bow_ties.property_map<Vertex, Halfedge>(prop::origin_halfedge).first;
  if (kind[f] != FaceKind::bow_tie || bow_ties.degree(f) != 6) return true;
  std::vector<Point> p;
  std::vector<Edge> e;
  for (Vertex u : CGAL::vertices_around_face(bow_ties.halfedge(f), bow_ties)) {
    p.push_back(bow_ties.point(u));
    e.push_back(along[u] == Halfedge() ? Edge() : quads.edge(along[u]));
  }
  for (std::size_t i = 0; i < 3; ++i)
    if (e[i] != Edge() && e[i] == e[i + 3]) {
      const double waist = CGAL::squared_distance(p[i], p[i + 3]);
      return waist < CGAL::squared_distance(p[i + 1], p[i + 2]) &&
             waist < CGAL::squared_distance(p[(i + 4) % 6], p[(i + 5) % 6]);
    }
  return true;
}

struct Opened {
  Mesh before, after;
  CornerOpening opening;
};

Opened open_corners(const Mesh& quads, double strut_width) {
  Opened o;
  o.before = extract_bow_ties(quads).bow_tie_mesh;
  o.after = o.before;
  CornerOpeningOptions options;
  options.strut_width = strut_width;
  o.opening = open_faces_by_moving_corners(quads, o.after, options);
  return o;
}

// What open_faces_by_moving_corners promises, face by face and vertex by vertex.
void expect_invariants_kept(const Mesh& quads, const Opened& o, double strut_width, const std::string& name) {
  SCOPED_TRACE(name);
  ASSERT_EQ(o.before.num_faces(), o.after.num_faces());
  const std::vector<bool> was_open = open_faces(o.before, strut_width), is_open = open_faces(o.after, strut_width);
  std::size_t narrow = 0, opened = 0, closed = 0, unfolded = 0;
  for (Face f : o.after.faces()) {
    narrow += was_open[f.idx()] ? 0 : 1;
    opened += !was_open[f.idx()] && is_open[f.idx()] ? 1 : 0;
    closed += was_open[f.idx()] && !is_open[f.idx()] ? 1 : 0;
    EXPECT_LE(face_defects(o.after, f), face_defects(o.before, f)) << "face " << f.idx();
    if (reentrant(quads, o.before, f)) unfolded += reentrant(quads, o.after, f) ? 0 : 1;
  }
  EXPECT_EQ(closed, 0u) << "open faces made narrow";
  EXPECT_EQ(unfolded, 0u) << "bow ties no longer re-entrant";
  const internal::Frame frame = internal::make_frame(o.before);
  std::size_t flat_narrow = 0;
  for (Face f : o.before.faces()) flat_narrow += frame.face_is_flat[f.idx()] && !was_open[f.idx()] ? 1 : 0;
  EXPECT_EQ(o.opening.narrow_faces, flat_narrow);
  EXPECT_EQ(o.opening.opened_faces, opened);
  EXPECT_LE(opened, narrow);
  const auto along = o.after.property_map<Vertex, Halfedge>(prop::origin_halfedge).first;
  const auto fraction = o.after.property_map<Vertex, double>(prop::origin_fraction).first;
  std::size_t moved = 0;
  for (Vertex v : o.after.vertices()) {
    EXPECT_LE(vertex_defects(o.after, v), vertex_defects(o.before, v)) << "vertex " << v.idx();
    if (o.after.point(v) == o.before.point(v)) continue;
    ++moved;
    // Moved along its input edge, to the fraction it reports, within (0, 1/2).
    ASSERT_NE(along[v], Halfedge());
    const Point& a = quads.point(quads.source(along[v]));
    const Point& b = quads.point(quads.target(along[v]));
    EXPECT_GT(fraction[v], 0.0);
    EXPECT_LT(fraction[v], 0.5);
    EXPECT_LT(CGAL::squared_distance(o.after.point(v), a + fraction[v] * (b - a)),
              1e-20 * CGAL::squared_distance(a, b));
  }
  EXPECT_EQ(moved, o.opening.moved_corners);
  EXPECT_TRUE(moved == 0 || opened + o.opening.straightened_faces > 0) << "corners moved without opening a face";
}

TEST(OpenFacesByMovingCorners, nothing_moves_where_nothing_is_narrow) {
  // 6.4 mm quads, 0.8 mm struts: every bow tie opens (waist 1.6 mm); the one narrow face, a gap
  // face at the border, opens by no allowed move, so none is kept: the grid keeps its exact geometry.
  const Mesh quads = make_grid(8, 8, 6.4);
  const Opened o = open_corners(quads, 0.8);
  EXPECT_EQ(o.opening.moved_corners, 0u);
  for (Vertex v : o.after.vertices()) EXPECT_EQ(o.after.point(v), o.before.point(v));
}

// Random quad meshes with singular vertices, at 6.4 mm quads (the default cell's): their gap faces
// between stripes are as thin as the remeshed meshes' (an eighth of a quad edge on one side).
Mesh random_quads_at_default_cell(std::uint64_t seed) {
  const test::RandomQuadMesh random = test::random_quad_mesh(seed, 200);
  Mesh quads = build_checked_mesh(random.soup, random.description);
  double length = 0;
  for (Edge e : quads.edges())
    length += std::sqrt(CGAL::squared_distance(quads.point(quads.vertex(e, 0)), quads.point(quads.vertex(e, 1))));
  scale_about_origin(quads, 6.4 / (length / quads.number_of_edges()));
  return quads;
}

std::size_t filled_narrow(const LatticeResult& result) {
  std::size_t filled = 0;
  for (const Repair& r : result.repairs) filled += r.action == RepairAction::filled_narrow_faces ? r.count : 0;
  return filled;
}

TEST(OpenFacesByMovingCorners, narrow_gap_face_opens) {
  // Seed 3 (a tube with singular vertices): thin gap faces between stripes, as on remeshed meshes.
  const Mesh quads = random_quads_at_default_cell(3);
  const double w = 0.8;
  const Opened o = open_corners(quads, w);
  expect_invariants_kept(quads, o, w, "seed 3");
  const auto kind = o.before.property_map<Face, FaceKind>(prop::face_kind).first;
  const std::vector<bool> was_open = open_faces(o.before, w), is_open = open_faces(o.after, w);
  std::size_t narrow_gaps = 0, opened_gaps = 0;
  for (Face f : o.before.faces()) {
    if (kind[f] != FaceKind::gap || was_open[f.idx()]) continue;
    ++narrow_gaps;
    opened_gaps += is_open[f.idx()] ? 1 : 0;
  }
  ASSERT_GT(narrow_gaps, 0u);
  EXPECT_GT(opened_gaps, 0u);
  // The lattice fills fewer faces for narrowness, and both solids are valid.
  LatticeOptions options;
  options.strut_width = w;
  const LatticeResult before = build_lattice(o.before, options), after = build_lattice(o.after, options);
  test::expect_valid_solid(before.solid);
  test::expect_valid_solid(after.solid);
  EXPECT_LE(filled_narrow(after) + opened_gaps, filled_narrow(before));
}

// build_lattice_of_bow_ties keeps the moves with their repair, and builds on the moved corners.
TEST(LatticeOfBowTies, builds_on_the_moved_corners_and_names_the_repair) {
  const Mesh quads = random_quads_at_default_cell(3);
  const Opened o = open_corners(quads, 0.8);
  ASSERT_GT(o.opening.moved_corners, 0u);
  Mesh bow_ties = o.before;
  const BowTieLatticeResult built = build_lattice_of_bow_ties(quads, bow_ties);
  ASSERT_TRUE(built.opening.has_value());
  EXPECT_FALSE(built.moves_undone);
  EXPECT_EQ(built.opening->moved_corners, o.opening.moved_corners);
  for (Vertex v : bow_ties.vertices()) EXPECT_EQ(bow_ties.point(v), o.after.point(v));
  ASSERT_FALSE(built.lattice.repairs.empty());
  EXPECT_EQ(built.lattice.repairs.front().action, RepairAction::moved_corners);
  EXPECT_EQ(built.lattice.repairs.front().count, o.opening.moved_corners);
  test::expect_valid_solid(built.lattice.solid);
  // Without the moves: the extracted corners, no opening, the lattice build_lattice makes.
  Mesh kept = o.before;
  const BowTieLatticeResult plain = build_lattice_of_bow_ties(quads, kept, {.lattice = {}, .move_corners = false});
  EXPECT_FALSE(plain.opening.has_value());
  for (Vertex v : kept.vertices()) EXPECT_EQ(kept.point(v), o.before.point(v));
  EXPECT_EQ(plain.lattice.solid.number_of_faces(), build_lattice(o.before).solid.number_of_faces());
}

// When the lattice on the moved corners would need the whole-lattice wrap, the corners go back:
// forced here by allowing no repair but that wrap, on a mesh whose moved lattice collides.
TEST(LatticeOfBowTies, moves_are_put_back_when_they_need_the_whole_wrap) {
  BowTieLatticeOptions options;
  options.lattice.max_repair_rounds = 0;
  options.lattice.allow_autorefine = false;
  options.lattice.allow_local_wrap = false;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Mesh quads = random_quads_at_default_cell(seed);
    const Opened o = open_corners(quads, 0.8);
    if (o.opening.moved_corners == 0) continue;
    LatticeOptions without_wrap = options.lattice;
    without_wrap.allow_wrap = false;
    bool moved_needs_wrap = false;
    try {
      build_lattice(o.after, without_wrap);
    } catch (const TopologyError&) {
      moved_needs_wrap = true;
    }
    Mesh bow_ties = o.before;
    const BowTieLatticeResult built = build_lattice_of_bow_ties(quads, bow_ties, options);
    EXPECT_EQ(built.moves_undone, moved_needs_wrap) << "seed " << seed;
    const Mesh& expected = moved_needs_wrap ? o.before : o.after;
    for (Vertex v : bow_ties.vertices()) ASSERT_EQ(bow_ties.point(v), expected.point(v)) << "seed " << seed;
    const bool repair_named =
        !built.lattice.repairs.empty() && built.lattice.repairs.front().action == RepairAction::moved_corners;
    EXPECT_EQ(repair_named, !moved_needs_wrap) << "seed " << seed;
    if (moved_needs_wrap) return;  // the put-back path was taken and checked
  }
  ADD_FAILURE() << "no generated mesh's moved lattice needed the whole wrap: the put-back path is untested";
}

TEST(OpenFacesByMovingCorners, invariants_kept_on_random_meshes) {
  std::size_t opened = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const Mesh quads = random_quads_at_default_cell(seed);
    const Opened o = open_corners(quads, 0.8);
    expect_invariants_kept(quads, o, 0.8, "seed " + std::to_string(seed));
    opened += o.opening.opened_faces;
  }
  EXPECT_GT(opened, 0u);
}

// The one-face test the moves measure with (what does not depend on the inset computed once, for
// a bisection) says what the lattice's check on the whole mesh's frame says, at every inset,
// before and after the moves.
TEST(OpenFacesByMovingCorners, face_hole_agrees_with_the_lattice_check) {
  std::size_t opening = 0, not_opening = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Mesh quads = random_quads_at_default_cell(seed);
    const Opened o = open_corners(quads, 0.8);
    for (const Mesh* mesh : {&o.before, &o.after}) {
      const internal::Frame frame = internal::make_frame(*mesh);
      for (Face f : mesh->faces()) {
        const std::optional<internal::FaceHole> hole = internal::face_hole(*mesh, f);
        if (!hole) continue;
        EXPECT_TRUE(frame.face_is_flat[f.idx()]);
        for (int i = 1; i <= 20; ++i) {
          const double inset = 0.05 * i;
          const bool fits = internal::check_face_inset(*mesh, frame, f.idx(), inset).fits;
          EXPECT_EQ(internal::face_hole_opens(*hole, inset), fits) << "seed " << seed << " face " << f.idx();
          EXPECT_EQ(internal::face_hole_opens(*mesh, f, inset), fits);
          ++(fits ? opening : not_opening);
        }
      }
    }
  }
  EXPECT_GT(opening, 0u);
  EXPECT_GT(not_opening, 0u);
}

class OpenFacesOnSharedMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(OpenFacesOnSharedMesh, invariants_kept_at_100_mm) {
  const std::string name = GetParam();
  AUXMESH_SHARED_FILE_OR_SKIP(file, name);
  MeshCheckOptions non_quads;
  non_quads.allow_non_quads = true;
  Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string(), non_quads);
  scale_about_origin(quads, 100 / longest_side(quads));
  const Opened o = open_corners(quads, 0.8);
  std::printf("%s: narrow %zu opened %zu moved %zu\n", name.c_str(), o.opening.narrow_faces, o.opening.opened_faces,
              o.opening.moved_corners);
  expect_invariants_kept(quads, o, 0.8, name);
}

INSTANTIATE_TEST_SUITE_P(SharedData, OpenFacesOnSharedMesh,
                         ::testing::ValuesIn(test::shared_meshes({"quad", "quad_dominant"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(OpenFacesOnSharedMesh);

}  // namespace
}  // namespace auxmesh
