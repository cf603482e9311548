// Before the lattice fills a face whose hole cannot open at the strut width, the bow tie mesh's
// corners around it may move along their input edges (their attraction changed locally) until
// it opens, while every face around stays valid (docs/lattice.md, "Corners moved to open faces").
#pragma once

#include "core/extract/check_bow_tie_geometry.h"
#include "core/mesh/mesh_types.h"

#include <cstddef>

namespace auxmesh {

struct CornerOpeningOptions {
  double strut_width = 0.8;      // mm: a face opens when its hole fits at an inset of half of it
  double strut_thickness = 0.8;  // mm: the hole's walls run along the vertex normals, this high
  // A corner's fraction along its input edge moves this share of the way towards 0 (the quad's
  // own corner) or towards max_fraction, the smallest share that helps first.
  double steps[3] = {0.25, 0.5, 0.75};
  double max_fraction = 0.5;
  // Also open faces whose hole opens in their plane but not at the inset plus their walls' lean
  // (the lattice would find those walls colliding and close the face).
  bool open_leaning_faces = true;
  // Border corners move the border's outer walls with them, which the exact check then finds
  // colliding (the vase at --cell 26: a face closed for collisions where none was).
  bool move_border_corners = false;
  int max_moves_per_face = 6;  // corner moves tried in turn on one narrow face
  BowTieGeometryOptions geometry;
};

struct CornerOpening {
  std::size_t narrow_faces = 0;        // flat faces whose hole did not open before
  std::size_t opened_faces = 0;        // ... and that open now
  std::size_t leaning_faces = 0;       // flat faces open in their plane, not with their walls' lean
  std::size_t straightened_faces = 0;  // ... and that open with it now
  std::size_t moved_corners = 0;       // vertices of the bow tie mesh moved
};

/// Moves corners of `bow_ties` (built from `quads` by extract_bow_ties, both at the print size)
/// along their input edges, within (0, max_fraction) of them, to open faces whose hole does not
/// fit at strut_width / 2. A face is opened for good when its hole fits at that inset plus its
/// walls' lean: the top and bottom of a hole wall stand strut_thickness / 2 (times the mitre) off
/// the face along its corner's vertex normal, which leans over in the face plane by the sine of
/// its tilt from the face normal; a hole that opens only in the face plane has walls that cross
/// above or below it. One corner moves at a time, the move that widens the face's largest inset
/// most; a move is taken only when every face at the moved corner keeps its geometry (no new face
/// or fan defect of check_bow_tie_geometry, no face turned against the input), every face there
/// that opened still opens, and every bow tie there whose waist was shorter than its ends stays
/// so. A face that cannot be opened for good gets its corners back. Corners that stay at an input
/// vertex, that adjust_bow_tie_corners moved off their edge, or on the border (unless
/// move_border_corners), do not move. Nothing moves where
/// no face is narrow or leaning. v:origin_fraction follows the moved corners.
/// \pre `bow_ties` carries the origin properties of build_bow_tie_mesh for `quads`.
CornerOpening open_faces_by_moving_corners(const Mesh& quads, Mesh& bow_ties, const CornerOpeningOptions& options = {});

}  // namespace auxmesh
