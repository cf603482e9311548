#include "core/remesh/quad_mesh_quality.h"

#include "core/remesh/internal/relax_quads.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auxmesh {

QuadMeshQuality measure_quad_mesh(const Mesh& m) {
  QuadMeshQuality q;
  for (Vertex v : m.vertices()) {
    ++q.vertices;
    const std::size_t valence = m.degree(v);
    const bool regular = m.is_border(v) ? (valence == 3 || valence == 2) : valence == 4;
    q.irregular_vertices += regular ? 0 : 1;
  }
  q.regular_fraction = q.vertices ? 1.0 - double(q.irregular_vertices) / q.vertices : 0;
  double sum = 0;
  std::size_t edges = 0;
  q.edge_min = std::numeric_limits<double>::infinity();
  for (Edge e : m.edges()) {
    const double length = std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
    sum += length, ++edges;
    q.edge_min = std::min(q.edge_min, length), q.edge_max = std::max(q.edge_max, length);
  }
  q.edge_mean = edges ? sum / edges : 0;
  if (!edges) q.edge_min = 0;
  for (Face f : m.faces()) {
    q.non_convex_faces += internal::is_convex_face(m, f) ? 0 : 1;
    for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const Vector u = m.point(m.source(h)) - m.point(m.target(h));
      const Vector w = m.point(m.target(m.next(h))) - m.point(m.target(h));
      const double c = (u * w) / std::sqrt(u.squared_length() * w.squared_length());
      const double angle = std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
      q.smallest_corner_deg = std::min(q.smallest_corner_deg, angle);
      q.largest_corner_deg = std::max(q.largest_corner_deg, angle);
    }
  }
  return q;
}

}  // namespace auxmesh
