// The paper's extraction (Algorithm 3.1): pair neighbouring quads into bow ties along stripes,
// then build the bow tie mesh with the merging operator (see ../shared/method.md).
#pragma once

#include "core/mesh_types.h"

#include <cstdint>
#include <optional>

namespace auxmesh {

struct PairingOptions {
  int restarts = 16;                     // searches from random start quads; the best is kept
  std::uint64_t seed = 1;                // seeds the random starts: same seed, same result
  std::optional<std::size_t> start_face; // first search starts here (face index) if given
  std::optional<std::size_t> pair_face;  // ... paired with this edge neighbour if given
};

struct PairingResult {
  std::size_t quads = 0;
  std::size_t paired_quads = 0;             // quads in a bow tie
  std::size_t internally_paired_quads = 0;  // quads just below an internal bow tie
  std::size_t bow_ties = 0;
  std::size_t internal_bow_ties = 0;
  int restarts = 0;
  std::uint64_t seed = 0;
  int best_restart = 0;                     // which restart was kept (0-based)
};

// Runs the search and leaves the kept pairing in quads' property maps: prop::bow_tie_id
// (bow tie index or -1) and prop::internally_paired.
// Preconditions: quads is a valid, pure-quad Surface_mesh (see build_checked_mesh).
// Throws InvalidInputError for a start/pair face that does not exist or is not a neighbour.
PairingResult find_bow_tie_pairing(Mesh& quads, const PairingOptions& options = {});

struct MergeOptions {
  double shared_attraction = 3.0 / 8.0;    // ends of the shared edge move this fraction of it
  double opposite_attraction = 1.0 / 8.0;  // ends of the opposite edges move this fraction of them
};

// Builds the bow tie mesh of a paired quad mesh: a valid 2-manifold polygon mesh over the same
// surface (same components, boundary loops, Euler characteristic) whose faces carry
// prop::face_kind. Unpaired faces (and non-quads) become gap faces.
// Throws InvalidInputError for attractions outside (0, 1/2), TopologyError if the result would
// not be a valid mesh (a bug: it is checked rather than assumed).
Mesh build_bow_tie_mesh(const Mesh& paired_quads, const MergeOptions& options = {});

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
  double seconds = 0;  // search plus bow tie mesh, without any file I/O
};

// Pairing search plus bow tie mesh in one call, on a copy of quads.
ExtractResult extract_bow_ties(const Mesh& quads, const ExtractOptions& options = {});

}  // namespace auxmesh
