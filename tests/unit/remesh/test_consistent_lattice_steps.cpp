// The minimum-cost flow that makes a position field's lattice steps consistent, on a flat
// triangulated square where the answer is known: a field along x has no singular triangle and
// steps that already sum to zero; steps torn on purpose are put back exactly, and a field
// turning a quarter about a point keeps its singular triangles while every other sum vanishes.
#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "core/remesh/internal/consistent_lattice_steps.h"
#include "core/remesh/internal/cross_field.h"
#include "core/remesh/internal/position_field.h"
#include "io/write_mesh.h"
#include "tests/support/meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace auxmesh {
namespace {

// A 24 x 24 grid of unit quads, each cut along a diagonal.
Mesh flat_square() {
  const PolygonSoup grid = polygon_soup_of(make_grid(24, 24, 1.0));
  PolygonSoup soup{grid.points, {}};
  for (const auto& f : grid.faces) {
    soup.faces.push_back({f[0], f[1], f[2]});
    soup.faces.push_back({f[0], f[2], f[3]});
  }
  return build_checked_mesh(soup, "flat square", {.allow_non_quads = true, .require_quads = false});
}

Point centroid(const Mesh& m, Face f) {
  Vector sum(0, 0, 0);
  for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) sum = sum + (m.point(v) - CGAL::ORIGIN);
  return CGAL::ORIGIN + sum / 3;
}

// Every vertex's direction kept as the cross field gives it (no smoothing changes it).
internal::PositionField position_field(const Mesh& m, const internal::CrossField& cross) {
  return internal::smooth_position_field(m, cross, std::vector<bool>(m.number_of_vertices(), true), {.spacing = 2.5});
}

// The cross field along x on every face (the vertices' first directions are any of x, y, -x, -y).
internal::PositionField field_along_x(const Mesh& m) {
  internal::CrossField cross;
  cross.direction.assign(m.number_of_faces(), Vector(1, 0, 0));
  return position_field(m, cross);
}

std::size_t count_torn(const internal::FaceStepSums& sums) {
  std::size_t torn = 0;
  for (std::size_t f = 0; f < sums.sum.size(); ++f)
    torn += !sums.singular[f] && sums.sum[f] != internal::LatticeStep{0, 0};
  return torn;
}

// Interior edges far apart from each other and from the border.
std::vector<Edge> edges_to_tear(const Mesh& m, Point avoid, double avoid_radius) {
  std::vector<Edge> chosen;
  for (Edge e : m.edges()) {
    const Point mid = CGAL::midpoint(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1)));
    if (mid.x() < 3 || mid.x() > 21 || mid.y() < 3 || mid.y() > 21) continue;
    if (CGAL::squared_distance(mid, avoid) < avoid_radius * avoid_radius) continue;
    bool far = true;
    for (Edge c : chosen)
      far = far && CGAL::squared_distance(mid, CGAL::midpoint(m.point(m.vertex(c, 0)), m.point(m.vertex(c, 1)))) > 25;
    if (far) chosen.push_back(e);
  }
  return chosen;
}

TEST(ConsistentLatticeSteps, torn_steps_of_a_flat_field_are_put_back_exactly) {
  const Mesh m = flat_square();
  const internal::PositionField field = field_along_x(m);
  const std::vector<internal::LatticeStep> steps = internal::edge_lattice_steps(m, field);
  const internal::FaceStepSums before = internal::face_step_sums(m, field, steps);
  for (Face f : m.faces()) {
    EXPECT_FALSE(before.singular[f.idx()]) << f;
    EXPECT_EQ(before.sum[f.idx()], (internal::LatticeStep{0, 0})) << f;
  }

  std::vector<internal::LatticeStep> torn = steps;
  const std::vector<Edge> tear = edges_to_tear(m, Point(-100, -100, 0), 0);
  ASSERT_GE(tear.size(), 6u);
  for (std::size_t k = 0; k < tear.size(); ++k) torn[tear[k].idx()][k % 2] += k % 3 == 0 ? -1 : 1;
  // Each torn edge leaves its two faces with sums of opposite sign.
  EXPECT_EQ(count_torn(internal::face_step_sums(m, field, torn)), 2 * tear.size());

  const internal::ConsistentLatticeSteps fixed = internal::consistent_lattice_steps(m, field, torn);
  EXPECT_EQ(fixed.torn_faces_before, 2 * tear.size());
  EXPECT_EQ(fixed.torn_faces_after, 0u);
  EXPECT_EQ(count_torn(internal::face_step_sums(m, field, fixed.step)), 0u);
  // The cheapest repair undoes each tear: one change per torn edge, and nothing else moves.
  EXPECT_EQ(fixed.changed_edges, tear.size());
  for (Edge e : m.edges()) EXPECT_EQ(fixed.step[e.idx()], steps[e.idx()]) << e;
}

