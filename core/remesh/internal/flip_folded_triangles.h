// Isotropic triangles folded against the surface they approximate, turned back by edge flips.
// Where the input is thinner than the edge length, or turns sharply between two feature lines,
// CGAL's isotropic remeshing can join a triangle across it that faces sideways or inwards (its
// normal against the surface's at the point closest to its centre, as surface_distance counts a
// fold); every quad split from it later would be folded too. An edge of such a triangle is
// flipped when the two new triangles are fewer folded than the two old ones, face the same way
// as each other and keep their corners at 15 degrees or more. Sharp and border edges stay.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/surface_projection.h"

#include <cstddef>
#include <vector>

namespace auxmesh::internal {

struct FoldFlips {
  std::size_t flipped_edges = 0;
  std::size_t folded_left = 0;  // triangles still folded (where the input folds or crosses itself)
};

/// \pre `triangles` is a valid triangle mesh without removed elements; `feature_edge` per edge
///      index (those edges are never flipped). A flip keeps the vertices, the edge indices and the
///      topology.
FoldFlips flip_folded_triangles(Mesh& triangles, const std::vector<bool>& feature_edge,
                                const SurfaceProjection& surface, int rounds = 4);

}  // namespace auxmesh::internal
