// Fewer singular vertices by edge rotations in a quad-dominant mesh (Blossom-Quad's topological
// clean-up, in its simplest form): the edge between two quads is turned to one of the hexagon's
// two other diagonals, and the edge between a quad and a lone triangle to one of the pentagon's
// other diagonals (the triangle moves over by a corner), when that leaves fewer irregular
// vertices in the mesh split into quads later, or valences nearer 4 (3 on the boundary), and
// worse on neither count; both new faces must be convex, face the same way as before and keep
// their corners at 30 degrees or more. Every rotation keeps a valid mesh with the same vertices,
// the same number of triangles and the same topology.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/surface_projection.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace auxmesh::internal {

/// \pre `mesh` is a valid polygon mesh; `is_feature(a, b)` tells whether the edge between vertex
///      indices a and b must stay; `surface` is the surface the mesh approximates (the new faces
///      must lie on it). \returns the number of rotations made.
std::size_t rotate_quad_edges(Mesh& mesh, const std::function<bool(std::size_t, std::size_t)>& is_feature,
                              const SurfaceProjection& surface);

}  // namespace auxmesh::internal
