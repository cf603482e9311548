// Flat sheets: graded grid, exact strut region, extruded solid.
#include "core/errors.h"
#include "core/graded_grid.h"
#include "core/sheet.h"
#include "core/sheet_outline.h"
#include "core/sheet_region.h"
#include "core/sheet_solid.h"
#include "core/solid_check.h"

#include "lattice_test_helpers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <cmath>
#include <numbers>

namespace auxmesh {
namespace {

constexpr double s_default = 3.0 / 8.0, t_default = 1.0 / 8.0;

Point2 at(const Mesh& mesh, Vertex v) { return {mesh.point(v).x(), mesh.point(v).y()}; }

std::array<Point2, 4> quad_corners(const Mesh& mesh, Face f) {
  std::array<Point2, 4> corners;
  int k = 0;
  for (Vertex v : mesh.vertices_around_face(mesh.halfedge(f))) corners[k++] = at(mesh, v);
  return corners;
}

// ---------------------------------------------------------------------------------------------
// Graded grid

Ring box_cover(double width, double height) { return {{0, 0}, {width, 0}, {width, height}, {0, height}}; }

TEST(GradedGrid, uniform_grid_aligns_with_the_border_centre_line_and_pairs_columns) {
  GradedGrid grid = make_graded_grid(box_cover(41, 21), {.cell_mm = 10, .alignment_inset_mm = 0.5});
  EXPECT_EQ(grid.columns % 2, 0);
  EXPECT_EQ(grid.quads.number_of_faces(), std::size_t(grid.columns * grid.rows));
  EXPECT_DOUBLE_EQ(grid.neighbour_ratio, 1);
  // Every quad is a 5 x 5 square, counter-clockwise from its lower left corner.
  for (Face f : grid.quads.faces()) {
    auto c = quad_corners(grid.quads, f);
    EXPECT_DOUBLE_EQ(c[1].x - c[0].x, 5);
    EXPECT_DOUBLE_EQ(c[3].y - c[0].y, 5);
    EXPECT_DOUBLE_EQ(c[2].x, c[1].x);
    EXPECT_DOUBLE_EQ(c[2].y, c[3].y);
  }
  // Face 1 is the right neighbour of face 0 (the pairing extract_bow_ties is asked for).
  auto c0 = quad_corners(grid.quads, Face(0)), c1 = quad_corners(grid.quads, Face(1));
  EXPECT_EQ(c0[1], c1[0]);
  EXPECT_EQ(c0[2], c1[3]);
  // Grid lines at 0.5 + 10 k (even columns) cover the outline with two quads to spare.
  double x0 = c0[0].x, y0 = c0[0].y;
  EXPECT_DOUBLE_EQ(std::remainder(x0 - 0.5, 10), 0);
  EXPECT_DOUBLE_EQ(std::remainder(y0 - 0.5, 5), 0);
  EXPECT_LE(x0, -10);
  EXPECT_LE(y0, -10);
  EXPECT_GE(x0 + 5 * grid.columns, 41 + 10);
  EXPECT_GE(y0 + 5 * grid.rows, 21 + 10);
}

TEST(GradedGrid, x_grading_grows_cells_monotonically_with_a_constant_ratio) {
  GradedGrid grid = make_graded_grid(box_cover(200, 50), {.cell_mm = 5, .cell_end_mm = 10, .grade = Grading::x});
  // Quad widths along the first row: non-decreasing; 2.5 at x = 0, 5 at x = 200; inside
  // the graded range consecutive cells (two quads) grow by exp((10 - 5) / 200).
  std::vector<double> left, width;
  for (int i = 0; i < grid.columns; ++i) {
    auto c = quad_corners(grid.quads, Face(i));
    left.push_back(c[0].x);
    width.push_back(c[1].x - c[0].x);
  }
  for (int i = 1; i < grid.columns; ++i) EXPECT_GE(width[i], width[i - 1] - 1e-12);
  double ratio = std::exp(5.0 / 200);
  for (int i = 0; i + 2 < grid.columns; ++i)
    if (left[i] >= 0 && left[i + 2] + width[i + 2] <= 200) {
      EXPECT_NEAR(width[i + 2] / width[i], ratio, 1e-9);
    }
  EXPECT_NEAR(grid.neighbour_ratio, ratio, 1e-9);
  auto width_at = [&](double x) {
    for (int i = 0; i < grid.columns; ++i)
      if (left[i] <= x && x < left[i] + width[i]) return width[i];
    return 0.0;
  };
  EXPECT_DOUBLE_EQ(width_at(-1), 2.5);
  EXPECT_NEAR(width_at(210), 5, 1e-9);
  // Rows keep the pitch of the first cell: 0.5 * 5.
  auto c = quad_corners(grid.quads, Face(0));
  EXPECT_DOUBLE_EQ(c[3].y - c[0].y, 2.5);
}

TEST(GradedGrid, graded_axis_position_and_node_are_inverse) {
  GradedAxis axis{10, 110, 4, 12, 0.5};
  for (double node : {-3.0, 0.0, 0.5, 7.0, 20.0, 35.0, 80.0}) EXPECT_NEAR(axis.node(axis.position(node)), node, 1e-9);
  EXPECT_DOUBLE_EQ(axis.position(0), 10);
  // dX/dn = 0.5 * size: 2 at the start, 6 past the end.
  EXPECT_NEAR(axis.position(1e-6) - 10, 2e-6, 1e-12);
  EXPECT_NEAR(axis.position(200) - axis.position(199), 6, 1e-9);
}

TEST(GradedGrid, radial_grading_scales_quad_area_with_the_size_function) {
  Ring cover{{-50, -50}, {50, -50}, {50, 50}, {-50, 50}};
  GradedGrid grid = make_graded_grid(cover, {.cell_mm = 4, .cell_end_mm = 8, .grade = Grading::radial});
  double reach = 50 * std::sqrt(2.0);
  auto expected_size = [&](double r) { return r >= reach ? 8 : 4 + 4 * r / reach; };
  std::vector<std::pair<double, double>> radius_and_size;
  for (Face f : grid.quads.faces()) {
    auto c = quad_corners(grid.quads, f);
    double area = std::abs(signed_area(Ring(c.begin(), c.end())));
    Point2 centre{(c[0].x + c[2].x) / 2, (c[0].y + c[2].y) / 2};
    double r = std::hypot(centre.x, centre.y);
    // A quad is half a cell wide and aspect cells tall: area = size^2 / 4.
    double size = std::sqrt(4 * area);
    if (r < reach) {
      EXPECT_NEAR(size / expected_size(r), 1, 0.03) << "at r = " << r;
    }
    radius_and_size.emplace_back(r, size);
  }
  // Monotone: a quad farther out is never smaller than one clearly closer in.
  std::sort(radius_and_size.begin(), radius_and_size.end());
  double largest_so_far = 0;
  for (auto [r, size] : radius_and_size) {
    EXPECT_GE(size, largest_so_far * 0.97);
    largest_so_far = std::max(largest_so_far, size);
  }
  EXPECT_LT(grid.neighbour_ratio, 1.2);
}

TEST(GradedGrid, angle_turns_the_grid_without_changing_its_quads) {
  GradedGrid grid = make_graded_grid(box_cover(30, 30), {.cell_mm = 6, .angle_deg = 30});
  auto c = quad_corners(grid.quads, Face(0));
  double angle = std::atan2(c[1].y - c[0].y, c[1].x - c[0].x) * 180 / std::numbers::pi;
  EXPECT_NEAR(angle, 30, 1e-9);
  EXPECT_NEAR(std::hypot(c[1].x - c[0].x, c[1].y - c[0].y), 3, 1e-12);
  EXPECT_NEAR(std::abs(signed_area(Ring(c.begin(), c.end()))), 9, 1e-9);
}

TEST(GradedGrid, refuses_steep_gradings_and_huge_grids) {
  Ring cover = box_cover(20, 20);
  EXPECT_THROW(make_graded_grid(cover, {.cell_mm = 2, .cell_end_mm = 20, .grade = Grading::x}), InvalidInputError);
  EXPECT_THROW(make_graded_grid(cover, {.cell_mm = 0.001}), InvalidInputError);
  EXPECT_THROW(make_graded_grid(cover, {.cell_mm = -1}), InvalidInputError);
  EXPECT_THROW(grading_from_string("diagonal"), InvalidInputError);
  EXPECT_EQ(grading_from_string("radial"), Grading::radial);
}

// ---------------------------------------------------------------------------------------------
// Region, on the regular pattern of ../shared/method.md built here cell by cell

struct RegularPattern {
  Point2 origin;          // grid node (0, 0)
  double quad_w = 5, quad_h = 5;
  int columns = 10, rows = 10;  // quads; bow ties for even columns i = 0, 2, ...
  double s = s_default, t = t_default;
};

Point2 grid_point(const RegularPattern& p, double i, double j) {
  return {p.origin.x + i * p.quad_w, p.origin.y + j * p.quad_h};
}

// Bow ties of quads (2k, j), (2k+1, j) and internal bow ties centred on nodes (2k, j+1), exactly
// as listed in method.md, for every cell whose quads lie in [-2, columns + 2) x [-2, rows + 2).
std::vector<SheetCell> regular_cells(const RegularPattern& p) {
  std::vector<SheetCell> cells;
  double s = p.s, t = p.t;
  for (int j = -2; j < p.rows + 2; ++j) {
    for (int i = -2; i < p.columns + 2; i += 2) {
      auto q = [&](double di, double dj) { return grid_point(p, i + di, j + dj); };
      cells.push_back({{q(0, t), q(1, s), q(2, t), q(2, 1 - t), q(1, 1 - s), q(0, 1 - t)}, FaceKind::bow_tie});
      if (i > -2 && j + 1 < p.rows + 2)
        cells.push_back(
            {{q(-1, 1 - s), q(0, 1 - t), q(1, 1 - s), q(1, 1 + s), q(0, 1 + t), q(-1, 1 + s)},
             FaceKind::internal_bow_tie});
    }
  }
  return cells;
}

// Mitred inward offset by d of a simple counter-clockwise polygon whose offset keeps its shape.
Ring mitred_inset(const Ring& ring, double d) {
  std::size_t n = ring.size();
  Ring inset;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2 &a = ring[(i + n - 1) % n], &b = ring[i], &c = ring[(i + 1) % n];
    auto normal = [](const Point2& p, const Point2& q) {  // inward (left) unit normal of p -> q
      double l = std::hypot(q.x - p.x, q.y - p.y);
      return Point2{-(q.y - p.y) / l, (q.x - p.x) / l};
    };
    Point2 n1 = normal(a, b), n2 = normal(b, c);
    // b + m with m . n1 = d and m . n2 = d.
    double det = n1.x * n2.y - n1.y * n2.x;
    inset.push_back({b.x + d * (n2.y - n1.y) / det, b.y + d * (n1.x - n2.x) / det});
  }
  return inset;
}

// Sutherland-Hodgman against the half-plane keep(p) >= 0: exact area even when the part kept
// falls apart (the bridges it leaves have no area).
template <class Side>
Ring clip_half_plane(const Ring& ring, Side side) {
  Ring out;
  for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
    const Point2 &a = ring[i], &b = ring[(i + 1) % n];
    double fa = side(a), fb = side(b);
    if (fa >= 0) out.push_back(a);
    if ((fa >= 0) != (fb >= 0)) {
      double u = fa / (fa - fb);
      out.push_back({a.x + u * (b.x - a.x), a.y + u * (b.y - a.y)});
    }
  }
  return out;
}