TEST(ConsistentLatticeSteps, a_quarter_turn_keeps_its_singular_triangles_and_every_other_sum_vanishes) {
  const Mesh m = flat_square();
  // Directions turning a quarter about c: angle(p - c) / 4, a singularity of index 1/4 at c.
  const Point c(12.3, 11.6, 0);
  internal::CrossField cross;
  for (Face f : m.faces()) {
    const Point p = centroid(m, f);
    const double angle = std::atan2(p.y() - c.y(), p.x() - c.x()) / 4;
    cross.direction.push_back(Vector(std::cos(angle), std::sin(angle), 0));
  }
  const internal::PositionField field = position_field(m, cross);
  const std::vector<internal::LatticeStep> steps = internal::edge_lattice_steps(m, field);
  const internal::FaceStepSums before = internal::face_step_sums(m, field, steps);
  // Singular triangles only near c, at least one of them.
  std::size_t singular = 0;
  for (Face f : m.faces()) {
    if (!before.singular[f.idx()]) continue;
    ++singular;
    EXPECT_LT(CGAL::squared_distance(centroid(m, f), c), 3.0 * 3.0) << f;
  }
  EXPECT_GE(singular, 1u);

  std::vector<internal::LatticeStep> torn = steps;
  const std::vector<Edge> tear = edges_to_tear(m, c, 6);
  ASSERT_GE(tear.size(), 4u);
  for (std::size_t k = 0; k < tear.size(); ++k) torn[tear[k].idx()][k % 2] += 1;
  const std::size_t torn_before = count_torn(internal::face_step_sums(m, field, torn));
  EXPECT_GE(torn_before, 2 * tear.size());

  const internal::ConsistentLatticeSteps fixed = internal::consistent_lattice_steps(m, field, torn);
  EXPECT_EQ(fixed.torn_faces_before, torn_before);
  EXPECT_EQ(fixed.torn_faces_after, 0u);
  const internal::FaceStepSums after = internal::face_step_sums(m, field, fixed.step);
  for (Face f : m.faces()) {
    EXPECT_EQ(after.singular[f.idx()], before.singular[f.idx()]) << f;
    if (!after.singular[f.idx()]) {
      EXPECT_EQ(after.sum[f.idx()], (internal::LatticeStep{0, 0})) << f;
    }
  }
  // The tears were away from the singularity: no singular triangle's sum moves.
  for (Face f : m.faces())
    if (before.singular[f.idx()]) {
      EXPECT_EQ(after.sum[f.idx()], before.sum[f.idx()]) << f;
    }
}

TEST(ConsistentLatticeSteps, lattice_points_follow_zero_steps_into_one_point) {
  const Mesh m = flat_square();
  const internal::PositionField field = field_along_x(m);
  const std::vector<internal::LatticeStep> steps = internal::edge_lattice_steps(m, field);
  const internal::PositionField followed = internal::lattice_points_following(m, field, steps);
  // The steps were consistent: the points solved again are the field's own (one lattice).
  for (Vertex v : m.vertices())
    EXPECT_LT(std::sqrt(CGAL::squared_distance(followed.lattice_point[v.idx()], field.lattice_point[v.idx()])), 1e-6)
        << v;
  // Joined by zero steps: one point; otherwise their steps apart along the first vertex's
  // directions (each vertex's cross is along x and y, but its first direction may be any of the four).
  for (Edge e : m.edges()) {
    const Vertex a = m.vertex(e, 0), b = m.vertex(e, 1);
    const Vector q = followed.direction[a.idx()], t = CGAL::cross_product(followed.normal[a.idx()], q);
    const Vector d = followed.lattice_point[b.idx()] - followed.lattice_point[a.idx()];
    const Vector expected = 2.5 * (steps[e.idx()][0] * q + steps[e.idx()][1] * t);
    EXPECT_LT(std::sqrt((d - expected).squared_length()), 1e-6) << e;
  }
}

}  // namespace
}  // namespace auxmesh
