// Fewer singular vertices on a pure-quad mesh by local topological operations (Tarini et al. 2010,
// "Practical quad mesh simplification"; Peng et al. 2011, "Connectivity editing for quadrilateral
// meshes"): edge rotations (the two quads around an edge re-split the hexagon they make along one
// of its two other diagonals) and diagonal collapses (a quad's two opposite corners merged into
// one vertex). A valence 3-5 pair is a dipole no single operation removes; it moves by rotations
// that leave the valence energy as it was, until it meets another pair it cancels with. So from
// each singular vertex, sequences of up to `depth` rotations are searched depth first (the energy
// may rise by `max_energy_rise` on the way), each state optionally ended by a collapse. A
// sequence is kept when it lowers the energy, the sum over vertices of (valence - ideal)^2 (the
// ideal 4 inside and, on the boundary, one more than the border's angle in right angles: 3 along
// a straight border, 2 at a square corner), without adding a singular vertex.
// Topology by construction: rotations keep the vertices and the numbers of faces and edges; a
// collapse removes one face, two edges and one vertex, only where the link condition holds. No
// operation moves a boundary or feature vertex or removes an edge between two of them. Geometry
// by check: after a sequence the vertices around it are smoothed a few times on the surface (as
// the relaxation does), then every face there must be convex, face the surface's way at its
// centre (the remesher's fold check), have no corner sharper than `min_corner_deg` or than the
// sharpest nearby before, and lie no farther from the surface than the farthest face nearby
// before; a collapse must also leave no edge longer than the longest nearby and its two merged
// vertices that close to the new faces. Otherwise the sequence is undone. Deterministic: vertices
// and candidates are visited in index and mesh order.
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
  // Rotations tried from one vertex, at most: around vertices of high valence (coarse cells,
  // needles at features) the sequences grow exponentially (the skull at the 12.8 mm cell: 76 s).
  long rotations_per_search = 2000;
  int smoothing_sweeps = 4;  // of the vertices around an applied sequence, before its faces are checked
  // The input-side guard: a sample of the input near a change may end farther from the quads
  // than it was only within this fraction of the mean edge length there (infinity: no guard).
  // At 0.2 up to half of the regular fraction's gain was lost; the Hausdorff distances of the
  // data folder's meshes are 0.5-0.75 of an edge.
  double input_slack = 0.35;
};

struct CancelSingularPairsResult {
  std::size_t rotations = 0;  // edge rotations applied (within accepted sequences)
  std::size_t collapses = 0;  // diagonal collapses applied
  long energy_before = 0, energy_after = 0;
  std::size_t kept_off_input = 0;  // sequences and collapses refused because they left the input farther
};

/// \pre `quads` is a valid, oriented, pure-quad mesh without removed elements, on `surface`, the
///      search structure over the triangle mesh `reference` (whose points the input guard samples);
///      `fixed` per vertex index: on a boundary or sharp feature (kept in place, edges between two
///      such vertices kept). A collapsed quad's merged vertex goes to the closest point on `surface`
///      of its two corners' midpoint.
/// \post `quads` is valid and pure-quad with the same Euler characteristic, components and
///      boundary loops, without removed elements; `fixed` is indexed by its vertices again.
CancelSingularPairsResult cancel_singular_pairs(Mesh& quads, std::vector<bool>& fixed, const Mesh& reference,
                                                const SurfaceProjection& surface,
                                                const CancelSingularPairsOptions& options = {});

}  // namespace auxmesh::internal
