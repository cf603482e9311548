// build_lattice on meshes built in code: analytic volumes on flat patches, validity on curved,
// closed, open and folded ones, and every repair path.
#include "core/lattice/lattice.h"

#include "core/lattice/internal/construction.h"

#include "core/mesh/errors.h"
#include "core/mesh/models.h"
#include "tests/support/expectations.h"
#include "tests/support/meshes.h"

#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace auxmesh {
namespace {

using test::expect_valid_solid;

// Area of the mitred offset of a simple counter-clockwise polygon by d (negative: inwards),
// valid while no edge vanishes: A + P d + d^2 sum tan(turn/2).
double mitred_offset_area(const std::vector<std::array<double, 2>>& polygon, double d) {
  double area = 0, perimeter = 0, tangents = 0;
  const std::size_t k = polygon.size();
  for (std::size_t i = 0; i < k; ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % k];
    const auto& o = polygon[(i + k - 1) % k];
    area += (p[0] * q[1] - q[0] * p[1]) / 2;
    perimeter += std::hypot(q[0] - p[0], q[1] - p[1]);
    const double turn = std::atan2((p[0] - o[0]) * (q[1] - p[1]) - (p[1] - o[1]) * (q[0] - p[0]),
                                   (p[0] - o[0]) * (q[0] - p[0]) + (p[1] - o[1]) * (q[1] - p[1]));
    tangents += std::tan(turn / 2);
  }
  return area + perimeter * d + d * d * tangents;
}

bool has_repair(const LatticeResult& result, RepairAction action) {
  return std::any_of(result.repairs.begin(), result.repairs.end(),
                     [&](const Repair& r) { return r.action == action && r.count > 0; });
}

LatticeOptions sizes(double width, double thickness) {
  LatticeOptions options;
  options.strut_width = width;
  options.strut_thickness = thickness;
  return options;
}

// Volume of the flat lattice of `mesh` predicted from its polygons: inside each cell a band of
// width w/2 (cell area minus its inset), outside the border a band of width w/2, all t thick.
double flat_lattice_volume(const Mesh& mesh, double w, double t) {
  const auto to_2d = [&](Halfedge h) {
    const Point& p = mesh.point(mesh.source(h));
    return std::array<double, 2>{p.x(), p.y()};
  };
  double area = 0;
  for (Face f : mesh.faces()) {
    std::vector<std::array<double, 2>> cell;
    for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) cell.push_back(to_2d(h));
    area += mitred_offset_area(cell, 0) - mitred_offset_area(cell, -w / 2);
  }
  // Border loops run clockwise around the patch (the hole is on their left): reverse them.
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  for (Halfedge start : mesh.halfedges()) {
    if (!mesh.is_border(start) || seen[start]) continue;
    std::vector<std::array<double, 2>> loop;
    for (Halfedge h : CGAL::halfedges_around_face(start, mesh)) {
      seen[h] = true;
      loop.push_back(to_2d(h));
    }
    std::reverse(loop.begin(), loop.end());
    area += mitred_offset_area(loop, w / 2) - mitred_offset_area(loop, 0);
  }
  return area * t;
}

TEST(Lattice, single_square_is_four_mitred_struts) {
  const double side = 10, w = 1, t = 1.5;
  const LatticeResult result = build_lattice(make_grid(1, 1, side), sizes(w, t));
  expect_valid_solid(result.solid);
  EXPECT_TRUE(result.check.printable());
  EXPECT_TRUE(result.repairs.empty());
  EXPECT_EQ(result.check.components, 1u);
  EXPECT_EQ(result.struts, 4u);
  // Four struts of length `side` (on the edge's centre line), width w, thickness t.
  EXPECT_NEAR(result.check.volume, 4 * side * w * t, 1e-6 * 4 * side * w * t);  // float coordinates
}

TEST(Lattice, flat_grid_volume_is_analytic) {
  const double side = 5, w = 0.8, t = 0.6;
  const int nx = 4, ny = 3;
  const LatticeResult result = build_lattice(make_grid(nx, ny, side), sizes(w, t));
  expect_valid_solid(result.solid);
  const double frame = (nx * side + w) * (ny * side + w) - nx * ny * (side - w) * (side - w);
  EXPECT_NEAR(result.check.volume, frame * t, 1e-6 * frame * t);
  EXPECT_TRUE(result.repairs.empty());
}

TEST(Lattice, bow_tie_patch_volume_is_analytic) {
  const double side = 4, w = 0.6, t = 0.8;  // waist = side / 4 = 1 mm > w
  const Mesh patch = test::bow_tie_patch(3, 3, side);
  const LatticeResult result = build_lattice(patch, sizes(w, t));
  expect_valid_solid(result.solid);
  EXPECT_TRUE(result.repairs.empty());
  EXPECT_NEAR(result.check.volume, flat_lattice_volume(patch, w, t), 1e-6 * flat_lattice_volume(patch, w, t));
  EXPECT_EQ(result.struts, patch.number_of_edges());
}

