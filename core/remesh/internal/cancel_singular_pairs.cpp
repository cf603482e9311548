#include "core/remesh/internal/cancel_singular_pairs.h"

#include "core/remesh/internal/relax_quads.h"

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace auxmesh::internal {
namespace {

// An edge rotation: the edge a-b between two quads replaced by the diagonal p-q of their hexagon.
struct Rotation {
  Vertex a, b, p, q;
};

// Points on the input surface, each with the normal of the surface there, found by box in a
// uniform grid: its vertices (their area-weighted normal) and, on faces larger than `spacing`, a
// barycentric grid of about that spacing (edges included), as the distance measure samples it.
class InputSamples {
 public:
  InputSamples(const Mesh& surface, double spacing) : cell_(4 * spacing) {
    namespace PMP = CGAL::Polygon_mesh_processing;
    for (Vertex v : surface.vertices()) add(surface.point(v), PMP::compute_vertex_normal(v, surface));
    for (Face f : surface.faces()) {
      const std::vector<Point> c = corners_of(surface, f);
      double longest2 = 0;
      for (int i = 0; i < 3; ++i) longest2 = std::max(longest2, CGAL::squared_distance(c[i], c[(i + 1) % 3]));
      const int n = int(std::ceil(std::sqrt(longest2) / spacing));
      if (n < 2) continue;
      const Vector normal = PMP::compute_face_normal(f, surface);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
          const int k = n - i - j;
          if (i == n || j == n || k == n) continue;  // a vertex, already there
          add(CGAL::ORIGIN + ((c[0] - CGAL::ORIGIN) * i + (c[1] - CGAL::ORIGIN) * j + (c[2] - CGAL::ORIGIN) * k) / n,
              normal);
        }
    }
    // Grouped by cell: each cell's samples contiguous.
    std::vector<std::size_t> order(points_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::vector<std::uint64_t> key(points_.size());
    for (std::size_t i = 0; i < key.size(); ++i) key[i] = key_of(cell_of(points_[i]));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
    std::vector<Point> points;
    std::vector<Vector> normals;
    for (std::size_t i : order) points.push_back(points_[i]), normals.push_back(normals_[i]);
    points_ = std::move(points), normals_ = std::move(normals);
    for (std::size_t i = 0; i < order.size(); ++i) {
      const std::uint64_t k = key[order[i]];
      auto [at, added] = range_.try_emplace(k, i, i + 1);
      if (!added) at->second.second = i + 1;
    }
  }

  // f(point, normal) for every sample in `box`.
  template <class F>
  void for_each_in(const CGAL::Bbox_3& box, const F& f) const {
    const std::array<long, 3> low = cell_of(Point(box.xmin(), box.ymin(), box.zmin())),
                              high = cell_of(Point(box.xmax(), box.ymax(), box.zmax()));
    for (long x = low[0]; x <= high[0]; ++x)
      for (long y = low[1]; y <= high[1]; ++y)
        for (long z = low[2]; z <= high[2]; ++z) {
          const auto at = range_.find(key_of({x, y, z}));
          if (at == range_.end()) continue;
          for (std::size_t i = at->second.first; i < at->second.second; ++i)
            if (CGAL::do_overlap(box, points_[i].bbox())) f(points_[i], normals_[i]);
        }
  }

 private:
  void add(const Point& p, const Vector& normal) { points_.push_back(p), normals_.push_back(normal); }
  std::array<long, 3> cell_of(const Point& p) const {
    return {long(std::floor(p.x() / cell_)), long(std::floor(p.y() / cell_)), long(std::floor(p.z() / cell_))};
  }
  static std::uint64_t key_of(const std::array<long, 3>& c) {
    return (std::uint64_t(c[0]) * 73856093u) ^ (std::uint64_t(c[1]) * 19349663u) ^ (std::uint64_t(c[2]) * 83492791u);
  }

  double cell_;
  std::vector<Point> points_;
  std::vector<Vector> normals_;
  // Samples by cell key (cells whose keys collide share a range: the box test sorts them out).
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> range_;
};

// Triangles of faces (fanned from their first corner), with their normals and boxes.
struct FaceTriangles {
  std::vector<Kernel::Triangle_3> triangles;
  std::vector<Vector> normals;
  std::vector<CGAL::Bbox_3> boxes;
  CGAL::Bbox_3 box;

  void add(const std::vector<Point>& corners) {
    for (std::size_t i = 1; i + 1 < corners.size(); ++i) {
      triangles.emplace_back(corners[0], corners[i], corners[i + 1]);
      normals.push_back(CGAL::cross_product(corners[i] - corners[0], corners[i + 1] - corners[0]));
      boxes.push_back(triangles.back().bbox());
      box += boxes.back();
    }
  }
  // The squared distance from p to the closest triangle facing p's normal's way, if below `bound2`.
  double squared_distance(const Point& p, const Vector& normal, double bound2) const {
    for (std::size_t i = 0; i < triangles.size(); ++i) {
      if (normals[i] * normal <= 0 || squared_distance_to_box(p, boxes[i]) >= bound2) continue;
      bound2 = std::min(bound2, CGAL::squared_distance(p, triangles[i]));
    }
    return bound2;
  }
  static double squared_distance_to_box(const Point& p, const CGAL::Bbox_3& b) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const double below = b.min(k) - p[k], above = p[k] - b.max(k);
      if (below > 0) d2 += below * below;
      if (above > 0) d2 += above * above;
    }
    return d2;
  }
};

