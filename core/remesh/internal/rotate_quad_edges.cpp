#include "core/remesh/internal/rotate_quad_edges.h"

#include "core/remesh/internal/split_irregularity.h"

#include <vector>

namespace auxmesh::internal {
namespace {

struct Rotation {
  Irregularity reduction;        // of the four vertices whose valence changes
  std::size_t from = 0, to = 0;  // the new diagonal, as positions in the joined polygon
};

}  // namespace

std::size_t rotate_quad_edges(Mesh& m, const std::function<bool(std::size_t, std::size_t)>& is_feature,
                              const SurfaceProjection& surface) {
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
      bool found = false;
      Rotation best;
      for (std::size_t from = 0; from < n; ++from) {
        // A diagonal cutting off `first` corners (4 and 4 of a hexagon; 3 or 4 of a pentagon).
        for (std::size_t first : {std::size_t(3), std::size_t(4)}) {
          const std::size_t to = (from + first - 1) % n, second = n + 2 - first;
          if (second != 3 && second != 4) continue;
          const Vertex p = polygon[from], q = polygon[to];
          if (p == q || (p == a && q == b) || (p == b && q == a) || CGAL::halfedge(p, q, m).second) continue;
          const ValenceChanges changes = valence_changes(m, {{a, -1}, {b, -1}, {p, 1}, {q, 1}});
          if (changes.leaves_valence_two || !changes.reduction.improves() ||
              (found && !(best.reduction < changes.reduction)) ||
              !splits_into_good_faces(corners, from, first, surface))
            continue;
          found = true, best = {changes.reduction, from, to};
        }
      }
      if (!found) continue;
      const Vertex p = polygon[best.from], q = polygon[best.to];
      split_face_between(m, CGAL::Euler::join_face(h, m), p, q);
      ++this_sweep;
    }
    rotations += this_sweep;
    if (this_sweep == 0) break;
  }
  return rotations;
}

}  // namespace auxmesh::internal
