#include "core/remesh/internal/rotate_quad_edges.h"

#include "core/remesh/internal/relax_quads.h"

#include <CGAL/boost/graph/Euler_operations.h>

#include <array>

namespace auxmesh::internal {
namespace {

int ideal_valence(const Mesh& m, Vertex v) { return m.is_border(v) ? 3 : 4; }

int irregularity(int valence, int ideal) { return (valence - ideal) * (valence - ideal); }

}  // namespace

std::size_t rotate_quad_edges(Mesh& m, const std::function<bool(std::size_t, std::size_t)>& is_feature) {
  std::size_t rotations = 0;
  for (int sweep = 0; sweep < 20; ++sweep) {
    std::size_t this_sweep = 0;
    for (Edge e : m.edges()) {
      if (m.is_removed(e) || m.is_border(e)) continue;
      const Halfedge h = m.halfedge(e), o = m.opposite(h);
      if (m.degree(m.face(h)) != 4 || m.degree(m.face(o)) != 4) continue;
      const Vertex a = m.source(h), b = m.target(h);
      if (is_feature(a.idx(), b.idx())) continue;
      // The hexagon b, x1, x2, a, y1, y2 the two quads make.
      const Vertex x1 = m.target(m.next(h)), x2 = m.target(m.next(m.next(h)));
      const Vertex y1 = m.target(m.next(o)), y2 = m.target(m.next(m.next(o)));
      const std::array<Vertex, 6> hexagon = {b, x1, x2, a, y1, y2};
      if (m.degree(a) <= 3 && !m.is_border(a)) continue;  // would leave a valence-2 vertex
      if (m.degree(b) <= 3 && !m.is_border(b)) continue;
      const int before_ab =
          irregularity(m.degree(a), ideal_valence(m, a)) + irregularity(m.degree(b), ideal_valence(m, b));
      const int after_ab =
          irregularity(m.degree(a) - 1, ideal_valence(m, a)) + irregularity(m.degree(b) - 1, ideal_valence(m, b));
      int best_gain = 0, best = -1;
      for (int k : {1, 2}) {  // the diagonal from hexagon[k] to hexagon[k + 3]
        const Vertex p = hexagon[k], q = hexagon[k + 3];
        if (p == q || CGAL::halfedge(p, q, m).second) continue;
        const int before =
            before_ab + irregularity(m.degree(p), ideal_valence(m, p)) + irregularity(m.degree(q), ideal_valence(m, q));
        const int after = after_ab + irregularity(m.degree(p) + 1, ideal_valence(m, p)) +
                          irregularity(m.degree(q) + 1, ideal_valence(m, q));
        if (before - after <= best_gain) continue;
        std::vector<Point> first, second;
        for (int i = 0; i < 4; ++i) first.push_back(m.point(hexagon[(k + i) % 6]));
        for (int i = 0; i < 4; ++i) second.push_back(m.point(hexagon[(k + 3 + i) % 6]));
        const FaceShape s1 = shape_of_polygon(first), s2 = shape_of_polygon(second);
        const Vector n = shape_of_polygon({m.point(b), m.point(x1), m.point(x2), m.point(a)}).normal +
                         shape_of_polygon({m.point(a), m.point(y1), m.point(y2), m.point(b)}).normal;
        if (!s1.convex || !s2.convex || s1.normal * n <= 0 || s2.normal * n <= 0) continue;
        if (s1.sharpest < 30 || s2.sharpest < 30) continue;
        best_gain = before - after, best = k;
      }
      if (best < 0) continue;
      const Vertex p = hexagon[best], q = hexagon[best + 3];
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
