// The pairing of quads into bow ties: the paper's greedy search (Algorithm 3.1), stripe after
// stripe from several random starts, and by default a global improvement of its result
// (docs/method.md).
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace auxmesh {

enum class PairingMethod {
  greedy,  // the paper's search alone
  global,  // the greedy result, then whole phase domains and seams re-paired where that is better
};

struct PairingOptions {
  PairingMethod method = PairingMethod::global;  // never fewer paired or internally paired than greedy
  int restarts = 16;       // searches from random starts; the best is kept (none after one that pairs all internally)
  std::uint64_t seed = 1;  // seeds the random starts: same seed, same result
  // global: strict searches from the kept restart and from up to starts - 1 other restarts that
  // internally pair more quads; the best is annealed too if it beats the kept one's (never fewer
  // internally paired quads than starts = 1, nor paired quads than greedy; up to 2.3x its time)
  std::size_t starts = 4;
  // Threads for the restarts, the bound and the global pairing's starts (0: the hardware's). The
  // result does not depend on it: the same mesh, options and seed give the same pairing.
  std::size_t threads = 0;
  std::optional<std::size_t> start_face;  // first search starts here (face index) if given
  std::optional<std::size_t> pair_face;   // ... paired with this edge neighbour if given
};

struct PairingResult {
  std::size_t quads = 0;
  std::size_t paired_quads = 0;                   // quads in a bow tie
  std::size_t internally_paired_quads = 0;        // quads just below an internal bow tie
  std::size_t internally_paired_upper_bound = 0;  // no pairing of this mesh has more (proven)
  std::size_t greedy_paired_quads = 0;            // the greedy search's counts (global starts there)
  std::size_t greedy_internally_paired_quads = 0;
  std::size_t bow_ties = 0;
  std::size_t internal_bow_ties = 0;
  int restarts = 0;
  std::uint64_t seed = 0;
  std::size_t starts = 0;  // PairingOptions::starts
  int best_restart = 0;    // which restart was kept (0-based)
  PairingMethod method = PairingMethod::greedy;
  std::size_t global_moves = 0;  // moves the global pairing kept (0 for greedy)
};

class Pairing;

/// The method's name in reports and on the command line ("greedy", "global").
const char* to_string(PairingMethod method);

/// Runs the search (and with PairingMethod::global the improvement) and leaves the kept pairing in the property maps of
/// `quads` (prop::bow_tie_id, prop::bow_tie_up, prop::internally_paired). \pre `quads` is a valid polygon Surface_mesh
/// (see build_checked_mesh); non-quads stay unpaired. \throws InvalidOptionError naming restarts, starts, start_face or
/// pair_face for a value that is out of
///         range, not a quad or not an edge neighbour.
/// \post the returned handle holds the same pairing; it is valid while `quads` lives and is not changed.
Pairing find_bow_tie_pairing(Mesh& quads, const PairingOptions& options = {});

/// The same search, leaving `quads` as it is (no property maps): the handle alone holds the pairing.
Pairing find_bow_tie_pairing(const Mesh& quads, const PairingOptions& options = {});

/// The pairing a search left in a quad mesh, and its counts. Only find_bow_tie_pairing makes
/// one, so a mesh that was never paired cannot be handed on as if it were.
// An internal bow tie: it forms around interior vertex `center` (valence 4) from the two
// "edge gaps" of edges `edges[0]` and `edges[1]`, where the opposite-edge corners of four bow
// ties meet; `below` are the two quads whose upper corner (along their stripe) is `center`.
struct InternalBowTieSite {
  Vertex center;
  Edge edges[2];
  Face below[2];
};

class Pairing {
 public:
  const Mesh& quads() const { return *quads_; }
  const PairingResult& counts() const { return counts_; }
  /// The bow tie's shared edge oriented along its stripe ("upwards"), as a halfedge of the bow
  /// tie's first face; the same on both faces. Null for an unpaired face.
  Halfedge up(Face f) const { return up_[f.idx()]; }
  /// Index of f's bow tie, or -1.
  int bow_tie(Face f) const { return bow_tie_[f.idx()]; }
  /// Whether f is just below an internal bow tie.
  bool internally_paired(Face f) const { return internally_paired_[f.idx()] != 0; }
  /// Where the internal bow ties form, as internal::find_internal_bow_tie_sites finds them on
  /// this pairing (kept from the search, so that the bow tie mesh need not look again).
  const std::vector<InternalBowTieSite>& internal_bow_tie_sites() const { return internal_bow_tie_sites_; }

 private:
  friend Pairing find_bow_tie_pairing(const Mesh&, const PairingOptions&);
  Pairing(const Mesh& quads, const PairingResult& counts) : quads_(&quads), counts_(counts) {}

  const Mesh* quads_;
  PairingResult counts_;
  std::vector<int> bow_tie_;  // per face index, as the maps of find_bow_tie_pairing(Mesh&, ...)
  std::vector<Halfedge> up_;
  std::vector<char> internally_paired_;
  std::vector<InternalBowTieSite> internal_bow_tie_sites_;
};

// Declared after Pairing: clang refuses a deleted definition with an incomplete result type.
Pairing find_bow_tie_pairing(Mesh&& quads, const PairingOptions& options = {}) = delete;  // would dangle

}  // namespace auxmesh
