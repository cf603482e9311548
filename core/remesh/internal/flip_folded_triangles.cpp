#include "core/remesh/internal/flip_folded_triangles.h"

#include "core/remesh/internal/relax_quads.h"

#include <CGAL/boost/graph/Euler_operations.h>

namespace auxmesh::internal {

FoldFlips flip_folded_triangles(Mesh& m, const std::vector<bool>& feature_edge, const SurfaceProjection& surface,
                                int rounds) {
  FoldFlips result;
  const auto folded = [&](const std::vector<Point>& corners) { return faces_against(corners, surface) ? 1 : 0; };
  // Each flip lowers the number of folded triangles, so the rounds end; the cap bounds the work.
  for (int round = 0; round < rounds; ++round) {
    std::size_t flips = 0;
    for (Face f : m.faces()) {
      if (!folded(corners_of(m, f))) continue;
      for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        if (feature_edge[m.edge(h).idx()] || m.is_border(m.opposite(h))) continue;
        // a -> b with c beyond it in f and d in the other triangle; the flip joins c and d.
        const Vertex a = m.source(h), b = m.target(h);
        const Vertex c = m.target(m.next(h)), d = m.target(m.next(m.opposite(h)));
        if (CGAL::halfedge(c, d, m).second) continue;  // that edge exists: the flip would pinch
        const Point &pa = m.point(a), &pb = m.point(b), &pc = m.point(c), &pd = m.point(d);
        const std::vector<Point> one{pa, pd, pc}, two{pb, pc, pd};
        const FaceShape s1 = shape_of_polygon(one), s2 = shape_of_polygon(two);
        if (s1.sharpest < 15 || s2.sharpest < 15 || s1.normal * s2.normal <= 0) continue;
        if (folded(one) + folded(two) >= folded({pa, pb, pc}) + folded({pb, pa, pd})) continue;
        CGAL::Euler::flip_edge(h, m);
        ++flips;
        break;  // f is another triangle now
      }
    }
    result.flipped_edges += flips;
    if (flips == 0) break;
  }
  for (Face f : m.faces()) result.folded_left += folded(corners_of(m, f));
  return result;
}

}  // namespace auxmesh::internal
