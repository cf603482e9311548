// Internal: a copy of a Surface_mesh's halfedge connectivity in plain arrays, with the accessors
// the stripe walks and corner moves use (stripe_walk.h, bow_tie_corners.h take either). Loops
// that walk the mesh millions of times (the global pairing's annealing) read one array instead
// of Surface_mesh's property maps, whose extra indirections the compiler cannot hoist past the
// stores into a pairing. Valid while the mesh is unchanged; the mesh must have no removed
// elements (indices are positions).
#pragma once

#include "core/mesh/mesh_types.h"

#include <vector>

namespace auxmesh::internal {

class FlatConnectivity {
 public:
  explicit FlatConnectivity(const Mesh& mesh) : halfedges_(mesh.number_of_halfedges()), face_halfedge_() {
    for (Halfedge h : mesh.halfedges())
      halfedges_[h.idx()] = {mesh.next(h), mesh.prev(h), mesh.target(h), mesh.face(h)};
    face_halfedge_.reserve(mesh.number_of_faces());
    for (Face f : mesh.faces()) face_halfedge_.push_back(mesh.halfedge(f));
  }

  Halfedge next(Halfedge h) const { return halfedges_[h.idx()].next; }
  Halfedge prev(Halfedge h) const { return halfedges_[h.idx()].prev; }
  // Surface_mesh stores a halfedge and its opposite side by side, an edge as the pair.
  static Halfedge opposite(Halfedge h) { return Halfedge(h.idx() ^ 1u); }
  static Edge edge(Halfedge h) { return Edge(h); }
  Vertex target(Halfedge h) const { return halfedges_[h.idx()].target; }
  Vertex source(Halfedge h) const { return target(opposite(h)); }
  Face face(Halfedge h) const { return halfedges_[h.idx()].face; }
  bool is_border(Halfedge h) const { return face(h) == Face(); }
  Halfedge halfedge(Face f) const { return face_halfedge_[f.idx()]; }

  // The halfedges of f from halfedge(f) on, in the order of CGAL::halfedges_around_face.
  class FaceHalfedges {
   public:
    struct Iterator {
      const FlatConnectivity* mesh;
      Halfedge first, h;  // h is null at the end
      Halfedge operator*() const { return h; }
      Iterator& operator++() {
        h = mesh->next(h);
        if (h == first) h = Halfedge();
        return *this;
      }
      bool operator!=(const Iterator& other) const { return h != other.h; }
    };
    Iterator begin() const { return {mesh_, first_, first_}; }
    Iterator end() const { return {mesh_, first_, Halfedge()}; }

   private:
    friend class FlatConnectivity;
    FaceHalfedges(const FlatConnectivity* mesh, Halfedge first) : mesh_(mesh), first_(first) {}
    const FlatConnectivity* mesh_;
    Halfedge first_;
  };
  FaceHalfedges halfedges_around_face(Face f) const { return {this, halfedge(f)}; }

 private:
  struct HalfedgeRecord {
    Halfedge next, prev;
    Vertex target;
    Face face;
  };
  std::vector<HalfedgeRecord> halfedges_;
  std::vector<Halfedge> face_halfedge_;
};

}  // namespace auxmesh::internal