double clipped_area(Ring ring, const Box2& box) {
  ring = clip_half_plane(ring, [&](const Point2& p) { return p.x - box.xmin; });
  ring = clip_half_plane(ring, [&](const Point2& p) { return box.xmax - p.x; });
  ring = clip_half_plane(ring, [&](const Point2& p) { return p.y - box.ymin; });
  ring = clip_half_plane(ring, [&](const Point2& p) { return box.ymax - p.y; });
  return ring.size() < 3 ? 0 : signed_area(ring);
}

// n x m cells of 10 x 10 mm (quads 5 x 10) in a rectangle one border wider, border = strut = 1.
struct RectangleCase {
  int stripes = 4, rows = 3;
  double cell = 10, pitch = 10, strut = 1, border = 1;
  double width() const { return stripes * cell + border; }
  double height() const { return rows * pitch + border; }
  RegularPattern pattern() const {
    return {{border / 2, border / 2}, cell / 2, pitch, 2 * stripes, rows};
  }
};

TEST(SheetRegion, rectangle_has_the_area_of_the_outline_minus_the_clipped_openings) {
  RectangleCase rc;
  std::vector<SheetCell> cells = regular_cells(rc.pattern());
  PolygonWithHoles outline = rectangle_outline(rc.width(), rc.height());
  SheetRegion region = build_sheet_region(outline, cells, {rc.strut, rc.border});

  Box2 inner{rc.border, rc.border, rc.width() - rc.border, rc.height() - rc.border};
  double expected = rc.width() * rc.height();
  std::size_t expected_openings = 0;
  for (const SheetCell& cell : cells) {
    double opening = clipped_area(mitred_inset(cell.ring, rc.strut / 2), inner);
    expected -= opening;
    expected_openings += opening > 0;
  }
  ASSERT_EQ(region.region.size(), 1u);
  EXPECT_NEAR(area(region.region), expected, 1e-9 * expected);
  EXPECT_NEAR(region.material_area_mm2, expected, 1e-9 * expected);
  EXPECT_DOUBLE_EQ(region.outline_area_mm2, rc.width() * rc.height());
  EXPECT_EQ(region.openings, expected_openings);
  EXPECT_EQ(region.region[0].holes.size(), expected_openings);
  EXPECT_EQ(region.filled_openings, 0u);
  EXPECT_EQ(region.removed_pieces, 0u);
  EXPECT_EQ(region.closed_cells, 0u);
  // The material's outer boundary is the outline itself.
  EXPECT_DOUBLE_EQ(signed_area(region.region[0].outer), rc.width() * rc.height());

  std::size_t complete_bow_ties = 0, complete_internal = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (region.placement[i] != CellPlacement::complete) continue;
    ++(cells[i].kind == FaceKind::bow_tie ? complete_bow_ties : complete_internal);
  }
  EXPECT_EQ(complete_bow_ties, std::size_t(rc.stripes * rc.rows));
  EXPECT_EQ(complete_internal, std::size_t((rc.stripes - 1) * (rc.rows - 1)));
}

