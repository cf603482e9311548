#include "core/remesh/internal/relax_quads.h"

#include <algorithm>
#include <cmath>

namespace auxmesh::internal {
namespace {

// The corners, into `corners` (a buffer kept by the caller: the sweeps' inner loops would
// otherwise allocate a vector per face visited).
const std::vector<Point>& corners_of(const Mesh& m, Face f, std::vector<Point>& corners) {
  corners.clear();
  for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m)) corners.push_back(m.point(v));
  return corners;
}

// The corners with vertex `moved` at `at`.
const std::vector<Point>& corners_of(const Mesh& m, Face f, Vertex moved, const Point& at,
                                     std::vector<Point>& corners) {
  corners.clear();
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

std::vector<Point> corners_of(const Mesh& m, Face f) {
  std::vector<Point> corners;
  return corners_of(m, f, corners);
}

std::vector<Point> corners_of(const Mesh& m, Face f, Vertex moved, const Point& at) {
  std::vector<Point> corners;
  return corners_of(m, f, moved, at, corners);
}

Point mean_point(const std::vector<Point>& points) {
  Vector sum(0, 0, 0);
  for (const Point& p : points) sum = sum + (p - CGAL::ORIGIN);
  return CGAL::ORIGIN + sum / double(points.size());
}

bool is_convex_face(const Mesh& m, Face f) { return shape_of_polygon(corners_of(m, f)).convex; }

bool faces_against(const std::vector<Point>& corners, const SurfaceProjection& surface) {
  return shape_of_polygon(corners).normal * surface.closest(mean_point(corners)).normal <= 0;
}

bool faces_against(const std::vector<Point>& corners, const SurfaceProjection& surface, Face start,
                   SurfaceProjection::WalkMemory& memory) {
  return shape_of_polygon(corners).normal * surface.closest_by_walk(mean_point(corners), start, memory).normal <= 0;
}

void relax_quads(Mesh& m, const std::vector<bool>& fixed, const SurfaceProjection& surface, double edge_length,
                 int sweeps) {
  // Each face's reference is the input surface's normal where the face lies, so that a face the
  // earlier steps turned over can be turned back and no other is turned over.
  // Each search starts with a walk from the face of the last one nearby (the same answers as
  // searching the tree, see SurfaceProjection::nearest_by_walk): for a vertex, the face its last
  // search found.
  SurfaceProjection::WalkMemory memory;
  std::vector<Face> last_face(m.number_of_vertices());
  const auto closest_to_vertex = [&](Vertex v, const Point& p) {
    const SurfaceProjection::Hit hit = surface.closest_by_walk(p, last_face[v.idx()], memory);
    last_face[v.idx()] = hit.face;
    return hit;
  };
  std::vector<Vector> reference(m.number_of_faces());
  std::vector<Face> reference_face(m.number_of_faces());
  Face previous;
  for (Face f : m.faces()) {
    const SurfaceProjection::Hit hit = surface.closest_by_walk(mean_point(corners_of(m, f)), previous, memory);
    reference[f.idx()] = hit.normal, reference_face[f.idx()] = previous = hit.face;
  }
  const double max_gap2 = 0.25 * edge_length * edge_length;
  // A face is spoilt when it is folded against the surface (as surface_distance counts it) or
  // not convex; the faces spoilt before the relaxation are those it may leave spoilt.
  std::vector<Point> corners;
  const auto spoilt = [&](Face f) {
    corners_of(m, f, corners);
    return !shape_of_polygon(corners).convex || faces_against(corners, surface, reference_face[f.idx()], memory);
  };
  std::vector<Point> start(m.points().begin(), m.points().end());
  std::vector<bool> spoilt_at_start(m.number_of_faces());
  for (Face f : m.faces()) spoilt_at_start[f.idx()] = spoilt(f);
  // Moving v to `target` keeps every face around it convex, not turned (further) against the
  // surface, and no sharper than it was or than 30 degrees.
  const auto keeps_faces = [&](Vertex v, const Point& target) {
    for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) {
      const FaceShape before = shape_of_polygon(corners_of(m, f, corners));
      const FaceShape after = shape_of_polygon(corners_of(m, f, v, target, corners));
      const Vector& r = reference[f.idx()];
      const double facing_before = before.normal * r / std::sqrt(before.normal.squared_length());
      const double facing_after = after.normal * r / std::sqrt(after.normal.squared_length());
      const bool turned = facing_after <= 0 && facing_after < facing_before;
      if (!after.convex || turned || after.sharpest < std::min(before.sharpest, 30.0)) return false;
    }
    return true;
  };
  const auto mean_reference_normal = [&](Vertex v) {
    Vector normal(0, 0, 0);
    for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) normal = normal + reference[f.idx()];
    return normal / std::sqrt(normal.squared_length());
  };
  const auto movable = [&](Vertex v) { return !fixed[v.idx()] && !m.is_border(v); };
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    for (Vertex v : m.vertices()) {
      if (!movable(v)) continue;
      const Point p = m.point(v);
      Vector centre_sum(0, 0, 0);
      int n = 0;
      for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) {
        centre_sum = centre_sum + (mean_point(corners_of(m, f, corners)) - CGAL::ORIGIN);
        ++n;
      }
      const Vector normal = mean_reference_normal(v);
      const Vector step = (CGAL::ORIGIN + centre_sum / n) - p;
      // Onto the surface, or not at all: a tangential step alone leaves it, and steps add up.
      const Point tangent_target = p + (step - (step * normal) * normal);
      const SurfaceProjection::Hit hit = closest_to_vertex(v, tangent_target);
      if (CGAL::squared_distance(hit.point, tangent_target) > max_gap2 || hit.normal * normal <= 0) continue;
      if (keeps_faces(v, hit.point)) m.point(v) = hit.point;
    }
  }
  // Vertices whose moves were refused (new points the split left on a face's plane, where
  // projecting them would have folded a quad) stay off the surface; each goes as far towards
  // its closest point as the same conditions allow (all the way, half, a quarter...).
  for (int pass = 0; pass < 2; ++pass) {
    for (Vertex v : m.vertices()) {
      if (!movable(v)) continue;
      const Point p = m.point(v);
      const SurfaceProjection::Hit hit = closest_to_vertex(v, p);
      const double gap2 = CGAL::squared_distance(hit.point, p);
      if (gap2 <= 1e-12 * max_gap2 || gap2 > 16 * max_gap2 || hit.normal * mean_reference_normal(v) <= 0) continue;
      // A long move can take a face to where the surface faces another way (a small part):
      // each face must also face the surface's normal where it then lies.
      const auto faces_the_surface = [&](const Point& target) {
        for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) {
          corners_of(m, f, v, target, corners);
          const Vector normal = surface.closest_by_walk(mean_point(corners), hit.face, memory).normal;
          if (shape_of_polygon(corners).normal * normal <= 0) return false;
        }
        return true;
      };
      for (double fraction = 1; fraction > 0.1; fraction /= 2) {
        const Point target = p + fraction * (hit.point - p);
        if (keeps_faces(v, target) && faces_the_surface(target)) {
          m.point(v) = target;
          break;
        }
      }
    }
  }
  // The moves were judged against each face's reference normal, fixed at the start, and one at a
  // time; a face can still end folded against the surface where it now lies (a thin part, a
  // place where the input crosses itself). Such a face, and one left not convex by moves of
  // different corners, takes its corners back to where they started, until no face is spoilt
  // that was not before: with every corner back, each face is as it started, so this ends.
  for (bool changed = true; changed;) {
    changed = false;
    for (Face f : m.faces()) {
      if (spoilt_at_start[f.idx()] || !spoilt(f)) continue;
      for (Vertex v : CGAL::vertices_around_face(m.halfedge(f), m))
        if (m.point(v) != start[v.idx()]) m.point(v) = start[v.idx()], changed = true;
    }
  }
}

}  // namespace auxmesh::internal
