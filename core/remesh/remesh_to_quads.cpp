#include "core/remesh/remesh_to_quads.h"

#include "core/mesh/errors.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "core/remesh/internal/cancel_singular_pairs.h"
#include "core/remesh/internal/collapse_to_lattice.h"
#include "core/remesh/internal/consistent_lattice_steps.h"
#include "core/remesh/internal/cross_field.h"
#include "core/remesh/internal/feature_corners.h"
#include "core/remesh/internal/flip_folded_triangles.h"
#include "core/remesh/internal/merge_lone_triangles.h"
#include "core/remesh/internal/pair_triangles.h"
#include "core/remesh/internal/position_field.h"
#include "core/remesh/internal/relax_quads.h"
#include "core/remesh/internal/rotate_quad_edges.h"
#include "core/remesh/internal/split_to_quads.h"
#include "core/remesh/internal/surface_projection.h"
#include "core/remesh/internal/triangulate.h"
#include "core/remesh/quad_mesh_quality.h"
#include "core/remesh/surface_distance.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

namespace auxmesh {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

void check_options(const RemeshOptions& o) {
  if (o.cell.has_value() == o.quads.has_value())
    throw InvalidOptionError("cell", "give either `cell` (the bow tie width) or `quads` (about how many), not " +
                                         std::string(o.cell ? "both" : "neither"));
  if (o.cell && !(*o.cell > 0 && std::isfinite(*o.cell)))
    throw InvalidOptionError("cell", "`cell` must be a positive length");
  if (o.quads && *o.quads == 0) throw InvalidOptionError("quads", "`quads` must be at least 1");
  if (!(o.sharp_angle_deg > 0 && o.sharp_angle_deg <= 180))
    throw InvalidOptionError("sharp_angle_deg", "`sharp_angle_deg` must lie in (0, 180]");
  if (o.relaxation_sweeps < 0) throw InvalidOptionError("relaxation_sweeps", "`relaxation_sweeps` must be >= 0");
  if (o.lattice_flow && o.method != RemeshMethod::position_field)
    throw InvalidOptionError("lattice_flow", "`lattice_flow` is a step of the field route (--method field)");
}

// Components of the input with less area than a cell's square: they are kept (the topology
// must be), but can hold few quads and no open bow tie.
std::size_t count_small_components(Mesh& triangles, double cell) {
  auto component = triangles.add_property_map<Face, std::size_t>("f:remesh_component", 0).first;
  const std::size_t count = PMP::connected_components(triangles, component);
  std::vector<double> area(count, 0.0);
  for (Face f : triangles.faces()) area[component[f]] += face_area(triangles, f);
  triangles.remove_property_map(component);
  return std::count_if(area.begin(), area.end(), [&](double a) { return a < cell * cell; });
}

// The vertices a feature polyline leaving source(h) along h passes until it has run `window` or
// stops (at an end, a meeting, or back where it started), and whether it ran `window`.
template <class ConstrainedMap>
std::pair<std::vector<Vertex>, bool> run_along_feature(const Mesh& m, const ConstrainedMap& constrained, Halfedge h,
                                                       double window) {
  const Vertex start = m.source(h);
  std::vector<Vertex> passed;
  double run = 0;
  for (;;) {
    run += std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
    const Vertex w = m.target(h);
    passed.push_back(w);
    if (run >= window) return {passed, true};
    if (w == start) return {passed, false};
    Halfedge next;
    int onward = 0;
    for (Halfedge out : CGAL::halfedges_around_source(w, m))
      if (constrained[m.edge(out)]) {
        ++onward;
        if (m.target(out) != m.source(h)) next = out;
      }
    if (onward != 2 || next == Halfedge()) return {passed, false};
    h = next;
  }
}

// Marks the corners of the feature polylines (boundary and sharp edges) that the remeshing must
// keep, judged at the scale of the new edges (`window`): where a polyline run at least a window
// long each way turns by more than 45 degrees between its two edges and between the points a
// window away (a square's corner or sharper), and turns most among its vertices within a window;
// and where three such runs meet. Judged edge by edge, a scan's jagged border and short creases
// pinned vertices an input edge apart, which left quads far smaller than the cell around them
// (docs/remesh.md). With no window, edge by edge as before (a feature's ends and meetings, turns
// over 45 degrees between a vertex's two feature edges): the field route keeps that, its fine
// triangles are collapsed onto the lattice later, and judged a cell away the skull's Hausdorff
// distance at 3,000 quads went from 0.378 to 0.876.
template <class ConstrainedMap, class CornerMap>
void mark_feature_corners(const Mesh& m, const ConstrainedMap& constrained, std::optional<double> window,
                          CornerMap& corner) {
  const double sharp = std::cos(45 * std::numbers::pi / 180);
  const auto turn_cosine_between = [](const Point& before, const Point& p, const Point& after) {
    const Vector in = p - before, onward = after - p;
    return in * onward / std::sqrt(in.squared_length() * onward.squared_length());
  };
  if (!window) {
    for (Vertex v : m.vertices()) {
      std::vector<Vertex> along;
      for (Halfedge h : CGAL::halfedges_around_source(v, m))
        if (constrained[m.edge(h)]) along.push_back(m.target(h));
      if (!along.empty())
        corner[v] =
            along.size() != 2 || internal::feature_turns_sharply(m.point(along[0]), m.point(v), m.point(along[1]), 45);
    }
    return;
  }
  // Cosine of the turn at each vertex through which the polyline runs a window each way.
  std::vector<double> turn_cosine(m.number_of_vertices(), 1.0);
  std::vector<std::vector<Vertex>> nearby(m.number_of_vertices());
  for (Vertex v : m.vertices()) {
    std::vector<Halfedge> out;
    for (Halfedge h : CGAL::halfedges_around_source(v, m))
      if (constrained[m.edge(h)]) out.push_back(h);
    if (out.size() == 2) {
      auto [before, reached_before] = run_along_feature(m, constrained, out[0], *window);
      auto [after, reached_after] = run_along_feature(m, constrained, out[1], *window);
      // A corner turns at the vertex itself too: a smooth curve (a vase's rim) turns by 45 degrees
      // a cell away where its radius is under 1.3 cells, and the turn's maximum there is arbitrary.
      const bool turns_here =
          internal::feature_turns_sharply(m.point(m.target(out[0])), m.point(v), m.point(m.target(out[1])), 45);
      if (!reached_before || !reached_after || !turns_here) continue;
      turn_cosine[v.idx()] = turn_cosine_between(m.point(before.back()), m.point(v), m.point(after.back()));
      nearby[v.idx()] = std::move(before);
      nearby[v.idx()].insert(nearby[v.idx()].end(), after.begin(), after.end());
    } else if (out.size() >= 3) {
      std::size_t long_runs = 0;
      for (Halfedge h : out) long_runs += run_along_feature(m, constrained, h, *window).second;
      corner[v] = long_runs >= 3;
    }
  }
  for (Vertex v : m.vertices()) {
    if (!(turn_cosine[v.idx()] < sharp)) continue;
    corner[v] = std::none_of(nearby[v.idx()].begin(), nearby[v.idx()].end(),
                             [&](Vertex w) { return turn_cosine[w.idx()] < turn_cosine[v.idx()]; });
  }
}

struct FeatureTriangles {
  Mesh mesh;
  std::vector<bool> feature_edge;   // per edge index: boundary or sharp
  std::vector<bool> feature_point;  // per vertex index: on a feature edge
  std::size_t sharp_edges = 0;      // of the input
};

// Isotropic triangles of side `length`, boundary and sharp edges kept as polylines (their
// vertices are not relaxed along them: CGAL 5.5 then leaves needles where polylines meet). With
// `quads_wanted` (each triangle will make two quads): CGAL's edges come out shorter than the
// target on average, so one more pass at the corrected length (from the first pass's triangles,
// whose constrained edges stay marked) lands within ~10%; `length` is then the corrected one.
FeatureTriangles isotropic_triangles(const Mesh& reference, double& length, double sharp_angle_deg,
                                     bool corners_at_cell_scale, std::optional<std::size_t> quads_wanted = {}) {
  FeatureTriangles out;
  Mesh& triangles = out.mesh;
  triangles = reference;
  auto constrained = triangles.add_property_map<Edge, bool>("e:remesh_feature", false).first;
  PMP::detect_sharp_edges(triangles, sharp_angle_deg, constrained);
  for (Edge e : triangles.edges()) {
    if (constrained[e]) ++out.sharp_edges;
    if (triangles.is_border(e)) constrained[e] = true;
  }
  // The polylines' corners stay: CGAL collapses constrained edges, and so cut acute corners off.
  auto corner = triangles.add_property_map<Vertex, bool>("v:remesh_corner", false).first;
  mark_feature_corners(triangles, constrained, corners_at_cell_scale ? std::optional<double>(length) : std::nullopt,
                       corner);
  const auto remesh = [&] {
    PMP::isotropic_remeshing(faces(triangles), length, triangles,
                             CGAL::parameters::number_of_iterations(4)
                                 .edge_is_constrained_map(constrained)
                                 .vertex_is_constrained_map(corner)
                                 .number_of_relaxation_steps(2));
  };
  remesh();
  if (quads_wanted) {
    const double predicted = 2.0 * double(triangles.number_of_faces()), wanted = double(*quads_wanted);
    if (std::abs(predicted - wanted) > 0.1 * wanted) {
      length *= std::sqrt(predicted / wanted);
      remesh();
    }
  }
  triangles.collect_garbage();
  out.feature_edge.assign(triangles.number_of_edges(), false);
  out.feature_point.assign(triangles.number_of_vertices(), false);
  for (Edge e : triangles.edges()) {
    if (!constrained[e] && !triangles.is_border(e)) continue;
    out.feature_edge[e.idx()] = true;
    out.feature_point[triangles.vertex(e, 0).idx()] = out.feature_point[triangles.vertex(e, 1).idx()] = true;
  }
  triangles.remove_property_map(constrained);
  triangles.remove_property_map(corner);
  return out;
}

// Each step's mesh is checked as an input would be; a refusal here is a bug of the construction.
Mesh checked(const PolygonSoup& soup, const MeshCheckOptions& options) {
  try {
    return build_checked_mesh(soup, "remeshed mesh", options);
  } catch (const InvalidInputError& e) {
    throw TopologyError(std::string("remesh: ") + e.what() + " (a bug: the construction keeps a valid mesh)");
  }
}

}  // namespace

