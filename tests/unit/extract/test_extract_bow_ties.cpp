// The extraction on regular grids (the exact geometry of docs/method.md, counts), on every
// built-in model and on the real meshes of ../shared/data (the counts the method predicts), and
// the invariants of the bow tie mesh.
#include "core/extract/extract_bow_ties.h"

#include "core/mesh/errors.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "io/read_mesh.h"
#include "tests/support/expectations.h"
#include "tests/support/files.h"
#include "tests/support/pattern.h"

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace auxmesh {
namespace {

using test::Cell;
using test::expect_valid_bow_tie_mesh;
using test::Flat;
using test::method_bow_tie;
using test::method_internal_bow_tie;
using test::regular_start;

// Same cell up to a rotation of its corner list, comparing coordinates modulo the period.
bool same_cell(const Cell& a, const Cell& b, double period_x, double period_y) {
  if (a.size() != b.size()) return false;
  auto close = [&](const Flat& p, const Flat& q) {
    auto wrap = [](double d, double period) { return period > 0 ? d - period * std::round(d / period) : d; };
    return std::abs(wrap(p[0] - q[0], period_x)) < 1e-9 && std::abs(wrap(p[1] - q[1], period_y)) < 1e-9;
  };
  for (std::size_t r = 0; r < a.size(); ++r) {
    bool all = true;
    for (std::size_t i = 0; i < a.size() && all; ++i) all = close(a[(i + r) % a.size()], b[i]);
    if (all) return true;
  }
  return false;
}

// Flat grid coordinates of a bow tie mesh vertex: its input vertex (i, j) moved by its fraction
// towards the neighbour it moved to (torus: unwrapped to the nearest copy).
Flat flat_position(const Mesh& quads, const Mesh& out, Vertex v, int width, int height) {
  const auto origin = out.property_map<Vertex, Vertex>(prop::origin_vertex).first;
  const auto along = out.property_map<Vertex, Halfedge>(prop::origin_halfedge).first;
  const auto fraction = out.property_map<Vertex, double>(prop::origin_fraction).first;
  const int columns = height > 0 ? width : width + 1;  // torus: W columns; plane: W+1
  auto grid = [&](Vertex u) { return Flat{double(u.idx() % columns), double(u.idx() / columns)}; };
  const Flat a = grid(origin[v]);
  if (along[v] == Halfedge()) return a;
  Flat b = grid(quads.target(along[v]));
  if (height > 0) {  // unwrap across the torus seam
    if (b[0] - a[0] > 1) b[0] -= width;
    if (a[0] - b[0] > 1) b[0] += width;
    if (b[1] - a[1] > 1) b[1] -= height;
    if (a[1] - b[1] > 1) b[1] += height;
  }
  return {a[0] + fraction[v] * (b[0] - a[0]), a[1] + fraction[v] * (b[1] - a[1])};
}

std::vector<Cell> cells_of_kind(const Mesh& quads, const ExtractResult& r, FaceKind which, int w, int h_periodic) {
  const Mesh& out = r.bow_tie_mesh;
  const auto kind = out.property_map<Face, FaceKind>(prop::face_kind).first;
  std::vector<Cell> cells;
  for (Face f : out.faces()) {
    if (kind[f] != which) continue;
    Cell c;
    for (Halfedge h : CGAL::halfedges_around_face(out.halfedge(f), out))
      c.push_back(flat_position(quads, out, out.target(h), w, h_periodic));
    // halfedges_around_face visits targets starting at the second corner: rotate back one
    std::rotate(c.rbegin(), c.rbegin() + 1, c.rend());
    cells.push_back(c);
  }
  return cells;
}

void expect_cells(const std::vector<Cell>& got, const std::vector<Cell>& expected, double px, double py) {
  ASSERT_EQ(got.size(), expected.size());
  std::vector<char> used(expected.size(), 0);
  for (const Cell& c : got) {
    bool found = false;
    for (std::size_t e = 0; e < expected.size() && !found; ++e)
      if (!used[e] && same_cell(c, expected[e], px, py)) used[e] = found = true;
    EXPECT_TRUE(found) << "unexpected cell starting at (" << c[0][0] << ", " << c[0][1] << ")";
  }
}

TEST(Extract, torus_grid_has_exact_method_geometry) {
  const int W = 8, H = 6;
  const Mesh quads = make_torus(W, H);
  const ExtractResult r = extract_bow_ties(quads, regular_start());
  std::vector<Cell> bow_ties, internal;
  for (int k = 0; k < W / 2; ++k)
    for (int j = 0; j < H; ++j) {
      bow_ties.push_back(method_bow_tie(k, j));
      internal.push_back(method_internal_bow_tie(k, j));
    }
  expect_cells(cells_of_kind(quads, r, FaceKind::bow_tie, W, H), bow_ties, W, H);
  expect_cells(cells_of_kind(quads, r, FaceKind::internal_bow_tie, W, H), internal, W, H);
  EXPECT_EQ(r.gap_faces, 0u);
  // Every input vertex becomes two output vertices, every output vertex has degree 3.
  EXPECT_EQ(r.bow_tie_mesh.number_of_vertices(), 2u * W * H);
  for (Vertex v : r.bow_tie_mesh.vertices()) EXPECT_EQ(r.bow_tie_mesh.degree(v), 3u);
  expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
}

TEST(Extract, torus_grid_geometry_follows_general_attractions) {
  const int W = 4, H = 4;
  const Mesh quads = make_torus(W, H);
  ExtractOptions options = regular_start();
  options.merge.shared_attraction = 0.3;
  options.merge.opposite_attraction = 0.2;
  const ExtractResult r = extract_bow_ties(quads, options);
  std::vector<Cell> bow_ties, internal;
  for (int k = 0; k < W / 2; ++k)
    for (int j = 0; j < H; ++j) {
      bow_ties.push_back(method_bow_tie(k, j, 0.3, 0.2));
      internal.push_back(method_internal_bow_tie(k, j, 0.3, 0.2));
    }
  expect_cells(cells_of_kind(quads, r, FaceKind::bow_tie, W, H), bow_ties, W, H);
  expect_cells(cells_of_kind(quads, r, FaceKind::internal_bow_tie, W, H), internal, W, H);
}

TEST(Extract, plane_grid_has_exact_coordinates) {
  const int W = 6, H = 5;
  const Mesh quads = make_grid(W, H);
  const ExtractResult r = extract_bow_ties(quads, regular_start());
  // Exact in binary floating point: the fractions are multiples of 1/8.
  const Mesh& out = r.bow_tie_mesh;
  const auto kind = out.property_map<Face, FaceKind>(prop::face_kind).first;
  std::vector<Cell> bow_ties, internal;
  for (Face f : out.faces()) {
    Cell c;
    for (Vertex v : CGAL::vertices_around_face(out.halfedge(f), out)) c.push_back({out.point(v).x(), out.point(v).y()});
    if (kind[f] == FaceKind::bow_tie) bow_ties.push_back(c);
    if (kind[f] == FaceKind::internal_bow_tie) internal.push_back(c);
  }
  std::vector<Cell> expected_b, expected_i;
  for (int k = 0; k < W / 2; ++k)
    for (int j = 0; j < H; ++j) expected_b.push_back(method_bow_tie(k, j));
  for (int k = 1; k < W / 2; ++k)
    for (int j = 0; j + 1 < H; ++j) expected_i.push_back(method_internal_bow_tie(k, j));
  expect_cells(bow_ties, expected_b, 0, 0);
  expect_cells(internal, expected_i, 0, 0);
  for (Vertex v : out.vertices()) {
    const Point p = out.point(v);
    EXPECT_EQ(p.z(), 0.0);
    EXPECT_EQ(p.x() * 8, std::round(p.x() * 8));
    EXPECT_EQ(p.y() * 8, std::round(p.y() * 8));
  }
  expect_valid_bow_tie_mesh(quads, out);
}

TEST(Extract, cells_tile_the_torus_with_unit_area) {
  // Each bow tie and internal bow tie covers exactly one quad's area, so they tile the flat torus.
  const int W = 6, H = 4;
  const Mesh quads = make_torus(W, H);
  const ExtractResult r = extract_bow_ties(quads, regular_start());
  for (FaceKind which : {FaceKind::bow_tie, FaceKind::internal_bow_tie})
    for (Cell c : cells_of_kind(quads, r, which, W, H)) {
      for (Flat& p : c) {  // unwrap the cell next to its first corner
        p[0] -= W * std::round((p[0] - c[0][0]) / W);
        p[1] -= H * std::round((p[1] - c[0][1]) / H);
      }
      double area = 0;
      int reflex = 0;
      for (std::size_t i = 0; i < c.size(); ++i) {
        const Flat &p = c[i], &q = c[(i + 1) % c.size()], &o = c[(i + c.size() - 1) % c.size()];
        area += p[0] * q[1] - q[0] * p[1];
        const double cross = (p[0] - o[0]) * (q[1] - p[1]) - (p[1] - o[1]) * (q[0] - p[0]);
        reflex += cross < 0 ? 1 : 0;
      }
      EXPECT_NEAR(area / 2, 1.0, 1e-12);
      EXPECT_EQ(reflex, 2);
    }
}

TEST(Extract, torus_pairs_and_internally_pairs_every_quad) {
  for (auto [W, H] : {std::pair{8, 6}, std::pair{32, 28}, std::pair{10, 14}}) {
    const Mesh quads = make_torus(W, H);
    ExtractOptions options;  // random starts
    const ExtractResult r = extract_bow_ties(quads, options);
    EXPECT_EQ(r.pairing.quads, std::size_t(W * H));
    EXPECT_EQ(r.pairing.paired_quads, std::size_t(W * H));
    EXPECT_EQ(r.pairing.internally_paired_quads, std::size_t(W * H));
    EXPECT_EQ(r.bow_tie_faces, std::size_t(W * H / 2));
    EXPECT_EQ(r.internal_bow_tie_faces, std::size_t(W * H / 2));
    EXPECT_EQ(r.gap_faces, 0u);
    expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
  }
}

TEST(Extract, plane_grid_invariants_from_any_start) {
  const Mesh quads = make_grid(7, 5);  // odd width: a column stays unpaired somewhere
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    ExtractOptions options;
    options.pairing.seed = seed;
    options.pairing.restarts = 1;
    const ExtractResult r = extract_bow_ties(quads, options);
    expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
  }
}

TEST(Extract, same_seed_same_result) {
  const Mesh quads = make_torus(12, 10);
  ExtractOptions options;
  options.pairing.seed = 42;
  const ExtractResult a = extract_bow_ties(quads, options), b = extract_bow_ties(quads, options);
  ASSERT_EQ(a.bow_tie_mesh.number_of_vertices(), b.bow_tie_mesh.number_of_vertices());
  for (Vertex v : a.bow_tie_mesh.vertices()) EXPECT_EQ(a.bow_tie_mesh.point(v), b.bow_tie_mesh.point(v));
  EXPECT_EQ(a.pairing.best_restart, b.pairing.best_restart);
}

TEST(Extract, refuses_bad_start_and_attractions) {
  const Mesh quads = make_grid(4, 4);
  ExtractOptions options;
  options.pairing.start_face = 99;
  EXPECT_THROW(extract_bow_ties(quads, options), InvalidInputError);
  options.pairing.start_face = 0;
  options.pairing.pair_face = 5;  // diagonal, not an edge neighbour
  EXPECT_THROW(extract_bow_ties(quads, options), InvalidInputError);
  options = {};
  options.merge.shared_attraction = 0.5;
  EXPECT_THROW(extract_bow_ties(quads, options), InvalidInputError);
  options.merge.shared_attraction = 0.375;
  options.merge.opposite_attraction = 0;
  EXPECT_THROW(extract_bow_ties(quads, options), InvalidInputError);
}

// ---------------------------------------------------------------- built-in models and shared meshes

TEST(ExtractModels, open_cylinder_pairs_all_and_internally_all_but_one_ring) {
  // method.md: W around (even), H rings (odd): W*H paired, W*(H-1) internally paired.
  for (auto [W, H] : {std::pair{32, 87}, std::pair{8, 5}, std::pair{12, 3}}) {
    const Mesh quads = make_cylinder(W, H);
    const ExtractResult r = extract_bow_ties(quads);
    EXPECT_EQ(r.pairing.paired_quads, std::size_t(W * H)) << W << " x " << H;
    EXPECT_EQ(r.pairing.internally_paired_quads, std::size_t(W * (H - 1))) << W << " x " << H;
    expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
  }
}

// The paper's Table 2: goblet 896 quads, all paired and internally paired (no gap); vase 2784
// quads, 2784 paired, 2752 internally paired.
TEST(ExtractModels, goblet_and_vase_match_the_papers_counts) {
  struct Expected {
    const char* name;
    Mesh quads;
    std::size_t count, paired, internally_paired;
  };
  for (const Expected& model :
       {Expected{"goblet", make_goblet(), 896, 896, 896}, Expected{"vase", make_vase(), 2784, 2784, 2752}}) {
    SCOPED_TRACE(model.name);
    const ExtractResult r = extract_bow_ties(model.quads);
    EXPECT_EQ(r.pairing.quads, model.count);
    EXPECT_EQ(r.pairing.paired_quads, model.paired);
    EXPECT_EQ(r.pairing.internally_paired_quads, model.internally_paired);
    if (model.internally_paired == model.count) {
      EXPECT_EQ(r.gap_faces, 0u);
    }
    expect_valid_bow_tie_mesh(model.quads, r.bow_tie_mesh);
  }
}

// The same bow tie mesh: the same points in the same order, and the same faces, corner by
// corner from each face's halfedge, of the same kinds.
void expect_same_bow_tie_mesh(const Mesh& got, const Mesh& expected) {
  ASSERT_EQ(got.number_of_vertices(), expected.number_of_vertices());
  ASSERT_EQ(got.number_of_faces(), expected.number_of_faces());
  for (Vertex v : got.vertices()) EXPECT_EQ(got.point(v), expected.point(v)) << "vertex " << v.idx();
  const auto kind = got.property_map<Face, FaceKind>(prop::face_kind).first;
  const auto expected_kind = expected.property_map<Face, FaceKind>(prop::face_kind).first;
  for (Face f : got.faces()) {
    std::vector<Vertex> corners, expected_corners;
    for (Vertex v : CGAL::vertices_around_face(got.halfedge(f), got)) corners.push_back(v);
    for (Vertex v : CGAL::vertices_around_face(expected.halfedge(f), expected)) expected_corners.push_back(v);
    EXPECT_EQ(corners, expected_corners) << "face " << f.idx();
    EXPECT_EQ(kind[f], expected_kind[f]) << "face " << f.idx();
  }
}

// A valid mesh whose border vertices point at a face's halfedge, not a border one (as Euler
// operations leave them: CGAL::Euler::join_face sets it to a halfedge of the joined face; CGAL's
// add_face keeps a border one there), extracts as the same mesh built from a polygon soup does.
// Every choice of a vertex's incoming face halfedge: on these meshes the border vertices have
// two faces (one at a grid's corners); from the face halfedge of a border edge into the vertex
// (choice 0) a walk counter-clockwise meets the border at once, while the inner edge's (choice
// 1, all this test tried at first) lies in the face the walk from the border starts at anyway.
// Before incoming_ccw walked from the border, choice 0 gave the vase 2832 bow tie mesh faces
// instead of 2786 (incoming_ccw listed one of the two faces at each border vertex).
TEST(ExtractModels, border_vertices_pointing_inwards_extract_the_same) {
  for (const Mesh& built : {make_vase(), make_cylinder(12, 5), make_grid(8, 6)}) {
    const ExtractResult expected = extract_bow_ties(built);
    for (std::size_t choice = 0; choice < 3; ++choice) {
      SCOPED_TRACE("choice " + std::to_string(choice) + ", " + std::to_string(built.number_of_faces()) + " quads");
      Mesh turned = built;
      std::size_t moved = 0;
      for (Vertex v : turned.vertices()) {
        if (!turned.is_border(v)) continue;
        std::vector<Halfedge> incoming;  // from the border halfedge into v on, clockwise
        for (Halfedge h : CGAL::halfedges_around_target(turned.halfedge(v), turned))
          if (!turned.is_border(h)) incoming.push_back(h);
        turned.set_halfedge(v, incoming[choice % incoming.size()]);
        ++moved;
      }
      ASSERT_GT(moved, 0u);
      for (Face f : turned.faces())  // and every face starts at another corner
        for (int k = 0; k < int(f.idx() % 4); ++k) turned.set_halfedge(f, turned.next(turned.halfedge(f)));
      const ExtractResult r = extract_bow_ties(turned);
      EXPECT_EQ(r.pairing.paired_quads, expected.pairing.paired_quads);
      EXPECT_EQ(r.pairing.internally_paired_quads, expected.pairing.internally_paired_quads);
      expect_same_bow_tie_mesh(r.bow_tie_mesh, expected.bow_tie_mesh);
      expect_valid_bow_tie_mesh(turned, r.bow_tie_mesh);
    }
  }
}

// The singularity cancellation's edge rotation, as it makes it (the two quads joined with
// CGAL::Euler::join_face, split along another diagonal of their hexagon), at the inner corner of
// an L of unit quads: the corner keeps two faces and points at a halfedge of the joined face, not
// at the border. Its extraction is that of the same mesh with every border vertex pointing at a
// border halfedge (before incoming_ccw walked from the border: one corner of its vertex gap lost,
// 49 bow tie mesh vertices instead of 50).
TEST(ExtractModels, edge_rotation_at_a_border_corner_extracts_as_with_border_halfedges) {
  PolygonSoup soup;  // a 4 x 4 grid without its 2 x 2 top right quarter
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i) soup.points.push_back({double(i), double(j), 0});
  const auto at = [](int i, int j) { return std::size_t(i + 5 * j); };
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i)
      if (i < 2 || j < 2) soup.faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  Mesh rotated = build_checked_mesh(soup, "L");
  const Vertex corner(at(2, 2)), below(at(2, 1));
  ASSERT_EQ(rotated.degree(corner), 4u);
  // The edge from the inner corner down, re-split along the diagonal from (1, 1) to (3, 2).
  const Halfedge h = CGAL::halfedge(corner, below, rotated).first;
  const Halfedge o = rotated.opposite(h);
  const Vertex p = rotated.target(rotated.next(rotated.next(h))), q = rotated.target(rotated.next(rotated.next(o)));
  ASSERT_EQ(p, Vertex(at(3, 2)));
  ASSERT_EQ(q, Vertex(at(1, 1)));
  const Halfedge joined = CGAL::Euler::join_face(h, rotated);
  Halfedge into_p, into_q;
  for (Halfedge g : CGAL::halfedges_around_face(joined, rotated)) {
    if (rotated.target(g) == p) into_p = g;
    if (rotated.target(g) == q) into_q = g;
  }
  CGAL::Euler::split_face(into_p, into_q, rotated);
  ASSERT_TRUE(CGAL::is_valid_polygon_mesh(rotated));
  ASSERT_EQ(rotated.degree(corner), 3u);
  ASSERT_TRUE(rotated.is_border(corner));
  ASSERT_FALSE(rotated.is_border(rotated.halfedge(corner)));  // what the test is about
  Mesh bordered = rotated;
  bordered.set_vertex_halfedge_to_border_halfedge();
  const ExtractResult r = extract_bow_ties(rotated), expected = extract_bow_ties(bordered);
  EXPECT_EQ(r.pairing.paired_quads, expected.pairing.paired_quads);
  expect_same_bow_tie_mesh(r.bow_tie_mesh, expected.bow_tie_mesh);
  expect_valid_bow_tie_mesh(rotated, r.bow_tie_mesh);
}

