// Jakob et al.'s extrinsic 4-PoSy smoothing on their multi-resolution hierarchy.
#include "core/remesh/internal/position_field.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numeric>
#include <random>
#include <span>
#include <tuple>

namespace auxmesh::internal {
namespace {

Vector unit(const Vector& v) {
  const double length = std::sqrt(v.squared_length());
  return length > 0 ? v / length : v;
}

Vector tangent(const Vector& v, const Vector& n) { return v - (v * n) * n; }

// The cross field's direction at each vertex: the faces' directions in the vertex's tangent plane,
// averaged as exp(4i angle) so that the four directions of a cross count as one.
template <class Field>
void vertex_frames(const Mesh& m, const CrossField& field, Field& out) {
  out.normal.assign(m.number_of_vertices(), Vector(0, 0, 1));
  out.direction.assign(m.number_of_vertices(), Vector(1, 0, 0));
  for (Vertex v : m.vertices()) {
    Vector n(0, 0, 0);
    for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) {
      if (f == Mesh::null_face()) continue;
      const Halfedge h = m.halfedge(f);
      const Point &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
      n = n + CGAL::cross_product(b - a, c - a);  // area weighted
    }
    n = unit(n);
    if (n.squared_length() == 0) continue;
    Vector e = unit(tangent(m.point(m.target(m.next(m.halfedge(v)))) - m.point(v), n));
    if (e.squared_length() == 0) continue;
    const Vector b = CGAL::cross_product(n, e);
    std::complex<double> sum(0, 0);
    for (Face f : CGAL::faces_around_target(m.halfedge(v), m)) {
      if (f == Mesh::null_face()) continue;
      const Vector d = tangent(field.direction[f.idx()], n);
      sum += std::polar(std::sqrt(d.squared_length()), 4 * std::atan2(d * b, d * e));
    }
    const double angle = std::abs(sum) > 0 ? std::arg(sum) / 4 : 0;
    out.normal[v.idx()] = n;
    out.direction[v.idx()] = std::cos(angle) * e + std::sin(angle) * b;
  }
}

// How many quarter turns about n bring the direction q (a cross) closest to `towards`.
int closest_turn_count(const Vector& q, const Vector& n, const Vector& towards) {
  const Vector t = CGAL::cross_product(n, q);
  const double along[4] = {q * towards, t * towards, -(q * towards), -(t * towards)};
  return int(std::max_element(std::begin(along), std::end(along)) - std::begin(along));
}

// The direction q (a cross about n) turned by a quarter turn multiple to lie closest to `towards`.
Vector closest_turn(const Vector& q, const Vector& n, const Vector& towards) {
  const Vector t = CGAL::cross_product(n, q);
  const Vector candidates[4] = {q, t, -q, -t};
  return candidates[closest_turn_count(q, n, towards)];
}

// j's direction turned to lie closest to i's.
template <class Field>
Vector matched_direction(const Field& pf, std::size_t i, std::size_t j) {
  return closest_turn(pf.direction[j], pf.normal[j], pf.direction[i]);
}

// The point closest to both tangent planes near the two vertices (Jakob et al.'s middle point).
Point middle_point(const Point& p0, const Vector& n0, const Point& p1, const Vector& n1) {
  const double n0p0 = n0 * (p0 - CGAL::ORIGIN), n0p1 = n0 * (p1 - CGAL::ORIGIN);
  const double n1p0 = n1 * (p0 - CGAL::ORIGIN), n1p1 = n1 * (p1 - CGAL::ORIGIN), n0n1 = n0 * n1;
  const double denominator = 1.0 / (1.0 - n0n1 * n0n1 + 1e-4);
  const double lambda0 = 2 * (n0p1 - n0p0 - n0n1 * (n1p0 - n1p1)) * denominator;
  const double lambda1 = 2 * (n1p0 - n1p1 - n0n1 * (n0p1 - n0p0)) * denominator;
  return CGAL::midpoint(p0, p1) - 0.25 * (lambda0 * n0 + lambda1 * n1);
}

struct LatticeFrame {
  Point origin;
  Vector q, t;
};

// The lattice point of `frame` whose cell holds p, as whole steps from the origin.
std::array<int, 2> cell_of(const LatticeFrame& frame, const Point& p, double spacing) {
  const Vector d = p - frame.origin;
  return {int(std::floor(d * frame.q / spacing)), int(std::floor(d * frame.t / spacing))};
}

Point at(const LatticeFrame& frame, std::array<int, 2> k, double spacing) {
  return frame.origin + spacing * (k[0] * frame.q + k[1] * frame.t);
}

struct Compatible {
  Point i, j;                 // the two lattices' representatives closest to each other
  std::array<int, 2> ki, kj;  // their steps from each lattice's own point
};

// The closest pair of representatives, one of each lattice, among the corners of the cells that
// hold the middle point.
Compatible compatible_points(const LatticeFrame& fi, const LatticeFrame& fj, const Point& middle, double spacing) {
  const std::array<int, 2> ci = cell_of(fi, middle, spacing), cj = cell_of(fj, middle, spacing);
  std::array<std::array<int, 2>, 4> kj;
  std::array<Point, 4> pj;  // each of j's corners once, not once per corner of i's
  for (int b = 0; b < 4; ++b) kj[b] = {cj[0] + (b & 1), cj[1] + (b >> 1)}, pj[b] = at(fj, kj[b], spacing);
  Compatible best{};
  double best_distance = INFINITY;
  for (int a = 0; a < 4; ++a) {
    const std::array<int, 2> ki = {ci[0] + (a & 1), ci[1] + (a >> 1)};
    const Point pi = at(fi, ki, spacing);
    for (int b = 0; b < 4; ++b) {
      const double d = CGAL::squared_distance(pi, pj[b]);
      if (d < best_distance) best_distance = d, best = {pi, pj[b], ki, kj[b]};
    }
  }
  return best;
}

template <class Field>
LatticeFrame frame_of(const Field& pf, std::size_t v, const Point& origin) {
  return {origin, pf.direction[v], CGAL::cross_product(pf.normal[v], pf.direction[v])};
}

template <class Field>
LatticeFrame matched_frame_of(const Field& pf, std::size_t i, std::size_t j) {
  const Vector q = matched_direction(pf, i, j);
  return {pf.lattice_point[j], q, CGAL::cross_product(pf.normal[j], q)};
}

// The lattice point of `frame` nearest to p.
Point nearest_lattice_point(const LatticeFrame& frame, const Point& p, double spacing) {
  const Vector d = p - frame.origin;
  return frame.origin +
         spacing * (std::round(d * frame.q / spacing) * frame.q + std::round(d * frame.t / spacing) * frame.t);
}

// Neighbour lists in one flat array (compressed rows, 32-bit indices): the sweeps read them in
// random vertex order many times, and a vector per vertex costs a pointer chase and a cache line
// of its own each time.
struct Neighbours {
  std::vector<std::uint32_t> start{0};  // vertex i's neighbours are index[start[i]] to index[start[i + 1]]
  std::vector<std::uint32_t> index;

