// Internal: the global pairing, a local search over regions of quads (parts where two pairings
// differ, balls around lost quads, phase domains), seeded by the greedy search's pairing
// (docs/method.md, "The global pairing").
#pragma once

#include "core/extract/internal/bow_tie_corners.h"
#include "core/mesh/mesh_types.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace auxmesh::internal {

struct GlobalPairingStats {
  int passes = 0;                  // passes over all moves until none was accepted (or the cap)
  std::size_t tried_moves = 0;     // regions re-paired and evaluated
  std::size_t accepted_moves = 0;  // of those, the ones kept
};

struct GlobalPairingOptions {
  std::uint64_t seed = 1;                     // seeds the annealing: same seed, same result
  std::size_t annealing_moves_per_quad = 20;  // 0: strict local search alone
  std::size_t annealing_max_moves = 200'000;  // cap for large meshes (about 2–4 s of moves)
  // Strict searches: from `up`, and from up to starts − 1 proposals that internally pair more
  // quads than `up` (1: from `up` alone). More starts lose fewer quads (hand 362 -> 272, koala
  // 444 -> 368 with 4; docs/performance.md). PairingOptions::starts sets it.
  std::size_t starts = 4;
  // Anneal every other start whose strict result keeps both counts of `up`, not only the best one
  // and only where it beats `up`'s strict result. Never below the default (which `up` anneals as
  // alone); lost quads at seed 1 / 7 hand 272 -> 267, skull 428 -> 419, horse seed 7 478 -> 468,
  // for up to 4 annealings instead of 2 where other starts qualify (docs/performance.md).
  bool anneal_every_start = false;
  // Threads for the starts' strict searches and annealings (0: the hardware's). Each start is
  // searched alone and the results are compared in a fixed order: the result does not depend on it.
  std::size_t threads = 0;
  // The annealing in parts side by side, on the threads: quads / annealing_quads_per_part parts,
  // at most annealing_parts (0 or 1: the annealing as a whole). The parts depend on the mesh
  // alone, not on the threads. Off: 4 parts lose 2 % more quads on horse split once (9,592 quads)
  // and 2 parts 14 % on bunny_quadriflow, for about half the annealing's wall time on 2 cores
  // (docs/performance.md, "Time targets, sixth pass").
  std::size_t annealing_parts = 1;
  std::size_t annealing_quads_per_part = 2000;
};

// Improves `up`, a pairing of `mesh`, in place. A move replaces the pairing on a region: by that
// of one of the `proposals` (other pairings, e.g. the greedy search's other restarts) on a
// connected part where the two differ; by stripes grown from bow ties just outside into a ball
// of quads around a lost quad or into a whole phase domain; or one bow tie turned around. A
// move is kept only when, counted at the region's vertices, internally paired quads increase
// and paired quads do not decrease (or paired increase and internally paired do not decrease),
// so neither count can fall below the starting pairing's. Then (options.annealing_moves_per_quad
// > 0) a simulated annealing over the same kinds of moves, keeping the best pairing it meets, and
// the strict moves again. The proposals that internally pair more quads than `up` are also
// started from (options.starts), with the strict moves but no fusion; the best of them that is better
// than `up`'s strict result and keeps both of `up`'s counts is annealed too, and the better of
// the two results is kept, so the result is never below that of `up` alone (starts = 1)
// (options.anneal_every_start: every one that keeps both counts is annealed, the best kept).
// Deterministic: the same input and seed give the same output.
// \pre `up` and the proposals pair only edge-adjacent quads of `mesh`, the same halfedge on both faces.
GlobalPairingStats improve_pairing_globally(const Mesh& mesh, BowTieUp& up, const std::vector<BowTieUp>& proposals,
                                            const GlobalPairingOptions& options = {});

// How many quads the internal bow tie around v credits (0 when none forms there): the per-vertex
// form of find_internal_bow_tie_sites, so that a move is evaluated where it changed something.
// `corners` is scratch space.
int internal_bow_tie_credit(const Mesh& mesh, const BowTieUp& up, Vertex v, std::vector<Halfedge>& corners);

// The counts the search keeps for `up`, where a vertex whose star is a 2 x 2 grid takes its
// credit from a table and lost quads are read from the credited faces kept per vertex: for tests
// against internal_bow_tie_credit and the direct count.
struct KeptCounts {
  std::vector<int> credit;  // per vertex, its internal bow tie credit
  std::vector<char> lost;   // per face: a quad unpaired, or not credited by the site at its upper corner
};
KeptCounts kept_counts(const Mesh& mesh, const BowTieUp& up);

}  // namespace auxmesh::internal
