// How far two surfaces are apart: the two-sided Hausdorff distance (CGAL's
// approximate_Hausdorff_distance, both ways) and the mean distance of points sampled on each to
// the other.
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstddef>

namespace auxmesh {

struct SurfaceDistance {
  double hausdorff = 0;
  double mean = 0;  // mean of the two one-sided means
  // Faces of `a` that turn against `b`: their normal and that of b's face closest to their
  // centre more than 90 degrees apart (folded over, or the wrong way round).
  std::size_t faces_against = 0;
};

/// Samples each surface on a grid of the given spacing per face, and its vertices and edges (faces triangulated
/// as fans for the purpose; neither mesh is changed).
/// \pre both meshes are valid polygon Surface_meshes with faces; spacing > 0.
SurfaceDistance surface_distance(const Mesh& a, const Mesh& b, double spacing);

}  // namespace auxmesh
