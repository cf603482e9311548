#include "core/remesh/internal/collapse_to_lattice.h"
#include "core/remesh/internal/feature_corners.h"

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace auxmesh::internal {
namespace {

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// Slivers the collapses left where some vertices stayed in place: the longest edge of a face
// under the smallest corner allowed is flipped (as in a Delaunay flip) when that makes the
// worse of the two faces better, so that no split quad folds on the surface later. `quality` is
// a face's smallest corner in degrees, negative when it is turned against the surface.
template <class Quality>
void flip_slivers(Mesh& m, const Mesh::Property_map<Vertex, bool>& feature, double smallest_corner_deg,
                  const Quality& quality) {
  for (int sweep = 0; sweep < 4; ++sweep) {
    bool flipped = false;
    for (Face f : m.faces()) {
      if (quality(f) >= smallest_corner_deg) continue;
      Halfedge longest = m.halfedge(f);
      for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m))
        if (CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))) >
            CGAL::squared_distance(m.point(m.source(longest)), m.point(m.target(longest))))
          longest = h;
      const Halfedge o = m.opposite(longest);
      if (m.is_border(o) || (feature[m.source(longest)] && feature[m.target(longest)])) continue;
      const Vertex c = m.target(m.next(longest)), d = m.target(m.next(o));
      if (c == d || CGAL::halfedge(c, d, m).second) continue;
      const double before = std::min(quality(m.face(longest)), quality(m.face(o)));
      CGAL::Euler::flip_edge(longest, m);
      if (std::min(quality(m.face(longest)), quality(m.face(m.opposite(longest)))) > before) {
        flipped = true;
        continue;
      }
      CGAL::Euler::flip_edge(longest, m);  // back
    }
    if (!flipped) break;
  }
}

}  // namespace

