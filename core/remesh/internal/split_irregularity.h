// How irregular a quad-dominant mesh's vertices will be once every face is split into quads at
// its edge midpoints and centre (split_to_quads): a vertex keeps its valence, each midpoint has
// four faces, and each face's centre as many as the face has sides, so a triangle leaves one
// valence-3 vertex. Shared by the clean-ups that change the coarse mesh before the split.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/relax_quads.h"
#include "core/remesh/internal/surface_projection.h"

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <vector>

namespace auxmesh::internal {

struct Irregularity {
  int vertices = 0;  // irregular vertices of the split mesh (and one centre per triangle)
  int squared = 0;   // sum of (valence - ideal)^2, the ideal being 4 (3 on the boundary)
  Irregularity& operator+=(const Irregularity& o) { return vertices += o.vertices, squared += o.squared, *this; }
  // Lexicographic: fewer irregular vertices first.
  bool operator<(const Irregularity& o) const {
    return vertices != o.vertices ? vertices < o.vertices : squared < o.squared;
  }
  // As a reduction: better on one count and worse on neither. Taking changes that only lower the
  // irregular vertices made more valence-6 vertices and folds (skull: Hausdorff 0.378 -> 0.441).
  bool improves() const { return vertices >= 0 && squared >= 0 && (vertices > 0 || squared > 0); }
};

/// A vertex's irregularity with its valence changed by `change` (quad_mesh_quality counts a
/// boundary vertex of valence 2 or 3 as regular).
inline Irregularity vertex_irregularity(const Mesh& m, Vertex v, int change) {
  const int valence = int(m.degree(v)) + change;
  const bool border = m.is_border(v);
  const int ideal = border ? 3 : 4;
  const bool regular = border ? (valence == 2 || valence == 3) : valence == 4;
  return {regular ? 0 : 1, (valence - ideal) * (valence - ideal)};
}

struct ValenceChanges {
  Irregularity reduction;           // of the vertices whose valence changes
  bool leaves_valence_two = false;  // an interior vertex with fewer than three edges
};

/// The effect of removing and adding edges on their ends' irregularity; a vertex may appear
/// more than once (its changes add up).
inline ValenceChanges valence_changes(const Mesh& m, std::initializer_list<std::pair<Vertex, int>> edge_ends) {
  std::vector<std::pair<Vertex, int>> changes;
  for (const std::pair<Vertex, int>& end : edge_ends) {  // not a structured binding: clang 14 cannot capture one
    auto it = std::find_if(changes.begin(), changes.end(), [&](const auto& c) { return c.first == end.first; });
    if (it == changes.end())
      changes.push_back(end);
    else
      it->second += end.second;
  }
  ValenceChanges result;
  for (auto [v, change] : changes) {
    const Irregularity before = vertex_irregularity(m, v, 0), after = vertex_irregularity(m, v, change);
    result.reduction += {before.vertices - after.vertices, before.squared - after.squared};
    result.leaves_valence_two |= !m.is_border(v) && int(m.degree(v)) + change < 3;
  }
  return result;
}

/// The polygon the faces on both sides of h make once h's edge is removed: h's target, the rest
/// of h's face, h's source, the rest of the other face.
inline std::vector<Vertex> joined_polygon(const Mesh& m, Halfedge h) {
  std::vector<Vertex> polygon;
  for (Halfedge side : {h, m.opposite(h)}) {
    polygon.push_back(m.target(side));
    for (Halfedge k = m.next(side); m.target(k) != m.source(side); k = m.next(k)) polygon.push_back(m.target(k));
  }
  return polygon;
}

/// Whether a new face lies on the surface as the split needs it to: its centre within a fifth of
/// its mean side from the surface, where the surface faces the face's way (else the split leaves
/// its centre off the surface; a face across a hollow or a thin part: skull, Hausdorff 0.33 -> 0.65).
inline bool lies_on_surface(const SurfaceProjection& surface, const std::vector<Point>& face, const Vector& normal) {
  double perimeter = 0;
  for (std::size_t i = 0; i < face.size(); ++i)
    perimeter += std::sqrt(CGAL::squared_distance(face[i], face[(i + 1) % face.size()]));
  const double within = 0.2 * perimeter / double(face.size());
  const SurfaceProjection::Hit hit = surface.closest(mean_point(face));
  return CGAL::squared_distance(hit.point, mean_point(face)) <= within * within && hit.normal * normal > 0;
}

/// Whether the quads the split makes of the face (a corner, the midpoints of its two sides and the
/// centre, before any projection) are convex: on a bent face they need not be (fish at 1,500 quads,
/// one more non-convex quad than before).
inline bool quarters_are_convex(const std::vector<Point>& face) {
  const std::size_t n = face.size();
  const Point centre = mean_point(face);
  for (std::size_t i = 0; i < n; ++i) {
    const Point& before = face[(i + n - 1) % n];
    const Point& after = face[(i + 1) % n];
    if (!shape_of_polygon({face[i], CGAL::midpoint(face[i], after), centre, CGAL::midpoint(before, face[i])}).convex)
      return false;
  }
  return true;
}

/// Whether cutting the polygon (corners in order) by the diagonal from corner `from` to corner
/// `from + first - 1` leaves two faces that are convex, face the polygon's way and have no
/// corner under 30 degrees, whose quarters are convex, and that lie on the surface.
inline bool splits_into_good_faces(const std::vector<Point>& polygon, std::size_t from, std::size_t first,
                                   const SurfaceProjection& surface) {
  const std::size_t n = polygon.size(), to = (from + first - 1) % n;
  std::vector<Point> one, other;
  for (std::size_t i = 0; i < first; ++i) one.push_back(polygon[(from + i) % n]);
  for (std::size_t i = 0; i < n + 2 - first; ++i) other.push_back(polygon[(to + i) % n]);
  const Vector normal = shape_of_polygon(polygon).normal;
  const FaceShape s1 = shape_of_polygon(one), s2 = shape_of_polygon(other);
  return s1.convex && s2.convex && s1.normal * normal > 0 && s2.normal * normal > 0 && s1.sharpest >= 30 &&
         s2.sharpest >= 30 && quarters_are_convex(one) && quarters_are_convex(other) &&
         lies_on_surface(surface, one, s1.normal) && lies_on_surface(surface, other, s2.normal);
}

/// Splits the face of `in_face` by a new edge from `p` to `q`, two of its corners.
inline void split_face_between(Mesh& m, Halfedge in_face, Vertex p, Vertex q) {
  Halfedge into_p, into_q;
  for (Halfedge g : CGAL::halfedges_around_face(in_face, m)) {
    if (m.target(g) == p) into_p = g;
    if (m.target(g) == q) into_q = g;
  }
  CGAL::Euler::split_face(into_p, into_q, m);
}

}  // namespace auxmesh::internal