TEST(SheetRegion, every_complete_cell_leaves_its_exact_mitred_opening) {
  RectangleCase rc;
  std::vector<SheetCell> cells = regular_cells(rc.pattern());
  SheetRegion region = build_sheet_region(rectangle_outline(rc.width(), rc.height()), cells, {rc.strut, rc.border});
  std::vector<double> hole_areas;
  for (const Ring& hole : region.region[0].holes) {
    EXPECT_LT(signed_area(hole), 0);  // holes clockwise
    hole_areas.push_back(-signed_area(hole));
  }
  // An opening of a complete cell (walls 1 mm from the border) is the cell shrunk by 0.5 mm;
  // bow tie: area of the hexagon minus its perimeter band, with mitres.
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (region.placement[i] != CellPlacement::complete) continue;
    double expected = signed_area(mitred_inset(cells[i].ring, 0.5));
    EXPECT_GT(expected, 0);
    EXPECT_TRUE(std::any_of(hole_areas.begin(), hole_areas.end(),
                            [&](double a) { return std::abs(a - expected) < 1e-9; }))
        << "cell " << i;
  }
}

TEST(SheetRegion, removes_a_ring_left_floating_in_an_opening) {
  RectangleCase rc;
  std::vector<SheetCell> cells = regular_cells(rc.pattern());
  PolygonWithHoles outline = rectangle_outline(rc.width(), rc.height());
  // A 0.4 mm hole in the middle of a bow tie's right half: its 1 mm border band is an island.
  Point2 c = grid_point(rc.pattern(), 2.5, 1.5);
  outline.holes.push_back({{c.x - 0.2, c.y - 0.2}, {c.x - 0.2, c.y + 0.2}, {c.x + 0.2, c.y + 0.2}, {c.x + 0.2, c.y - 0.2}});
  SheetRegion region = build_sheet_region(outline, cells, {rc.strut, rc.border});
  EXPECT_EQ(region.removed_pieces, 1u);
  ASSERT_EQ(region.region.size(), 1u);
  SheetRegion plain = build_sheet_region(rectangle_outline(rc.width(), rc.height()), cells, {rc.strut, rc.border});
  // The island was inside an opening: the part left is the plain sheet's.
  EXPECT_NEAR(area(region.region), area(plain.region), 1e-9);
}