class SingularPairCancelling {
 public:
  SingularPairCancelling(Mesh& m, const std::vector<bool>& fixed, const SurfaceProjection& surface,
                         const InputSamples& input, const CancelSingularPairsOptions& options)
      : m_(m),
        fixed_(fixed),
        surface_(surface),
        input_(input),
        options_(options),
        ideal_(m.number_of_vertices(), 4),
        valence_(m.number_of_vertices()),
        border_(m.number_of_vertices()),
        visited_(m.number_of_vertices(), 0),
        in_snapshot_(m.number_of_vertices(), 0) {
    // On the boundary, the ideal valence is one more than the border's angle in right angles.
    for (Vertex v : m_.vertices()) {
      valence_[v.idx()] = int(m_.degree(v)), border_[v.idx()] = m_.is_border(v);
      if (!border_[v.idx()]) continue;
      double angle = 0;
      for (Halfedge h : CGAL::halfedges_around_target(v, m_)) {
        if (m_.is_border(h)) continue;
        const Vector u = m_.point(m_.source(h)) - m_.point(v), w = m_.point(m_.target(m_.next(h))) - m_.point(v);
        angle += std::acos(std::clamp(u * w / std::sqrt(u.squared_length() * w.squared_length()), -1.0, 1.0));
      }
      ideal_[v.idx()] = std::max(2, int(std::lround(angle / (std::numbers::pi / 2))) + 1);
    }
  }

  long energy() const {
    long sum = 0;
    for (Vertex v : m_.vertices()) sum += energy(v, valence_[v.idx()]);
    return sum;
  }

  CancelSingularPairsResult run() {
    CancelSingularPairsResult result;
    result.energy_before = energy();
    // A vertex is searched from again only where a sequence changed the mesh near it since.
    std::vector<char> pending(ideal_.size(), 1);  // per vertex index, removed ones too
    for (int round = 0; round < options_.rounds; ++round) {
      bool changed = false;
      std::vector<char> next(ideal_.size(), 0);
      for (Vertex v : m_.vertices()) {
        if (m_.is_removed(v) || !pending[v.idx()] || energy(v, valence_[v.idx()]) == 0) continue;
        std::vector<Rotation> applied;
        std::vector<Vertex> touched = {v};
        measure_near(v, options_.depth + 1);
        rotations_left_ = options_.rotations_per_search;
        if (search(touched, applied, Gain())) {
          changed = true;
          result.rotations += applied.size();
          result.collapses += collapsed_in_search_;
          collapsed_in_search_ = 0;
          std::erase_if(touched, [&](Vertex w) { return m_.is_removed(w); });
          for (Vertex w : rings_around(touched, options_.depth + 1)) next[w.idx()] = 1;
        }
      }
      if (!changed) break;
      pending = std::move(next);
    }
    result.energy_after = energy();
    result.kept_off_input = kept_off_input_;
    return result;
  }

