// Every face of a polygon mesh split into quads at its edge midpoints and centre (one
// Catmull-Clark step without the smoothing): a pure-quad mesh with the same topology, new
// points moved onto the input surface where that keeps the faces the right way round.
#pragma once

#include "core/mesh/polygon_soup.h"
#include "core/remesh/internal/surface_projection.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace auxmesh::internal {

struct SplitQuads {
  PolygonSoup quads;
  std::vector<bool> on_feature;  // per point: on a boundary or sharp edge (kept in place later)
};

/// \pre `faces` is a valid oriented polygon mesh over `points`; `feature_edge(a, b)` tells
///      whether the edge between points a and b is a boundary or sharp edge.
SplitQuads split_to_quads(const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& faces,
                          const std::vector<bool>& feature_point,
                          const std::function<bool(std::size_t, std::size_t)>& feature_edge,
                          const SurfaceProjection& surface, double edge_length);

}  // namespace auxmesh::internal