  std::size_t size() const { return start.size() - 1; }
  std::span<const std::uint32_t> of(std::size_t i) const {
    return {index.data() + start[i], index.data() + start[i + 1]};
  }
  void end_row() { start.push_back(std::uint32_t(index.size())); }
};

// One level of the multi-resolution hierarchy: the finest is the mesh's vertices, each coarser
// one merges pairs of neighbours with the most similar normals (Jakob et al.'s coarsening).
struct Level {
  std::vector<Point> point;
  std::vector<Vector> normal, direction;
  std::vector<double> area;
  Neighbours neighbours;
  std::vector<Point> lattice_point;
  std::vector<std::size_t> parent;  // per vertex: its vertex in the next coarser level
  std::vector<bool> fixed;          // direction fixed by a feature
};

Level finest_level(const Mesh& m, const CrossField& field) {
  Level level;
  vertex_frames(m, field, level);
  const std::size_t n = m.number_of_vertices();
  level.point.resize(n);
  level.area.assign(n, 0.0);
  level.neighbours.start.reserve(n + 1);
  level.neighbours.index.reserve(m.number_of_halfedges());
  level.fixed.assign(n, false);
  for (Vertex v : m.vertices()) {  // in index order: the mesh has no removed elements
    level.point[v.idx()] = m.point(v);
    for (Vertex w : CGAL::vertices_around_target(m.halfedge(v), m)) level.neighbours.index.push_back(w.idx());
    level.neighbours.end_row();
  }
  for (Face f : m.faces()) {
    const Halfedge h = m.halfedge(f);
    const Point &a = m.point(m.source(h)), &b = m.point(m.target(h)), &c = m.point(m.target(m.next(h)));
    const double third = std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) / 6;
    for (Vertex v : CGAL::vertices_around_face(h, m)) level.area[v.idx()] += third;
  }
  return level;
}

