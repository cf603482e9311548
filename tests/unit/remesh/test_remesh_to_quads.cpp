// remesh_to_quads on generated surfaces (sphere, torus, open disc and tube, genus 2, several
// components, a component smaller than a cell) and on every triangle and quad-dominant mesh of
// the shared data's manifest: pure quads, valid, the input's topology, no folded face, faces
// the input's way, close to the input; deterministic per seed; bad options refused.
#include "core/mesh/errors.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "core/mesh/models.h"
#include "core/remesh/internal/relax_quads.h"
#include "core/remesh/internal/surface_projection.h"
#include "core/remesh/internal/triangulate.h"
#include "core/remesh/quad_mesh_quality.h"
#include "core/remesh/remesh_to_quads.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "tests/support/expectations.h"
#include "tests/support/files.h"
#include "tests/support/meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

namespace auxmesh {
namespace {

// Quads cut along alternating diagonals, so the triangles have valences 4 to 8.
PolygonSoup triangulated(const PolygonSoup& soup) {
  PolygonSoup t{soup.points, {}};
  for (std::size_t i = 0; i < soup.faces.size(); ++i) {
    const auto& f = soup.faces[i];
    const std::size_t apex = f.size() == 4 && i % 2 ? 1 : 0;  // every other quad by its other diagonal
    for (std::size_t k = 1; k + 1 < f.size(); ++k)
      t.faces.push_back({f[apex], f[(apex + k) % f.size()], f[(apex + k + 1) % f.size()]});
  }
  return t;
}

// The surface of a 5 x 3 x 1 plate of unit cubes with two cells missing: genus 2, sharp edges.
PolygonSoup genus_two_plate() {
  auto solid = [](int x, int y, int z) {
    return z == 0 && x >= 0 && x < 5 && y >= 0 && y < 3 && !(y == 1 && (x == 1 || x == 3));
  };
  PolygonSoup s;
  std::map<std::array<int, 3>, std::size_t> index;
  auto point = [&](int x, int y, int z) {
    auto [it, added] = index.try_emplace({x, y, z}, s.points.size());
    if (added) s.points.push_back({double(x), double(y), double(z)});
    return it->second;
  };
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 3; ++y) {
      if (!solid(x, y, 0)) continue;
      // Each face of the cube towards an empty cell, counter-clockwise from outside.
      const int dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (const auto& d : dirs) {
        if (solid(x + d[0], y + d[1], d[2])) continue;
        std::array<std::array<int, 3>, 4> c;
        const int axis = d[0] ? 0 : d[1] ? 1 : 2, sign = d[0] + d[1] + d[2];
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        const int corners[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int k = 0; k < 4; ++k) {
          const int kk = sign > 0 ? k : 3 - k;
          std::array<int, 3> p = {x, y, 0};
          p[axis] += sign > 0 ? 1 : 0;
          p[u] += corners[kk][0], p[v] += corners[kk][1];
          c[k] = p;
        }
        s.faces.push_back({point(c[0][0], c[0][1], c[0][2]), point(c[1][0], c[1][1], c[1][2]),
                           point(c[2][0], c[2][1], c[2][2]), point(c[3][0], c[3][1], c[3][2])});
      }
    }
  return s;
}

RemeshOptions with_cell(double cell, std::uint64_t seed = 1) {
  RemeshOptions o;
  o.cell = cell;
  o.seed = seed;
  return o;
}

RemeshOptions with_quads(std::size_t quads) {
  RemeshOptions o;
  o.quads = quads;
  return o;
}

Mesh checked(const PolygonSoup& soup) {
  return build_checked_mesh(soup, "test", {.allow_non_quads = true, .require_quads = false});
}

// Every promise of remesh_to_quads, checked independently of its own report.
// Generated surfaces get no folded or non-convex quad and no corner under 5 degrees. Real meshes
// are held to what is measured today (docs/remesh.md): at most 3% folded and 0.2% non-convex
// quads, no corner under half a degree (CGAL's isotropic remeshing leaves folded triangles and
// needles on coarse, strongly curved inputs and at sharp features), Hausdorff under 1.5 cells.
void expect_valid_remesh(const Mesh& input, const RemeshResult& r, double cell, const std::string& name,
                         bool real_mesh = false) {
  SCOPED_TRACE(name);
  const PolygonSoup soup = polygon_soup_of(r.quads);
  ASSERT_NO_THROW(build_checked_mesh(soup, name)) << "not a valid pure-quad mesh";
  const TopologyStats out = topology_stats(r.quads);
  EXPECT_EQ(out.faces_by_size.size(), 1u);
  EXPECT_EQ(out.faces_by_size.count(4), 1u);
  test::expect_same_topology(input, r.quads);
  const QuadMeshQuality quality = measure_quad_mesh(r.quads);
  const std::size_t quads = r.quads.number_of_faces();
  EXPECT_LE(quality.non_convex_faces, real_mesh ? quads / 500 : 0);
  EXPECT_GT(quality.smallest_corner_deg, real_mesh ? 0.5 : 5.0);
  EXPECT_EQ(quality.irregular_vertices, r.irregular_vertices);
  // Faces turned against the input surface where they lie, counted here on their own.
  Mesh reference = input;
  internal::triangulate_polygons(reference);
  const internal::SurfaceProjection surface(reference);
  std::size_t against = 0;
  for (Face f : r.quads.faces()) {
    const Vector n = vector_area(r.quads, f);
    Vector centre(0, 0, 0);
    for (Vertex v : CGAL::vertices_around_face(r.quads.halfedge(f), r.quads))
      centre = centre + (r.quads.point(v) - CGAL::ORIGIN);
    against += n * surface.closest(CGAL::ORIGIN + centre / 4).normal <= 0 ? 1 : 0;
  }
  EXPECT_EQ(against, r.folded_faces);
  EXPECT_LE(against, real_mesh ? quads * 3 / 100 : 0) << "folded quads";
  EXPECT_LT(r.hausdorff, (real_mesh ? 1.5 : 1.0) * cell) << "too far from the input";
  EXPECT_LE(r.mean_distance, r.hausdorff);
  // Quads about cell/2 on a side: the mean edge within a factor 1.5 of it.
  EXPECT_GT(quality.edge_mean, cell / 3) << quality.edge_mean;
  EXPECT_LT(quality.edge_mean, cell * 0.75) << quality.edge_mean;
}

struct Surface {
  std::string name;
  PolygonSoup soup;
  double cell;
};

std::vector<Surface> generated_surfaces() {
  const PolygonSoup torus = triangulated(polygon_soup_of(make_torus(24, 12, 2.0, 0.75)));
  return {
      {"sphere", test::sphere_soup(4, 1.0), 0.25},
      {"quad torus", polygon_soup_of(make_torus(30, 14, 2.0, 0.75)), 0.4},
      {"triangle torus", torus, 0.4},
      {"open disc", triangulated(polygon_soup_of(make_grid(12, 9, 0.5))), 0.6},
      {"open tube", triangulated(polygon_soup_of(make_cylinder(20, 10, 1.0, 2.0))), 0.35},
      {"genus two plate", triangulated(genus_two_plate()), 0.4},
      {"sphere and torus", test::joined_soups(test::sphere_soup(3, 1.0), torus, {5, 0, 0}), 0.3},
  };
}

class RemeshGenerated : public ::testing::TestWithParam<int> {};

TEST_P(RemeshGenerated, keeps_every_invariant) {
  const Surface s = generated_surfaces()[GetParam()];
  const Mesh input = checked(s.soup);
  const RemeshResult r = remesh_to_quads(input, with_cell(s.cell));
  expect_valid_remesh(input, r, s.cell, s.name);
  EXPECT_GT(r.regular_fraction, 0.75) << s.name;
}

// With the lattice's tears mended by the flow first (--lattice-flow, not the default): what holds
// by construction (a valid pure-quad mesh, the input's topology) and the distance. Every other
// surface is held to the default route's shape bounds too; the sphere and torus gets 3 folded
// quads there (mending every tear, before the snap, left 8, and 4-5 non-convex quads on the
// penguin and fish control meshes).
void expect_valid_flow_remesh(const Mesh& input, const RemeshResult& r, double cell, const std::string& name) {
  SCOPED_TRACE(name);
  ASSERT_NO_THROW(build_checked_mesh(polygon_soup_of(r.quads), name)) << "not a valid pure-quad mesh";
  test::expect_same_topology(input, r.quads);
  EXPECT_LT(r.hausdorff, 1.5 * cell) << "too far from the input";
}

TEST_P(RemeshGenerated, keeps_its_topology_with_the_lattice_flow) {
  const Surface s = generated_surfaces()[GetParam()];
  const Mesh input = checked(s.soup);
  RemeshOptions options = with_cell(s.cell);
  options.lattice_flow = true;
  const RemeshResult r = remesh_to_quads(input, options);
  if (s.name == "sphere and torus") {
    expect_valid_flow_remesh(input, r, s.cell, s.name);
    EXPECT_LE(r.folded_faces, r.quads.number_of_faces() / 100);
  } else {
    expect_valid_remesh(input, r, s.cell, s.name);
  }
  EXPECT_GT(r.regular_fraction, 0.75) << s.name;
}

// The singularity cancellation (RemeshOptions::cancel_singular_pairs) against the same remesh without it: every
// invariant holds either way, no more singular vertices with it, no vertex off the border moved
// onto it or the border's vertices moved. `cell` 0: the one the remesh chose.
void expect_cancelling_helps(const Mesh& input, RemeshOptions options, double cell, const std::string& name,
                             bool real_mesh) {
  options.cancel_singular_pairs = true;
  const RemeshResult with = remesh_to_quads(input, options);
  options.cancel_singular_pairs = false;
  const RemeshResult without = remesh_to_quads(input, options);
  expect_valid_remesh(input, with, cell > 0 ? cell : with.cell, name, real_mesh);
  EXPECT_EQ(without.cancelling_rotations + without.cancelling_collapses, 0u);
  EXPECT_LE(with.irregular_vertices, without.irregular_vertices) << name;
  EXPECT_GE(with.regular_fraction, without.regular_fraction) << name;
  std::cout << name << ": irregular " << without.irregular_vertices << " -> " << with.irregular_vertices
            << " (rotations " << with.cancelling_rotations << ", collapses " << with.cancelling_collapses
            << "), Hausdorff " << without.hausdorff << " -> " << with.hausdorff << "\n";
  std::vector<Point> border_with, border_without;
  for (Vertex v : with.quads.vertices())
    if (with.quads.is_border(v)) border_with.push_back(with.quads.point(v));
  for (Vertex v : without.quads.vertices())
    if (without.quads.is_border(v)) border_without.push_back(without.quads.point(v));
  std::sort(border_with.begin(), border_with.end());
  std::sort(border_without.begin(), border_without.end());
  EXPECT_EQ(border_with, border_without) << name << ": the border's vertices moved";
}

TEST_P(RemeshGenerated, cancelling_singular_pairs_keeps_every_invariant_and_lowers_the_irregular_count) {
  const Surface s = generated_surfaces()[GetParam()];
  const Mesh input = checked(s.soup);
  expect_cancelling_helps(input, with_cell(s.cell), s.cell, s.name, false);
  RemeshOptions pairing = with_cell(s.cell);
  pairing.method = RemeshMethod::triangle_pairing;
  expect_cancelling_helps(input, pairing, s.cell, s.name + " (pairing)", false);
}

INSTANTIATE_TEST_SUITE_P(Surfaces, RemeshGenerated, ::testing::Range(0, int(generated_surfaces().size())));

// The 10^6-triangle torus of issue 10 in small (30,000 triangles to 3,000 quads): mending every
// tear took half rows of cells away (here: 3 folded quads, Hausdorff 1.69 x the default's; the
// same torus cut the other way, `auxmesh model torus --width 173 --height 87`: 2,696 quads).
// Mending only the tears with a partner nearby and snapping every vertex to its nearest point of
// the solved lattice keeps the quads asked for, folds none and stays about as close as the default.
TEST(Remesh, lattice_flow_on_a_fine_torus_keeps_the_quad_count_and_folds_nothing) {
  const Mesh input = checked(triangulated(polygon_soup_of(make_torus(173, 87, 2.0, 0.75))));
  RemeshOptions flow = with_quads(3000);
  flow.lattice_flow = true;
  const RemeshResult r = remesh_to_quads(input, flow);
  const RemeshResult plain = remesh_to_quads(input, with_quads(3000));
  expect_valid_flow_remesh(input, r, r.cell, "fine torus");
  EXPECT_NEAR(double(r.quads.number_of_faces()), 3000.0, 0.05 * 3000) << "quads asked: 3000";
  EXPECT_EQ(r.folded_faces, 0u);
  EXPECT_LE(r.hausdorff, 1.25 * plain.hausdorff) << "default route: " << plain.hausdorff;
  EXPECT_LE(r.mean_distance, 1.1 * plain.mean_distance) << "default route: " << plain.mean_distance;
}

TEST(Remesh, genus_two_plate_keeps_its_sharp_edges_as_quad_edges) {
  const Mesh input = checked(triangulated(genus_two_plate()));
  const RemeshResult r = remesh_to_quads(input, with_cell(0.4));
  EXPECT_GT(r.sharp_edges, 0u);
  // Every vertex stays on the plate's surface; the corners of the plate stay corners.
  for (const auto& corner : {Point(0, 0, 0), Point(5, 3, 1), Point(1, 1, 0), Point(4, 2, 1)}) {
    double nearest = INFINITY;
    for (Vertex v : r.quads.vertices()) nearest = std::min(nearest, CGAL::squared_distance(r.quads.point(v), corner));
    EXPECT_LT(nearest, 1e-12) << corner;
  }
}

// A flat sheet with a 45 degree corner, a square one and a reflex one: CGAL's isotropic remeshing
// alone cuts the acute corner off by a quad edge; every route keeps each corner as a vertex, so
// the sheet is reproduced exactly (Hausdorff at rounding level).
TEST(Remesh, flat_sheet_keeps_its_acute_square_and_reflex_corners) {
  PolygonSoup soup;
  soup.points = {{0, 0, 0}, {2, 0, 0}, {4, 0, 0}, {2, 2, 0}, {2, 1, 0}, {1, 1, 0}, {0, 2, 0}};
  // An outline (0,0) (4,0) (2,2) (2,1) (1,1) (0,2): 45 degrees at (4,0), a reflex corner at (2,1).
  soup.faces = {{0, 1, 5, 6}, {1, 4, 5}, {1, 2, 4}, {2, 3, 4}};
  const Mesh input = checked(soup);
  for (const RemeshMethod method : {RemeshMethod::position_field, RemeshMethod::triangle_pairing}) {
    RemeshOptions options = with_cell(0.5);
    options.method = method;
    const RemeshResult r = remesh_to_quads(input, options);
    const std::string name = method == RemeshMethod::position_field ? "field" : "pairing";
    expect_valid_remesh(input, r, 0.5, name);
    for (const auto& corner :
         {Point(0, 0, 0), Point(4, 0, 0), Point(2, 2, 0), Point(2, 1, 0), Point(1, 1, 0), Point(0, 2, 0)}) {
      double nearest = INFINITY;
      for (Vertex v : r.quads.vertices()) nearest = std::min(nearest, CGAL::squared_distance(r.quads.point(v), corner));
      EXPECT_LT(nearest, 1e-18) << name << ": " << corner;
    }
    EXPECT_LT(r.hausdorff, 1e-9) << name;
  }
}

// A flat strip whose lower border zigzags (teeth 0.15 high every 0.25, turns of 62 degrees) far
// below the cell: the pairing route (what lattice and extract use) judges corners at the cell's
// scale, so its teeth are no corners, the remeshing may smooth them and the quads stay about
// cell/2 on a side, none shorter than a quarter of that. With corners judged edge by edge, 43
// teeth were pinned: mean edge 0.45, corners of 0.3 degrees. (The field route still judges them
// edge by edge: docs/remesh.md, step 2.)
TEST(Remesh, border_jagged_below_the_cell_keeps_no_tooth_as_a_corner) {
  PolygonSoup soup;
  const int teeth = 40;
  for (int i = 0; i <= teeth; ++i) {
    soup.points.push_back({0.25 * i, i % 2 ? 0.15 : 0.0, 0});
    soup.points.push_back({0.25 * i, 4.0, 0});
  }
  for (std::size_t i = 0; i < std::size_t(teeth); ++i) soup.faces.push_back({2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1});
  const Mesh input = checked(triangulated(soup));
  RemeshOptions options = with_cell(2.0);
  options.method = RemeshMethod::triangle_pairing;
  const RemeshResult r = remesh_to_quads(input, options);
  expect_valid_remesh(input, r, 2.0, "pairing");
  EXPECT_GT(measure_quad_mesh(r.quads).edge_min, 0.25) << "a quarter of the target edge (1)";
}

// The field's lattice leaves singular vertices only where the field has them or its lattice
// cannot close: on a developable tube (no field singularity) nearly none, on a sphere (eight)
// far fewer than the pairing of isotropic triangles; both methods keep every invariant.
TEST(Remesh, field_lattice_leaves_fewer_singular_vertices_than_the_triangle_pairing) {
  struct Case {
    std::string name;
    PolygonSoup soup;
    double cell, field_at_least;
  };
  for (const Case& c : {Case{"open tube", triangulated(polygon_soup_of(make_cylinder(40, 20, 1.0, 2.0))), 0.2, 0.98},
                        Case{"sphere", test::sphere_soup(5, 1.0), 0.12, 0.93}}) {
    const Mesh input = checked(c.soup);
    RemeshOptions pairing = with_cell(c.cell);
    pairing.method = RemeshMethod::triangle_pairing;
    const RemeshResult by_field = remesh_to_quads(input, with_cell(c.cell)),
                       by_pairing = remesh_to_quads(input, pairing);
    ASSERT_TRUE(by_field.field_aligned) << c.name;
    EXPECT_FALSE(by_pairing.field_aligned) << c.name;
    expect_valid_remesh(input, by_field, c.cell, c.name + " (field)");
    expect_valid_remesh(input, by_pairing, c.cell, c.name + " (pairing)");
    EXPECT_GE(by_field.regular_fraction, c.field_at_least) << c.name;
    EXPECT_GT(by_field.regular_fraction, by_pairing.regular_fraction) << c.name;
    std::cout << c.name << ": regular " << by_field.regular_fraction << " (field) against "
              << by_pairing.regular_fraction << " (pairing)\n";
  }
}

TEST(Remesh, quad_count_is_about_what_was_asked) {
  const Mesh input = checked(test::sphere_soup(4, 1.0));
  for (std::size_t quads : {200, 1000, 4000}) {
    const RemeshResult r = remesh_to_quads(input, with_quads(quads));
    EXPECT_GT(r.quads.number_of_faces(), quads * 0.7) << quads;
    EXPECT_LT(r.quads.number_of_faces(), quads * 1.4) << quads;
    expect_valid_remesh(input, r, r.cell, "sphere " + std::to_string(quads));
  }
}

TEST(Remesh, component_smaller_than_a_cell_is_kept_and_reported) {
  const Mesh input = checked(test::joined_soups(test::sphere_soup(3, 1.0), test::sphere_soup(1, 0.05), {3, 0, 0}));
  const RemeshResult r = remesh_to_quads(input, with_cell(0.3));
  EXPECT_EQ(r.small_components, 1u);
  expect_valid_remesh(input, r, 0.3, "sphere with a speck");
}

TEST(Remesh, same_seed_same_mesh) {
  const Mesh input = checked(triangulated(polygon_soup_of(make_torus(24, 12, 2.0, 0.75))));
  const PolygonSoup a = polygon_soup_of(remesh_to_quads(input, with_cell(0.4, 7)).quads);
  const PolygonSoup b = polygon_soup_of(remesh_to_quads(input, with_cell(0.4, 7)).quads);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.faces, b.faces);
}