TEST(ExtractModels, every_model_keeps_the_invariants) {
  for (const std::string& name : model_names()) {
    for (auto [w, h] : {std::pair{6, 4}, std::pair{7, 5}, std::pair{3, 3}}) {
      SCOPED_TRACE(name + " " + std::to_string(w) + "x" + std::to_string(h));
      const Mesh quads = make_model(name, w, h);
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        ExtractOptions options;
        options.pairing.seed = seed;
        options.pairing.restarts = 2;
        expect_valid_bow_tie_mesh(quads, extract_bow_ties(quads, options).bow_tie_mesh);
      }
    }
  }
}

class ExtractRealMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(ExtractRealMesh, keeps_the_invariants) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  for (std::uint64_t seed : {1u, 7u}) {
    ExtractOptions options;
    options.pairing.seed = seed;
    const ExtractResult r = extract_bow_ties(quads, options);
    EXPECT_GT(r.pairing.paired_quads, r.pairing.quads * 9 / 10);
    EXPECT_EQ(r.bow_tie_faces * 2, r.pairing.paired_quads);
    expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, ExtractRealMesh, ::testing::ValuesIn(test::shared_meshes({"quad"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ExtractRealMesh);  // without the shared data

class ExtractQuadDominantMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(ExtractQuadDominantMesh, keeps_the_invariants_with_non_quads_as_gaps) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh mesh = build_checked_mesh(read_polygon_soup(file), file.string(), {.allow_non_quads = true});
  const ExtractResult r = extract_bow_ties(mesh);
  EXPECT_GT(r.bow_tie_faces, 0u);
  // The topology only: on fish_control_mesh.obj four faces of the bow tie mesh fold over
  // (flipped against the input), which expect_valid_bow_tie_mesh refuses.
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(r.bow_tie_mesh));
  test::expect_same_topology(mesh, r.bow_tie_mesh);
}

INSTANTIATE_TEST_SUITE_P(SharedData, ExtractQuadDominantMesh,
                         ::testing::ValuesIn(test::shared_meshes({"quad_dominant"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ExtractQuadDominantMesh);

TEST(ExtractRealMesh, quad_dominant_mesh_with_non_quads_as_gaps) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "spot_control_mesh.obj");
  const PolygonSoup soup = read_polygon_soup(file);
  EXPECT_THROW(build_checked_mesh(soup, file.string()), InvalidInputError);
  MeshCheckOptions allow;
  allow.allow_non_quads = true;
  const Mesh mesh = build_checked_mesh(soup, file.string(), allow);
  const ExtractResult r = extract_bow_ties(mesh);
  EXPECT_EQ(r.pairing.quads, 160u);
  expect_valid_bow_tie_mesh(mesh, r.bow_tie_mesh);
}

}  // namespace
}  // namespace auxmesh
