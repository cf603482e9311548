// check_bow_tie_geometry, face_defects and vertex_defects against a straightforward reference
// (an atan2 per corner, every corner measured in every pass, as the check was first written):
// the same lists and counts on the bow tie meshes of every quad mesh of ../shared/data, on
// random meshes with singular vertices, on the same meshes with their vertices shaken (folds,
// needles, flat and reflex corners) and on corners placed right at the bounds.
#include "core/extract/check_bow_tie_geometry.h"

#include "core/extract/extract_bow_ties.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "core/mesh/models.h"
#include "io/read_mesh.h"
#include "tests/support/files.h"
#include "tests/support/random_quad_mesh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

namespace auxmesh {
namespace {

namespace reference {

constexpr double pi = std::numbers::pi;
constexpr double degree = pi / 180;

bool closed(double angle, const BowTieGeometryOptions& options) {
  const double min = options.min_corner_deg * degree;
  return angle < min || angle > 2 * pi - min;
}

bool flat(double angle, const BowTieGeometryOptions& options) {
  return std::abs(angle - pi) < options.flat_band_deg * degree;
}

Vector mean_normal(const Mesh& mesh, Vertex v) {
  Vector n(0, 0, 0);
  for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
    if (!mesh.is_border(h)) n = n + vector_area(mesh, mesh.face(h));
  return n;
}

double corner_angle(const Mesh& mesh, Halfedge h, const Vector& normal) {
  const Point& p = mesh.point(mesh.target(h));
  const Vector a = mesh.point(mesh.target(mesh.next(h))) - p;
  const Vector b = mesh.point(mesh.source(h)) - p;
  const double nn = normal * normal;
  const double sine = (CGAL::cross_product(a, b) * normal) * std::sqrt(nn);
  const double cosine = (a * b) * nn - (a * normal) * (b * normal);
  const double angle = std::atan2(sine, cosine);
  return angle < 0 ? angle + 2 * pi : angle;
}

struct Winding {
  bool winds_once = true;
  std::size_t closed_corners = 0;
};

Winding measure_face(const Mesh& mesh, Face f, const BowTieGeometryOptions& options) {
  const Vector normal = vector_area(mesh, f);
  double sum = 0;
  std::size_t corners = 0;
  Winding m;
  for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
    const double angle = corner_angle(mesh, h, normal);
    sum += angle;
    m.closed_corners += closed(angle, options) ? 1 : 0;
    ++corners;
  }
  m.winds_once = std::abs(sum - (double(corners) - 2) * pi) < 1e-6 * double(corners);
  return m;
}

Winding measure_fan(const Mesh& mesh, Vertex v, const BowTieGeometryOptions& options) {
  const Vector normal = mean_normal(mesh, v);
  double turn = 0;
  bool turned_over = false;
  Winding m;
  for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
    if (mesh.is_border(h)) continue;
    turned_over = turned_over || vector_area(mesh, mesh.face(h)) * normal <= 0;
    const double angle = corner_angle(mesh, h, normal);
    turn += angle;
    m.closed_corners += closed(angle, options) ? 1 : 0;
  }
  const double turns = turn / (2 * pi);
  m.winds_once = !turned_over && (mesh.is_border(v) ? turns < 1 + 1e-9 : std::abs(turns - 1) < 1e-6);
  return m;
}

BowTieGeometryCheck check(const Mesh& mesh, const BowTieGeometryOptions& options) {
  BowTieGeometryCheck check;
  for (Face f : mesh.faces())
    if (!measure_face(mesh, f, {}).winds_once) check.overlapping_faces.push_back(f);
  for (Vertex v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    if (!measure_fan(mesh, v, {}).winds_once) check.folded_vertices.push_back(v);
    const Vector normal = mean_normal(mesh, v);
    for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (mesh.is_border(h)) continue;
      const double about_vertex = corner_angle(mesh, h, normal);
      const double in_face = corner_angle(mesh, h, vector_area(mesh, mesh.face(h)));
      if (!mesh.is_border(v) && (flat(about_vertex, options) || flat(in_face, options)))
        check.flat_corners.push_back(h);
      if (closed(about_vertex, options) || closed(in_face, options)) check.closed_corners.push_back(h);
    }
  }
  return check;
}

}  // namespace reference