Level coarser_level(Level& fine) {
  const std::size_t n = fine.point.size();
  struct Candidate {
    double score;
    std::size_t i, j;
  };
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : fine.neighbours.of(i))
      if (i < j) candidates.push_back({fine.normal[i] * fine.normal[j], i, j});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.score != b.score ? a.score > b.score : std::tie(a.i, a.j) < std::tie(b.i, b.j);
  });
  const std::size_t none = std::size_t(-1);
  fine.parent.assign(n, none);
  std::size_t next = 0;
  std::vector<std::array<std::size_t, 2>> children;
  for (const Candidate& c : candidates) {
    if (fine.parent[c.i] != none || fine.parent[c.j] != none) continue;
    fine.parent[c.i] = fine.parent[c.j] = next++;
    children.push_back({c.i, c.j});
  }
  for (std::size_t i = 0; i < n; ++i)
    if (fine.parent[i] == none) fine.parent[i] = next++, children.push_back({i, i});

  Level coarse;
  coarse.point.resize(next);
  coarse.normal.resize(next);
  coarse.direction.resize(next);
  coarse.area.resize(next);
  coarse.fixed.resize(next);
  for (std::size_t k = 0; k < next; ++k) {
    const auto [i, j] = children[k];
    coarse.fixed[k] = fine.fixed[i] || fine.fixed[j];
    const double ai = fine.area[i], aj = i == j ? 0.0 : fine.area[j], total = ai + aj;
    coarse.area[k] = total;
    coarse.point[k] =
        total > 0 ? CGAL::ORIGIN + ((fine.point[i] - CGAL::ORIGIN) * ai + (fine.point[j] - CGAL::ORIGIN) * aj) / total
                  : fine.point[i];
    const Vector normal = unit(fine.normal[i] * ai + fine.normal[j] * aj);
    coarse.normal[k] = normal.squared_length() > 0 ? normal : fine.normal[i];
    const Vector q = tangent(fine.direction[i] * ai + matched_direction(fine, i, j) * aj, coarse.normal[k]);
    coarse.direction[k] = q.squared_length() > 0 ? unit(q) : unit(tangent(fine.direction[i], coarse.normal[k]));
    if (fine.fixed[i] != fine.fixed[j]) {  // a feature's direction wins
      const std::size_t f = fine.fixed[i] ? i : j;
      coarse.direction[k] = unit(tangent(fine.direction[f], coarse.normal[k]));
    }
  }
  // Each coarse vertex's neighbours, sorted and without repeats: the pairs of parents across the
  // fine edges, sorted as (vertex, neighbour) keys.
  std::vector<std::uint64_t> links;
  links.reserve(fine.neighbours.index.size());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j : fine.neighbours.of(i))
      if (fine.parent[i] != fine.parent[j]) links.push_back(std::uint64_t(fine.parent[i]) << 32 | fine.parent[j]);
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  coarse.neighbours.start.reserve(next + 1);
  coarse.neighbours.index.reserve(links.size());
  std::size_t link = 0;
  for (std::size_t k = 0; k < next; ++k) {
    for (; link < links.size() && (links[link] >> 32) == k; ++link)
      coarse.neighbours.index.push_back(std::uint32_t(links[link]));
    coarse.neighbours.end_row();
  }
  return coarse;
}

// Gauss-Seidel sweeps of the orientation field (Jakob et al.'s extrinsic 4-RoSy smoothing):
// each free vertex's direction becomes the mean of its neighbours' turned to match.
void smooth_directions(Level& level, int sweeps, std::mt19937_64& random) {
  std::vector<std::size_t> order(level.point.size());
  std::iota(order.begin(), order.end(), 0);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    std::shuffle(order.begin(), order.end(), random);
    for (std::size_t i : order) {
      if (level.fixed[i]) continue;
      Vector sum = level.direction[i] * level.area[i];
      for (std::size_t j : level.neighbours.of(i))
        sum = sum + closest_turn(level.direction[j], level.normal[j], sum) * level.area[j];
      const Vector d = unit(tangent(sum, level.normal[i]));
      if (d.squared_length() > 0) level.direction[i] = d;
    }
  }
}

// What a lattice sweep compares across one neighbour link (i, j), fixed while the directions are:
// j's weight, the middle point of the two tangent planes and j's cross turned to match i's.
struct Link {
  Point middle;
  Vector q, t;
  double weight;
};

// Per neighbour entry of `level`, in the same order.
std::vector<Link> links_of(const Level& level) {
  std::vector<Link> links;
  links.reserve(level.neighbours.index.size());
  for (std::size_t i = 0; i < level.neighbours.size(); ++i)
    for (std::size_t j : level.neighbours.of(i)) {
      const Vector q = matched_direction(level, i, j);
      links.push_back({middle_point(level.point[i], level.normal[i], level.point[j], level.normal[j]), q,
                       CGAL::cross_product(level.normal[j], q), level.area[j]});
    }
  return links;
}

