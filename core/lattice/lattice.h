// The printable lattice of a polygon mesh (paper §3.3): every edge becomes a strut, faces are
// removed, and the result is checked with CGAL (core/mesh/solid_check.h) before it is returned.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/mesh/repair.h"
#include "core/mesh/solid_check.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace auxmesh {

/// What to do with a face whose hole cannot open at the full strut width (the strut is wider
/// than a bow tie waist or a short edge allows).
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
  // A face whose hole walls or bands collide first gets a smaller hole, inset deeper (wider struts
  // around it, the hole still at least a strut width across), and is closed only when that does
  // not help; false: closed at once.
  bool deepen_colliding_holes = true;
  // Before that, such a face's hole walls stand on the face normal instead of the corners' vertex
  // normals (they no longer lean over in the face plane). Experimental, off by default.
  bool straighten_colliding_walls = false;
  int max_repair_rounds = 6;                         // exact check + local repair rounds before the last resort
  bool allow_autorefine = true;                      // then the union of what still collides: CGAL autorefinement,
  bool allow_local_wrap = true;                      // or else the union with an alpha wrap of the region around it
  bool allow_wrap = true;                            // last resort: CGAL::alpha_wrap_3 of the whole lattice
  std::function<void(const std::string&)> progress;  // told each stage; may be empty
};

struct LatticeResult {
  Mesh solid;                        // closed, 2-manifold, outward triangle mesh
  SolidCheck check;                  // exact check of `solid`: check.printable() holds
  std::vector<Repair> repairs;       // empty when the direct construction was valid
  std::size_t struts = 0;            // edges of the input
  std::size_t input_components = 0;  // of the input mesh: each gives one piece of the lattice
  int repair_rounds = 0;             // exact checks that found self-intersections
  bool autorefined = false;          // collisions left by the local repairs were united exactly
  bool locally_wrapped = false;      // ... or united with an alpha wrap of their region
  bool wrapped = false;              // solid comes from the alpha-wrap last resort
  double build_seconds = 0, check_seconds = 0;
};

/// Refuses options build_lattice cannot honour, before any work is done.
/// \throws InvalidOptionError naming strut_width or strut_thickness when it is not positive and finite.
void check_lattice_options(const LatticeOptions& options);

/// Builds the lattice of `polygons`: per face, corners inset in the face plane by strut_width/2;
/// every point offset along its vertex normal by ±strut_thickness/2; top, bottom, hole walls and
/// outer walls along border edges stitched. Then checks exactly and repairs what collides:
/// locally, then by the union of what still collides, and as a last resort by an alpha wrap.
/// \pre `polygons` is a valid polygon Surface_mesh (any face sizes, closed or open, any genus).
/// \throws InvalidInputError for a mesh without faces; InvalidOptionError naming strut_width or
///         strut_thickness when it is not positive and finite; TopologyError when no valid solid
///         could be made (the allowed repairs did not suffice, the alpha wrap is disabled or the
///         lattice is too large for it).
/// \post `solid` passes check_solid (`check.printable()`); `repairs` lists what was changed.
LatticeResult build_lattice(const Mesh& polygons, const LatticeOptions& options = {});

}  // namespace auxmesh
