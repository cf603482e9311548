// Every face of a polygon mesh cut into triangles: CGAL's triangulate_faces (a constrained
// Delaunay triangulation of each face), and a fan for the faces it leaves as they are (it
// gives up on some non-planar ones, e.g. pentagons of control meshes).
#pragma once

#include "core/mesh/mesh_types.h"

namespace auxmesh::internal {

/// \pre `mesh` is a valid polygon mesh. \post a valid triangle mesh with the same vertices.
/// \throws InvalidInputError when a face has no corner a fan can start from without repeating
///         an edge of the mesh.
void triangulate_polygons(Mesh& mesh);

}  // namespace auxmesh::internal
