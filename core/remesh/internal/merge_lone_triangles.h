// Lone triangles of a quad-dominant mesh merged where two meet (each leaves a valence-3 vertex
// when split into quads): two triangles sharing an edge become a quad, and two triangles on two
// sides of one quad make a hexagon that is split into two quads by one of its diagonals. Taken
// where that leaves fewer irregular vertices after the split (or valences nearer 4) and worse
// on neither count, and the new faces are convex, face the same way and have no corner under
// 30 degrees; feature edges stay. The triangle pairing leaves such triangles where it could not
// pair them (a fold, or an interior vertex left with two faces); the rotations that move lone
// triangles (rotate_quad_edges) bring more of them together.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/surface_projection.h"

#include <cstddef>
#include <functional>

namespace auxmesh::internal {

struct LoneTriangleMerges {
  std::size_t into_a_quad = 0;    // pairs of neighbouring triangles
  std::size_t across_a_quad = 0;  // pairs on two sides of a quad
};

/// \pre `mesh` is a valid polygon mesh of triangles and quads; `is_feature(a, b)` tells whether
///      the edge between vertex indices a and b must stay; the new faces must lie on `surface`
///      (as rotate_quad_edges). Keeps the vertices and topology.
LoneTriangleMerges merge_lone_triangles(Mesh& mesh, const std::function<bool(std::size_t, std::size_t)>& is_feature,
                                        const SurfaceProjection& surface);

}  // namespace auxmesh::internal