TEST(Lattice, thick_struts_wider_than_the_waist_fill_faces) {
  const double side = 2;  // waist 0.5 mm
  const LatticeResult result = build_lattice(test::bow_tie_patch(3, 3, side), sizes(1.0, 0.8));
  expect_valid_solid(result.solid);
  EXPECT_TRUE(has_repair(result, RepairAction::filled_narrow_faces));
  EXPECT_FALSE(result.wrapped);
}

TEST(Lattice, clamp_policy_keeps_holes_open_with_thinner_struts) {
  LatticeOptions options = sizes(0.7, 0.8);
  options.narrow_faces = NarrowFacePolicy::clamp;
  const Mesh patch = test::bow_tie_patch(3, 3, 2);
  const LatticeResult result = build_lattice(patch, options);
  expect_valid_solid(result.solid);
  EXPECT_TRUE(has_repair(result, RepairAction::clamped_narrow_faces));
  EXPECT_FALSE(has_repair(result, RepairAction::filled_narrow_faces));
  // Clamped struts hold less material than the full width would.
  EXPECT_LT(result.check.volume, flat_lattice_volume(patch, 0.7, 0.8));
}

TEST(Lattice, closed_bow_tie_torus_is_one_valid_solid) {
  const LatticeResult result = build_lattice(test::bow_tie_torus(8, 8, 40, 15), sizes(1, 1));
  expect_valid_solid(result.solid);
  EXPECT_EQ(result.check.components, 1u);
  EXPECT_TRUE(result.repairs.empty());
}

TEST(Lattice, open_bow_tie_cylinder_closes_its_border_struts) {
  const double height = 40, radius = 20, w = 1;
  const Mesh tube = test::bow_tie_cylinder(8, 5, radius, height);
  const LatticeResult result = build_lattice(tube, sizes(w, 1));
  expect_valid_solid(result.solid);
  EXPECT_TRUE(result.repairs.empty());
  // Border struts have their full width: the solid reaches w/2 beyond the lowest and highest
  // border corners, a little more where the mitre of the zigzag border points down (104 deg).
  const auto input_box = CGAL::bbox_3(tube.points().begin(), tube.points().end());
  const auto solid_box = CGAL::bbox_3(result.solid.points().begin(), result.solid.points().end());
  EXPECT_GE(input_box.zmin() - solid_box.zmin(), w / 2);
  EXPECT_LE(input_box.zmin() - solid_box.zmin(), w / 2 * 1.1);
  EXPECT_GE(solid_box.zmax() - input_box.zmax(), w / 2);
  EXPECT_LE(solid_box.zmax() - input_box.zmax(), w / 2 * 1.1);
}

TEST(Lattice, cube_with_sharp_folds_is_valid) {
  const LatticeResult result = build_lattice(test::quad_cube(4, 20), sizes(1, 1));
  expect_valid_solid(result.solid);
  EXPECT_EQ(result.check.components, 1u);
}

TEST(Lattice, one_solid_per_connected_part) {
  std::vector<test::Polygon> squares;
  for (double x : {0.0, 20.0})
    squares.push_back({Point(x, 0, 0), Point(x + 10, 0, 0), Point(x + 10, 10, 0), Point(x, 10, 0)});
  const LatticeResult result = build_lattice(test::mesh_from_polygons(squares), sizes(1, 1));
  expect_valid_solid(result.solid);
  EXPECT_EQ(result.check.components, 2u);
  EXPECT_NEAR(result.check.volume, 2 * 4 * 10 * 1 * 1, 1e-6 * 80);
}

// Two squares whose struts pass through each other: no local repair can separate them (their
// faces are filled and borders made flush, and the two plates still cross).
Mesh crossing_squares() {
  return test::mesh_from_polygons({{Point(0, 0, 0), Point(10, 0, 0), Point(10, 10, 0), Point(0, 10, 0)},
                                   {Point(5, 0, -5), Point(5, 0, 5), Point(5, -10, 5), Point(5, -10, -5)}});
}

// Local repairs only: what is left when the unions and the wrap are off.
LatticeOptions local_repairs_only() {
  LatticeOptions options = sizes(1, 1);
  options.allow_autorefine = false;
  options.allow_local_wrap = false;
  options.allow_wrap = false;
  return options;
}

