#include "core/remesh/internal/triangulate.h"

#include "core/mesh/errors.h"

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <vector>

namespace auxmesh::internal {
namespace {

// A corner whose diagonals to the face's other corners are not edges of the mesh yet.
Halfedge fan_apex(const Mesh& m, Face f) {
  std::vector<Halfedge> around;
  for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) around.push_back(h);
  const std::size_t k = around.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Vertex apex = m.target(around[i]);
    bool free = true;
    for (std::size_t j = 2; j + 1 < k && free; ++j)
      free = !CGAL::halfedge(apex, m.target(around[(i + j) % k]), m).second;
    if (free) return around[i];
  }
  return Halfedge();
}

}  // namespace

void triangulate_polygons(Mesh& m) {
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  std::vector<Face> left;
  for (Face f : m.faces())
    if (m.degree(f) > 3) left.push_back(f);
  for (Face f : left) {
    const Halfedge apex = fan_apex(m, f);
    if (apex == Halfedge())
      throw InvalidInputError("face " + std::to_string(f.idx()) +
                              " cannot be cut into triangles without repeating an edge");
    // Cut off the triangle after the apex until one is left; `apex` stays in the rest.
    while (m.degree(m.face(apex)) > 3) CGAL::Euler::split_face(apex, m.next(m.next(apex)), m);
  }
}

}  // namespace auxmesh::internal
