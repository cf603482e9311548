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

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace auxmesh {
namespace {

// A quad mesh's quads, each cut along a diagonal.
Mesh cut_into_triangles(const Mesh& quads, const std::string& name) {
  const PolygonSoup grid = polygon_soup_of(quads);
  PolygonSoup soup{grid.points, {}};
  for (const auto& f : grid.faces) {
    soup.faces.push_back({f[0], f[1], f[2]});
    soup.faces.push_back({f[0], f[2], f[3]});
  }
  return build_checked_mesh(soup, name, {.allow_non_quads = true, .require_quads = false});
}

// A 24 x 24 grid of unit quads, each cut along a diagonal.
Mesh flat_square() { return cut_into_triangles(make_grid(24, 24, 1.0), "flat square"); }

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

// Vertices joined by zero steps (a group: one vertex of the quad mesh) lying outside the cell
// of their group's lattice point, the mean of its vertices' points: farther than half a step
// from it (with 10% to spare) along either of their directions.
std::size_t vertices_outside_their_groups_cell(const Mesh& m, const internal::PositionField& field,
                                               const std::vector<internal::LatticeStep>& step) {
  const internal::ZeroStepGroups groups = internal::zero_step_groups(m, step);
  std::vector<Vector> sum(groups.count, CGAL::NULL_VECTOR);
  std::vector<double> count(groups.count, 0);
  for (Vertex v : m.vertices()) {
    const int g = groups.group[v.idx()];
    sum[g] = sum[g] + (field.lattice_point[v.idx()] - CGAL::ORIGIN), ++count[g];
  }
  std::size_t outside = 0;
  for (Vertex v : m.vertices()) {
    const int g = groups.group[v.idx()];
    const Vector d = m.point(v) - (CGAL::ORIGIN + sum[g] / count[g]);
    const Vector q = field.direction[v.idx()], t = CGAL::cross_product(field.normal[v.idx()], q);
    outside += std::max(std::abs(d * q), std::abs(d * t)) > 0.55 * field.spacing;
  }
  return outside;
}

// On a torus (no singularity, no border: every tear must be paired with another), QuadriFlow's
// flow mending every tear moves lines of steps, and the groups joined across them stretch over
// two cells: three times as many vertices lie outside their group's cell as with the field's own
// steps (1,047 against 310 of 3,456 here). Mending only the tears with a partner nearby, then
// snapping every vertex to its nearest point of the lattice solved to follow the steps, leaves
// no more than the field's own (295; on this torus no tear has a partner near enough). (Groups still chain through the
// tears left, as they do without the flow: a triangle with two zero steps and a third that is not.)
TEST(ConsistentLatticeSteps, mending_near_tears_and_snapping_stretches_no_more_groups_than_the_field) {
  const Mesh m = cut_into_triangles(make_torus(96, 36, 2.0, 0.75), "torus");
  const internal::CrossField cross = internal::smooth_cross_field(m, std::vector<bool>(m.number_of_edges(), false));
  const internal::PositionField field =
      internal::smooth_position_field(m, cross, std::vector<bool>(m.number_of_vertices(), false), {.spacing = 0.5});
  const std::vector<internal::LatticeStep> own = internal::edge_lattice_steps(m, field);
  const std::size_t outside_with_own_steps = vertices_outside_their_groups_cell(m, field, own);
  EXPECT_GT(outside_with_own_steps, 0u);

  const internal::ConsistentLatticeSteps every = internal::consistent_lattice_steps(m, field, own);
  EXPECT_GT(every.torn_faces_before, 0u);
  EXPECT_EQ(every.torn_faces_after, 0u);
  const internal::PositionField followed = internal::lattice_points_following(m, field, every.step);
  EXPECT_GT(vertices_outside_their_groups_cell(m, followed, every.step), 2 * outside_with_own_steps);

  const internal::ConsistentLatticeSteps near =
      internal::consistent_lattice_steps(m, field, own, {.torn_face_cost = 4});
  EXPECT_LE(near.torn_faces_after, near.torn_faces_before);
  EXPECT_GT(near.torn_faces_after, 0u);  // tears with no partner nearby stay (here all 28 do)
  const internal::PositionField snapped =
      internal::snapped_to_nearest_lattice_points(m, internal::lattice_points_following(m, field, near.step));
  EXPECT_LE(vertices_outside_their_groups_cell(m, snapped, internal::edge_lattice_steps(m, snapped)),
            outside_with_own_steps);
  // Each vertex's point is the nearest of its solved lattice's: half a step from it at most.
  for (Vertex v : m.vertices()) {
    const Vector d = m.point(v) - snapped.lattice_point[v.idx()];
    const Vector q = snapped.direction[v.idx()], t = CGAL::cross_product(snapped.normal[v.idx()], q);
    EXPECT_LE(std::max(std::abs(d * q), std::abs(d * t)), 0.5 * 0.5 + 1e-9) << v;
  }
}

}  // namespace
}  // namespace auxmesh