 private:
  long energy(Vertex v, int valence) const {
    const long d = valence - ideal_[v.idx()];
    return d * d;
  }

  // What an operation takes away: energy, and singular vertices (a 6 split into two 5s lowers
  // the energy, 4 -> 1 + 1, but the regular fraction counts singular vertices).
  struct Gain {
    long energy = 0, singular = 0;
    Gain operator+(const Gain& o) const { return {energy + o.energy, singular + o.singular}; }
    bool is_kept() const { return energy > 0 && singular >= 0; }
  };
  // From each vertex's valence before and after (a vertex that goes: after = its ideal).
  Gain gain_of(std::initializer_list<std::tuple<Vertex, int, int>> changes) const {
    Gain g;
    for (const auto& [v, before, after] : changes) {
      g.energy += energy(v, before) - energy(v, after);
      g.singular += long(before != ideal_[v.idx()]) - long(after != ideal_[v.idx()]);
    }
    return g;
  }
  bool inside(Vertex v) const { return !border_[v.idx()]; }
  int lowest_valence(Vertex v) const { return inside(v) ? 3 : 2; }

  // Depth-first: rotations lowering the energy by `gain` so far; true when a sequence (kept
  // applied) lowered it, else every rotation tried is undone.
  bool search(std::vector<Vertex>& touched, std::vector<Rotation>& applied, Gain gain) {
    // Faces by handle (collapses are tried first, before anything changes), edges by their
    // vertices (a rotation undone may give them other handles).
    std::vector<std::pair<Vertex, Vertex>> edges;
    std::vector<Face> faces;
    ++visit_;
    for (Vertex v : touched)
      for (Halfedge h : CGAL::halfedges_around_target(v, m_)) {
        if (!m_.is_border(h) && first_visit(face_visit_, m_.face(h).idx())) faces.push_back(m_.face(h));
        if (!m_.is_border(m_.edge(h)) && first_visit(edge_visit_, m_.edge(h).idx()))
          edges.emplace_back(m_.source(h), v);
      }
    // A collapse after rotations is applied only where the rotations' faces, smoothed, hold: it
    // cannot be undone. Checked once, when a collapse is otherwise allowed.
    bool state_checked = applied.empty(), state_valid = applied.empty();
    std::vector<std::pair<Vertex, Point>> saved;
    const auto state_holds = [&] {
      if (!state_checked) state_checked = true, state_valid = smoothed_shapes_hold(touched, saved);
      return state_valid;
    };
    for (Face f : faces)
      for (Halfedge h : CGAL::halfedges_around_face(m_.halfedge(f), m_))
        if (collapse_if_it_lowers(h, gain, state_holds)) return true;
    if (state_checked && state_valid && !applied.empty()) restore(saved);
    for (const auto& [from, to] : edges) {
      if (!applied.empty() && ((from == applied.back().p && to == applied.back().q) ||
                               (from == applied.back().q && to == applied.back().p)))
        continue;
      for (int k : {1, 2}) {
        const auto [h, found] = CGAL::halfedge(from, to, m_);
        if (!found) break;
        Rotation r;
        Gain change;
        const bool last = int(applied.size()) + 1 >= options_.depth;
        const auto wanted = [&](const Gain& change) {
          const Gain after = gain + change;
          return after.is_kept() || (!last && after.energy >= -options_.max_energy_rise);
        };
        if (!rotation(h, k, r, change, wanted)) continue;
        const Gain after = gain + change;
        if (rotations_left_ == 0) return false;
        --rotations_left_;
        rotate(r.a, r.b, r.p, r.q);
        applied.push_back(r);
        const std::size_t size = touched.size();
        for (Vertex w : {r.a, r.b, r.p, r.q})
          if (std::find(touched.begin(), touched.end(), w) == touched.end()) touched.push_back(w);
        std::vector<std::pair<Vertex, Point>> smoothed;
        if (after.is_kept() && smoothed_shapes_hold(touched, smoothed)) return true;
        if (!after.is_kept() && search(touched, applied, after)) return true;
        touched.resize(size);
        applied.pop_back();
        rotate(r.p, r.q, r.a, r.b);
      }
    }
    return false;
  }

