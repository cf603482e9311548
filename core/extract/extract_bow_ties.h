// The paper's extraction (Algorithm 3.1): pair neighbouring quads into bow ties along stripes,
// then build the bow tie mesh with the merging operator (docs/method.md).
#pragma once

#include "core/extract/adjust_bow_tie_corners.h"
#include "core/extract/build_bow_tie_mesh.h"
#include "core/extract/find_bow_tie_pairing.h"
#include "core/mesh/mesh_types.h"

#include <cstdint>
#include <optional>

namespace auxmesh {

struct ExtractOptions {
  PairingOptions pairing;
  MergeOptions merge;
};

struct ExtractResult {
  Mesh bow_tie_mesh;
  PairingResult pairing;
  std::size_t bow_tie_faces = 0;
  std::size_t internal_bow_tie_faces = 0;
  std::size_t gap_faces = 0;
  CornerAdjustment corners;  // what adjust_bow_tie_corners moved (nothing with merge.adjust_corners off)
  double seconds = 0;        // search plus bow tie mesh, without any file I/O
};

/// Pairing search plus bow tie mesh in one call (`quads` is left unchanged).
/// \pre `quads` is a valid polygon Surface_mesh (see build_checked_mesh); non-quads stay unpaired.
/// \throws what find_bow_tie_pairing and build_bow_tie_mesh throw: InvalidOptionError naming
///         restarts, start_face, pair_face, shared_attraction or opposite_attraction; TopologyError
///         if the bow tie mesh would not be valid (a bug).
/// \post `bow_tie_mesh` as build_bow_tie_mesh makes it, then adjust_bow_tie_corners (unless
///       merge.adjust_corners is off); the three face counts add up to its faces.
ExtractResult extract_bow_ties(const Mesh& quads, const ExtractOptions& options = {});

}  // namespace auxmesh
