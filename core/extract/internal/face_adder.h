// Internal: Surface_mesh::add_face (CGAL::Euler::add_face) without its allocations, for meshes
// built face by face (the bow tie meshes).
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstdint>
#include <utility>
#include <vector>

namespace auxmesh::internal {

// CGAL::Euler::add_face (CGAL 5.5), step for step, with its scratch space kept from one face to
// the next and repeated corners found without sorting a copy: the same mesh, halfedge for
// halfedge (the edges' order, each vertex's and face's halfedge, the border's links), as
// Surface_mesh::add_face gives. A face that cannot be added leaves the mesh unchanged and gives a
// null face, as there.
class FaceAdder {
 public:
  Face add(Mesh& mesh, const std::vector<Vertex>& vertices);

 private:
  std::vector<Vertex> sorted_;
  std::vector<Halfedge> halfedges_;
  std::vector<char> is_new_;
  std::vector<std::pair<Halfedge, Halfedge>> next_cache_;
};

// The faces corners[starts[f]] ... corners[starts[f + 1] - 1] (vertex indices; f = 0, 1, ...)
// written into `mesh`, which has its vertices and no edges or faces, in one pass: every array
// sized once and filled directly, the same mesh, halfedge for halfedge, as adding the faces one
// by one with FaceAdder (or Surface_mesh::add_face) gives. That holds where the result is a
// 2-manifold mesh (each edge with at most one face on either side, the faces around each vertex
// one fan) of `edge_count` edges (known from its Euler characteristic). Where it would not be
// (or a face repeats a corner or has fewer than three, or the edges are more or fewer), returns
// false and leaves `mesh` with its vertices only: add the faces one by one there, which decides
// what is refused.
bool add_faces_in_one_pass(Mesh& mesh, const std::vector<std::uint32_t>& corners,
                           const std::vector<std::uint32_t>& starts, std::size_t edge_count);

}  // namespace auxmesh::internal