  // The rotation of h's edge to the hexagon's diagonal from hexagon[k], and the energy it takes
  // away; false where it is not allowed by topology (a feature edge, an existing diagonal, a
  // valence falling too low).
  // `wanted(gain)` says whether a rotation of that gain is worth the topology checks.
  template <class Wanted>
  bool rotation(Halfedge h, int k, Rotation& r, Gain& gain, const Wanted& wanted) const {
    const Halfedge o = m_.opposite(h);
    const Vertex a = m_.source(h), b = m_.target(h);
    if (fixed_[a.idx()] && fixed_[b.idx()]) return false;
    const std::array<Vertex, 6> hexagon = {b, m_.target(m_.next(h)), m_.target(m_.next(m_.next(h))),
                                           a, m_.target(m_.next(o)), m_.target(m_.next(m_.next(o)))};
    const Vertex p = hexagon[k], q = hexagon[k + 3];
    const int da = valence_[a.idx()], db = valence_[b.idx()], dp = valence_[p.idx()], dq = valence_[q.idx()];
    if (da - 1 < lowest_valence(a) || db - 1 < lowest_valence(b)) return false;
    gain = gain_of({{a, da, da - 1}, {b, db, db - 1}, {p, dp, dp + 1}, {q, dq, dq + 1}});
    if (!wanted(gain)) return false;
    for (int i = 0; i < 6; ++i)
      for (int j = i + 1; j < 6; ++j)
        if (hexagon[i] == hexagon[j]) return false;
    if (CGAL::halfedge(p, q, m_).second) return false;
    r = {a, b, p, q};
    return true;
  }

  // A new face's corners against the old faces it replaces: convex, facing the way each of them
  // and the surface face, its sharpest corner no sharper than theirs or the bound.
  bool keeps_shape(const std::vector<Point>& corners, const std::vector<Vector>& old_normals,
                   double old_sharpest) const {
    const FaceShape s = shape_of_polygon(corners);
    if (!s.convex || s.sharpest < std::min(options_.min_corner_deg, old_sharpest)) return false;
    for (const Vector& n : old_normals)
      if (s.normal * n <= 0) return false;
    return close_and_facing(corners, s);
  }

  // The face's centre no farther from the surface than the farthest centre near the search's
  // start was (cutting a corner of the surface shows there), and the face turned the surface's way.
  bool close_and_facing(const std::vector<Point>& corners, const FaceShape& shape) const {
    const Point centre = mean_point(corners);
    const SurfaceProjection::Hit hit = surface_.closest(centre);
    return shape.normal * hit.normal > 0 && CGAL::squared_distance(centre, hit.point) <= farthest_before2_;
  }

