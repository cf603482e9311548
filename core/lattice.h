// The printable lattice of a polygon mesh (paper §3.3): every edge becomes a strut, faces are
// removed, and the result is checked with CGAL (core/solid_check.h) before it is returned.
#pragma once

#include "core/mesh_types.h"
#include "core/solid_check.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace auxmesh {

// What to do with a face whose hole cannot open at the full strut width (the strut is wider
// than a bow tie waist or a short edge allows).
enum class NarrowFacePolicy {
  fill,   // close the face: the struts around it merge into a plate (keeps the strut width)
  clamp,  // open a smaller hole: thinner struts around that face (fill if even that fails)
};

struct LatticeOptions {
  // Two 0.4 mm extrusion widths by four 0.2 mm layers: the 100 mm goblet's lattice then slices
  // faster than the goblet and with a quarter of its filament (docs/performance.md).
  double strut_width = 0.8;      // mm, in the surface
  double strut_thickness = 0.8;  // mm, along the surface normal
  NarrowFacePolicy narrow_faces = NarrowFacePolicy::fill;
  int max_repair_rounds = 6;     // exact check + local repair rounds before the last resort
  bool allow_autorefine = true;  // then the union of what still collides: CGAL autorefinement,
  bool allow_local_wrap = true;  // or else the union with an alpha wrap of the region around it
  bool allow_wrap = true;        // last resort: CGAL::alpha_wrap_3 of the whole lattice
  std::function<void(const std::string&)> progress;  // told each stage; may be empty
};

// One kind of change made to reach a valid solid, for the report.
struct LatticeRepair {
  std::string action;  // "filled_faces", "clamped_faces", "thinned_vertices", ...
  std::size_t count = 0;
  std::string reason;
};

struct LatticeResult {
  Mesh solid;                          // closed, 2-manifold, outward triangle mesh
  SolidCheck check;                    // exact check of `solid`: check.printable() holds
  std::vector<LatticeRepair> repairs;  // empty when the direct construction was valid
  std::size_t struts = 0;              // edges of the input
  int repair_rounds = 0;               // exact checks that found self-intersections
  bool autorefined = false;            // collisions left by the local repairs were united exactly
  bool locally_wrapped = false;        // ... or united with an alpha wrap of their region
  bool wrapped = false;                // solid comes from the alpha-wrap last resort
  double build_seconds = 0, check_seconds = 0;
};

// Builds the lattice of `polygons`: per face, corners inset in the face plane by strut_width/2;
// every point offset along its vertex normal by ±strut_thickness/2; top, bottom, hole walls and
// outer walls along border edges stitched. Then checks exactly and repairs what collides:
// locally, then by the union of what still collides, and as a last resort by an alpha wrap.
// Preconditions: a valid polygon Surface_mesh (any face sizes, closed or open, any genus).
// Throws InvalidInputError for an empty mesh or non-positive sizes, TopologyError when no
// valid solid could be made (never returns a solid that fails check_solid).
LatticeResult build_lattice(const Mesh& polygons, const LatticeOptions& options = {});

}  // namespace auxmesh
