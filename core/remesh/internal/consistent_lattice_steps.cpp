// The flow is QuadriFlow's, on a graph of our own: one node per component of every face's sum
// (two per face) and one ground node that stands for every place a sum need not vanish (singular
// faces, the outside of the border). Each edge's two step components are arcs between the face
// equations they enter with opposite signs; a unit of flow along one changes that step by one.
// Successive shortest paths with potentials, each Dijkstra stopped at the first sink it reaches,
// so that one augmentation only visits the faces near its torn triangle.
#include "core/remesh/internal/consistent_lattice_steps.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>

namespace auxmesh::internal {
namespace {

// v turned by `turns` quarter turns counterclockwise (in a frame's coordinates).
LatticeStep turned(LatticeStep v, int turns) {
  for (int k = 0; k < (turns & 3); ++k) v = {-v[1], v[0]};
  return v;
}

// How the step of a halfedge's edge enters its face's sum: the sign of the edge's direction along
// the halfedge and the quarter turns from the edge's frame (its vertex 0) into the face's.
struct Entry {
  int sign;
  int turns;
};

Entry entry_of(const Mesh& m, const PositionField& field, Halfedge h, Vertex face_first) {
  const Edge e = m.edge(h);
  const Vertex u = m.vertex(e, 0);
  const int sign = m.source(h) == u ? 1 : -1;
  return {sign, 4 - quarter_turns(field, face_first.idx(), u.idx())};
}

bool is_singular(const Mesh& m, const PositionField& field, Face f) {
  const Halfedge h = m.halfedge(f);
  const std::size_t a = m.source(h).idx(), b = m.target(h).idx(), c = m.target(m.next(h)).idx();
  return (quarter_turns(field, a, b) + quarter_turns(field, b, c) + quarter_turns(field, c, a)) % 4 != 0;
}

// A residual graph for successive shortest paths: arc 2i and 2i+1 are each other's reverse.
struct FlowGraph {
  std::vector<std::uint32_t> head;  // per arc
  std::vector<int> capacity;        // per arc: residual
  std::vector<std::int64_t> cost;   // per arc
  std::vector<std::size_t> first;   // per node: its arcs out in `out`, CSR
  std::vector<std::uint32_t> out;

  void add_arc(std::uint32_t from, std::uint32_t to, int cap, std::int64_t c, std::vector<std::uint32_t>& tail) {
    head.push_back(to), capacity.push_back(cap), cost.push_back(c), tail.push_back(from);
    head.push_back(from), capacity.push_back(0), cost.push_back(-c), tail.push_back(to);
  }
  void finish(std::size_t nodes, const std::vector<std::uint32_t>& tail) {
    first.assign(nodes + 1, 0);
    for (std::uint32_t t : tail) ++first[t + 1];
    for (std::size_t i = 0; i < nodes; ++i) first[i + 1] += first[i];
    out.resize(tail.size());
    std::vector<std::size_t> next(first.begin(), first.end() - 1);
    for (std::uint32_t a = 0; a < tail.size(); ++a) out[next[tail[a]]++] = a;
  }
};

// Successive shortest paths from `source` to `sink` with potentials (Dijkstra on reduced costs,
// stopped once it settles the sink), until the sink is out of reach: a flow of the largest value
// at the least cost.
void successive_shortest_paths(FlowGraph& g, std::uint32_t source, std::uint32_t sink) {
  const std::size_t n = g.first.size() - 1;
  constexpr std::int64_t infinity = std::numeric_limits<std::int64_t>::max() / 4;
  constexpr std::uint32_t none = std::uint32_t(-1);
  std::vector<std::int64_t> potential(n, 0), distance(n, infinity);
  std::vector<std::uint32_t> via(n, none);  // the arc a node was reached by
  std::vector<bool> done(n, false);
  std::vector<std::uint32_t> touched, settled;
  using Item = std::pair<std::int64_t, std::uint32_t>;
  for (;;) {
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    distance[source] = 0, via[source] = none;
    touched.push_back(source);
    queue.push({0, source});
    bool reached = false;
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (done[v] || d != distance[v]) continue;
      if (v == sink) {
        reached = true;
        break;
      }
      done[v] = true;
      settled.push_back(v);
      for (std::size_t k = g.first[v]; k < g.first[v + 1]; ++k) {
        const std::uint32_t a = g.out[k];
        if (g.capacity[a] <= 0) continue;
        const std::uint32_t w = g.head[a];
        const std::int64_t dw = d + g.cost[a] + potential[v] - potential[w];
        if (done[w] || dw >= distance[w]) continue;
        if (distance[w] == infinity) touched.push_back(w);
        distance[w] = dw, via[w] = a;
        queue.push({dw, w});
      }
    }
    if (reached) {
      // Reduced costs stay non-negative when settled nodes' potentials rise by their distance
      // and all others' by the sink's: the same as lowering the settled ones by the difference.
      const std::int64_t at_sink = distance[sink];
      for (std::uint32_t v : settled) potential[v] += distance[v] - at_sink;
      int amount = std::numeric_limits<int>::max();
      for (std::uint32_t v = sink; v != source; v = g.head[via[v] ^ 1]) amount = std::min(amount, g.capacity[via[v]]);
      for (std::uint32_t v = sink; v != source; v = g.head[via[v] ^ 1])
        g.capacity[via[v]] -= amount, g.capacity[via[v] ^ 1] += amount;
    }
    for (std::uint32_t v : touched) distance[v] = infinity, done[v] = false;
    touched.clear(), settled.clear();
    if (!reached) break;
  }
}

}  // namespace

