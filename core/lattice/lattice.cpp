// build_lattice: direct construction, exact check, local repairs, last resort.
// Repairs only ever add material or thin struts locally, so each round changes strictly more
// of the elements that collided and the loop ends; the returned solid has passed check_solid.
#include "core/lattice/lattice.h"

#include "core/lattice/internal/construction.h"
#include "core/mesh/errors.h"
#include "core/mesh/mesh_measures.h"
#include "core/mesh/mesh_topology.h"
#include "core/mesh/self_intersections.h"

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

namespace auxmesh {
namespace {

using namespace internal;
using Clock = std::chrono::steady_clock;

// Insets tried, as fractions of strut_width/2, before a narrow face is filled (clamp policy).
constexpr double clamp_steps[] = {0.75, 0.5, 0.35, 0.25};
// Deeper insets tried, as fractions of strut_width/2, before a face whose hole collides is filled
// (its walls then stand further from its edges, its struts get wider); the last one tried is the
// deepest at which the hole still leaves room for a strut-wide circle (deepest_printable_scale).
constexpr double deeper_steps[] = {1.5, 2, 3};
// That deepest scale, found by bisection between the face's scale and the last step to this
// fraction of strut_width/2; a last step closer than this to the one before it is not tried.
constexpr double deepest_scale_tolerance = 1.0 / 8;
// Largest lattice area, in units of alpha^2, handed to the alpha wrap (minutes: 2.54e5 cells took
// 190 s here, the remeshed Spot control mesh at 200 mm); beyond it the lattice is refused.
constexpr double max_wrap_cells = 4e5;
// The union of the colliding parts may differ from the self-intersecting lattice's signed volume
// by their overlaps: at most this fraction. The local wrap adds material (its offset, concave
// corners and holes narrower than alpha), but only in its region: there only losses are bounded.
constexpr double max_union_volume_change = 0.01;
constexpr double no_limit = std::numeric_limits<double>::infinity();
// The local wrap covers the colliding triangles and this many strut sizes around them, so that
// the collisions lie strictly inside it and its cut ends meet whole struts.
constexpr double region_margin = 2.5;
// A colliding side of a node is thinned by halves down to this fraction of its offset.
constexpr double min_side_scale = 1.0 / 16;

// Reports a repair only when it changed something.
void add_repair(std::vector<Repair>& repairs, RepairAction action, std::size_t count, const std::string& reason) {
  if (count > 0) repairs.push_back({action, count, reason});
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

class LatticeBuilder {
 public:
  LatticeBuilder(const Mesh& polygons, const LatticeOptions& options)
      : mesh_(polygons), options_(options), frame_(make_frame(mesh_)) {
    parameters_.state.assign(frame_.rings.size(), RingState::open);
    parameters_.inset_scale.assign(frame_.rings.size(), 1.0);
    parameters_.straight_walls.assign(frame_.rings.size(), false);
    parameters_.top_scale.assign(mesh_.number_of_vertices(), 1.0);
    parameters_.bottom_scale.assign(mesh_.number_of_vertices(), 1.0);
  }

  LatticeResult run() {
    LatticeResult result;
    result.struts = mesh_.number_of_edges();
    open_narrow_faces(result.repairs);
    Construction construction;
    for (int round = 0;; ++round) {
      tell("building lattice: " + std::to_string(frame_.faces) + " faces, " + std::to_string(result.struts) +
           " struts");
      auto start = Clock::now();
      construction = construct(mesh_, frame_, parameters_, options_.strut_width, options_.strut_thickness);
      result.build_seconds += seconds_since(start);

      tell("checking solid exactly: " + std::to_string(construction.solid.number_of_faces()) + " triangles");
      start = Clock::now();
      result.check = check_solid(construction.solid);
      result.check_seconds += seconds_since(start);
      if (result.check.printable() || !result.check.self_intersecting || round >= options_.max_repair_rounds) break;

      start = Clock::now();
      const auto pairs = find_self_intersections(construction.solid);
      result.check_seconds += seconds_since(start);
      ++result.repair_rounds;
      tell("repair round " + std::to_string(result.repair_rounds) + ": " + std::to_string(pairs.size()) +
           " intersecting triangle pairs");
      if (!repair_collisions(construction, pairs)) break;
    }
    add_collision_repairs(result.repairs);
    if (!result.check.printable()) unite_collisions(construction.solid, result);
    if (!result.check.printable()) wrap(construction.solid, result);
    remove_floating_pieces(construction.solid, result);
    result.solid = std::move(construction.solid);
    return result;
  }

 private:
  // Struts follow the input's edges, so each of its components gives one piece of material; a
  // union or a wrap can leave more (a sliver apart, an island inside a cavity), which would fall
  // off in the printer. The largest pieces, as many as the input has components, are kept.
  void remove_floating_pieces(Mesh& solid, LatticeResult& result) const {
    result.input_components = topology_stats(mesh_).components;
    if (!result.check.printable() || result.check.pieces <= result.input_components) return;
    const MaterialPieces pieces = material_pieces(solid);
    std::vector<std::size_t> order(pieces.volume.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return pieces.volume[a] > pieces.volume[b]; });
    std::vector<bool> kept(order.size(), false);
    for (std::size_t i = 0; i < result.input_components; ++i) kept[order[i]] = true;
    Mesh remaining;
    std::vector<Vertex> copy(solid.num_vertices());
    for (Face f : solid.faces()) {
      if (!kept[pieces.piece_of_face[f]]) continue;
      std::array<Vertex, 3> corners;
      int k = 0;
      for (Vertex v : CGAL::vertices_around_face(solid.halfedge(f), solid)) {
        if (copy[v] == Vertex()) copy[v] = remaining.add_vertex(solid.point(v));
        corners[k++] = copy[v];
      }
      remaining.add_face(corners[0], corners[1], corners[2]);
    }
    const std::size_t removed = pieces.volume.size() - result.input_components;
    result.check = check_solid(remaining);
    solid = std::move(remaining);
    result.repairs.push_back({RepairAction::removed_pieces, removed,
                              "pieces of the lattice apart from the rest where the input is connected (left by a "
                              "union or a wrap; they would fall off in the printer) were removed"});
  }

  void tell(const std::string& stage) const {
    if (options_.progress) options_.progress(stage);
  }

  // 2D check per face before anything is built: a hole that cannot open at the full inset.
  void open_narrow_faces(std::vector<Repair>& repairs) {
    std::size_t filled = 0, clamped = 0, curved = 0;
    for (std::size_t r = 0; r < frame_.faces; ++r) {
      if (!frame_.face_is_flat[r]) {
        parameters_.state[r] = RingState::filled;
        ++curved;
        continue;
      }
      if (check_face_inset(mesh_, frame_, r, options_.strut_width / 2).fits) continue;
      bool opened = false;
      if (options_.narrow_faces == NarrowFacePolicy::clamp)
        for (double scale : clamp_steps)
          if (check_face_inset(mesh_, frame_, r, scale * options_.strut_width / 2).fits) {
            parameters_.inset_scale[r] = scale;
            opened = true;
            break;
          }
      if (opened) {
        ++clamped;
      } else {
        parameters_.state[r] = RingState::filled;
        ++filled;
      }
    }
    add_repair(repairs, RepairAction::filled_narrow_faces, filled,
               "the strut width leaves no hole in these faces (bow tie waist or edges shorter than the "
               "strut width): the struts merge into a plate there");
    add_repair(repairs, RepairAction::filled_curved_faces, curved,
               "their projection on their mean plane keeps less than half their area (a gap band around a "
               "tube, a face across a sharp fold): no hole can be inset in them, so they are closed");
    if (clamped > 0) {
      const double narrowest = *std::min_element(parameters_.inset_scale.begin(), parameters_.inset_scale.end());
      repairs.push_back({RepairAction::clamped_narrow_faces, clamped,
                         "warning: the struts around these faces are thinner than strut_width (down to " +
                             format_fraction(narrowest) + " of it) so that their holes stay open"});
    }
  }

  // A hole is printable at `scale` when it opens there (its band tiles the face) and leaves room
  // for a strut-wide circle: the face still opens at an inset one strut_width/2 deeper (the
  // corners' inset is linear in the depth, so that is the hole itself inset by strut_width/2). A
  // hole narrower than a strut closes in print (FDM extrusions bridge it, SLA resin fills it).
  bool hole_printable_at(std::size_t r, double scale) const {
    const double half = options_.strut_width / 2;
    return check_face_inset(mesh_, frame_, r, scale * half).fits &&
           check_face_inset(mesh_, frame_, r, (scale + 1) * half).fits;
  }

  // The deepest scale up to the last of deeper_steps at which face r's hole is printable, when it
  // is printable at `from` (bisection, to within deepest_scale_tolerance); `from` otherwise.
  double deepest_printable_scale(std::size_t r, double from) const {
    double lo = from, hi = std::end(deeper_steps)[-1];
    if (!hole_printable_at(r, lo)) return from;
    if (hole_printable_at(r, hi)) return hi;
    while (hi - lo > deepest_scale_tolerance / 2) {
      const double mid = (lo + hi) / 2;
      (hole_printable_at(r, mid) ? lo : hi) = mid;
    }
    return lo;
  }

  // The next inset scale for face r, whose hole collided at its present scale: the first of
  // deeper_steps above it at which the hole is printable, else the deepest printable scale below
  // the first step where it is not (when deeper by at least the tolerance); nullopt when no
  // deeper hole is printable: the face is closed. A face's scale only grows, each time by at
  // least the tolerance and at most to the last step, so it is deepened a bounded number of
  // times. Faces whose hole was clamped (scale below 1) are not deepened: their hole does not
  // open at the full inset.
  std::optional<double> deeper_scale(std::size_t r) const {
    const double now = parameters_.inset_scale[r];
    if (!options_.deepen_colliding_holes || now < 1) return std::nullopt;
    const double* next = std::upper_bound(std::begin(deeper_steps), std::end(deeper_steps), now);
    if (next == std::end(deeper_steps)) return std::nullopt;
    if (hole_printable_at(r, *next)) return *next;
    const double deepest = deepest_printable_scale(r, now);
    if (deepest - now >= deepest_scale_tolerance) return deepest;
    return std::nullopt;
  }

  // Escalates what made each colliding triangle: the band or wall of an open face straightens
  // the face's hole walls (straighten_colliding_walls), insets its hole deeper while it stays
  // printable (deeper_scale), then closes the face (an open
  // border loop turns flush); a cap or a flush wall thins its side (top, bottom, or both for
  // walls) at the triangle's nodes. False when nothing could change any more.
  bool repair_collisions(const Construction& construction, const std::vector<std::pair<Face, Face>>& pairs) {
    std::set<std::uint32_t> closing;
    std::set<std::pair<Vertex, bool>> thinning;  // (node, top side?)
    for (const auto& [f, g] : pairs)
      for (Face t : {f, g}) {
        const TriangleOwner& owner = construction.owner[t];
        if (parameters_.state[owner.ring] == RingState::open) {
          closing.insert(owner.ring);
          continue;
        }
        const bool top = owner.part != Part::bottom_band && owner.part != Part::bottom_cap;
        const bool bottom = owner.part != Part::top_band && owner.part != Part::top_cap;
        for (Vertex corner : CGAL::vertices_around_face(construction.solid.halfedge(t), construction.solid)) {
          const Vertex v = construction.source[corner];
          if (v == Vertex()) continue;
          if (top) thinning.insert({v, true});
          if (bottom) thinning.insert({v, false});
        }
      }
    bool changed = false;
    for (std::uint32_t r : closing) {
      const bool border = frame_.rings[r].is_border;
      if (!border && options_.straighten_colliding_walls && !parameters_.straight_walls[r]) {
        parameters_.straight_walls[r] = true;
        straightened_.insert(r);
        changed = true;
        continue;
      }
      if (!border)
        if (const std::optional<double> deeper = deeper_scale(r)) {
          parameters_.inset_scale[r] = *deeper;
          deepened_.insert(r);
          changed = true;
          continue;
        }
      deepened_.erase(r);
      straightened_.erase(r);
      parameters_.state[r] = border ? RingState::flush : RingState::filled;
      ++(border ? flushed_borders_ : filled_colliding_);
      changed = true;
    }
    for (const auto& [v, top] : thinning) {
      double& scale = (top ? parameters_.top_scale : parameters_.bottom_scale)[v];
      if (scale / 2 < min_side_scale) continue;
      scale /= 2;
      thinned_.insert(v);
      changed = true;
    }
    return changed;
  }

  void add_collision_repairs(std::vector<Repair>& repairs) const {
    if (!deepened_.empty()) {
      double deepest = 1;
      for (std::uint32_t r : deepened_) deepest = std::max(deepest, parameters_.inset_scale[r]);
      repairs.push_back({RepairAction::deepened_holes, deepened_.size(),
                         "warning: the hole walls or bands of these faces intersected other parts of the lattice: "
                         "their holes were inset deeper, up to " +
                             format_fraction(deepest) +
                             " times strut_width/2 (wider struts around them), each still at least a strut width "
                             "across"});
    }
    add_repair(repairs, RepairAction::straightened_walls, straightened_.size(),
               "warning: the hole walls or bands of these faces intersected other parts of the lattice: their hole "
               "walls now stand on the face normal instead of leaning with the corners' vertex normals");
    add_repair(repairs, RepairAction::filled_colliding_faces, filled_colliding_,
               "their hole walls or bands intersected other parts of the lattice (sharp fold, short "
               "edge or thin part): the faces were closed");
    add_repair(repairs, RepairAction::flush_border_loops, flushed_borders_,
               "their outward half-struts intersected the lattice: border struts there are half as wide");
    if (!thinned_.empty()) {
      double thinnest = 1;
      std::size_t top = 0, bottom = 0;
      for (Vertex v : thinned_) {
        thinnest = std::min({thinnest, parameters_.top_scale[v], parameters_.bottom_scale[v]});
        top += parameters_.top_scale[v] < 1;
        bottom += parameters_.bottom_scale[v] < 1;
      }
      repairs.push_back({RepairAction::thinned_vertices, thinned_.size(),
                         "warning: an offset surface folded there (concave side of a crease, high curvature or "
                         "a thin part): that side's offset was reduced, down to " +
                             format_fraction(thinnest) + " of strut_thickness/2 (top side at " + std::to_string(top) +
                             " nodes, bottom side at " + std::to_string(bottom) + ")"});
    }
  }

  // What the local repairs cannot change (faces of the input that overlap: a folded vertex star,
  // crossing parts) is resolved by a union: first CGAL's autorefinement of the lattice (exact,
  // nothing rounded), else the union with an alpha wrap of the region around the collisions
  // (rounded there only). Each result is kept only when it passes the check and changed the
  // lattice only near the collisions.
  void unite_collisions(Mesh& solid, LatticeResult& result) {
    if (!result.check.self_intersecting || !(options_.allow_autorefine || options_.allow_local_wrap)) return;
    auto start = Clock::now();
    const auto pairs = find_self_intersections(solid);
    result.check_seconds += seconds_since(start);
    const std::string left = "local repairs left " + std::to_string(pairs.size()) + " intersecting triangle pairs";
    const double strut = std::max(options_.strut_width, options_.strut_thickness);
    if (options_.allow_autorefine) {
      tell(left + ": autorefining them");
      start = Clock::now();
      std::optional<Mesh> united = autorefine_union(solid);
      result.build_seconds += seconds_since(start);
      if (accept_union(solid, united, boxes_around(solid, pairs, 2 * strut), max_union_volume_change,
                       max_union_volume_change, result)) {
        result.autorefined = true;
        result.repairs.push_back({RepairAction::autorefined, pairs.size(),
                                  left +
                                      " (faces of the input that overlap: a folded vertex or crossing parts): "
                                      "CGAL's autorefinement cut them along their intersections and kept the union of "
                                      "the colliding struts"});
        return;
      }
    }
    if (!options_.allow_local_wrap) return;
    const double alpha = std::min(options_.strut_width, options_.strut_thickness);
    const double margin = region_margin * strut;
    const std::vector<CGAL::Bbox_3> near = boxes_around(solid, pairs, margin);
    std::vector<Face> region;
    std::vector<CGAL::Bbox_3> wrapped;  // what the wrap may cover: the region's faces, grown by alpha
    double area = 0;
    for (Face f : solid.faces())
      if (overlaps_any(near, face_box(solid, f))) {
        region.push_back(f);
        wrapped.push_back(grown(face_box(solid, f), alpha));
        area += face_area(solid, f);
      }
    if (!(area / (alpha * alpha) <= max_wrap_cells)) return;
    tell(left + ": wrapping the region around them (" + std::to_string(region.size()) + " triangles, alpha " +
         format_fraction(alpha) + " mm)");
    start = Clock::now();
    std::optional<Mesh> united = unite_with_local_wrap(solid, region, alpha, alpha / 20);
    result.build_seconds += seconds_since(start);
    if (accept_union(solid, united, wrapped, max_union_volume_change, no_limit, result)) {
      result.locally_wrapped = true;
      result.repairs.push_back({RepairAction::wrapped_collisions, pairs.size(),
                                left +
                                    " (faces of the input that overlap: a folded vertex or crossing parts): the "
                                    "region within " +
                                    format_fraction(margin) +
                                    " mm of them was united with its CGAL "
                                    "alpha wrap (alpha " +
                                    format_fraction(alpha) + " mm, offset " + format_fraction(alpha / 20) +
                                    " mm), which rounds the struts there only"});
    }
  }

  // Keeps `united` as the solid when it passes the check, its volume lost at most `max_loss` and
  // gained at most `max_gain` (fractions of the self-intersecting lattice's signed volume: a wrong
  // union drops whole patches) and every vertex it removed lay in `near`.
  bool accept_union(Mesh& solid, std::optional<Mesh>& united, const std::vector<CGAL::Bbox_3>& near, double max_loss,
                    double max_gain, LatticeResult& result) {
    if (!united) return false;
    const auto start = Clock::now();
    const SolidCheck check = check_solid(*united);
    result.check_seconds += seconds_since(start);
    const double before = result.check.volume, gain = check.volume - before;
    if (!check.printable() || !(-gain <= max_loss * std::abs(before)) || gain > max_gain * std::abs(before))
      return false;
    std::vector<Point> kept(united->points().begin(), united->points().end());
    std::sort(kept.begin(), kept.end());
    for (Vertex v : solid.vertices()) {
      const Point& p = solid.point(v);
      if (!std::binary_search(kept.begin(), kept.end(), p) && !overlaps_any(near, p.bbox())) return false;
    }
    solid = std::move(*united);
    result.check = check;
    return true;
  }

  static CGAL::Bbox_3 face_box(const Mesh& triangles, Face f) {
    CGAL::Bbox_3 box;
    for (Vertex v : CGAL::vertices_around_face(triangles.halfedge(f), triangles)) box += triangles.point(v).bbox();
    return box;
  }

  static CGAL::Bbox_3 grown(const CGAL::Bbox_3& box, double margin) {
    return {box.xmin() - margin, box.ymin() - margin, box.zmin() - margin,
            box.xmax() + margin, box.ymax() + margin, box.zmax() + margin};
  }

  // The boxes of the colliding triangles, grown by `margin`.
  static std::vector<CGAL::Bbox_3> boxes_around(const Mesh& triangles, const std::vector<std::pair<Face, Face>>& pairs,
                                                double margin) {
    std::vector<CGAL::Bbox_3> boxes;
    for (const auto& [f, g] : pairs)
      for (Face t : {f, g}) boxes.push_back(grown(face_box(triangles, t), margin));
    return boxes;
  }

  static bool overlaps_any(const std::vector<CGAL::Bbox_3>& boxes, const CGAL::Bbox_3& box) {
    return std::any_of(boxes.begin(), boxes.end(), [&](const CGAL::Bbox_3& b) { return CGAL::do_overlap(b, box); });
  }

  void wrap(Mesh& solid, LatticeResult& result) {
    if (!options_.allow_wrap)
      throw TopologyError("lattice: no valid solid after " + std::to_string(result.repair_rounds) +
                          " repair rounds and the alpha-wrap last resort is disabled");
    // The wrap's size grows as area / alpha^2 (minutes for 10^5 triangles): refuse rather than hang.
    const double alpha = std::min(options_.strut_width, options_.strut_thickness);
    const double cells = surface_area(solid) / (alpha * alpha);
    if (!(cells <= max_wrap_cells))  // NaN too: an area overflowed (coordinates beyond 1e154), the wrap would crash
      throw TopologyError("lattice: no valid solid after " + std::to_string(result.repair_rounds) +
                          " repair rounds, and the lattice is too large for the alpha-wrap last resort (" +
                          format_fraction(cells) + " cells of alpha^2); try thinner struts or a larger model");
    tell("local repairs did not suffice: alpha-wrapping the lattice (alpha " + format_fraction(alpha) + " mm)");
    const auto start = Clock::now();
    solid = alpha_wrap_solid(solid, alpha, alpha / 20);
    result.build_seconds += seconds_since(start);
    const auto check_start = Clock::now();
    result.check = check_solid(solid);
    result.check_seconds += seconds_since(check_start);
    if (!result.check.printable())
      throw TopologyError("lattice: no valid solid could be made, even by alpha wrapping (a bug: please report it)");
    result.wrapped = true;
    result.repairs.push_back({RepairAction::alpha_wrap, 1,
                              "local repairs and unions left self-intersections: the whole lattice was replaced by its "
                              "CGAL alpha wrap (alpha " +
                                  format_fraction(alpha) + " mm, offset " + format_fraction(alpha / 20) +
                                  " mm), which rounds edges and may close small holes"});
  }

  static std::string format_fraction(double x) {
    std::ostringstream out;
    out.precision(3);
    out << x;
    return out.str();
  }

  const Mesh& mesh_;
  const LatticeOptions& options_;
  Frame frame_;
  Parameters parameters_;
  std::size_t filled_colliding_ = 0, flushed_borders_ = 0;
  std::set<Vertex> thinned_;
  // Faces open at the end with their hole inset deeper than at the start, or with straight walls.
  std::set<std::uint32_t> deepened_, straightened_;
};

}  // namespace

void check_lattice_options(const LatticeOptions& options) {
  if (!(options.strut_width > 0) || !(options.strut_thickness > 0) || !std::isfinite(options.strut_width) ||
      !std::isfinite(options.strut_thickness))
    throw InvalidOptionError(
        options.strut_width > 0 && std::isfinite(options.strut_width) ? "strut_thickness" : "strut_width",
        "lattice: `strut_width` and `strut_thickness` must be positive (got " + std::to_string(options.strut_width) +
            " and " + std::to_string(options.strut_thickness) + " mm)");
}

LatticeResult build_lattice(const Mesh& polygons, const LatticeOptions& options) {
  check_lattice_options(options);
  if (polygons.number_of_faces() == 0) throw InvalidInputError("lattice: the mesh has no faces");
  if (polygons.has_garbage()) {
    Mesh compact = polygons;
    compact.collect_garbage();
    return LatticeBuilder(compact, options).run();
  }
  return LatticeBuilder(polygons, options).run();
}

}  // namespace auxmesh
