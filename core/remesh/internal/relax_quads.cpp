#include "core/remesh/internal/relax_quads.h"

#include <algorithm>
#include <cmath>

namespace auxmesh::internal {
namespace {

std::vector<Point> corners_of(const Mesh& m, Face f) {
  std::vector<Point> corners;
  for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) corners.push_back(m.point(v));
  return corners;
}

// The corners with vertex `moved` at `at`.
std::vector<Point> corners_of(const Mesh& m, Face f, Vertex moved, const Point& at) {
  std::vector<Point> corners;
  for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) corners.push_back(v == moved ? at : m.point(v));
  return corners;
}

Vector newell(const std::vector<Point>& c) {
  double x = 0, y = 0, z = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Point& p = c[i];
    const Point& q = c[(i + 1) % c.size()];
    x += (p.y() - q.y()) * (p.z() + q.z());
    y += (p.z() - q.z()) * (p.x() + q.x());
    z += (p.x() - q.x()) * (p.y() + q.y());
  }
  return Vector(x, y, z);
}

}  // namespace

FaceShape shape_of_polygon(const std::vector<Point>& c) {
  FaceShape s;
  s.normal = newell(c);
  const std::size_t k = c.size();
  for (std::size_t i = 0; i < k; ++i) {
    const Vector in = c[i] - c[(i + k - 1) % k], out = c[(i + 1) % k] - c[i];
    if (CGAL::cross_product(in, out) * s.normal <= 0) s.convex = false;
    const Vector u = c[(i + k - 1) % k] - c[i];
    const double cosine = (u * out) / std::sqrt(u.squared_length() * out.squared_length());
    s.sharpest = std::min(s.sharpest, std::acos(std::clamp(cosine, -1.0, 1.0)) * 180 / M_PI);
  }
  return s;
}

Point mean_point(const std::vector<Point>& points) {
  Vector sum(0, 0, 0);
  for (const Point& p : points) sum = sum + (p - CGAL::ORIGIN);
  return CGAL::ORIGIN + sum / double(points.size());
}

bool is_convex_face(const Mesh& m, Face f) { return shape_of_polygon(corners_of(m, f)).convex; }

void relax_quads(Mesh& m, const std::vector<bool>& fixed, const SurfaceProjection& surface, double edge_length,
                 int sweeps) {
  // Each face's reference is the input surface's normal where the face lies, so that a face the
  // earlier steps turned over can be turned back and no other is turned over.
  std::vector<Vector> reference(m.number_of_faces());
  for (Face f : m.faces()) reference[f.idx()] = surface.closest(mean_point(corners_of(m, f))).normal;
  const double max_gap2 = 0.25 * edge_length * edge_length;
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (Vertex v : m.vertices()) {
      if (fixed[v.idx()] || m.is_border(v)) continue;
      const Point p = m.point(v);
      Vector centre_sum(0, 0, 0), normal(0, 0, 0);
      int n = 0;
      for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) {
        const auto c = corners_of(m, f);
        centre_sum = centre_sum + (mean_point(c) - CGAL::ORIGIN);
        normal = normal + reference[f.idx()];
        ++n;
      }
      normal = normal / std::sqrt(normal.squared_length());
      const Vector step = (CGAL::ORIGIN + centre_sum / n) - p;
      Point target = p + (step - (step * normal) * normal);
      const SurfaceProjection::Hit hit = surface.closest(target);
      if (CGAL::squared_distance(hit.point, target) <= max_gap2 && hit.normal * normal > 0) target = hit.point;
      bool keep = true;
      for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) {
        const FaceShape before = shape_of_polygon(corners_of(m, f));
        const FaceShape after = shape_of_polygon(corners_of(m, f, v, target));
        const Vector& r = reference[f.idx()];
        const double facing_before = before.normal * r / std::sqrt(before.normal.squared_length());
        const double facing_after = after.normal * r / std::sqrt(after.normal.squared_length());
        const bool turned = facing_after <= 0 && facing_after < facing_before;
        if (!after.convex || turned || after.sharpest < std::min(before.sharpest, 30.0)) {
          keep = false;
          break;
        }
      }
      if (keep) m.point(v) = target;
    }
  }
}

}  // namespace auxmesh::internal