double perimeter(const Ring& ring) {
  double sum = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Point2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
    sum += std::hypot(b.x - a.x, b.y - a.y);
  }
  return sum;
}

TEST(SheetRegion, fills_slits_the_border_cuts_from_openings) {
  RectangleCase rc;
  std::vector<SheetCell> cells = regular_cells(rc.pattern());
  // The top border's inner edge 0.2 mm above the lowest points of the openings of the bow ties
  // in row `rows` (beyond the sheet): each leaves two slits, 0.2 mm high, in its lower corners.
  double lowest = HUGE_VAL;
  for (const SheetCell& cell : cells)
    if (cell.kind == FaceKind::bow_tie && std::abs(cell.ring[0].y - grid_point(rc.pattern(), 0, rc.rows + t_default).y) < 1e-9)
      for (const Point2& p : mitred_inset(cell.ring, rc.strut / 2)) lowest = std::min(lowest, p.y);
  double height = lowest + 0.2 + rc.border;
  SheetRegion region = build_sheet_region(rectangle_outline(rc.width(), height), cells, {rc.strut, rc.border});
  EXPECT_EQ(region.filled_openings, std::size_t(2 * rc.stripes));
  ASSERT_EQ(region.region.size(), 1u);
  // What is left has no slit: a hole whose points all lie within w/4 of its boundary would have
  // an area below w/4 times its perimeter.
  for (const Ring& hole : region.region[0].holes) EXPECT_GT(-signed_area(hole), rc.strut / 4 * perimeter(hole));
  // The slits are filled: more material than the clipped openings alone leave.
  Box2 inner{rc.border, rc.border, rc.width() - rc.border, height - rc.border};
  double clipped = rc.width() * height;
  for (const SheetCell& cell : cells) clipped -= clipped_area(mitred_inset(cell.ring, rc.strut / 2), inner);
  EXPECT_GT(area(region.region), clipped + 1e-6);
}

