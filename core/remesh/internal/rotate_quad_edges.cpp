#include "core/remesh/internal/rotate_quad_edges.h"

#include "core/remesh/internal/relax_quads.h"

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace auxmesh::internal {
namespace {

// What a vertex of the coarse mesh adds to the split mesh's irregular vertices (the split keeps
// its valence; quad_mesh_quality counts a boundary vertex of valence 2 or 3 as regular), and,
// to break ties, how far its valence is from 4 (3 on the boundary).
struct Irregularity {
  int vertices = 0;  // irregular vertices of the split mesh (and one centre per triangle)
  int squared = 0;   // sum of (valence - ideal)^2
  Irregularity& operator+=(const Irregularity& o) { return vertices += o.vertices, squared += o.squared, *this; }
  // Lexicographic: fewer irregular vertices first.
  bool operator<(const Irregularity& o) const {
    return vertices != o.vertices ? vertices < o.vertices : squared < o.squared;
  }
  // As a reduction: better on one count and worse on neither. Taking rotations that only lower the irregular
  // vertices made more valence-6 vertices and folds: the skull's Hausdorff went 0.378 -> 0.441.
  bool improves() const { return vertices >= 0 && squared >= 0 && (vertices > 0 || squared > 0); }
};

Irregularity irregularity(const Mesh& m, Vertex v, int change) {
  const int valence = int(m.degree(v)) + change;
  const bool border = m.is_border(v);
  const int ideal = border ? 3 : 4;
  const bool regular = border ? (valence == 2 || valence == 3) : valence == 4;
  return {regular ? 0 : 1, (valence - ideal) * (valence - ideal)};
}

// The polygon the faces on both sides of h make once h's edge is removed: h's target, the rest
// of h's face, h's source, the rest of the other face.
std::vector<Vertex> joined_polygon(const Mesh& m, Halfedge h) {
  std::vector<Vertex> polygon;
  for (Halfedge side : {h, m.opposite(h)}) {
    polygon.push_back(m.target(side));
    for (Halfedge k = m.next(side); m.target(k) != m.source(side); k = m.next(k)) polygon.push_back(m.target(k));
  }
  return polygon;
}

struct Rotation {
  Irregularity reduction;        // of the four vertices whose valence changes
  std::size_t from = 0, to = 0;  // the new diagonal, as positions in the joined polygon
};

}  // namespace

std::size_t rotate_quad_edges(Mesh& m, const std::function<bool(std::size_t, std::size_t)>& is_feature) {
  std::size_t rotations = 0;
  for (int sweep = 0; sweep < 20; ++sweep) {
    std::size_t this_sweep = 0;
    for (Edge e : m.edges()) {
      if (m.is_removed(e) || m.is_border(e)) continue;
      const Halfedge h = m.halfedge(e), o = m.opposite(h);
      const std::size_t sides = m.degree(m.face(h)) + m.degree(m.face(o));
      // Two quads (a hexagon, split again into two quads) or a quad and a triangle (a pentagon,
      // split again into a quad and a triangle: the triangle moves, with its valence-3 centre).
      if (sides != 8 && sides != 7) continue;
      const Vertex a = m.source(h), b = m.target(h);
      if (is_feature(a.idx(), b.idx())) continue;
      const std::vector<Vertex> polygon = joined_polygon(m, h);
      const std::size_t n = polygon.size();
      std::vector<Point> corners;
      for (Vertex v : polygon) corners.push_back(m.point(v));
      const Vector normal = shape_of_polygon(corners).normal;
      bool found = false;
      Rotation best;
      for (std::size_t from = 0; from < n; ++from) {
        // A diagonal cutting off `first` corners (4 and 4 of a hexagon; 3 or 4 of a pentagon).
        for (std::size_t first : {std::size_t(3), std::size_t(4)}) {
          const std::size_t to = (from + first - 1) % n, second = n + 2 - first;
          if (second != 3 && second != 4) continue;
          const Vertex p = polygon[from], q = polygon[to];
          if (p == q || (p == a && q == b) || (p == b && q == a) || CGAL::halfedge(p, q, m).second) continue;
          // The valence changes: a and b lose the edge, p and q gain the diagonal (one of them
          // may be a or b).
          std::vector<std::pair<Vertex, int>> changes;
          for (auto [v, change] : {std::pair{a, -1}, std::pair{b, -1}, std::pair{p, 1}, std::pair{q, 1}}) {
            auto it = std::find_if(changes.begin(), changes.end(), [&](const auto& c) { return c.first == v; });
            if (it == changes.end())
              changes.push_back({v, change});
            else
              it->second += change;
          }
          Irregularity before, after;
          bool leaves_valence_two = false;
          for (auto [v, change] : changes) {
            before += irregularity(m, v, 0), after += irregularity(m, v, change);
            leaves_valence_two |= !m.is_border(v) && int(m.degree(v)) + change < 3;
          }
          if (leaves_valence_two) continue;
          const Irregularity reduction = {before.vertices - after.vertices, before.squared - after.squared};
          if (!reduction.improves() || (found && !(best.reduction < reduction))) continue;
          std::vector<Point> one, other;
          for (std::size_t i = 0; i < first; ++i) one.push_back(corners[(from + i) % n]);
          for (std::size_t i = 0; i < second; ++i) other.push_back(corners[(to + i) % n]);
          const FaceShape s1 = shape_of_polygon(one), s2 = shape_of_polygon(other);
          if (!s1.convex || !s2.convex || s1.normal * normal <= 0 || s2.normal * normal <= 0) continue;
          if (s1.sharpest < 30 || s2.sharpest < 30) continue;
          found = true, best = {reduction, from, to};
        }
      }
      if (!found) continue;
      const Vertex p = polygon[best.from], q = polygon[best.to];
      const Halfedge joined = CGAL::Euler::join_face(h, m);
      Halfedge into_p, into_q;
      for (Halfedge g : CGAL::halfedges_around_face(joined, m)) {
        if (m.target(g) == p) into_p = g;
        if (m.target(g) == q) into_q = g;
      }
      CGAL::Euler::split_face(into_p, into_q, m);
      ++this_sweep;
    }
    rotations += this_sweep;
    if (this_sweep == 0) break;
  }
  return rotations;
}

}  // namespace auxmesh::internal