  // The vertices near `touched` (not on the boundary or a feature) relaxed a few times towards
  // their faces' centres on the surface, as the relaxation later does; true when every face
  // around them and around `touched` is then convex, faces the surface's way at its centre, and
  // has no corner sharper than the bound (or than the sharpest corner there before the search).
  // Otherwise the points are put back; `saved` has them for a caller who must put them back later.
  bool smoothed_shapes_hold(const std::vector<Vertex>& touched, std::vector<std::pair<Vertex, Point>>& saved) {
    std::vector<Vertex> region = touched;
    for (Vertex v : touched)
      for (Vertex w : CGAL::vertices_around_target(m_.halfedge(v), m_))
        if (std::find(region.begin(), region.end(), w) == region.end()) region.push_back(w);
    saved.clear();
    for (Vertex v : region) saved.emplace_back(v, m_.point(v));
    for (int sweep = 0; sweep < options_.smoothing_sweeps; ++sweep)
      for (Vertex v : region) {
        if (fixed_[v.idx()] || border_[v.idx()]) continue;
        std::vector<Point> centres;
        for (Face f : CGAL::faces_around_target(m_.halfedge(v), m_)) centres.push_back(mean_point(corners_of(m_, f)));
        m_.point(v) = surface_.closest(mean_point(centres)).point;
      }
    std::vector<Face> faces;
    for (Vertex v : region)
      for (Face f : CGAL::faces_around_target(m_.halfedge(v), m_))
        if (f != Face() && std::find(faces.begin(), faces.end(), f) == faces.end()) faces.push_back(f);
    const bool hold = std::all_of(faces.begin(), faces.end(),
                                  [&](Face f) {
                                    const std::vector<Point> corners = corners_of(m_, f);
                                    const FaceShape shape = shape_of_polygon(corners);
                                    return shape.convex &&
                                           shape.sharpest >= std::min(options_.min_corner_deg, sharpest_before_) &&
                                           close_and_facing(corners, shape);
                                  }) &&
                      keeps_input_close_since_start(region, faces);
    if (!hold) restore(saved);
    return hold;
  }

  // The faces around `region` (the vertices the search changed and moved), `faces` now, against
  // those around it in the snapshot: the input must stay as close to them (keeps_input_close),
  // the snapshot's other faces, unchanged, counted on both sides.
  bool keeps_input_close_since_start(const std::vector<Vertex>& region, const std::vector<Face>& faces) {
    ++visit_;
    for (Vertex v : region) {
      if (in_snapshot_[v.idx()] != snapshot_visit_) return false;  // beyond what was kept: not judged, not done
      visited_[v.idx()] = visit_;
    }
    FaceTriangles before, after, unchanged;
    std::vector<std::size_t> others;
    for (std::size_t i = 0; i < snapshot_corners_.size(); ++i) {
      const bool changed = std::any_of(snapshot_corners_[i].begin(), snapshot_corners_[i].end(),
                                       [&](Vertex v) { return visited_[v.idx()] == visit_; });
      if (changed)
        before.add(snapshot_points_[i]);
      else
        others.push_back(i);
    }
    for (Face f : faces) after.add(corners_of(m_, f));
    // Only the unchanged faces that can be the closest to a sample near the change.
    const CGAL::Bbox_3 reach = dilated(before.box + after.box, slack_ + std::sqrt(longest_before2_));
    for (std::size_t i : others) {
      CGAL::Bbox_3 box;
      for (const Point& p : snapshot_points_[i]) box += p.bbox();
      if (CGAL::do_overlap(box, reach)) unchanged.add(snapshot_points_[i]);
    }
    return keeps_input_close(before, after, unchanged);
  }

  // Cutting a tip or a ridge of the input off shows on the input's side only: no sample of the
  // input near the changed faces may end farther from the faces facing its way (`after`, or the
  // `unchanged` ones around) than it was from `before` and `unchanged`, unless it ends within the
  // slack of them (a fraction of the edge length there: no part of the Hausdorff distance).
  bool keeps_input_close(const FaceTriangles& before, const FaceTriangles& after, const FaceTriangles& unchanged) {
    if (!std::isfinite(slack_)) return true;  // no guard
    const CGAL::Bbox_3 box = dilated(before.box + after.box, slack_);
    const double slack2 = slack_ * slack_, inf = std::numeric_limits<double>::infinity();
    bool kept = true;
    input_.for_each_in(box, [&](const Point& p, const Vector& normal) {
      if (!kept || after.squared_distance(p, normal, slack2) < slack2) return;
      const double now2 = unchanged.squared_distance(p, normal, after.squared_distance(p, normal, inf));
      if (now2 <= slack2) return;
      const double then2 = unchanged.squared_distance(p, normal, before.squared_distance(p, normal, inf));
      if (now2 > then2 * (1 + 1e-9)) kept = false;
    });
    if (!kept) ++kept_off_input_;
    return kept;
  }