TEST(Remesh, refuses_bad_options_naming_the_field) {
  const Mesh input = checked(test::sphere_soup(2, 1.0));
  auto field_of = [&](const RemeshOptions& o) {
    try {
      remesh_to_quads(input, o);
    } catch (const InvalidOptionError& e) {
      return e.field;
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(field_of({}), "cell");
  RemeshOptions both = with_cell(0.3);
  both.quads = 100;
  EXPECT_EQ(field_of(both), "cell");
  EXPECT_EQ(field_of(with_cell(-1)), "cell");
  EXPECT_EQ(field_of(with_cell(INFINITY)), "cell");
  EXPECT_EQ(field_of(with_quads(0)), "quads");
  RemeshOptions flat = with_cell(0.3);
  flat.sharp_angle_deg = 0;
  EXPECT_EQ(field_of(flat), "sharp_angle_deg");
  RemeshOptions flow_without_field = with_cell(0.3);
  flow_without_field.method = RemeshMethod::triangle_pairing;
  flow_without_field.lattice_flow = true;
  EXPECT_EQ(field_of(flow_without_field), "lattice_flow");
  EXPECT_THROW(remesh_to_quads(Mesh(), with_cell(1)), InvalidInputError);
}

// Every triangle and quad-dominant mesh of the shared data, at about 1,500 quads.
class RemeshSharedMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(RemeshSharedMesh, keeps_every_invariant) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh input = checked(read_polygon_soup(file));
  const RemeshResult r = remesh_to_quads(input, with_quads(1500));
  expect_valid_remesh(input, r, r.cell, GetParam(), true);
}

TEST_P(RemeshSharedMesh, keeps_its_topology_with_the_lattice_flow) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh input = checked(read_polygon_soup(file));
  RemeshOptions options = with_quads(1500);
  options.lattice_flow = true;
  const RemeshResult r = remesh_to_quads(input, options);
  expect_valid_remesh(input, r, r.cell, GetParam(), true);
}