// Everything the check answers, against the reference; returns how many elements were compared.
std::size_t expect_as_reference(const Mesh& mesh, const std::string& name, const BowTieGeometryOptions& options = {}) {
  const BowTieGeometryCheck fast = check_bow_tie_geometry(mesh, options), slow = reference::check(mesh, options);
  EXPECT_EQ(fast.folded_vertices, slow.folded_vertices) << name;
  EXPECT_EQ(fast.overlapping_faces, slow.overlapping_faces) << name;
  EXPECT_EQ(fast.flat_corners, slow.flat_corners) << name;
  EXPECT_EQ(fast.closed_corners, slow.closed_corners) << name;
  std::size_t differ = 0;
  for (Face f : mesh.faces()) {
    const reference::Winding m = reference::measure_face(mesh, f, options);
    differ += face_defects(mesh, f, options) != (m.winds_once ? 0 : 1) + m.closed_corners ? 1 : 0;
    differ += face_winds_once(mesh, f) != reference::measure_face(mesh, f, {}).winds_once ? 1 : 0;
  }
  for (Vertex v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    const reference::Winding m = reference::measure_fan(mesh, v, options);
    differ += vertex_defects(mesh, v, options) != (m.winds_once ? 0 : 1) + m.closed_corners ? 1 : 0;
    differ += fan_winds_once(mesh, v) != reference::measure_fan(mesh, v, {}).winds_once ? 1 : 0;
    differ += mean_normal(mesh, v) != reference::mean_normal(mesh, v) ? 1 : 0;
  }
  for (Halfedge h : mesh.halfedges()) {
    if (mesh.is_border(h)) continue;
    differ += face_corner_angle(mesh, h) != reference::corner_angle(mesh, h, vector_area(mesh, mesh.face(h))) ? 1 : 0;
  }
  EXPECT_EQ(differ, 0u) << name;
  return mesh.number_of_faces() + mesh.number_of_vertices();
}

// The check's answers should not all be "nothing": the meshes compared have defects of every kind.
struct Found {
  std::size_t folded = 0, overlapping = 0, flat = 0, closed = 0;
  void add(const Mesh& mesh) {
    const BowTieGeometryCheck c = reference::check(mesh, {});
    folded += c.folded_vertices.size();
    overlapping += c.overlapping_faces.size();
    flat += c.flat_corners.size();
    closed += c.closed_corners.size();
  }
};

// Every vertex moved by up to `amount` of the mean edge length, in a random direction.
Mesh shaken(Mesh mesh, double amount, std::uint64_t seed) {
  double length = 0;
  for (Edge e : mesh.edges())
    length += std::sqrt(
        CGAL::squared_distance(mesh.point(mesh.source(mesh.halfedge(e))), mesh.point(mesh.target(mesh.halfedge(e)))));
  length /= double(mesh.number_of_edges());
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (Vertex v : mesh.vertices())
    mesh.point(v) = mesh.point(v) + amount * length * Vector(unit(random), unit(random), unit(random));
  return mesh;
}