TEST(SheetRegion, refuses_bad_strut_and_border_widths) {
  RectangleCase rc;
  std::vector<SheetCell> cells = regular_cells(rc.pattern());
  PolygonWithHoles outline = rectangle_outline(rc.width(), rc.height());
  EXPECT_THROW(build_sheet_region(outline, cells, {0, 1}), InvalidInputError);
  EXPECT_THROW(build_sheet_region(outline, cells, {1, 0.5}), InvalidInputError);
  EXPECT_THROW(build_sheet_region(outline, cells, {1, -1}), InvalidInputError);
  try {
    build_sheet_region(outline, cells, {8, 8});
    FAIL() << "8 mm struts in 10 mm cells leave no opening";
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("--strut-width"), std::string::npos) << e.what();
  }
}

TEST(SheetRegion, without_border_the_pattern_is_cut_at_the_outline) {
  RectangleCase rc;
  rc.border = 0;
  std::vector<SheetCell> cells = regular_cells(rc.pattern());
  SheetRegion region = build_sheet_region(rectangle_outline(rc.width(), rc.height()), cells, {rc.strut, 0});
  ASSERT_GE(region.region.size(), 1u);
  double expected = rc.width() * rc.height();
  for (const SheetCell& cell : cells) expected -= clipped_area(mitred_inset(cell.ring, 0.5), {0, 0, rc.width(), rc.height()});
  // Openings cut by the outline open the boundary: less material, never more than expected.
  EXPECT_LE(area(region.region), expected + 1e-9);
  EXPECT_GT(area(region.region), 0.2 * expected);
}

// ---------------------------------------------------------------------------------------------
// Extrusion

// The checks of the lattice issue (exact, CGAL PMP), one piece; returns the solid's volume.
double expect_valid_solid(const Mesh& solid) {
  SolidCheck check = check_solid(solid);
  test::expect_printable(check);
  EXPECT_EQ(check.components, 1u);
  return check.volume;
}

TEST(SheetSolid, square_with_a_hole_extrudes_to_a_closed_ring) {
  PolygonWithHoles square = rectangle_outline(10, 10);
  square.holes.push_back({{3, 3}, {3, 7}, {7, 7}, {7, 3}});
  Mesh solid = extrude_region({square}, 2);
  EXPECT_NEAR(expect_valid_solid(solid), (100 - 16) * 2, 1e-9);
  // A solid ring: genus 1, Euler characteristic 0; 8 corners, each at top and bottom.
  EXPECT_EQ(solid.number_of_vertices(), 16u);
  long chi = long(solid.number_of_vertices()) - long(solid.number_of_edges()) + long(solid.number_of_faces());
  EXPECT_EQ(chi, 0);
}

TEST(SheetSolid, sheet_region_extrudes_to_a_valid_solid_of_area_times_thickness) {
  RectangleCase rc;
  SheetRegion region = build_sheet_region(rectangle_outline(rc.width(), rc.height()),
                                          regular_cells(rc.pattern()), {rc.strut, rc.border});
  Mesh solid = extrude_region(region.region, 1.5);
  EXPECT_NEAR(expect_valid_solid(solid), 1.5 * region.material_area_mm2, 1e-9 * region.material_area_mm2);
  long chi = long(solid.number_of_vertices()) - long(solid.number_of_edges()) + long(solid.number_of_faces());
  EXPECT_EQ(chi, 2 - 2 * long(region.openings));  // one handle per opening
}