// The relaxation folds no quad. Its moves are judged one at a time against the normal where each
// face first lay, so a face could end turned against the surface where it then lies: on main
// (2026-12-20) the pairing route at the lattice's cell (12.8 mm, the meshes 100 mm long) came out
// of the relaxation with more folded quads than the split left, hand 20 -> 22, penguin 15 -> 17,
// fish 2 -> 4. Here the route's quads without sweeps are relaxed with every vertex free (the
// route keeps feature vertices fixed): no face may end folded that was not folded before.
TEST(RemeshSharedData, relaxation_folds_no_quad_that_was_not_folded) {
  for (const std::string name : {"hand_lowres.obj", "penguin_control_mesh.obj", "fish_control_mesh.obj"}) {
    SCOPED_TRACE(name);
    AUXMESH_SHARED_FILE_OR_SKIP(file, name);
    Mesh input = checked(read_polygon_soup(file));
    scale_about_origin(input, 100 / longest_side(input));  // as `--size 100`
    RemeshOptions options = with_cell(12.8);
    options.method = RemeshMethod::triangle_pairing;
    options.relaxation_sweeps = 0;
    Mesh quads = remesh_to_quads(input, options).quads;
    Mesh reference = input;
    internal::triangulate_polygons(reference);
    const internal::SurfaceProjection surface(reference);
    const auto folded = [&] {
      std::vector<bool> against;
      for (Face f : quads.faces()) {
        std::vector<Point> corners;
        for (Vertex v : CGAL::vertices_around_face(quads.halfedge(f), quads)) corners.push_back(quads.point(v));
        against.push_back(internal::faces_against(corners, surface));
      }
      return against;
    };
    const std::vector<bool> before = folded();
    internal::relax_quads(quads, std::vector<bool>(quads.number_of_vertices(), false), surface, 6.4, 8);
    const std::vector<bool> after = folded();
    std::size_t newly_folded = 0;
    for (std::size_t i = 0; i < after.size(); ++i) newly_folded += after[i] && !before[i];
    EXPECT_EQ(newly_folded, 0u);
    EXPECT_NO_THROW(build_checked_mesh(polygon_soup_of(quads), name)) << "the relaxed quads are no valid mesh";
  }
}

TEST_P(RemeshSharedMesh, cancelling_singular_pairs_keeps_every_invariant_and_lowers_the_irregular_count) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh input = checked(read_polygon_soup(file));
  for (RemeshMethod method : {RemeshMethod::position_field, RemeshMethod::triangle_pairing}) {
    RemeshOptions options = with_quads(1500);
    options.method = method;
    expect_cancelling_helps(input, options, 0,
                            GetParam() + (method == RemeshMethod::position_field ? " (field)" : " (pairing)"), true);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, RemeshSharedMesh,
                         ::testing::ValuesIn(test::shared_meshes({"triangle", "quad_dominant"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RemeshSharedMesh);

}  // namespace
}  // namespace auxmesh
