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
// The samples come face by face, so each search starts from the previous sample's closest face
// (the tree's own start, a nearest stored point, costs a k-d tree search and a loose first
// bound), unless the sample is far from the previous one (a jump to another face's samples);
// most searches are settled by a walk over the faces around that face, without the tree.
std::pair<double, double> one_sided(const Mesh& from, const internal::SurfaceProjection& to, double spacing) {
  std::vector<Point> samples;
  PMP::sample_triangle_mesh(from, std::back_inserter(samples),
                            CGAL::parameters::use_grid_sampling(true)
                                .grid_spacing(spacing)
                                .do_sample_vertices(true)
                                .do_sample_edges(true)
                                .do_sample_faces(true));
  double worst = 0, sum = 0;
  const double near2 = 4 * spacing * spacing;
  Point previous = CGAL::ORIGIN;
  Face previous_face;
  internal::SurfaceProjection::WalkMemory memory;
  for (const Point& p : samples) {
    const Face near = CGAL::squared_distance(p, previous) <= near2 ? previous_face : Face();
    const internal::SurfaceProjection::Nearest closest = to.nearest_by_walk(p, near, near, memory);
    const double d = std::sqrt(CGAL::squared_distance(p, closest.point));
    worst = std::max(worst, d), sum += d;
    previous = p, previous_face = closest.face;
  }
  return {worst, samples.empty() ? 0.0 : sum / samples.size()};
}

}  // namespace

SurfaceDistance surface_distance(const Mesh& a, const Mesh& b, double spacing) {
  const Mesh tb = triangulated(b);
  return surface_distance(a, tb, internal::SurfaceProjection(tb), spacing);
}

SurfaceDistance surface_distance(const Mesh& a, const Mesh& b, const internal::SurfaceProjection& surface_b,
                                 double spacing) {
  const Mesh ta = triangulated(a);
  const auto [ab, mean_ab] = one_sided(ta, surface_b, spacing);
  const auto [ba, mean_ba] = one_sided(b, internal::SurfaceProjection(ta), spacing);
  SurfaceDistance d{std::max(ab, ba), 0.5 * (mean_ab + mean_ba), 0};
  for (Face f : a.faces()) d.faces_against += internal::faces_against(internal::corners_of(a, f), surface_b) ? 1 : 0;
  return d;
}

}  // namespace auxmesh