  static CGAL::Bbox_3 dilated(const CGAL::Bbox_3& b, double by) {
    return {b.xmin() - by, b.ymin() - by, b.zmin() - by, b.xmax() + by, b.ymax() + by, b.zmax() + by};
  }

  void restore(const std::vector<std::pair<Vertex, Point>>& saved) {
    for (const auto& [v, p] : saved) m_.point(v) = p;
  }

  // Whether element `index` is met for the first time in this visit (visit_).
  bool first_visit(std::vector<std::size_t>& visits, std::size_t index) const {
    if (index >= visits.size()) visits.resize(2 * index + 1, 0);
    if (visits[index] == visit_) return false;
    visits[index] = visit_;
    return true;
  }

  // The vertices within `rings` edges of `seeds`.
  std::vector<Vertex> rings_around(std::vector<Vertex> near, int rings) {
    ++visit_;
    for (Vertex v : near) visited_[v.idx()] = visit_;
    for (std::size_t ring = 0, from = 0; int(ring) < rings; ++ring) {
      const std::size_t to = near.size();
      for (std::size_t i = from; i < to; ++i)
        for (Vertex w : CGAL::vertices_around_target(m_.halfedge(near[i]), m_))
          if (visited_[w.idx()] != visit_) visited_[w.idx()] = visit_, near.push_back(w);
      from = to;
    }
    return near;
  }

  // The sharpest corner of the faces within `rings` of v, and the squared distance of the
  // farthest of their centres from the surface.
  // Also keeps the faces a few rings farther, as they are (what keeps_input_close_since_start
  // compares with), and sets the input guard's slack from their mean edge length.
  void measure_near(Vertex v, int rings) {
    const std::vector<Vertex> near = rings_around({v}, rings);
    sharpest_before_ = 180, farthest_before2_ = 0, longest_before2_ = 0;
    const std::vector<Face> faces = faces_around(near);
    for (Face f : faces) {
      const std::vector<Point> corners = corners_of(m_, f);
      sharpest_before_ = std::min(sharpest_before_, shape_of_polygon(corners).sharpest);
      for (std::size_t i = 0; i < corners.size(); ++i)
        longest_before2_ =
            std::max(longest_before2_, CGAL::squared_distance(corners[i], corners[(i + 1) % corners.size()]));
      const Point centre = mean_point(corners);
      farthest_before2_ = std::max(farthest_before2_, CGAL::squared_distance(centre, surface_.closest(centre).point));
    }
    // The snapshot reaches two rings beyond what a search of `depth` rotations can change.
    const std::vector<Vertex> kept = rings_around({v}, rings + 2);
    ++snapshot_visit_;
    for (Vertex w : kept) in_snapshot_[w.idx()] = snapshot_visit_;
    snapshot_corners_.clear(), snapshot_points_.clear();
    double edges = 0;
    std::size_t count = 0;
    for (Face f : faces_around(kept)) {
      auto& corners = snapshot_corners_.emplace_back();
      for (Vertex w : CGAL::vertices_around_face(m_.halfedge(f), m_)) corners.push_back(w);
      snapshot_points_.push_back(corners_of(m_, f));
      const std::vector<Point>& p = snapshot_points_.back();
      for (std::size_t i = 0; i < p.size(); ++i)
        edges += std::sqrt(CGAL::squared_distance(p[i], p[(i + 1) % p.size()]));
      count += p.size();
    }
    slack_ = options_.input_slack * edges / double(std::max<std::size_t>(count, 1));
  }

  // The faces around the vertices, each once.
  std::vector<Face> faces_around(const std::vector<Vertex>& vertices) {
    std::vector<Face> faces;
    ++visit_;
    for (Vertex w : vertices)
      for (Face f : CGAL::faces_around_target(m_.halfedge(w), m_))
        if (f != Face() && first_visit(face_visit_, f.idx())) faces.push_back(f);
    return faces;
  }