TEST(Lattice, crossing_parts_are_united_by_autorefinement) {
  const LatticeResult result = build_lattice(crossing_squares(), sizes(1, 1));
  expect_valid_solid(result.solid);
  EXPECT_TRUE(result.autorefined);
  EXPECT_FALSE(result.wrapped);
  EXPECT_TRUE(has_repair(result, RepairAction::autorefined));
  EXPECT_EQ(result.check.components, 1u);  // the union of the two squares' lattices
  // Sharp: the plates keep their exact extent (the wrap would add its offset and round them).
  const CGAL::Bbox_3 box = CGAL::bbox_3(result.solid.points().begin(), result.solid.points().end());
  EXPECT_EQ(box, CGAL::Bbox_3(0, -10, -5, 10, 10, 5));
}

// A 10 x 10 grid of 4 mm squares in z = 0 crossed by a 5 x 5 grid in the plane y = 20.1, shifted
// by 0.3 mm so that no strut faces are coplanar: the struts cross only around their meeting line.
Mesh crossing_grids() {
  Mesh grids = make_grid(10, 10, 4);
  Mesh upright = make_grid(5, 5, 4);  // its (x, y) to (10.3 + y, 20.1, -9.7 + x): normal +y
  for (Vertex v : upright.vertices()) {
    const Point p = upright.point(v);
    upright.point(v) = Point(10.3 + p.y(), 20.1, -9.7 + p.x());
  }
  grids.join(upright);
  return grids;
}

TEST(Lattice, crossing_parts_are_united_with_a_local_wrap_without_autorefinement) {
  LatticeOptions options = sizes(1, 1);
  options.allow_autorefine = false;
  const LatticeResult result = build_lattice(crossing_grids(), options);
  expect_valid_solid(result.solid);
  EXPECT_TRUE(result.locally_wrapped);
  EXPECT_FALSE(result.wrapped);
  EXPECT_TRUE(has_repair(result, RepairAction::wrapped_collisions));
  EXPECT_EQ(result.check.components, 1u);
  // Far from the crossing the struts stay sharp: the flat grid's outer corners are exact.
  const CGAL::Bbox_3 box = CGAL::bbox_3(result.solid.points().begin(), result.solid.points().end());
  EXPECT_EQ(box.xmin(), -0.5);
  EXPECT_EQ(box.ymin(), -0.5);
  EXPECT_EQ(box.xmax(), 40.5);
}

TEST(Lattice, crossing_parts_fall_back_to_the_alpha_wrap) {
  LatticeOptions options = sizes(1, 1);
  options.allow_autorefine = false;
  options.allow_local_wrap = false;
  const LatticeResult result = build_lattice(crossing_squares(), options);
  expect_valid_solid(result.solid);
  EXPECT_TRUE(result.wrapped);
  EXPECT_TRUE(has_repair(result, RepairAction::alpha_wrap));
}

TEST(Lattice, refuses_rather_than_returning_a_broken_solid) {
  EXPECT_THROW(build_lattice(crossing_squares(), local_repairs_only()), TopologyError);
}

TEST(Lattice, rejects_bad_sizes_and_empty_meshes) {
  EXPECT_THROW(build_lattice(make_grid(1, 1), sizes(0, 1)), InvalidInputError);
  EXPECT_THROW(build_lattice(make_grid(1, 1), sizes(1, -1)), InvalidInputError);
  EXPECT_THROW(build_lattice(Mesh(), sizes(1, 1)), InvalidInputError);
}

// The largest corner (degrees) of each top cap triangle of ring 0, the face filled.
std::vector<double> top_cap_largest_corners(const Mesh& polygons) {
  const internal::Frame frame = internal::make_frame(polygons);
  internal::Parameters parameters;
  parameters.state.assign(frame.rings.size(), internal::RingState::open);
  parameters.state[0] = internal::RingState::filled;
  parameters.inset_scale.assign(frame.rings.size(), 1.0);
  parameters.top_scale.assign(polygons.number_of_vertices(), 1.0);
  parameters.bottom_scale.assign(polygons.number_of_vertices(), 1.0);
  const internal::Construction construction = internal::construct(polygons, frame, parameters, 0.1, 0.1);
  std::vector<double> largest;
  for (Face t : construction.solid.faces()) {
    const internal::TriangleOwner& owner = construction.owner[t.idx()];
    if (owner.ring != 0 || owner.part != internal::Part::top_cap) continue;
    std::vector<Point> p;
    for (Vertex v : CGAL::vertices_around_face(construction.solid.halfedge(t), construction.solid))
      p.push_back(construction.solid.point(v));
    double degrees = 0;
    for (int i = 0; i < 3; ++i) {
      const Vector a = p[(i + 1) % 3] - p[i], b = p[(i + 2) % 3] - p[i];
      degrees = std::max(
          degrees, std::acos(a * b / std::sqrt(a.squared_length() * b.squared_length())) * 180 / std::numbers::pi);
    }
    largest.push_back(degrees);
  }
  return largest;
}

