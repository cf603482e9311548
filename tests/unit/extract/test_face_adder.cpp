// FaceAdder and add_faces_in_one_pass against Surface_mesh::add_face: the same mesh, array for
// array (every halfedge's next, prev, target and face, every vertex's and face's halfedge), for the
// bow tie meshes of models, random quad meshes and the shared meshes, for faces added in shuffled
// orders (which makes add_face re-link patches around vertices), and for faces that cannot be
// added (the one pass refuses the whole set there).
#include "core/extract/extract_bow_ties.h"
#include "core/extract/internal/face_adder.h"

#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "io/read_mesh.h"
#include "tests/support/files.h"
#include "tests/support/random_quad_mesh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace auxmesh::internal {
namespace {

using Polygons = std::vector<std::vector<std::size_t>>;

Polygons polygons_of(const Mesh& mesh) {
  Polygons polygons;
  for (Face f : mesh.faces()) {
    polygons.emplace_back();
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) polygons.back().push_back(v.idx());
  }
  return polygons;
}

// The same arrays, halfedge for halfedge.
void expect_same_arrays(const Mesh& expected, const Mesh& actual, const std::string& what) {
  ASSERT_EQ(expected.num_vertices(), actual.num_vertices()) << what;
  ASSERT_EQ(expected.num_halfedges(), actual.num_halfedges()) << what;
  ASSERT_EQ(expected.num_faces(), actual.num_faces()) << what;
  for (Halfedge h : expected.halfedges()) {
    ASSERT_EQ(expected.next(h), actual.next(h)) << what << ", halfedge " << h.idx();
    ASSERT_EQ(expected.prev(h), actual.prev(h)) << what << ", halfedge " << h.idx();
    ASSERT_EQ(expected.target(h), actual.target(h)) << what << ", halfedge " << h.idx();
    ASSERT_EQ(expected.face(h), actual.face(h)) << what << ", halfedge " << h.idx();
  }
  for (Vertex v : expected.vertices())
    ASSERT_EQ(expected.halfedge(v), actual.halfedge(v)) << what << ", vertex " << v.idx();
  for (Face f : expected.faces()) ASSERT_EQ(expected.halfedge(f), actual.halfedge(f)) << what << ", face " << f.idx();
}

// Whether some vertex's faces form more than one fan (add_face allows that, the one pass does not).
bool has_vertex_of_two_fans(const Mesh& mesh) {
  for (Vertex v : mesh.vertices()) {
    if (mesh.halfedge(v) == Halfedge()) continue;
    std::size_t around = 0, into = 0;
    for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) around += h != Halfedge() ? 1 : 0;
    for (Halfedge h : mesh.halfedges()) into += mesh.target(h) == v ? 1 : 0;
    if (around != into) return true;
  }
  return false;
}

// The polygons written in one pass against `by_cgal`, built face by face from them; `all_added`:
// add_face took every face.
void expect_one_pass_as_add_face(const Mesh& by_cgal, std::size_t vertex_count, const Polygons& polygons,
                                 bool all_added, const std::string& what) {
  Mesh one_pass;
  for (std::size_t v = 0; v < vertex_count; ++v) one_pass.add_vertex(Point(double(v), 0, 0));
  std::vector<std::uint32_t> corners, starts;
  for (const auto& polygon : polygons) {
    starts.push_back(std::uint32_t(corners.size()));
    for (std::size_t v : polygon) corners.push_back(std::uint32_t(v));
  }
  starts.push_back(std::uint32_t(corners.size()));
  // add_face's edge count where it took every face; else (the one pass fails anyway) any.
  if (add_faces_in_one_pass(one_pass, corners, starts, all_added ? by_cgal.num_edges() : corners.size() / 2)) {
    ASSERT_TRUE(all_added) << what;
    expect_same_arrays(by_cgal, one_pass, what + " (one pass)");
  } else {
    EXPECT_TRUE(!all_added || has_vertex_of_two_fans(by_cgal)) << what;
    EXPECT_EQ(one_pass.num_halfedges(), 0u) << what;
    EXPECT_EQ(one_pass.num_faces(), 0u) << what;
    for (Vertex v : one_pass.vertices()) EXPECT_EQ(one_pass.halfedge(v), Halfedge()) << what;
  }
}

