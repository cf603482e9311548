// The lattice of an extracted bow tie mesh, with its narrow faces first opened by moving corners
// (open_faces_by_moving_corners), and the moves put back where they cost the whole-lattice wrap.
#pragma once

#include "core/lattice/lattice.h"
#include "core/lattice/open_faces_by_moving_corners.h"
#include "core/mesh/mesh_types.h"

#include <optional>

namespace auxmesh {

struct BowTieLatticeOptions {
  LatticeOptions lattice;    // the corner moves use its strut_width and strut_thickness
  bool move_corners = true;  // false: the bow tie mesh is taken as extracted (`--keep-corners`)
};

struct BowTieLatticeResult {
  LatticeResult lattice;                 // with a `moved_corners` repair first when corners moved
  std::optional<CornerOpening> opening;  // what the corner moves did (absent without move_corners)
  bool moves_undone = false;             // the moves were put back (`opening` counts what was tried)
};

/// build_lattice of `bow_ties` after its corners moved to open narrow faces. The moves are kept
/// only when the lattice built on them needs no whole-lattice alpha wrap: near input that crosses
/// itself they can turn a local union into that last resort (the penguin control mesh at 200 mm:
/// 169 s and half again the volume, against 10 s with its corners kept). Then the corners are put
/// back and the lattice is built as without the moves.
/// \pre `bow_ties` was built from `quads` by extract_bow_ties, both at the print size.
/// \post `bow_ties` holds the corners the lattice was built on.
/// \throws as build_lattice.
BowTieLatticeResult build_lattice_of_bow_ties(const Mesh& quads, Mesh& bow_ties,
                                              const BowTieLatticeOptions& options = {});

}  // namespace auxmesh
