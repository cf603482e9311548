// Fewer singular vertices by edge rotations in a quad-dominant mesh (Blossom-Quad's topological
// clean-up, in its simplest form): the edge between two quads is turned to one of the hexagon's
// two other diagonals when that brings the valences nearer to 4 (3 on the boundary) and both new
// quads are convex and face the same way as before. Every rotation keeps a valid mesh with the
// same vertices and topology.
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace auxmesh::internal {

/// \pre `mesh` is a valid polygon mesh; `is_feature(a, b)` tells whether the edge between vertex
///      indices a and b must stay. \returns the number of rotations made.
std::size_t rotate_quad_edges(Mesh& mesh, const std::function<bool(std::size_t, std::size_t)>& is_feature);

}  // namespace auxmesh::internal