// Gauss-Seidel sweeps in random order: each vertex's lattice averaged with its neighbours'
// (compared where their tangent planes meet), then snapped to the lattice point nearest it.
void smooth_lattice(Level& level, double spacing, int sweeps, std::mt19937_64& random) {
  std::vector<std::size_t> order(level.point.size());
  std::iota(order.begin(), order.end(), 0);
  const std::vector<Link> links = links_of(level);
  for (int sweep = 0; sweep < sweeps; ++sweep) {
    std::shuffle(order.begin(), order.end(), random);
    for (std::size_t i : order) {
      const Point& pi = level.point[i];
      const Vector& ni = level.normal[i];
      const Vector& qi = level.direction[i];
      const Vector ti = CGAL::cross_product(ni, qi);
      Point sum = level.lattice_point[i];
      double weight = 0;
      const std::uint32_t first = level.neighbours.start[i], last = level.neighbours.start[i + 1];
      for (std::uint32_t e = first; e < last; ++e) {
        const Link& link = links[e];
        const double w = link.weight;
        const Compatible c = compatible_points(
            {sum, qi, ti}, {level.lattice_point[level.neighbours.index[e]], link.q, link.t}, link.middle, spacing);
        sum = CGAL::ORIGIN + ((c.i - CGAL::ORIGIN) * weight + (c.j - CGAL::ORIGIN) * w) / (weight + w);
        weight += w;
        sum = sum - ((sum - pi) * ni) * ni;
      }
      level.lattice_point[i] = nearest_lattice_point({sum, qi, ti}, pi, spacing);
    }
  }
}

}  // namespace

PositionField smooth_position_field(const Mesh& m, const CrossField& field, const std::vector<bool>& fixed,
                                    const PositionFieldOptions& options) {
  const double spacing = options.spacing;
  std::vector<Level> levels;
  levels.push_back(finest_level(m, field));
  levels[0].fixed = fixed;
  while (levels.size() < 40) {
    Level coarse = coarser_level(levels.back());
    if (coarse.point.size() == levels.back().point.size()) break;  // every vertex alone: one per component
    levels.push_back(std::move(coarse));
  }
  // Directions, then positions, solved on the coarsest level; each finer level starts from its
  // parent's and is smoothed again.
  std::mt19937_64 random(options.seed);
  for (std::size_t k = levels.size(); k-- > 0;) {
    Level& level = levels[k];
    if (k + 1 < levels.size())
      for (std::size_t i = 0; i < level.point.size(); ++i) {
        if (level.fixed[i]) continue;
        const Vector d = unit(tangent(levels[k + 1].direction[level.parent[i]], level.normal[i]));
        if (d.squared_length() > 0) level.direction[i] = d;
      }
    smooth_directions(level, options.sweeps_per_level, random);
  }
  levels.back().lattice_point = levels.back().point;
  for (std::size_t k = levels.size(); k-- > 0;) {
    Level& level = levels[k];
    if (k + 1 < levels.size()) {
      const Level& coarse = levels[k + 1];
      level.lattice_point.resize(level.point.size());
      for (std::size_t i = 0; i < level.point.size(); ++i) {
        const Point& o = coarse.lattice_point[level.parent[i]];
        const Point in_plane = o - ((o - level.point[i]) * level.normal[i]) * level.normal[i];
        level.lattice_point[i] = nearest_lattice_point(frame_of(level, i, in_plane), level.point[i], spacing);
      }
    }
    smooth_lattice(level, spacing, k == 0 ? options.smoothing_sweeps : options.sweeps_per_level, random);
  }
  PositionField pf;
  pf.spacing = spacing;
  pf.normal = std::move(levels[0].normal);
  pf.direction = std::move(levels[0].direction);
  pf.lattice_point = std::move(levels[0].lattice_point);
  return pf;
}

PositionField snapped_to_nearest_lattice_points(const Mesh& m, PositionField pf) {
  for (Vertex v : m.vertices()) {
    const std::size_t i = v.idx();
    pf.lattice_point[i] = nearest_lattice_point(frame_of(pf, i, pf.lattice_point[i]), m.point(v), pf.spacing);
  }
  return pf;
}

std::array<int, 2> lattice_step(const Mesh& m, const PositionField& pf, std::size_t i, std::size_t j) {
  const Point middle = middle_point(m.point(Vertex(i)), pf.normal[i], m.point(Vertex(j)), pf.normal[j]);
  const Compatible c =
      compatible_points(frame_of(pf, i, pf.lattice_point[i]), matched_frame_of(pf, i, j), middle, pf.spacing);
  return {c.ki[0] - c.kj[0], c.ki[1] - c.kj[1]};
}

int quarter_turns(const PositionField& pf, std::size_t i, std::size_t j) {
  return closest_turn_count(pf.direction[j], pf.normal[j], pf.direction[i]);
}

}  // namespace auxmesh::internal