std::optional<LatticeMesh> collapse_to_lattice(const Mesh& triangles, const std::vector<bool>& feature_edge,
                                               const PositionField& field, const SurfaceProjection& surface) {
  Mesh m = triangles;
  const std::size_t n = m.number_of_vertices();
  auto feature = m.add_property_map<Vertex, bool>("v:lattice_feature", false).first;
  auto original = m.add_property_map<Vertex, std::size_t>("v:lattice_original", 0).first;
  auto label = m.add_property_map<Vertex, std::size_t>("v:lattice_label", 0).first;
  // Feature edges as neighbours along the features, by original vertex index (kept up to date as
  // collapses along a feature join its vertices).
  std::vector<std::vector<std::size_t>> along_feature(n);
  for (Edge e : m.edges()) {
    if (!feature_edge[e.idx()]) continue;
    const Vertex a = m.vertex(e, 0), b = m.vertex(e, 1);
    feature[a] = feature[b] = true;
    along_feature[a.idx()].push_back(b.idx());
    along_feature[b.idx()].push_back(a.idx());
  }
  const auto is_feature_edge = [&](std::size_t a, std::size_t b) {
    return std::find(along_feature[a].begin(), along_feature[a].end(), b) != along_feature[a].end();
  };
  // A corner stays: where features meet or end, or where one turns by more than 30 degrees.
  const auto is_corner = [&](std::size_t a) {
    const auto& along = along_feature[a];
    return along.size() != 2 || feature_turns_sharply(triangles.point(Vertex(along[0])), triangles.point(Vertex(a)),
                                                      triangles.point(Vertex(along[1])), 30);
  };

  // Vertices sharing a lattice point, joined over the edges between them. A group's feature
  // vertices are joined along a feature, so that they collapse into one vertex of it.
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<bool> group_has_feature(n);
  for (Vertex v : m.vertices()) group_has_feature[v.idx()] = feature[v];
  for (Edge e : m.edges()) {
    const std::size_t u = m.vertex(e, 0).idx(), w = m.vertex(e, 1).idx();
    const std::size_t a = find_root(parent, u), b = find_root(parent, w);
    if (a == b || (group_has_feature[a] && group_has_feature[b] && !is_feature_edge(u, w))) continue;
    if (lattice_step(triangles, field, u, w) != std::array<int, 2>{0, 0}) continue;
    parent[a] = b;
    group_has_feature[b] = group_has_feature[b] || group_has_feature[a];
  }
  std::vector<Vector> sum(n, Vector(0, 0, 0));
  std::vector<double> count(n, 0);
  for (Vertex v : m.vertices()) {
    original[v] = v.idx();
    label[v] = find_root(parent, v.idx());
    sum[label[v]] = sum[label[v]] + (field.lattice_point[v.idx()] - CGAL::ORIGIN);
    count[label[v]] += 1;
  }

  // Where each vertex will end: a free group's lattice point on the surface (where that is near),
  // a feature vertex where it is; a free vertex of a group with a feature collapses into it.
  const double spacing = field.spacing;
  std::vector<Point> group_place(n);
  std::vector<bool> group_placed(n, false);
  for (Vertex v : m.vertices()) {
    const std::size_t g = label[v];
    if (group_placed[g] || count[g] == 0) continue;
    const Point target = CGAL::ORIGIN + sum[g] / count[g];
    const SurfaceProjection::Hit hit = surface.closest(target);
    group_placed[g] = CGAL::squared_distance(hit.point, target) <= 0.25 * spacing * spacing;
    group_place[g] = hit.point;
  }
  for (Vertex v : m.vertices())
    if (feature[v]) group_placed[label[v]] = false;
  const auto final_place = [&](Vertex v) { return group_placed[label[v]] ? group_place[label[v]] : m.point(v); };
  // A face is good when, at the vertices' final places, it is not degenerate and turns the way of
  // the surface's normal at its free corners (or of the fine face it comes from, between features).
  constexpr double smallest_corner_deg = 12;  // a sliver's split quads would fold on the surface
  // A face's smallest corner in degrees at the given places, or -1 when it is degenerate or turned
  // against the surface's normal at its free corners (or the fine face's, between features).
  const auto quality = [&](const std::array<Point, 3>& corner, const std::array<Vertex, 3>& vertex,
                           const Vector& fallback_normal) {
    const Vector normal = CGAL::cross_product(corner[1] - corner[0], corner[2] - corner[0]);
    if (!(normal.squared_length() > 1e-8 * spacing * spacing * spacing * spacing)) return -1.0;
    Vector reference = CGAL::NULL_VECTOR;
    for (Vertex v : vertex)
      if (!feature[v]) reference = reference + field.normal[original[v]];
    if (reference == CGAL::NULL_VECTOR) reference = fallback_normal;
    if (!(normal * reference > 0.05 * std::sqrt(normal.squared_length() * reference.squared_length()))) return -1.0;
    double largest_cosine = -1;
    for (int k = 0; k < 3; ++k) {
      const Vector u = corner[(k + 1) % 3] - corner[k], v = corner[(k + 2) % 3] - corner[k];
      largest_cosine = std::max(largest_cosine, (u * v) / std::sqrt(u.squared_length() * v.squared_length()));
    }
    return std::acos(std::clamp(largest_cosine, -1.0, 1.0)) * 180 / std::numbers::pi;
  };
  const auto is_good = [&](const std::array<Point, 3>& corner, const std::array<Vertex, 3>& vertex,
                           const Vector& fallback_normal) {
    return quality(corner, vertex, fallback_normal) >= smallest_corner_deg;
  };
  // Collapsing `gone` into `kept` (placed at `place`) keeps every face around `gone` good.
  const auto keeps_faces_good = [&](Vertex gone, Vertex kept, const Point& place) {
    for (Halfedge h : CGAL::halfedges_around_target(m.halfedge(gone), m)) {
      if (m.is_border(h)) continue;
      const Vertex a = m.target(m.next(h)), b = m.source(h);  // the face (gone, a, b)
      if (a == kept || b == kept) continue;                   // removed by the collapse
      // Removed by a later collapse of the group (unless between two feature vertices, which a
      // corner may keep apart).
      const auto merge_later = [&](Vertex x, Vertex y) { return label[x] == label[y] && !(feature[x] && feature[y]); };
      if (merge_later(a, kept) || merge_later(b, kept) || merge_later(a, b)) continue;
      const Point& g = m.point(gone);
      const Vector before = CGAL::cross_product(m.point(a) - g, m.point(b) - g);
      if (!is_good({place, final_place(a), final_place(b)}, {kept, a, b}, before)) return false;
    }
    return true;
  };

  LatticeMesh result;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < m.num_edges(); ++k) {
      const Edge e(k);
      if (m.is_removed(e)) continue;
      const Vertex v0 = m.vertex(e, 0), v1 = m.vertex(e, 1);
      if (label[v0] != label[v1]) continue;
      const std::size_t o0 = original[v0], o1 = original[v1];
      if (feature[v0] && feature[v1] && (!is_feature_edge(o0, o1) || (is_corner(o0) && is_corner(o1)))) continue;
      if (!CGAL::Euler::does_satisfy_link_condition(e, m)) continue;
      // The data kept: a feature vertex's over a free one's, a corner's over the rest of a feature.
      const bool keep_v0 = feature[v0] && (!feature[v1] || is_corner(o0));
      const Vertex kept = keep_v0 ? v0 : v1, gone = keep_v0 ? v1 : v0;
      if (!keeps_faces_good(gone, kept, final_place(kept))) continue;
      const Point p = m.point(kept);
      const bool f = feature[kept];
      const std::size_t o = original[kept], l = label[kept], o_gone = original[gone];
      if (feature[gone] && f) {  // the feature's next vertex after `gone` becomes the kept one's neighbour
        auto& kept_along = along_feature[o];
        kept_along.erase(std::find(kept_along.begin(), kept_along.end(), o_gone));
        for (std::size_t next : along_feature[o_gone]) {
          if (next == o) continue;
          std::replace(along_feature[next].begin(), along_feature[next].end(), o_gone, o);
          kept_along.push_back(next);
        }
        along_feature[o_gone].clear();
      }
      const Vertex survivor = CGAL::Euler::collapse_edge(e, m);
      m.point(survivor) = p, feature[survivor] = f, original[survivor] = o, label[survivor] = l;
      changed = true;
    }
  }

  // Every vertex to its final place, except those of a group that some refused collapse left in
  // several vertices (they would coincide); a face that is not good takes its vertices back to
  // where the collapses left them (where every face was good as the fine mesh's were), until none does.
  std::vector<std::size_t> survivors(n, 0);
  for (Vertex v : m.vertices()) ++survivors[label[v]];
  std::vector<Point> in_place(m.num_vertices());
  std::vector<Vector> normal_in_place(m.num_faces());
  for (Vertex v : m.vertices()) in_place[v.idx()] = m.point(v);
  const auto corners_of = [&](Face f) {
    const Halfedge h = m.halfedge(f);
    return std::array<Vertex, 3>{m.source(h), m.target(h), m.target(m.next(h))};
  };
  const auto points_of = [&](const std::array<Vertex, 3>& c) {
    return std::array<Point, 3>{m.point(c[0]), m.point(c[1]), m.point(c[2])};
  };
  for (Face f : m.faces()) {
    const auto p = points_of(corners_of(f));
    normal_in_place[f.idx()] = CGAL::cross_product(p[1] - p[0], p[2] - p[0]);
  }
  std::vector<bool> moved(m.num_vertices(), false);
  for (Vertex v : m.vertices()) {
    if (feature[v] || survivors[label[v]] > 1 || !group_placed[label[v]]) continue;
    m.point(v) = group_place[label[v]];
    moved[v.idx()] = true;
  }
  // With no corner moved, a face is as the collapses left it: bad only if degenerate.
  const auto is_bad = [&](Face f) {
    const auto c = corners_of(f);
    if (moved[c[0].idx()] || moved[c[1].idx()] || moved[c[2].idx()])
      return !is_good(points_of(c), c, normal_in_place[f.idx()]);
    return !(normal_in_place[f.idx()].squared_length() > 1e-8 * spacing * spacing * spacing * spacing);
  };
  for (bool changed = true; changed;) {
    changed = false;
    for (Face f : m.faces()) {
      if (!is_bad(f)) continue;
      for (Vertex v : corners_of(f)) {
        if (!moved[v.idx()]) continue;
        m.point(v) = in_place[v.idx()];
        moved[v.idx()] = false;
        changed = true;
      }
    }
  }
  for (Face f : m.faces())
    if (is_bad(f)) return std::nullopt;
  flip_slivers(m, feature, smallest_corner_deg, [&](Face f) {
    const auto c = corners_of(f);
    return quality(points_of(c), c, normal_in_place[f.idx()]);
  });

  m.collect_garbage();
  result.feature_point.assign(m.number_of_vertices(), false);
  for (Vertex v : m.vertices()) result.feature_point[v.idx()] = feature[v];
  result.feature_edge.assign(m.number_of_edges(), false);
  for (Edge e : m.edges()) {
    const Vertex a = m.vertex(e, 0), b = m.vertex(e, 1);
    result.feature_edge[e.idx()] = m.is_border(e) || is_feature_edge(original[a], original[b]);
  }
  // A diagonal step between two faces that are halves of lattice squares (two unit steps each).
  const auto step_length = [&](Halfedge h) {
    const auto step = lattice_step(triangles, field, original[m.source(h)], original[m.target(h)]);
    return std::abs(step[0]) == 1 && std::abs(step[1]) == 1 ? 2 : std::abs(step[0]) + std::abs(step[1]) == 1 ? 1 : 0;
  };
  const auto is_half_square = [&](Halfedge diagonal) {
    return step_length(m.next(diagonal)) == 1 && step_length(m.prev(diagonal)) == 1;
  };
  result.diagonal.assign(m.number_of_edges(), false);
  for (Edge e : m.edges()) {
    const Halfedge h = m.halfedge(e);
    if (m.is_border(e) || step_length(h) != 2) continue;
    result.diagonal[e.idx()] = is_half_square(h) && is_half_square(m.opposite(h));
  }
  m.remove_property_map(feature);
  m.remove_property_map(original);
  m.remove_property_map(label);
  result.triangles = std::move(m);
  return result;
}

}  // namespace auxmesh::internal