std::vector<LatticeStep> edge_lattice_steps(const Mesh& m, const PositionField& field) {
  std::vector<LatticeStep> step(m.number_of_edges());
  for (Edge e : m.edges()) step[e.idx()] = lattice_step(m, field, m.vertex(e, 0).idx(), m.vertex(e, 1).idx());
  return step;
}

FaceStepSums face_step_sums(const Mesh& m, const PositionField& field, const std::vector<LatticeStep>& step) {
  FaceStepSums sums;
  sums.sum.assign(m.number_of_faces(), {0, 0});
  sums.singular.assign(m.number_of_faces(), false);
  for (Face f : m.faces()) {
    const Vertex first = m.source(m.halfedge(f));
    LatticeStep& sum = sums.sum[f.idx()];
    for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const Entry entry = entry_of(m, field, h, first);
      const LatticeStep s = turned(step[m.edge(h).idx()], entry.turns);
      sum[0] += entry.sign * s[0], sum[1] += entry.sign * s[1];
    }
    sums.singular[f.idx()] = is_singular(m, field, f);
  }
  return sums;
}

ConsistentLatticeSteps consistent_lattice_steps(const Mesh& m, const PositionField& field,
                                                std::vector<LatticeStep> step, const LatticeStepFlowOptions& options) {
  ConsistentLatticeSteps result;
  result.step = std::move(step);
  const FaceStepSums sums = face_step_sums(m, field, result.step);
  const std::uint32_t ground = std::uint32_t(2 * m.number_of_faces());
  std::vector<std::int64_t> excess(ground + 1, 0);
  for (Face f : m.faces()) {
    if (sums.singular[f.idx()]) continue;
    const LatticeStep& s = sums.sum[f.idx()];
    excess[2 * f.idx()] = s[0], excess[2 * f.idx() + 1] = s[1];
    result.torn_faces_before += s != LatticeStep{0, 0};
  }
  if (result.torn_faces_before == 0) return result;

  // Where one unit of an edge's step component enters a face: its equation node and sign.
  struct Node {
    std::uint32_t node;
    int sign;
  };
  const auto node_of = [&](Halfedge h, int component) -> Node {
    if (m.is_border(h) || sums.singular[m.face(h).idx()]) return {ground, 0};
    const Face f = m.face(h);
    const Entry entry = entry_of(m, field, h, m.source(m.halfedge(f)));
    const LatticeStep unit = turned(component == 0 ? LatticeStep{1, 0} : LatticeStep{0, 1}, entry.turns);
    const int c = unit[0] != 0 ? 0 : 1;
    return {std::uint32_t(2 * f.idx() + c), entry.sign * unit[c]};
  };
  const double spacing = field.spacing;
  // A unit's cost: 0.2, plus how far beyond half a step it moves the step from the vertices'
  // own offset along the edge's direction (x 100, +1 so that nothing is free). Changes where
  // both vertices lie near the border between two lattice points cost little: the flow's
  // paths follow those borders, where reassigning a vertex to the other point distorts least.
  const auto unit_cost = [](int from, int to, double offset) {
    const auto beyond_half = [&](int step) { return std::max(0.0, std::abs(step - offset) - 0.5); };
    return std::max<std::int64_t>(0, std::lround(100 * (0.2 + beyond_half(to) - beyond_half(from)))) + 1;
  };
  FlowGraph graph;
  std::vector<std::uint32_t> tail;
  struct Variable {
    std::uint32_t edge;
    int component;
    std::size_t first_arc;  // 4 arcs (with reverses): +1, +2 then -1, -2
  };
  std::vector<Variable> variables;
  for (Edge e : m.edges()) {
    const Halfedge h = m.halfedge(e);
    const Vertex u = m.vertex(e, 0), w = m.vertex(e, 1);
    const std::size_t ui = u.idx();
    const Vector q = field.direction[ui], t = CGAL::cross_product(field.normal[ui], q);
    const Vector along = m.point(w) - m.point(u);
    const double offset[2] = {along * q / spacing, along * t / spacing};
    for (int component = 0; component < 2; ++component) {
      Node a = node_of(h, component), b = node_of(m.opposite(h), component);
      if (a.node == ground && b.node == ground) continue;
      if (a.node != ground && b.node != ground && a.sign == b.sign) continue;  // no flow: both sums move together
      // plus: the node whose sum rises when the step grows by one; minus: the one whose sum falls.
      const bool a_rises = a.node == ground ? b.sign < 0 : a.sign > 0;
      const Node plus = a_rises ? a : b, minus = a_rises ? b : a;
      const int s = result.step[e.idx()][component];
      const double o = offset[component];
      variables.push_back({std::uint32_t(e.idx()), component, graph.head.size()});
      // A unit of flow from minus to plus grows the step (it lowers minus's sum, raises plus's).
      graph.add_arc(minus.node, plus.node, 1, unit_cost(s, s + 1, o), tail);
      graph.add_arc(minus.node, plus.node, 1, unit_cost(s + 1, s + 2, o), tail);
      graph.add_arc(plus.node, minus.node, 1, unit_cost(s, s - 1, o), tail);
      graph.add_arc(plus.node, minus.node, 1, unit_cost(s - 1, s - 2, o), tail);
    }
  }
  // A face's positive sum is supply, a negative one demand. The ground can give every demand and
  // take every supply (a tear may end in a singular face or at the border): of the flows that
  // meet them all, the cheapest pairs tears where that costs less than sending both to the ground.
  // With a cost for leaving a tear, its supply may also go straight to the sink (its demand come
  // straight from the source) at that cost: the tear stays.
  const std::uint32_t source = ground + 1, sink = ground + 2;
  const std::optional<std::int64_t> leave =
      options.torn_face_cost ? std::optional(std::llround(100 * *options.torn_face_cost)) : std::nullopt;
  int supply = 0, demand = 0;
  for (std::uint32_t v = 0; v < ground; ++v) {
    if (excess[v] > 0) graph.add_arc(source, v, int(excess[v]), 0, tail), supply += int(excess[v]);
    if (excess[v] < 0) graph.add_arc(v, sink, int(-excess[v]), 0, tail), demand -= int(excess[v]);
    if (leave && excess[v] > 0) graph.add_arc(v, sink, int(excess[v]), *leave, tail);
    if (leave && excess[v] < 0) graph.add_arc(source, v, int(-excess[v]), *leave, tail);
  }
  graph.add_arc(source, ground, demand, 0, tail);
  graph.add_arc(ground, sink, supply, 0, tail);
  graph.finish(ground + 3, tail);
  successive_shortest_paths(graph, source, sink);

  std::vector<bool> changed(m.number_of_edges(), false);
  for (const Variable& v : variables) {
    const std::size_t a = v.first_arc;
    const int change = graph.capacity[a + 1] + graph.capacity[a + 3] - graph.capacity[a + 5] - graph.capacity[a + 7];
    if (change == 0) continue;
    result.step[v.edge][v.component] += change;
    changed[v.edge] = true;
  }
  result.changed_edges = std::size_t(std::count(changed.begin(), changed.end(), true));
  const FaceStepSums after = face_step_sums(m, field, result.step);
  for (Face f : m.faces())
    result.torn_faces_after += !after.singular[f.idx()] && after.sum[f.idx()] != LatticeStep{0, 0};
  return result;
}