  // Re-splits the hexagon of the two quads around a-b along p-q.
  void rotate(Vertex a, Vertex b, Vertex p, Vertex q) {
    const Halfedge joined = CGAL::Euler::join_face(CGAL::halfedge(a, b, m_).first, m_);
    Halfedge into_p, into_q;
    for (Halfedge g : CGAL::halfedges_around_face(joined, m_)) {
      if (m_.target(g) == p) into_p = g;
      if (m_.target(g) == q) into_q = g;
    }
    CGAL::Euler::split_face(into_p, into_q, m_);
    --valence_[a.idx()], --valence_[b.idx()], ++valence_[p.idx()], ++valence_[q.idx()];
  }

  // Collapses h's face across its diagonal from target(h) (a) to the opposite corner (c), when
  // that lowers the energy (with `gain` from rotations before) and keeps the mesh valid and its
  // faces' shapes: a and c inside, not on features, sharing no neighbour but the face's other two
  // corners b and d and no other face; b and d keep a valence of 3 (2 on the boundary); and
  // `ready()`, the state the collapse starts from holds.
  template <class Ready>
  bool collapse_if_it_lowers(Halfedge h, Gain gain, const Ready& ready) {
    const Face f = m_.face(h);
    const Vertex a = m_.target(h), b = m_.target(m_.next(h)), c = m_.target(m_.next(m_.next(h))), d = m_.source(h);
    if (!inside(a) || !inside(c) || fixed_[a.idx()] || fixed_[c.idx()] || CGAL::halfedge(a, c, m_).second) return false;
    const int va = valence_[a.idx()], vb = valence_[b.idx()], vc = valence_[c.idx()], vd = valence_[d.idx()];
    if (vb - 1 < lowest_valence(b) || vd - 1 < lowest_valence(d)) return false;
    const Gain change = gain_of({{a, va, va + vc - 2}, {c, vc, ideal_[c.idx()]}, {b, vb, vb - 1}, {d, vd, vd - 1}});
    if (!(gain + change).is_kept()) return false;
    for (Vertex w : CGAL::vertices_around_target(m_.halfedge(a), m_))
      if (w != b && w != d && CGAL::halfedge(w, c, m_).second) return false;
    for (Face g : CGAL::faces_around_target(m_.halfedge(a), m_))
      if (g != f && g != Face())
        for (Vertex w : CGAL::vertices_around_face(m_.halfedge(g), m_))
          if (w == c) return false;
    if (!ready()) return false;
    const Point merged = surface_.closest(CGAL::midpoint(m_.point(a), m_.point(c))).point;
    // The merged vertex's faces, as triangles fanned from it: a and c, which lay on the surface,
    // must stay as close to them as the farthest face centre nearby (a tip is not cut off).
    std::vector<Kernel::Triangle_3> fan;
    for (Vertex v : {a, c})
      for (Face g : CGAL::faces_around_target(m_.halfedge(v), m_)) {
        if (g == f) continue;
        const FaceShape before = shape_of_polygon(corners_of(m_, g));
        const std::vector<Point> after = corners_of(m_, g, v, merged);
        if (!keeps_shape(after, {before.normal}, before.sharpest)) return false;
        for (std::size_t i = 0; i < after.size(); ++i)
          if (CGAL::squared_distance(after[i], after[(i + 1) % after.size()]) > longest_before2_) return false;
        for (std::size_t i = 0; i < after.size(); ++i)
          if (!(after[i] == merged) && !(after[(i + 1) % after.size()] == merged))
            fan.emplace_back(merged, after[i], after[(i + 1) % after.size()]);
      }
    for (Vertex v : {a, c}) {
      double nearest2 = std::numeric_limits<double>::infinity();
      for (const Kernel::Triangle_3& t : fan) nearest2 = std::min(nearest2, CGAL::squared_distance(m_.point(v), t));
      if (nearest2 > farthest_before2_) return false;
    }
    // And no other part of the input cut off: the faces around a and c before and after, the
    // faces around their corners unchanged.
    {
      FaceTriangles before, after, unchanged;
      const std::vector<Face> patch = faces_around({a, c});
      std::vector<Vertex> corners;
      for (Face g : patch) {
        before.add(corners_of(m_, g));
        bool around_a = false;
        for (Vertex w : CGAL::vertices_around_face(m_.halfedge(g), m_)) corners.push_back(w), around_a |= w == a;
        if (g != f) after.add(corners_of(m_, g, around_a ? a : c, merged));
      }
      for (Face g : faces_around(corners))
        if (std::find(patch.begin(), patch.end(), g) == patch.end()) unchanged.add(corners_of(m_, g));
      if (!keeps_input_close(before, after, unchanged)) return false;
    }
    // Two triangles across a-c, then the edge collapsed: the triangles go, a-b joins c-b, a-d joins c-d.
    Halfedge into_a = h, into_c = m_.next(m_.next(h));
    CGAL::Euler::split_face(into_a, into_c, m_);
    const Vertex kept = CGAL::Euler::collapse_edge(m_.edge(CGAL::halfedge(a, c, m_).first), m_);
    m_.point(kept) = merged;
    valence_[kept.idx()] = va + vc - 2, --valence_[b.idx()], --valence_[d.idx()];
    ++collapsed_in_search_;
    return true;
  }

