#include "core/remesh/surface_distance.h"

#include "core/remesh/internal/relax_quads.h"
#include "core/remesh/internal/surface_projection.h"
#include "core/remesh/internal/triangulate.h"

#include <CGAL/Polygon_mesh_processing/distance.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace auxmesh {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;

Mesh triangulated(const Mesh& m) {
  Mesh t = m;
  internal::triangulate_polygons(t);
  return t;
}

// Hausdorff and mean of the distances from points sampled on `from` to `to`.
// Grid sampling: deterministic, and spread evenly over each face.
std::pair<double, double> one_sided(const Mesh& from, const Mesh& to, double spacing) {
  std::vector<Point> samples;
  PMP::sample_triangle_mesh(from, std::back_inserter(samples),
                            CGAL::parameters::use_grid_sampling(true)
                                .grid_spacing(spacing)
                                .do_sample_vertices(true)
                                .do_sample_edges(true)
                                .do_sample_faces(true));
  const internal::SurfaceProjection projection(to);
  double worst = 0, sum = 0;
  for (const Point& p : samples) {
    const double d = std::sqrt(projection.squared_distance(p));
    worst = std::max(worst, d), sum += d;
  }
  return {worst, samples.empty() ? 0.0 : sum / samples.size()};
}

}  // namespace

SurfaceDistance surface_distance(const Mesh& a, const Mesh& b, double spacing) {
  const Mesh ta = triangulated(a), tb = triangulated(b);
  const auto [ab, mean_ab] = one_sided(ta, tb, spacing);
  const auto [ba, mean_ba] = one_sided(tb, ta, spacing);
  SurfaceDistance d{std::max(ab, ba), 0.5 * (mean_ab + mean_ba), 0};
  const internal::SurfaceProjection surface_b(tb);
  for (Face f : a.faces()) {
    std::vector<Point> corners;
    for (Vertex v : CGAL::vertices_around_face(a.halfedge(f), a)) corners.push_back(a.point(v));
    const internal::FaceShape shape = internal::shape_of_polygon(corners);
    d.faces_against += shape.normal * surface_b.closest(internal::mean_point(corners)).normal <= 0 ? 1 : 0;
  }
  return d;
}

}  // namespace auxmesh
