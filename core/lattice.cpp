// build_lattice: direct construction, exact check, local repairs, last resort.
// Repairs only ever add material or thin struts locally, so each round changes strictly more
// of the elements that collided and the loop ends; the returned solid has passed check_solid.
#include "core/lattice.h"

#include "core/errors.h"
#include "core/lattice_construction.h"
#include "core/self_intersections.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>

namespace auxmesh {
namespace {

using namespace lattice_detail;
using Clock = std::chrono::steady_clock;

// Insets tried, as fractions of strut_width/2, before a narrow face is filled (clamp policy).
constexpr double clamp_steps[] = {0.75, 0.5, 0.35, 0.25};
// Largest lattice area, in units of alpha^2, handed to the alpha wrap (a few minutes).
constexpr double max_wrap_cells = 2.5e5;
// Colliding nodes are thinned by halves down to this fraction of strut_thickness.
constexpr double min_thickness_scale = 0.25;

double surface_area(const Mesh& triangles) {
  double area = 0;
  for (Face f : triangles.faces()) {
    const Halfedge h = triangles.halfedge(f);
    const Point& a = triangles.point(triangles.source(h));
    area += std::sqrt(CGAL::cross_product(triangles.point(triangles.target(h)) - a,
                                          triangles.point(triangles.target(triangles.next(h))) - a)
                          .squared_length()) /
            2;
  }
  return area;
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

class LatticeBuilder {
 public:
  LatticeBuilder(const Mesh& polygons, const LatticeOptions& options)
      : mesh_(polygons), options_(options), frame_(make_frame(mesh_)) {
    parameters_.state.assign(frame_.rings.size(), RingState::open);
    parameters_.inset_scale.assign(frame_.rings.size(), 1.0);
    parameters_.thickness_scale.assign(mesh_.number_of_vertices(), 1.0);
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
      if (!repair_collisions(construction.owner, pairs)) break;
    }
    add_collision_repairs(result.repairs);
    if (!result.check.printable()) wrap(construction.solid, result);
    result.solid = std::move(construction.solid);
    return result;
  }

 private:
  void tell(const std::string& stage) const {
    if (options_.progress) options_.progress(stage);
  }

  // 2D check per face before anything is built: a hole that cannot open at the full inset.
  void open_narrow_faces(std::vector<LatticeRepair>& repairs) {
    std::size_t filled = 0, clamped = 0;
    for (std::size_t r = 0; r < frame_.faces; ++r) {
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
    if (filled > 0)
      repairs.push_back({"filled_narrow_faces", filled,
                         "the strut width leaves no hole in these faces (bow tie waist or edges shorter than the "
                         "strut width): the struts merge into a plate there"});
    if (clamped > 0) {
      const double narrowest = *std::min_element(parameters_.inset_scale.begin(), parameters_.inset_scale.end());
      repairs.push_back({"clamped_narrow_faces", clamped,
                         "warning: the struts around these faces are thinner than strut_width (down to " +
                             format_fraction(narrowest) + " of it) so that their holes stay open"});
    }
  }

  // Escalates every ring that owns a colliding triangle: open face -> filled, open border
  // loop -> flush, otherwise its nodes are thinned. False when nothing could change.
  bool repair_collisions(const std::vector<TriangleOwner>& owner, const std::vector<std::pair<Face, Face>>& pairs) {
    std::set<std::uint32_t> rings;
    for (const auto& [f, g] : pairs) {
      rings.insert(owner[f].ring);
      rings.insert(owner[g].ring);
    }
    bool changed = false;
    for (std::uint32_t r : rings) {
      RingState& state = parameters_.state[r];
      if (state == RingState::open) {
        state = frame_.rings[r].is_border ? RingState::flush : RingState::filled;
        ++(frame_.rings[r].is_border ? flushed_borders_ : filled_colliding_);
        changed = true;
        continue;
      }
      for (Halfedge h : frame_.rings[r].halfedges) {
        double& scale = parameters_.thickness_scale[mesh_.source(h)];
        if (scale / 2 < min_thickness_scale) continue;
        scale /= 2;
        thinned_.insert(mesh_.source(h));
        changed = true;
      }
    }
    return changed;
  }

  void add_collision_repairs(std::vector<LatticeRepair>& repairs) const {
    if (filled_colliding_ > 0)
      repairs.push_back({"filled_colliding_faces", filled_colliding_,
                         "their hole walls or bands intersected other parts of the lattice (sharp fold, short "
                         "edge or thin part): the faces were closed"});
    if (flushed_borders_ > 0)
      repairs.push_back({"flush_border_loops", flushed_borders_,
                         "their outward half-struts intersected the lattice: border struts there are half as wide"});
    if (!thinned_.empty()) {
      double thinnest = 1;
      for (Vertex v : thinned_) thinnest = std::min(thinnest, parameters_.thickness_scale[v]);
      repairs.push_back({"thinned_vertices", thinned_.size(),
                         "warning: the offset surfaces crossed there (high curvature or thin part): strut "
                         "thickness reduced to " +
                             format_fraction(thinnest) + " of strut_thickness at these nodes"});
    }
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
                          format_fraction(cells) + " cells of alpha^2); try thinner struts or a larger --size");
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
    result.repairs.push_back({"alpha_wrap", 1,
                              "local repairs left self-intersections: the whole lattice was replaced by its "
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
};

}  // namespace

LatticeResult build_lattice(const Mesh& polygons, const LatticeOptions& options) {
  if (!(options.strut_width > 0) || !(options.strut_thickness > 0) || !std::isfinite(options.strut_width) ||
      !std::isfinite(options.strut_thickness))
    throw InvalidInputError("lattice: strut width and thickness must be positive (got " +
                            std::to_string(options.strut_width) + " and " + std::to_string(options.strut_thickness) +
                            " mm)");
  if (polygons.number_of_faces() == 0) throw InvalidInputError("lattice: the mesh has no faces");
  if (polygons.has_garbage()) {
    Mesh compact = polygons;
    compact.collect_garbage();
    return LatticeBuilder(compact, options).run();
  }
  return LatticeBuilder(polygons, options).run();
}

}  // namespace auxmesh