// Gap faces as the bow tie mesh makes them: an input quad whose edge carries two corners slid
// from its ends (1/8 of it each), so both are 180 degrees. Least area alone ties between the
// triangulations of such a planar face and, by rounding, often cuts a sliver ear at a slid corner,
// whose chord runs along that corner's two edges (on inspired's lattice its offset turned over and
// the neighbouring faces' caps crossed it). The caps take a triangulation without slivers.
TEST(Lattice, filled_caps_cut_no_sliver_at_flat_corners) {
  for (int i = 0; i < 200; ++i) {
    // A quad turned about z by i degrees, skewed and stretched with i, lifted along a tilted plane.
    const double turn = i * std::numbers::pi / 180, c = std::cos(turn), s = std::sin(turn);
    const std::array<std::array<double, 2>, 4> quad{
        {{0, 0}, {1 + 0.013 * (i % 7), 0.02 * (i % 5)}, {1.1 + 0.01 * (i % 3), 0.9 + 0.017 * (i % 11)}, {-0.05, 1}}};
    const auto at = [&](double x, double y) {
      const double scale = 0.3 + 0.07 * (i % 13);
      const double u = scale * (c * x - s * y), w = scale * (s * x + c * y);
      return Point(u + 3.1, w - 1.7, 0.3 * u - 0.2 * w + 5);
    };
    const auto along = [&](std::size_t a, std::size_t b, double f) {
      return at(quad[a][0] + f * (quad[b][0] - quad[a][0]), quad[a][1] + f * (quad[b][1] - quad[a][1]));
    };
    Mesh gap;
    const std::vector<Vertex> corners{
        gap.add_vertex(at(quad[0][0], quad[0][1])), gap.add_vertex(along(0, 1, 1.0 / 8)),
        gap.add_vertex(along(0, 1, 7.0 / 8)),       gap.add_vertex(at(quad[1][0], quad[1][1])),
        gap.add_vertex(at(quad[2][0], quad[2][1])), gap.add_vertex(at(quad[3][0], quad[3][1]))};
    ASSERT_NE(gap.add_face(corners), Mesh::null_face());
    for (double degrees : top_cap_largest_corners(gap)) EXPECT_LT(degrees, 179.0) << "turn " << i;
  }
}

// The thin gap triangle at a border vertex whose two neighbours slid along the border's input
// edges (hand_lowres_quadriflow at starts = 4, vertex 4930: a corner of 169 degrees, 0.02 mm
// from the edge it shares with a gap quad): its three corners lie along the border, so its
// plane is the border's osculating plane, here tilted out of the surface by lifting the vertex.
// With that plane as the vertex's normal, the border struts there cross the quad's next to it.
// Generated: a curved 4 x 2 grid of 2 mm quads, the triangle on the border edge of its second
// quad, its apex h out of the edge's line in the surface and lifted by h tan(tilt) off it.
TEST(Lattice, border_vertex_of_one_thin_triangle_offsets_along_the_surface) {
  std::size_t failed = 0, cases = 0;
  for (int i = 0; i < 120; ++i) {
    const double h = 0.01 + 0.02 * (i % 6), tilt = (20 + 11 * (i % 5)) * std::numbers::pi / 180;
    const double lift = (i % 2 == 0 ? 1 : -1) * h * std::tan(tilt), slide = 0.15 * ((i / 6) % 7) - 0.45;
    const double bend = 0.02 + 0.01 * (i % 3), step = 0.8;
    const auto surface = [&](double x, double y) { return Point(x, y, bend * (x * x - 0.5 * y * y)); };
    Mesh mesh;
    std::vector<Vertex> grid;
    for (int y = 0; y <= 2; ++y)
      for (int x = 0; x <= 4; ++x) grid.push_back(mesh.add_vertex(surface(step * x, step * y)));
    const auto at = [&](int x, int y) { return grid[static_cast<std::size_t>(5 * y + x)]; };
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 4; ++x)
        ASSERT_NE(mesh.add_face(at(x, y), at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)), Face());
    // The apex: below the edge (outside the border) by h, lifted along the surface's normal there.
    const Point mid = surface(step * (1.5 + slide), 0);
    const Vector normal(-2 * bend * step * (1.5 + slide), 0, 1);
    const Vertex apex =
        mesh.add_vertex(Point(mid.x(), -h, mid.z()) + lift / std::sqrt(normal.squared_length()) * normal);
    ASSERT_NE(mesh.add_face(at(1, 0), apex, at(2, 0)), Face());
    ++cases;
    try {
      const LatticeResult result = build_lattice(mesh, local_repairs_only());
      failed += result.check.printable() && !result.autorefined && !result.locally_wrapped ? 0 : 1;
    } catch (const TopologyError&) {
      ++failed;  // the local repairs did not suffice
    }
  }
  EXPECT_EQ(failed, 0u) << "of " << cases;
}

}  // namespace
}  // namespace auxmesh
