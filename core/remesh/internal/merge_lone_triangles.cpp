#include "core/remesh/internal/merge_lone_triangles.h"

#include "core/remesh/internal/split_irregularity.h"

#include <vector>

namespace auxmesh::internal {
namespace {

bool removable(const Mesh& m, Halfedge h, const std::function<bool(std::size_t, std::size_t)>& is_feature) {
  return !m.is_border(m.edge(h)) && !is_feature(m.source(h).idx(), m.target(h).idx());
}

// Each triangle is one irregular vertex of the split mesh (its centre, valence 3).
constexpr Irregularity triangle_centre{1, 1};

// The triangles on both sides of h made one quad, if that is better.
bool merged_into_a_quad(Mesh& m, Halfedge h, const SurfaceProjection& surface) {
  const Vertex a = m.source(h), b = m.target(h);
  const std::vector<Vertex> polygon = joined_polygon(m, h);
  if (polygon.size() != 4 || polygon[1] == polygon[3]) return false;
  ValenceChanges changes = valence_changes(m, {{a, -1}, {b, -1}});
  changes.reduction += triangle_centre, changes.reduction += triangle_centre;
  if (changes.leaves_valence_two || !changes.reduction.improves()) return false;
  std::vector<Point> corners;
  for (Vertex v : polygon) corners.push_back(m.point(v));
  const FaceShape shape = shape_of_polygon(corners);
  if (!shape.convex || shape.sharpest < 30 || !quarters_are_convex(corners) ||
      !lies_on_surface(surface, corners, shape.normal))
    return false;
  for (Halfedge side : {h, m.opposite(h)}) {
    std::vector<Point> triangle;
    for (Vertex v : CGAL::vertices_around_face(side, m)) triangle.push_back(m.point(v));
    if (shape_of_polygon(triangle).normal * shape.normal <= 0) return false;
  }
  CGAL::Euler::join_face(h, m);
  return true;
}

// The triangle of h, the quad across h and the triangle across k (an edge of that quad) made two
// quads, if that is better.
bool merged_across_a_quad(Mesh& m, Halfedge h, Halfedge k, const SurfaceProjection& surface) {
  std::vector<Vertex> polygon = joined_polygon(m, h);  // the triangle and the quad: a pentagon
  const Vertex apex = m.target(m.next(m.opposite(k)));
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    if (polygon[i] == m.source(k) && polygon[(i + 1) % polygon.size()] == m.target(k)) {
      polygon.insert(polygon.begin() + std::ptrdiff_t(i + 1), apex);
      break;
    }
  }
  if (polygon.size() != 6) return false;
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i + 1; j < 6; ++j)
      if (polygon[i] == polygon[j]) return false;
  std::vector<Point> corners;
  for (Vertex v : polygon) corners.push_back(m.point(v));
  bool found = false;
  Irregularity best;
  std::size_t best_from = 0;
  for (std::size_t from = 0; from < 3; ++from) {
    const Vertex p = polygon[from], q = polygon[from + 3];
    if (CGAL::halfedge(p, q, m).second) continue;
    ValenceChanges changes = valence_changes(
        m, {{m.source(h), -1}, {m.target(h), -1}, {m.source(k), -1}, {m.target(k), -1}, {p, 1}, {q, 1}});
    changes.reduction += triangle_centre, changes.reduction += triangle_centre;
    if (changes.leaves_valence_two || !changes.reduction.improves() || (found && !(best < changes.reduction)) ||
        !splits_into_good_faces(corners, from, 4, surface))
      continue;
    found = true, best = changes.reduction, best_from = from;
  }
  if (!found) return false;
  const Halfedge far_edge = m.opposite(k);  // stays valid through the first join
  CGAL::Euler::join_face(h, m);
  split_face_between(m, CGAL::Euler::join_face(far_edge, m), polygon[best_from], polygon[best_from + 3]);
  return true;
}

}  // namespace

LoneTriangleMerges merge_lone_triangles(Mesh& m, const std::function<bool(std::size_t, std::size_t)>& is_feature,
                                        const SurfaceProjection& surface) {
  LoneTriangleMerges merges;
  for (bool changed = true; changed;) {
    changed = false;
    for (Face f : m.faces()) {
      if (m.is_removed(f) || m.degree(f) != 3) continue;
      for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        if (!removable(m, h, is_feature)) continue;
        const Face g = m.face(m.opposite(h));
        if (m.degree(g) == 3 && merged_into_a_quad(m, h, surface)) {
          ++merges.into_a_quad, changed = true;
          break;
        }
        if (m.degree(g) != 4) continue;
        bool merged = false;
        for (Halfedge k : CGAL::halfedges_around_face(m.opposite(h), m)) {
          if (k == m.opposite(h) || !removable(m, k, is_feature)) continue;
          const Face t = m.face(m.opposite(k));
          if (t == f || m.degree(t) != 3) continue;
          if ((merged = merged_across_a_quad(m, h, k, surface))) break;
        }
        if (merged) {
          ++merges.across_a_quad, changed = true;
          break;
        }
      }
    }
  }
  return merges;
}

}  // namespace auxmesh::internal
