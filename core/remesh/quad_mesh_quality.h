// Measures of a quad mesh that tell how well it will pair into bow ties: singular vertices
// (each starts a lane of gap faces), edge lengths, and faces that are folded or degenerate.
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstddef>

namespace auxmesh {

struct QuadMeshQuality {
  std::size_t vertices = 0;
  std::size_t irregular_vertices = 0;  // interior valence != 4, boundary valence != 3 (a corner of 2 counts as regular)
  double regular_fraction = 0;
  double edge_mean = 0, edge_min = 0, edge_max = 0;
  std::size_t non_convex_faces = 0;  // not convex in the plane of their own normal (folded or degenerate)
  double smallest_corner_deg = 180, largest_corner_deg = 0;
};

/// \pre `mesh` is a valid polygon Surface_mesh.
QuadMeshQuality measure_quad_mesh(const Mesh& mesh);

}  // namespace auxmesh