TEST(SheetSolid, refuses_a_region_that_touches_itself_and_a_bad_thickness) {
  PolygonWithHoles square = rectangle_outline(10, 10);
  square.holes.push_back({{2, 2}, {2, 5}, {5, 5}, {5, 2}});
  square.holes.push_back({{5, 5}, {5, 8}, {8, 8}, {8, 5}});  // touches the first at (5, 5)
  EXPECT_THROW(extrude_region({square}, 1), TopologyError);
  EXPECT_THROW(extrude_region({rectangle_outline(1, 1)}, 0), InvalidInputError);
}

// ---------------------------------------------------------------------------------------------
// Outline

TEST(SheetOutline, makes_the_largest_ring_the_outer_boundary_and_orients_rings) {
  std::vector<NamedRing> rings{{{{2, 2}, {4, 2}, {4, 4}, {2, 4}}, "hole"},
                               {{{0, 0}, {0, 10}, {10, 10}, {10, 0}, {0, 0}}, "outer"}};
  PolygonWithHoles outline = make_outline(rings, "test");
  EXPECT_DOUBLE_EQ(signed_area(outline.outer), 100);
  ASSERT_EQ(outline.holes.size(), 1u);
  EXPECT_DOUBLE_EQ(signed_area(outline.holes[0]), -4);
  EXPECT_DOUBLE_EQ(area(outline), 96);
  EXPECT_EQ(outline.outer.size(), 4u);  // closing repetition merged
}

