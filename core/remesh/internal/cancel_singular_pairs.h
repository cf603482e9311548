// Fewer singular vertices on a pure-quad mesh by local topological operations (Tarini et al. 2010,
// "Practical quad mesh simplification"; Peng et al. 2011, "Connectivity editing for quadrilateral
// meshes"): edge rotations (the two quads around an edge re-split the hexagon they make along one
// of its two other diagonals) and diagonal collapses (a quad's two opposite corners merged into
// one vertex). A valence 3-5 pair is a dipole no single operation removes; it moves by rotations
// that leave the valence energy as it was, until it meets another pair it cancels with. So
// sequences of up to `depth` rotations around a singular vertex are searched, optionally ended by
// a collapse, and one is applied only when it lowers the energy: the sum over vertices of
// (valence - ideal)^2, the ideal being 4 inside and, on the boundary, one more than the border's
// angle in right angles (3 along a straight border, 2 at a square corner).
// Every operation keeps a valid pure-quad mesh with the same topology: rotations keep the
// vertices and the number of faces and edges; a collapse removes one face, two edges and one
// vertex, only where the link condition holds. Neither touches the boundary or feature vertices'
// positions or feature edges; every new quad is convex, faces the way the quads it replaces
// faced (the fold check), and its sharpest corner is no sharper than theirs or `min_corner_deg`.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/surface_projection.h"

#include <cstddef>
#include <vector>

namespace auxmesh::internal {

struct CancelSingularPairsOptions {
  int depth = 5;               // rotations in a searched sequence
  int rounds = 8;              // passes over the singular vertices, until one changes nothing
  double min_corner_deg = 30;  // a new quad's sharpest corner: at least this, or its old quads'
  int max_energy_rise = 2;     // how far a sequence's energy may rise before it falls (one 3-5 pair)
  int smoothing_sweeps = 4;    // of the vertices around an applied sequence, before its faces are checked
};

struct CancelSingularPairsResult {
  std::size_t rotations = 0;  // edge rotations applied (within accepted sequences)
  std::size_t collapses = 0;  // diagonal collapses applied
  long energy_before = 0, energy_after = 0;
};

/// \pre `quads` is a valid, oriented, pure-quad mesh without removed elements, on `surface`;
///      `fixed` per vertex index: on a boundary or sharp feature (kept in place, edges between two
///      such vertices kept). A collapsed quad's merged vertex goes to the closest point on `surface`
///      of its two corners' midpoint.
/// \post `quads` is valid and pure-quad with the same Euler characteristic, components and
///      boundary loops, without removed elements; `fixed` is indexed by its vertices again.
CancelSingularPairsResult cancel_singular_pairs(Mesh& quads, std::vector<bool>& fixed, const SurfaceProjection& surface,
                                                const CancelSingularPairsOptions& options = {});

}  // namespace auxmesh::internal
