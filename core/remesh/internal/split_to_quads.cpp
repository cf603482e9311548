#include "core/remesh/internal/split_to_quads.h"

#include "core/remesh/internal/relax_quads.h"

#include <cmath>
#include <unordered_map>

namespace auxmesh::internal {

SplitQuads split_to_quads(const std::vector<Point>& points, const std::vector<std::vector<std::size_t>>& faces,
                          const std::vector<bool>& feature_point,
                          const std::function<bool(std::size_t, std::size_t)>& feature_edge,
                          const SurfaceProjection& surface, double edge_length) {
  std::vector<Point> out(points), unprojected(points);
  std::vector<bool> on_feature(feature_point);
  // The projection of a new point is taken only when it moves less than half an edge and the
  // surface there faces the same way as the face: on thin parts the closest point may be on the
  // other side.
  const double max_move2 = 0.25 * edge_length * edge_length;
  // Each search walks from the face of the last one (the same answers as searching the tree, see
  // SurfaceProjection::nearest_by_walk): the new points come face by face.
  SurfaceProjection::WalkMemory memory;
  Face previous;
  auto add_point = [&](const Point& p, const Vector& face_normal, bool feature) {
    Point placed = p;
    if (!feature) {
      const SurfaceProjection::Hit hit = surface.closest_by_walk(p, previous, memory);
      previous = hit.face;
      if (CGAL::squared_distance(hit.point, p) <= max_move2 && hit.normal * face_normal > 0) placed = hit.point;
    }
    out.push_back(placed);
    unprojected.push_back(p);
    on_feature.push_back(feature);
    return out.size() - 1;
  };

  std::unordered_map<std::uint64_t, std::size_t> midpoint_of;
  SplitQuads result;
  for (const auto& face : faces) {
    std::vector<Point> corners;
    for (std::size_t v : face) corners.push_back(points[v]);
    const Vector normal = shape_of_polygon(corners).normal;
    const std::size_t k = face.size();
    std::vector<std::size_t> mid(k);
    for (std::size_t i = 0; i < k; ++i) {
      const std::size_t a = face[i], b = face[(i + 1) % k];
      const std::uint64_t key = (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
      auto [it, inserted] = midpoint_of.try_emplace(key, 0);
      if (inserted) it->second = add_point(CGAL::midpoint(points[a], points[b]), normal, feature_edge(a, b));
      mid[i] = it->second;
    }
    const std::size_t centre = add_point(mean_point(corners), normal, false);
    for (std::size_t i = 0; i < k; ++i) result.quads.faces.push_back({face[i], mid[i], centre, mid[(i + k - 1) % k]});
  }
  // Near a crease, projections of neighbouring new points can meet: a face whose quads are no
  // longer convex, have a corner under 10 degrees, or face against the surface where they lie (a
  // thin part: the closest point was on its other side), takes its new points back to where the
  // split put them (convex quads of the convex face), until no face changes.
  const auto folds_where_unprojected_does_not = [&](std::size_t q) {
    std::vector<Point> c, flat;
    for (std::size_t v : result.quads.faces[q]) c.push_back(out[v]), flat.push_back(unprojected[v]);
    return faces_against(c, surface, previous, memory) && !faces_against(flat, surface, previous, memory);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t first = 0; first < result.quads.faces.size();) {  // one face's quads: same centre
      std::size_t corners = 0;
      const std::size_t centre = result.quads.faces[first][2];
      while (first + corners < result.quads.faces.size() && result.quads.faces[first + corners][2] == centre) ++corners;
      bool bad = false;
      for (std::size_t q = first; q < first + corners && !bad; ++q) {
        std::vector<Point> c;
        for (std::size_t v : result.quads.faces[q]) c.push_back(out[v]);
        const FaceShape shape = shape_of_polygon(c);
        bad = !shape.convex || shape.sharpest < 10 || folds_where_unprojected_does_not(q);
      }
      if (bad) {
        for (std::size_t q = first; q < first + corners; ++q)
          for (std::size_t v : result.quads.faces[q])
            if (v >= points.size() && !(out[v] == unprojected[v])) out[v] = unprojected[v], changed = true;
      }
      first += corners;
    }
  }
  result.quads.points.reserve(out.size());
  for (const Point& p : out) result.quads.points.push_back({p.x(), p.y(), p.z()});
  result.on_feature = std::move(on_feature);
  return result;
}

}  // namespace auxmesh::internal