RemeshResult remesh_to_quads(const Mesh& surface, const RemeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  check_options(options);
  if (surface.number_of_faces() == 0) throw InvalidInputError("the mesh has no faces to remesh");
  RemeshResult result;
  result.input_topology = topology_stats(surface);

  Mesh reference = surface;  // the surface new points are projected onto
  reference.collect_garbage();
  internal::triangulate_polygons(reference);
  const double area = surface_area(reference);
  if (!(area > 0)) throw InvalidInputError("the mesh has no area to remesh");
  // A pair of equilateral triangles of side L split in four gives quads of side L/2 and area
  // (sqrt(3)/8) L^2: so L is the cell (the bow tie is two quads wide).
  double edge = options.cell ? *options.cell : std::sqrt(8 * area / (std::sqrt(3.0) * double(*options.quads)));

  const internal::SurfaceProjection projection(reference);
  FeatureTriangles triangles;
  std::vector<bool> diagonal;  // of the lattice's squares, when it is used
  bool on_lattice = false;
  if (options.method == RemeshMethod::position_field) {
    // Quads of the lattice are split in four: its spacing is the cell, 2 quad edges.
    const double spacing = options.cell ? *options.cell : std::sqrt(4 * area / double(*options.quads));
    double fine_edge = spacing / 2;
    FeatureTriangles fine = isotropic_triangles(reference, fine_edge, options.sharp_angle_deg, false);
    const internal::CrossField fine_field = internal::smooth_cross_field(fine.mesh, fine.feature_edge);
    const internal::PositionField positions = internal::smooth_position_field(
        fine.mesh, fine_field, fine.feature_point,
        {.spacing = spacing, .smoothing_sweeps = options.position_sweeps, .seed = options.seed});
    // With --lattice-flow: the steps made consistent around the triangles where a tear can be
    // mended near where it is (QuadriFlow's flow), the lattice points solved again to follow
    // them, and every vertex snapped to its nearest point of that lattice, so that no group of
    // vertices sharing a point spans two cells; the collapse follows the snapped points' steps.
    std::vector<internal::LatticeStep> steps = internal::edge_lattice_steps(fine.mesh, positions);
    internal::PositionField snapped;
    internal::LatticeCollapseOptions collapse;
    if (options.lattice_flow) {
      // Leaving a tear costs as much as about 20 changes of the cheapest kind: mending far ones
      // took half rows of cells away (a 10^6-triangle torus: 18% fewer quads, 155 folded).
      const internal::ConsistentLatticeSteps consistent =
          internal::consistent_lattice_steps(fine.mesh, positions, std::move(steps), {.torn_face_cost = 4});
      snapped = internal::snapped_to_nearest_lattice_points(
          fine.mesh, internal::lattice_points_following(fine.mesh, positions, consistent.step));
      steps = internal::edge_lattice_steps(fine.mesh, snapped);
      collapse.second_pass_corner_deg = 4;
    }
    const internal::PositionField& lattice_field = options.lattice_flow ? snapped : positions;
    if (auto lattice =
            internal::collapse_to_lattice(fine.mesh, fine.feature_edge, lattice_field, steps, projection, collapse)) {
      triangles = {std::move(lattice->triangles), std::move(lattice->feature_edge), std::move(lattice->feature_point),
                   fine.sharp_edges};
      diagonal = std::move(lattice->diagonal);
      edge = spacing;
      on_lattice = true;
    }
  }
  if (!on_lattice) {
    triangles = isotropic_triangles(reference, edge, options.sharp_angle_deg, true, options.quads);
    internal::flip_folded_triangles(triangles.mesh, triangles.feature_edge, projection);
  }
  result.field_aligned = on_lattice;
  result.sharp_edges = triangles.sharp_edges;
  result.cell = edge;
  result.target_edge = edge / 2;
  result.small_components = count_small_components(reference, edge);
  const std::vector<bool>& feature = triangles.feature_edge;
  const std::vector<bool>& feature_point = triangles.feature_point;

  const internal::CrossField field = internal::smooth_cross_field(triangles.mesh, feature);
  const internal::TrianglePairing pairing =
      internal::pair_triangles(triangles.mesh, field, feature, options.seed, diagonal);
  result.unpaired_triangles = pairing.unpaired_triangles;

  std::vector<Point> points;
  for (Vertex v : triangles.mesh.vertices()) points.push_back(triangles.mesh.point(v));
  const auto is_feature_edge = [&](std::size_t a, std::size_t b) {
    const auto [h, found] = CGAL::halfedge(Vertex(a), Vertex(b), triangles.mesh);
    return found && feature[triangles.mesh.edge(h).idx()];
  };
  // The pairs as a mesh, for the rotations that cancel singular vertices before the split.
  std::vector<std::vector<std::size_t>> faces = pairing.faces;
  {
    PolygonSoup soup;
    for (const Point& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
    soup.faces = std::move(faces);
    Mesh paired = checked(soup, {.allow_non_quads = true, .require_quads = false});
    // Lone triangles merged where two meet, and edges rotated; rotations move lone triangles and
    // may bring two together, so both once more.
    std::size_t merged = 0;
    for (int round = 0; round < 2; ++round) {
      const internal::LoneTriangleMerges merges = internal::merge_lone_triangles(paired, is_feature_edge, projection);
      merged += merges.into_a_quad + merges.across_a_quad;
      result.rotated_edges += internal::rotate_quad_edges(paired, is_feature_edge, projection);
    }
    result.unpaired_triangles -= 2 * merged;
    faces.clear();
    for (Face f : paired.faces()) {
      auto& face = faces.emplace_back();
      for (Vertex v : CGAL::vertices_around_face(paired.halfedge(f), paired)) face.push_back(v.idx());
    }
  }
  internal::SplitQuads split =
      internal::split_to_quads(points, faces, feature_point, is_feature_edge, projection, edge);
  result.quads = checked(split.quads, {});
  if (options.cancel_singular_pairs) {
    const internal::CancelSingularPairsResult cancelled =
        internal::cancel_singular_pairs(result.quads, split.on_feature, reference, projection);
    result.cancelling_rotations = cancelled.rotations;
    result.cancelling_collapses = cancelled.collapses;
    // Checked again, and rebuilt in the order a file would give (vertices in index order, so
    // `on_feature` still fits). Not for the extraction (it failed on the mesh as the Euler
    // operations left it until incoming_ccw walked from the border wherever a border vertex's
    // halfedge points), but so that the quads in memory have the halfedge order of the written
    // file: the pairing's search follows halfedge indices (the vase at a 26 mm cell: 70 gap
    // faces from the file and with the rebuild, 69 without), and the relaxation sums around a
    // vertex and a face from their halfedges (without: the same faces, but most coordinates
    // off in their last bits, up to 4e-16 of the longest side, the five triangle meshes at
    // 3,000 quads).
    PolygonSoup soup;
    for (Vertex v : result.quads.vertices()) {
      const Point& p = result.quads.point(v);
      soup.points.push_back({p.x(), p.y(), p.z()});
    }
    for (Face f : result.quads.faces()) {
      auto& face = soup.faces.emplace_back();
      for (Vertex v : CGAL::vertices_around_face(result.quads.halfedge(f), result.quads)) face.push_back(v.idx());
    }
    result.quads = checked(soup, {});
  }
  internal::relax_quads(result.quads, split.on_feature, projection, result.target_edge, options.relaxation_sweeps);

  const QuadMeshQuality quality = measure_quad_mesh(result.quads);
  result.edge_length = {quality.edge_mean, quality.edge_min, quality.edge_max};
  result.irregular_vertices = quality.irregular_vertices;
  result.regular_fraction = quality.regular_fraction;
  result.output_topology = topology_stats(result.quads);
  const TopologyStats& in = result.input_topology;
  const TopologyStats& out = result.output_topology;
  if (in.euler_characteristic != out.euler_characteristic || in.components != out.components ||
      in.boundary_loops != out.boundary_loops)
    throw TopologyError("remesh: the topology changed (a bug): Euler characteristic " +
                        std::to_string(in.euler_characteristic) + " -> " + std::to_string(out.euler_characteristic) +
                        ", components " + std::to_string(in.components) + " -> " + std::to_string(out.components) +
                        ", boundary loops " + std::to_string(in.boundary_loops) + " -> " +
                        std::to_string(out.boundary_loops));
  // Sampled as `auxmesh info --distance-to` samples (a quarter of the mean edge), so that both say the same.
  const SurfaceDistance distance = surface_distance(result.quads, reference, projection, quality.edge_mean / 4);
  result.hausdorff = distance.hausdorff;
  result.mean_distance = distance.mean;
  result.folded_faces = distance.faces_against;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace auxmesh
