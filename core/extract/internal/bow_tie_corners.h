// Internal: where the corners of paired quads go under the merging operator, and where internal
// bow ties form. Shared by the pairing search (to count) and the bow tie mesh (to build).
#pragma once

#include "core/extract/find_bow_tie_pairing.h"
#include "core/mesh/mesh_types.h"

#include <vector>

namespace auxmesh::internal {

// A pairing, indexed by face index: the bow tie's canonical shared halfedge (oriented along the
// stripe, in the bow tie's first face), or a null halfedge for an unpaired face.
using BowTieUp = std::vector<Halfedge>;

// The halfedge out of v along which the corner of face f at v moves (ends of the shared edge
// move along it, ends of the opposite edge along that), or a null halfedge when f is unpaired.
// Inline (with on_shared_edge and incoming_ccw): the inner loops of the search, the global
// pairing and the bow tie mesh call them per corner. `M` is the Mesh or a copy of its
// connectivity with the same accessors (the global pairing's flat arrays).
// Always inlined: GCC stops inlining it into the global pairing's credit count once that file
// grows, which costs 8 % of the pairing's instructions.
template <class M>
[[gnu::always_inline]] inline Halfedge corner_move(const M& mesh, const BowTieUp& up, Face f, Vertex v) {
  const Halfedge h = up[f.idx()];
  if (h == Halfedge()) return Halfedge();
  const Halfedge shared = mesh.face(h) == f ? h : mesh.opposite(h);
  if (mesh.source(shared) == v) return shared;
  if (mesh.target(shared) == v) return mesh.opposite(shared);
  const Halfedge opposite_edge = mesh.next(mesh.next(shared));
  if (mesh.source(opposite_edge) == v) return opposite_edge;
  if (mesh.target(opposite_edge) == v) return mesh.opposite(opposite_edge);
  return Halfedge();  // not reached for a quad
}

// True when halfedge h lies on the shared edge of a bow tie.
template <class M>
inline bool on_shared_edge(const M& mesh, const BowTieUp& up, Halfedge h) {
  if (mesh.is_border(h)) h = mesh.opposite(h);
  const Halfedge u = up[mesh.face(h).idx()];
  return u != Halfedge() && mesh.edge(u) == mesh.edge(h);
}

// The halfedges with target v, one per incident face, in counter-clockwise order around v (as
// seen from outside). For a border vertex the list starts with the face just after the border,
// wherever v's own halfedge is: Surface_mesh keeps a border one there when it adds faces, but
// CGAL::Euler::join_face (the singularity cancellation's rotations) sets it to a halfedge of the
// joined face, and a walk from a face in the middle of the fan stops at the border short of the
// faces before it (the vase at a 26 mm cell lost corners of 5 vertex gaps: a bow tie mesh of
// Euler characteristic -1 from quads of 0).
// Fills `result` (cleared first; reused to spare allocations on hot paths).
inline void incoming_ccw(const Mesh& mesh, Vertex v, std::vector<Halfedge>& result) {
  // From `start` counter-clockwise, until the fan closes (a null halfedge returned) or the
  // border comes (the border halfedge out of v returned).
  const auto walk = [&](Halfedge start) {
    result.clear();
    Halfedge h = start;
    do {
      result.push_back(h);
      const Halfedge across = mesh.opposite(h);
      if (mesh.is_border(across)) return across;
      h = mesh.prev(across);
    } while (h != start);
    return Halfedge();
  };
  Halfedge start = mesh.halfedge(v);  // incoming
  if (mesh.is_border(start)) start = mesh.prev(mesh.opposite(start));
  const Halfedge border_out = walk(start);
  if (border_out == Halfedge()) return;  // inside: any start
  // The face just after the border: the one of the border halfedge into v, across.
  const Halfedge first = mesh.prev(mesh.opposite(mesh.prev(border_out)));
  if (first != start) walk(first);
}

using auxmesh::InternalBowTieSite;  // declared with Pairing, which keeps them

std::vector<InternalBowTieSite> find_internal_bow_tie_sites(const Mesh& mesh, const BowTieUp& up);

// find_internal_bow_tie_sites for many pairings of one mesh (the search's restarts): the interior
// vertices of valence 4 and their corners are found once. Valid while the mesh is unchanged.
class InternalBowTieSiteFinder {
 public:
  explicit InternalBowTieSiteFinder(const Mesh& mesh);
  // The sites of `up`, as find_internal_bow_tie_sites gives them (`sites` is cleared first).
  void find(const BowTieUp& up, std::vector<InternalBowTieSite>& sites) const;

 private:
  const Mesh& mesh_;
  std::vector<Vertex> centers_;
  std::vector<Halfedge> corners_;  // four per center, as incoming_ccw lists them
};

}  // namespace auxmesh::internal