TEST(SheetOutline, refuses_crossing_outside_and_nested_rings) {
  Ring square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
  auto message = [](std::vector<NamedRing> rings) {
    try {
      make_outline(std::move(rings), "f.svg");
    } catch (const InvalidInputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{{{0, 0}, {10, 10}, {10, 0}, {0, 5}}, "bowtie"}}).find("f.svg: bowtie crosses itself"),
            std::string::npos);
  EXPECT_NE(message({{square, "a"}, {{{5, 5}, {15, 5}, {15, 8}, {5, 8}}, "b"}}).find("cross or touch"),
            std::string::npos);
  EXPECT_NE(message({{square, "a"}, {{{20, 0}, {21, 0}, {21, 1}}, "far"}}).find("far lies outside"),
            std::string::npos);
  EXPECT_NE(message({{square, "a"}, {{{1, 1}, {9, 1}, {9, 9}, {1, 9}}, "hole"}, {{{4, 4}, {5, 4}, {5, 5}}, "island"}})
                .find("island lies inside the hole hole"),
            std::string::npos);
  EXPECT_NE(message({{{{0, 0}, {1, 1}, {2, 2}}, "flat"}}).find("flat encloses no area"), std::string::npos);
  EXPECT_NE(message({}).find("no closed path"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// Whole sheets (grid, extract_bow_ties, region, solid)

bool is_reentrant_hexagon(const SheetCell& cell, const SheetOptions& options) {
  CellShape shape = measure_cell(cell, options);
  return shape.corners == 6 && shape.reflex_corners == 2 && shape.area_mm2 > 0 && shape.width_mm > 0;
}

Point2 centroid(const Ring& ring) {
  Point2 sum;
  for (const Point2& p : ring) sum = {sum.x + p.x / ring.size(), sum.y + p.y / ring.size()};
  return sum;
}

// Pairs of cells that share an edge.
std::vector<std::pair<std::size_t, std::size_t>> neighbouring_cells(const std::vector<SheetCell>& cells) {
  std::map<std::pair<std::pair<double, double>, std::pair<double, double>>, std::size_t> owner;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const Ring& ring = cells[c].ring;
    for (std::size_t i = 0; i < ring.size(); ++i) {
      std::pair<double, double> a{ring[i].x, ring[i].y}, b{ring[(i + 1) % ring.size()].x, ring[(i + 1) % ring.size()].y};
      auto twin = owner.find({b, a});
      if (twin != owner.end()) pairs.emplace_back(twin->second, c);
      else owner[{a, b}] = c;
    }
  }
  return pairs;
}

void expect_sheet_solid(const SheetResult& sheet, const SheetOptions& options) {
  ASSERT_EQ(sheet.region.size(), 1u);
  EXPECT_NEAR(expect_valid_solid(sheet.solid), options.thickness_mm * sheet.material_area_mm2, 1e-8 * sheet.material_area_mm2);
  EXPECT_NEAR(sheet.porosity, 1 - sheet.material_area_mm2 / sheet.outline_area_mm2, 1e-12);
}

TEST(Sheet, rectangle_with_uniform_cells_has_the_counts_and_area_its_sizes_give) {
  RectangleCase rc;  // 4 x 3 cells of 10 x 10 mm, border and struts 1 mm
  SheetOptions options;
  options.cell_mm = rc.cell;
  options.aspect = rc.pitch / rc.cell;
  SheetResult sheet = make_sheet(rectangle_outline(rc.width(), rc.height()), options);
  EXPECT_EQ(sheet.bow_ties, std::size_t(rc.stripes * rc.rows));
  EXPECT_EQ(sheet.internal_bow_ties, std::size_t((rc.stripes - 1) * (rc.rows - 1)));
  EXPECT_DOUBLE_EQ(sheet.border_mm, 1);
  EXPECT_TRUE(sheet.repairs.empty());
  // The same area as the pattern of method.md shrunk by half a strut and clipped to the border.
  double expected = rc.width() * rc.height();
  for (const SheetCell& cell : regular_cells(rc.pattern()))
    expected -= clipped_area(mitred_inset(cell.ring, rc.strut / 2),
                             {rc.border, rc.border, rc.width() - rc.border, rc.height() - rc.border});
  EXPECT_NEAR(sheet.material_area_mm2, expected, 1e-9 * expected);
  EXPECT_NEAR(area(sheet.region), expected, 1e-9 * expected);
  // Every complete cell is a re-entrant hexagon with two reflex corners, 10 mm wide, one quad in area.
  for (std::size_t i = 0; i < sheet.cells.size(); ++i) {
    if (sheet.placement[i] != CellPlacement::complete || sheet.cells[i].kind == FaceKind::gap) continue;
    CellShape shape = measure_cell(sheet.cells[i], options);
    EXPECT_EQ(shape.corners, 6u);
    EXPECT_EQ(shape.reflex_corners, 2u);
    EXPECT_NEAR(shape.width_mm, 10, 1e-9);
    EXPECT_NEAR(shape.pitch_mm, 10, 1e-9);
    EXPECT_NEAR(shape.area_mm2, 50, 1e-9);
  }
  EXPECT_NEAR(sheet.min_cell_mm, 10, 1e-9);
  EXPECT_NEAR(sheet.max_cell_mm, 10, 1e-9);
  expect_sheet_solid(sheet, options);
}

TEST(Sheet, default_square_quads_count_cells_from_the_sizes) {
  SheetOptions options;  // 10 mm cells, pitch 5 mm
  SheetResult sheet = make_sheet(rectangle_outline(6 * 10 + 1, 8 * 5 + 1), options);
  EXPECT_EQ(sheet.bow_ties, 6u * 8u);
  EXPECT_EQ(sheet.internal_bow_ties, 5u * 7u);
  expect_sheet_solid(sheet, options);
}

// Sizes of the complete regular cells, and checks that no cell of the pattern is broken.
std::vector<std::pair<Point2, double>> graded_cells(const SheetResult& sheet, const SheetOptions& options) {
  std::vector<std::pair<Point2, double>> sizes;
  for (std::size_t i = 0; i < sheet.cells.size(); ++i) {
    const SheetCell& cell = sheet.cells[i];
    if (sheet.placement[i] == CellPlacement::outside) continue;
    EXPECT_TRUE(is_reentrant_hexagon(cell, options)) << "cell " << i << " is broken or degenerate";
    if (sheet.placement[i] == CellPlacement::complete)
      sizes.emplace_back(centroid(cell.ring), cell_size(measure_cell(cell, options), options));
  }
  // Neighbouring cells differ by a bounded ratio.
  for (auto [a, b] : neighbouring_cells(sheet.cells)) {
    if (sheet.placement[a] == CellPlacement::outside || sheet.placement[b] == CellPlacement::outside) continue;
    double sa = cell_size(measure_cell(sheet.cells[a], options), options);
    double sb = cell_size(measure_cell(sheet.cells[b], options), options);
    EXPECT_LT(std::max(sa / sb, sb / sa), 1.15) << "cells " << a << " and " << b;
  }
  return sizes;
}

// Sizes never shrink along `along` (beyond a small tolerance for cells at the same position).
template <class Along>
void expect_monotone(std::vector<std::pair<Point2, double>> sizes, Along along, double tolerance) {
  std::sort(sizes.begin(), sizes.end(), [&](const auto& a, const auto& b) { return along(a.first) < along(b.first); });
  double largest = 0;
  for (const auto& [at, size] : sizes) {
    EXPECT_GE(size, largest * (1 - tolerance)) << "at (" << at.x << ", " << at.y << ")";
    largest = std::max(largest, size);
  }
}

struct GradedSheet {
  SheetOptions options;
  SheetResult sheet;
  std::vector<std::pair<Point2, double>> sizes;  // complete cells: centroid, size
};

// A graded sheet with square-pitched cells (aspect 1), checked for broken cells, neighbour
// ratios and validity of the solid on the way.
GradedSheet graded_sheet(Grading grade, double cell, double cell_end, double width, double height) {
  GradedSheet graded;
  graded.options.cell_mm = cell;
  graded.options.cell_end_mm = cell_end;
  graded.options.aspect = 1;
  graded.options.grade = grade;
  graded.sheet = make_sheet(rectangle_outline(width, height), graded.options);
  graded.sizes = graded_cells(graded.sheet, graded.options);
  EXPECT_GT(graded.sizes.size(), 30u);
  expect_sheet_solid(graded.sheet, graded.options);
  return graded;
}

TEST(Sheet, x_grading_grows_cells_across_the_stripes) {
  GradedSheet g = graded_sheet(Grading::x, 6, 12, 150, 40);
  expect_monotone(g.sizes, [](const Point2& p) { return p.x; }, 1e-9);
  EXPECT_NEAR(g.sheet.min_cell_mm, 6, 0.6);
  EXPECT_NEAR(g.sheet.max_cell_mm, 12, 1.2);
}

TEST(Sheet, y_grading_shrinks_the_pitch_along_the_stripes) {
  GradedSheet g = graded_sheet(Grading::y, 8, 4, 50, 120);
  expect_monotone(g.sizes, [](const Point2& p) { return -p.y; }, 1e-9);  // smaller upwards
  EXPECT_NEAR(g.sheet.max_cell_mm, 8, 0.8);
  EXPECT_NEAR(g.sheet.min_cell_mm, 4, 0.4);
}

TEST(Sheet, radial_grading_grows_cells_away_from_the_centre) {
  GradedSheet g = graded_sheet(Grading::radial, 5, 10, 100, 100);
  expect_monotone(g.sizes, [](const Point2& p) { return std::hypot(p.x - 50, p.y - 50); }, 0.05);
  EXPECT_GT(g.sheet.max_cell_mm, 1.5 * g.sheet.min_cell_mm);
}

TEST(Sheet, turned_pattern_keeps_its_cells) {
  SheetOptions options;
  options.cell_mm = 8;
  options.angle_deg = 30;
  SheetResult sheet = make_sheet(rectangle_outline(60, 40), options);
  EXPECT_GT(sheet.bow_ties, 10u);
  EXPECT_NEAR(sheet.min_cell_mm, 8, 1e-9);
  EXPECT_NEAR(sheet.max_cell_mm, 8, 1e-9);
  // Walls run at 30 degrees from the y axis.
  std::size_t walls = 0;
  for (std::size_t i = 0; i < sheet.cells.size(); ++i) {
    if (sheet.placement[i] != CellPlacement::complete || sheet.cells[i].kind != FaceKind::bow_tie) continue;
    const Ring& r = sheet.cells[i].ring;
    for (std::size_t k = 0; k < 6; ++k) {
      const Point2 &a = r[k], &b = r[(k + 1) % 6];
      double length = std::hypot(b.x - a.x, b.y - a.y);
      if (std::abs(length - 0.75 * 4) < 1e-9) {  // a wall: 3/4 of the 4 mm pitch
        ++walls;
        EXPECT_NEAR(std::abs((b.x - a.x) / length), std::sin(30 * std::numbers::pi / 180), 1e-9);
      }
    }
  }
  EXPECT_EQ(walls, 2 * sheet.bow_ties);
  expect_sheet_solid(sheet, options);
}

TEST(Sheet, refuses_inconsistent_grading_options) {
  PolygonWithHoles outline = rectangle_outline(50, 50);
  SheetOptions no_end;
  no_end.grade = Grading::x;
  EXPECT_THROW(make_sheet(outline, no_end), InvalidInputError);
  SheetOptions no_grade;
  no_grade.cell_end_mm = 5;
  EXPECT_THROW(make_sheet(outline, no_grade), InvalidInputError);
  SheetOptions flat;
  flat.thickness_mm = 0;
  EXPECT_THROW(make_sheet(outline, flat), InvalidInputError);
  SheetOptions attraction;
  attraction.shared_attraction = 0.6;
  EXPECT_THROW(make_sheet(outline, attraction), InvalidInputError);
}

}  // namespace
}  // namespace auxmesh