ZeroStepGroups zero_step_groups(const Mesh& m, const std::vector<LatticeStep>& step) {
  const std::size_t n = m.number_of_vertices();
  std::vector<std::size_t> parent(n);
  for (std::size_t v = 0; v < n; ++v) parent[v] = v;
  const auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (Edge e : m.edges())
    if (step[e.idx()] == LatticeStep{0, 0}) parent[root(m.vertex(e, 0).idx())] = root(m.vertex(e, 1).idx());
  ZeroStepGroups groups;
  groups.group.assign(n, -1);
  for (std::size_t v = 0; v < n; ++v)
    if (groups.group[root(v)] < 0) groups.group[root(v)] = groups.count++;
  for (std::size_t v = 0; v < n; ++v) groups.group[v] = groups.group[root(v)];
  return groups;
}

PositionField lattice_points_following(const Mesh& m, const PositionField& field,
                                       const std::vector<LatticeStep>& step) {
  const std::size_t n = m.number_of_vertices();
  const ZeroStepGroups zero_step = zero_step_groups(m, step);
  const std::vector<int>& group = zero_step.group;
  const int groups = zero_step.count;

  // Normal equations of: X[group(w)] - X[group(u)] = spacing (step along u's directions) per
  // edge (u, w) between groups, and anchor (X[group(v)] = the field's point of v) per vertex.
  constexpr double anchor = 1;
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(groups, 3);
  const auto add = [&](int g, const Vector& d, double w) {
    rhs(g, 0) += w * d.x(), rhs(g, 1) += w * d.y(), rhs(g, 2) += w * d.z();
  };
  for (Edge e : m.edges()) {
    const std::size_t u = m.vertex(e, 0).idx(), w = m.vertex(e, 1).idx();
    const int a = group[u], b = group[w];
    if (a == b) continue;
    const Vector q = field.direction[u], t = CGAL::cross_product(field.normal[u], q);
    const Vector d = field.spacing * (step[e.idx()][0] * q + step[e.idx()][1] * t);
    entries.push_back({a, a, 1}), entries.push_back({b, b, 1}), entries.push_back({a, b, -1}),
        entries.push_back({b, a, -1});
    add(b, d, 1), add(a, -d, 1);
  }
  for (std::size_t v = 0; v < n; ++v) {
    entries.push_back({group[v], group[v], anchor});
    add(group[v], field.lattice_point[v] - CGAL::ORIGIN, anchor);
  }
  Eigen::SparseMatrix<double> system(groups, groups);
  system.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(system);
  PositionField result = field;
  if (solver.info() != Eigen::Success) return result;
  const Eigen::MatrixXd x = solver.solve(rhs);
  if (solver.info() != Eigen::Success || !x.allFinite()) return result;
  for (Vertex v : m.vertices()) {
    const int g = group[v.idx()];
    const Point p(x(g, 0), x(g, 1), x(g, 2));
    const Vector& normal = field.normal[v.idx()];
    const Point in_plane = p - ((p - m.point(v)) * normal) * normal;  // in v's tangent plane
    result.lattice_point[v.idx()] = in_plane;
  }
  return result;
}

}  // namespace auxmesh::internal
