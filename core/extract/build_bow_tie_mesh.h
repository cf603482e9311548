// The merging operator (paper §3.2): a paired quad mesh becomes the bow tie mesh, whose faces are
// bow ties, internal bow ties and gaps (docs/method.md).
#pragma once

#include "core/extract/find_bow_tie_pairing.h"
#include "core/mesh/mesh_types.h"

namespace auxmesh {

struct MergeOptions {
  double shared_attraction = 3.0 / 8.0;    // ends of the shared edge move this fraction of it
  double opposite_attraction = 1.0 / 8.0;  // ends of the opposite edges move this fraction of them
  bool adjust_corners = true;  // extract_bow_ties: move corners back where these fold the mesh (adjust_bow_tie_corners)
};

/// Builds the bow tie mesh of `quads` as `pairing` pairs it.
/// \pre `pairing` was found on `quads` (find_bow_tie_pairing), which has not changed since.
/// \throws InvalidOptionError for an attraction outside (0, 1/2); InvalidInputError for a pairing
///         of another mesh; TopologyError if the result would not be a valid mesh (a bug: it is
///         checked rather than assumed).
/// \post a valid 2-manifold polygon mesh over the same surface (same components, boundary loops,
///       Euler characteristic) whose faces carry prop::face_kind; unpaired faces (and non-quads)
///       become gap faces.
Mesh build_bow_tie_mesh(const Mesh& quads, const Pairing& pairing, const MergeOptions& options = {});

}  // namespace auxmesh
