// Internal: the fixed halfedge walks between neighbouring bow ties, shared by the greedy search
// and the global pairing. A bow tie is its shared halfedge h, oriented up its stripe, in its first
// face q = face(h); with q = (a, b, c, d) and h = a->b, the next bow tie up the stripe lies across
// q's side edge b->c, the one down across d->a, the neighbouring stripes across the opposite edges.
#pragma once

#include "core/mesh/mesh_types.h"

#include <deque>
#include <utility>
#include <vector>

namespace auxmesh::internal {

// Each takes the Mesh or a copy of its connectivity with the same accessors (`M`).

// The shared halfedge of the next bow tie up the stripe, or a null halfedge at a border.
template <class M>
inline Halfedge step_up(const M& mesh, Halfedge h) {
  const Halfedge side = mesh.opposite(mesh.next(h));
  return mesh.is_border(side) ? Halfedge() : mesh.next(side);
}

// The shared halfedge of the next bow tie down the stripe, or a null halfedge at a border.
template <class M>
inline Halfedge step_down(const M& mesh, Halfedge h) {
  const Halfedge side = mesh.opposite(mesh.prev(h));
  return mesh.is_border(side) ? Halfedge() : mesh.prev(side);
}

// GETOPPOSITESIDENEIGHBOR for the neighbouring stripes: the bow tie whose face shares the
// opposite edge of q (left) or of r = face(opposite(h)) (right), oriented like h.
template <class M>
inline Halfedge stripe_left(const M& mesh, Halfedge h) {
  const Halfedge across = mesh.opposite(mesh.next(mesh.next(h)));
  if (mesh.is_border(across)) return Halfedge();
  return mesh.opposite(mesh.next(mesh.next(across)));
}
template <class M>
inline Halfedge stripe_right(const M& mesh, Halfedge h) {
  const Halfedge across = mesh.opposite(mesh.next(mesh.next(mesh.opposite(h))));
  if (mesh.is_border(across)) return Halfedge();
  return mesh.next(mesh.next(across));
}

// A first-in first-out queue of halfedges in one vector, for grow_stripes on hot paths: unlike a
// std::deque it allocates nothing once grown, and pushing and popping are an index each.
// (Growing is out of line so that a push stays small enough for GCC to inline into the walk.)
class HalfedgeQueue {
 public:
  bool empty() const { return head_ == tail_; }
  Halfedge front() const { return items_[head_]; }
  void pop_front() { ++head_; }
  void push_back(Halfedge h) {
    if (tail_ == items_.size()) grow();
    items_[tail_++] = h;
  }
  void clear() { head_ = tail_ = 0; }

 private:
  [[gnu::noinline]] void grow() { items_.resize(2 * items_.size() + 64); }
  std::vector<Halfedge> items_;
  std::size_t head_ = 0, tail_ = 0;
};

// FINDBOWTIES: grows the stripe through each seed up and down until it closes or stops, then the
// stripes beside each of its bow ties, breadth first (a queue instead of recursion, so deep
// meshes cannot overflow the stack). `can_pair(h)` says whether the bow tie h may be added,
// `pair(h)` adds it; `seeds` (a std::deque or a HalfedgeQueue) is consumed. `stripe` is scratch
// space (reused on hot paths).
template <class M, class Queue, class CanPair, class Pair>
void grow_stripes(const M& mesh, Queue& seeds, CanPair&& can_pair, Pair&& pair, std::vector<Halfedge>& stripe) {
  while (!seeds.empty()) {
    const Halfedge s = seeds.front();
    seeds.pop_front();
    if (!can_pair(s)) continue;
    stripe.clear();
    pair(s);
    stripe.push_back(s);
    for (Halfedge h = step_up(mesh, s); can_pair(h); h = step_up(mesh, h)) {
      pair(h);
      stripe.push_back(h);
    }
    for (Halfedge h = step_down(mesh, s); can_pair(h); h = step_down(mesh, h)) {
      pair(h);
      stripe.push_back(h);
    }
    for (Halfedge h : stripe) {
      const Halfedge left = stripe_left(mesh, h), right = stripe_right(mesh, h);
      if (can_pair(left)) seeds.push_back(left);
      if (can_pair(right)) seeds.push_back(right);
    }
  }
}
template <class CanPair, class Pair>
void grow_stripes(const Mesh& mesh, std::deque<Halfedge>& seeds, CanPair&& can_pair, Pair&& pair) {
  std::vector<Halfedge> stripe;
  grow_stripes(mesh, seeds, std::forward<CanPair>(can_pair), std::forward<Pair>(pair), stripe);
}

}  // namespace auxmesh::internal