// Both meshes built from the same polygons in the same order; whether each face was added.
void expect_same_mesh(std::size_t vertex_count, const Polygons& polygons, const std::string& what) {
  Mesh by_cgal, by_adder;
  for (std::size_t v = 0; v < vertex_count; ++v) {
    by_cgal.add_vertex(Point(double(v), 0, 0));
    by_adder.add_vertex(Point(double(v), 0, 0));
  }
  FaceAdder adder;
  std::vector<Vertex> corners;
  std::size_t added = 0;
  for (const auto& polygon : polygons) {
    corners.clear();
    for (std::size_t v : polygon) corners.push_back(Vertex(Mesh::size_type(v)));
    const Face a = by_cgal.add_face(corners), b = adder.add(by_adder, corners);
    ASSERT_EQ(a, b) << what << ", face " << added;
    ++added;
  }
  expect_same_arrays(by_cgal, by_adder, what);
  expect_one_pass_as_add_face(by_cgal, vertex_count, polygons, by_cgal.num_faces() == polygons.size(), what);
}

void expect_same_mesh_in_orders(const Mesh& mesh, const std::string& what) {
  Polygons polygons = polygons_of(mesh);
  expect_same_mesh(mesh.num_vertices(), polygons, what + " (mesh order)");
  std::mt19937 rng(5);
  for (int k = 0; k < 3; ++k) {
    std::shuffle(polygons.begin(), polygons.end(), rng);
    expect_same_mesh(mesh.num_vertices(), polygons, what + " (shuffled " + std::to_string(k) + ")");
  }
}

TEST(FaceAdder, builds_the_mesh_add_face_builds_on_models_and_their_bow_tie_meshes) {
  for (const auto& [name, quads] :
       {std::pair{std::string("grid"), make_grid(9, 7)}, std::pair{std::string("torus"), make_torus(12, 8)},
        std::pair{std::string("goblet"), make_goblet()}, std::pair{std::string("vase"), make_vase()}}) {
    expect_same_mesh_in_orders(quads, name);
    expect_same_mesh_in_orders(extract_bow_ties(quads).bow_tie_mesh, name + " bow ties");
  }
}

TEST(FaceAdder, builds_the_mesh_add_face_builds_on_random_quad_meshes) {
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    const auto random = test::random_quad_mesh(seed);
    const Mesh quads = build_checked_mesh(random.soup, random.description);
    expect_same_mesh_in_orders(quads, random.description);
    expect_same_mesh_in_orders(extract_bow_ties(quads).bow_tie_mesh, random.description + " bow ties");
  }
}

TEST(FaceAdder, refuses_what_add_face_refuses_and_leaves_the_same_mesh) {
  // A fan of quads around vertex 0, then: the same face again, a repeated corner, a face through
  // the closed fan's centre, a face that would join two fans at one vertex, too few corners.
  const Polygons polygons{{0, 1, 2, 3}, {0, 3, 4, 5},   {0, 5, 6, 7}, {0, 7, 8, 1}, {0, 1, 2, 3}, {9, 10, 9, 11},
                          {0, 9, 10},   {2, 9, 10, 11}, {11, 12, 2},  {9, 10},      {4, 13, 14},  {14, 13, 4}};
  expect_same_mesh(15, polygons, "refusals");
}

class FaceAdderSharedMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(FaceAdderSharedMesh, builds_the_bow_tie_mesh_add_face_builds) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string(), {.allow_non_quads = true});
  expect_same_mesh_in_orders(quads, GetParam());
  expect_same_mesh_in_orders(extract_bow_ties(quads).bow_tie_mesh, GetParam() + " bow ties");
}

INSTANTIATE_TEST_SUITE_P(SharedData, FaceAdderSharedMesh,
                         ::testing::ValuesIn(test::shared_meshes({"quad", "quad_dominant"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(FaceAdderSharedMesh);

}  // namespace
}  // namespace auxmesh::internal