  Mesh& m_;
  const std::vector<bool>& fixed_;
  const SurfaceProjection& surface_;
  const InputSamples& input_;
  const CancelSingularPairsOptions& options_;
  std::vector<int> ideal_;    // per vertex index: the valence of no energy
  std::vector<int> valence_;  // per vertex index, kept through every operation
  std::vector<char> border_;  // per vertex index: on the boundary (no operation changes that)
  std::size_t collapsed_in_search_ = 0;
  long rotations_left_ = 0;           // in the search from one vertex
  std::vector<std::size_t> visited_;  // per vertex index: the last rings_around that reached it
  // The faces near the vertex searched from as they were before the search (measure_near), as
  // corners and points; in_snapshot_ per vertex index: snapshot_visit_ when among them.
  std::vector<std::vector<Vertex>> snapshot_corners_;
  std::vector<std::vector<Point>> snapshot_points_;
  std::vector<std::size_t> in_snapshot_;
  std::size_t snapshot_visit_ = 0;
  double slack_ = 0;  // the input guard's, from the snapshot's edge length
  std::size_t kept_off_input_ = 0;
  std::vector<std::size_t> face_visit_, edge_visit_;  // per index: the last search node that listed it
  std::size_t visit_ = 0;
  double sharpest_before_ = 180, farthest_before2_ = 0,
         longest_before2_ = 0;  // near the vertex searched from (measure_near)
};

}  // namespace

CancelSingularPairsResult cancel_singular_pairs(Mesh& m, std::vector<bool>& fixed, const Mesh& reference,
                                                const SurfaceProjection& surface,
                                                const CancelSingularPairsOptions& options) {
  double edges = 0;
  for (Edge e : m.edges()) edges += std::sqrt(CGAL::squared_distance(m.point(m.vertex(e, 0)), m.point(m.vertex(e, 1))));
  const InputSamples input(reference, edges / double(std::max<std::size_t>(m.number_of_edges(), 1)) / 4);
  SingularPairCancelling cancelling(m, fixed, surface, input, options);
  const CancelSingularPairsResult result = cancelling.run();
  auto fixed_map = m.add_property_map<Vertex, bool>("v:cancel_fixed", false).first;
  for (Vertex v : m.vertices()) fixed_map[v] = fixed[v.idx()];
  m.collect_garbage();
  fixed.assign(m.number_of_vertices(), false);
  for (Vertex v : m.vertices()) fixed[v.idx()] = fixed_map[v];
  m.remove_property_map(fixed_map);
  return result;
}

}  // namespace auxmesh::internal