TEST(BowTieGeometryReference, random_meshes_with_singularities_plain_and_shaken) {
  Found found;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const test::RandomQuadMesh random = test::random_quad_mesh(seed, 200);
    const Mesh quads = build_checked_mesh(random.soup, random.description);
    ExtractOptions fixed;
    fixed.merge.adjust_corners = false;
    for (const ExtractOptions& options : {ExtractOptions{}, fixed}) {
      const Mesh bow_ties = extract_bow_ties(quads, options).bow_tie_mesh;
      expect_as_reference(bow_ties, random.description);
      for (double amount : {0.05, 0.3, 1.0}) {
        const Mesh moved = shaken(bow_ties, amount, seed);
        expect_as_reference(moved, random.description + " shaken");
        found.add(moved);
      }
    }
    // Other bounds: narrow, wide, and outside where the tangents apply (the angles decide).
    for (const auto& [flat_band, min_corner] : {std::pair{2.0, 0.1}, {44.0, 30.0}, {0.0, 0.0}, {95.0, 60.0}}) {
      BowTieGeometryOptions options;
      options.flat_band_deg = flat_band;
      options.min_corner_deg = min_corner;
      expect_as_reference(shaken(extract_bow_ties(quads).bow_tie_mesh, 0.3, seed + 100), random.description, options);
    }
  }
  EXPECT_GT(found.folded, 0u);
  EXPECT_GT(found.overlapping, 0u);
  EXPECT_GT(found.flat, 0u);
  EXPECT_GT(found.closed, 0u);
}

// A fan of four faces around the origin in the plane z = 0 whose corner at the origin between
// the x axis and direction `angle` is that angle: the bounds 1, 170, 190 and 359 degrees, met
// to within a few units in the last place, where the tangents cannot decide.
TEST(BowTieGeometryReference, corners_at_the_bounds) {
  constexpr double degree = std::numbers::pi / 180;
  std::size_t compared = 0;
  for (double bound : {1.0, 170.0, 190.0, 359.0, 180.0, 90.0, 0.0}) {
    for (int ulps = -4; ulps <= 4; ++ulps) {
      double angle = bound * degree;
      for (int i = 0; i < std::abs(ulps); ++i) angle = std::nextafter(angle, ulps < 0 ? 0.0 : 10.0);
      for (double z : {0.0, 1e-3}) {
        Mesh mesh;
        const Vertex o = mesh.add_vertex(Point(0, 0, 0)), x = mesh.add_vertex(Point(1, 0, 0)),
                     d = mesh.add_vertex(Point(std::cos(angle), std::sin(angle), z)),
                     far = mesh.add_vertex(Point(-1, -1, 0)), e = mesh.add_vertex(Point(1, -1, 0));
        mesh.add_face(o, x, d);
        mesh.add_face(o, d, far);
        mesh.add_face(o, far, e);
        compared += expect_as_reference(mesh, "bound " + std::to_string(bound) + " " + std::to_string(ulps));
        Mesh quad;
        const Vertex p = quad.add_vertex(Point(0, 0, 0)), q = quad.add_vertex(Point(1, 0, 0)),
                     r = quad.add_vertex(Point(1 + std::cos(angle), std::sin(angle), z)),
                     s = quad.add_vertex(Point(std::cos(angle), std::sin(angle) + 0.5, 0));
        quad.add_face(p, q, r, s);
        compared += expect_as_reference(quad, "quad " + std::to_string(bound) + " " + std::to_string(ulps));
      }
    }
  }
  EXPECT_GT(compared, 0u);
}

TEST(BowTieGeometryReference, regular_models) {
  for (const Mesh& quads : {make_grid(8, 6), make_torus(20, 12), make_goblet(), make_vase()})
    expect_as_reference(extract_bow_ties(quads).bow_tie_mesh, "model");
}

class BowTieGeometryReferenceRealMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(BowTieGeometryReferenceRealMesh, same_as_reference) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  MeshCheckOptions non_quads;
  non_quads.allow_non_quads = true;
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string(), non_quads);
  ExtractOptions fixed;
  fixed.merge.adjust_corners = false;
  for (const ExtractOptions& options : {ExtractOptions{}, fixed}) {
    const Mesh bow_ties = extract_bow_ties(quads, options).bow_tie_mesh;
    expect_as_reference(bow_ties, GetParam());
    expect_as_reference(shaken(bow_ties, 0.3, 1), GetParam() + " shaken");
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, BowTieGeometryReferenceRealMesh,
                         ::testing::ValuesIn(test::shared_meshes({"quad", "quad_dominant"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(BowTieGeometryReferenceRealMesh);

}  // namespace
}  // namespace auxmesh
