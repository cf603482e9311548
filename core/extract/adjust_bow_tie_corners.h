// Where the fixed attractions of the merging operator fold the bow tie mesh (a face that runs
// back over itself, a fan that folds, a corner closed to a needle), its corners are moved back
// locally: the topology and the face counts stay, only positions change (docs/method.md).
#pragma once

#include "core/extract/check_bow_tie_geometry.h"
#include "core/mesh/mesh_types.h"

#include <cstddef>

namespace auxmesh {

struct CornerAdjustmentOptions {
  double min_scale = 1.0 / 16;     // a moved corner keeps at least this share of its attraction
  double nudge = 0.25;             // a corner that stays at an input vertex moves this share towards a face's centre
  double border_nudge = 1.0 / 16;  // the same on the border (0: the border never moves)
  double slid_nudge = 0.25;        // a corner that slid along an interior input edge moves this share off it (0: never)
  int max_nudges = 2;              // per corner that stays
  int max_rounds = 8;              // passes over what is still broken
  BowTieGeometryOptions geometry;  // what counts as broken: vertex_defects, face_defects
};

struct CornerAdjustment {
  std::size_t adjusted_corners = 0;  // vertices of the bow tie mesh no longer where the fixed attractions put them
  std::size_t defects_before = 0;    // vertex_defects plus face_defects over the whole mesh
  std::size_t defects_after = 0;
};

/// Lowers the geometry defects of `bow_ties` (built from `quads` by build_bow_tie_mesh) by
/// moving its vertices: a corner that moved along an input edge moves back towards its input
/// vertex (its attraction halved, at most down to min_scale of it; v:origin_fraction follows); a
/// corner that stayed at an interior input vertex (beside an unpaired face) moves into one of its
/// faces, which is the only way to clear a face whose two neighbouring corners slid along collinear
/// input edges on either side of that vertex (halving both keeps them collinear with it). Then a
/// corner that slid along an interior input edge may move off it towards a face's centre (the same
/// needle at a border vertex, which moves only border_nudge), and last any interior vertex towards
/// the mean of its neighbours (untangling a face folded over itself); earlier moves win ties. A move
/// is kept only when it lowers the defects of every face and fan it changes, summed; nothing moves
/// where nothing is broken, so regular grids keep the exact geometry of docs/method.md.
/// \pre `bow_ties` is the unchanged result of build_bow_tie_mesh(quads, ...).
CornerAdjustment adjust_bow_tie_corners(const Mesh& quads, Mesh& bow_ties, const CornerAdjustmentOptions& options = {});

}  // namespace auxmesh
