#include "core/extract/internal/face_adder.h"

#include <algorithm>
#include <limits>

namespace auxmesh::internal {
namespace {

// CGAL::is_border(vertex, graph): a border halfedge around v.
bool on_border(const Mesh& g, Vertex v) {
  for (Halfedge h : CGAL::halfedges_around_target(g.halfedge(v), g))
    if (g.is_border(h)) return true;
  return false;
}
// As CGAL::internal::adjust_incoming_halfedge: v's halfedge a border one where there is one (a name
// of its own: with CGAL's, argument-dependent lookup finds CGAL's template, which clang rejects).
void prefer_border_halfedge(Mesh& g, Vertex v) {
  Halfedge h = g.halfedge(v);
  if (h == Halfedge()) return;
  if (g.target(h) != v) {
    h = g.opposite(h);
    g.set_halfedge(v, h);
  }
  const Halfedge start = h;
  do {
    if (g.is_border(h)) {
      g.set_halfedge(v, h);
      return;
    }
    h = g.opposite(g.next(h));
  } while (h != start);
}

}  // namespace

Face FaceAdder::add(Mesh& g, const std::vector<Vertex>& vertices) {
  const std::size_t n = vertices.size();
  if (n <= 16) {  // the faces of bow tie meshes, nearly all
    for (std::size_t i = 1; i < n; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (vertices[i] == vertices[j]) return Face();
  } else {
    sorted_.assign(vertices.begin(), vertices.end());
    std::sort(sorted_.begin(), sorted_.end());
    if (std::adjacent_find(sorted_.begin(), sorted_.end()) != sorted_.end()) return Face();
  }
  if (n <= 2) return Face();
  halfedges_.assign(n, Halfedge());
  is_new_.assign(n, 0);
  for (std::size_t i = 0, ii = 1; i < n; ++i, ++ii, ii %= n) {
    if (!g.is_isolated(vertices[i]) && !on_border(g, vertices[i])) return Face();
    halfedges_[i] = g.halfedge(vertices[i], vertices[ii]);
    is_new_[i] = halfedges_[i] == Halfedge();
    if (!is_new_[i] && !g.is_border(halfedges_[i])) return Face();
  }
  next_cache_.clear();
  // Re-link patches if necessary.
  for (std::size_t i = 0, ii = 1; i < n; ++i, ++ii, ii %= n) {
    if (is_new_[i] || is_new_[ii]) continue;
    const Halfedge inner_prev = halfedges_[i], inner_next = halfedges_[ii];
    if (g.next(inner_prev) == inner_next) continue;
    // A free gap between border_prev and border_next.
    const Halfedge outer_prev = g.opposite(inner_next);
    Halfedge border_prev = outer_prev;
    do {
      border_prev = g.opposite(g.next(border_prev));
    } while (!g.is_border(border_prev) || border_prev == inner_prev);
    const Halfedge border_next = g.next(border_prev);
    if (border_next == inner_next) return Face();
    const Halfedge patch_start = g.next(inner_prev), patch_end = g.prev(inner_next);
    next_cache_.emplace_back(border_prev, patch_start);
    next_cache_.emplace_back(patch_end, border_next);
    next_cache_.emplace_back(inner_prev, inner_next);
  }
  // Missing edges.
  for (std::size_t i = 0, ii = 1; i < n; ++i, ++ii, ii %= n) {
    if (!is_new_[i]) continue;
    halfedges_[i] = g.add_edge(vertices[i], vertices[ii]);
    g.set_face(g.opposite(halfedges_[i]), Face());  // it may be recycled
  }
  const Face f = g.add_face();
  g.set_halfedge(f, halfedges_[n - 1]);
  // Halfedges.
  for (std::size_t i = 0, ii = 1; i < n; ++i, ++ii, ii %= n) {
    const Vertex v = vertices[ii];
    const Halfedge inner_prev = halfedges_[i], inner_next = halfedges_[ii];
    const int id = (is_new_[i] ? 1 : 0) | (is_new_[ii] ? 2 : 0);
    if (id) {
      const Halfedge outer_prev = g.opposite(inner_next), outer_next = g.opposite(inner_prev);
      if (id == 1) {  // prev is new, next is old
        const Halfedge border_prev = g.prev(inner_next);
        next_cache_.emplace_back(border_prev, outer_next);
        g.set_halfedge(v, border_prev);
      } else if (id == 2) {  // next is new, prev is old
        const Halfedge border_next = g.next(inner_prev);
        next_cache_.emplace_back(outer_prev, border_next);
        g.set_halfedge(v, outer_prev);
      } else {  // both are new: a border halfedge with v as target, if any
        Halfedge hv = g.halfedge(v);
        if (hv != Halfedge() && !g.is_border(hv)) {
          for (Halfedge around : CGAL::halfedges_around_target(hv, g))
            if (g.is_border(around)) {
              hv = around;
              break;
            }
          if (!g.is_border(hv)) hv = Halfedge();
        }
        if (hv == Halfedge()) {
          g.set_halfedge(v, outer_prev);
          next_cache_.emplace_back(outer_prev, outer_next);
        } else {
          const Halfedge border_next = g.next(hv);
          next_cache_.emplace_back(hv, outer_next);
          next_cache_.emplace_back(outer_prev, border_next);
        }
      }
      next_cache_.emplace_back(inner_prev, inner_next);
    }
    g.set_face(halfedges_[i], f);
  }
  for (const auto& [a, b] : next_cache_) g.set_next(a, b);
  for (Vertex v : vertices) prefer_border_halfedge(g, v);
  return f;
}

namespace {

// Whether a face's corners repeat (as FaceAdder::add tests before adding it).
bool repeats_a_corner(const std::uint32_t* first, const std::uint32_t* last) {
  const std::size_t n = std::size_t(last - first);
  if (n <= 16) {
    for (std::size_t i = 1; i < n; ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (first[i] == first[j]) return true;
    return false;
  }
  std::vector<std::uint32_t> sorted(first, last);
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

}  // namespace

// What adding the faces one by one leaves, where the result is a 2-manifold mesh:
//  - edges in the order their first side comes (face by face, side by side), each edge's first
//    halfedge along that side; every face's halfedge its side from its last corner to its first;
//  - a border halfedge into v followed by the border halfedge out of v (there is one);
//  - a border vertex's halfedge its border halfedge in (where every add_face leaves it), an
//    interior vertex's the side into it of the last face at it: that face closed its fan, and
//    before it the vertex's halfedge was the border halfedge that became that side.
// Written straight into the mesh's arrays, sized once; besides them, one list link per edge.
bool add_faces_in_one_pass(Mesh& mesh, const std::vector<std::uint32_t>& corners,
                           const std::vector<std::uint32_t>& starts, std::size_t edge_count) {
  using Index = std::uint32_t;
  constexpr Index none = std::numeric_limits<Index>::max();
  const std::size_t vertex_count = mesh.num_vertices(), face_count = starts.empty() ? 0 : starts.size() - 1;
  if (mesh.num_halfedges() != 0 || mesh.num_faces() != 0 || edge_count >= none / 2) return false;
  for (std::size_t f = 0; f < face_count; ++f) {
    if (starts[f + 1] - starts[f] < 3 || repeats_a_corner(&corners[starts[f]], &corners[starts[f + 1]])) return false;
    for (std::size_t s = starts[f]; s < starts[f + 1]; ++s)
      if (corners[s] >= vertex_count) return false;
  }
  mesh.resize(Mesh::size_type(vertex_count), Mesh::size_type(edge_count), Mesh::size_type(face_count));
  auto fail = [&] {  // back to the vertices alone
    mesh.resize(Mesh::size_type(vertex_count), 0, 0);
    for (Vertex v : mesh.vertices()) mesh.set_halfedge(v, Halfedge());
    return false;
  };
  // The edges at each vertex where it is the lower end, as a list: first_edge[v], next_edge[e].
  std::vector<Index> first_edge(vertex_count, none), next_edge(edge_count);
  Index used = 0;
  for (std::size_t f = 0; f < face_count; ++f) {
    const Face face{Mesh::size_type(f)};
    Halfedge first, previous;
    for (std::size_t s = starts[f]; s < starts[f + 1]; ++s) {
      const Index u = corners[s], w = corners[s + 1 == starts[f + 1] ? starts[f] : s + 1];
      const Index low = std::min(u, w), high = std::max(u, w);
      Index e = first_edge[low];
      while (e != none) {
        const Halfedge h(2 * e);  // its ends: target(h) and target(opposite(h)), one of them `low`
        if ((mesh.target(h).idx() == low ? mesh.target(mesh.opposite(h)) : mesh.target(h)).idx() == high) break;
        e = next_edge[e];
      }
      Halfedge h;
      if (e == none) {  // a new edge, along this side
        if (used == edge_count) return fail();
        e = used++;
        next_edge[e] = first_edge[low];
        first_edge[low] = e;
        h = Halfedge(2 * e);
        mesh.set_target(h, Vertex(w));
        mesh.set_target(mesh.opposite(h), Vertex(u));
      } else {  // the edge's second side, against its first
        h = Halfedge(2 * e + 1);
        if (mesh.target(h).idx() != w || mesh.face(h) != Face()) return fail();  // two faces on one side
      }
      mesh.set_face(h, face);
      if (previous == Halfedge()) {
        first = h;
      } else {
        mesh.set_next(previous, h);
      }
      previous = h;
      mesh.set_halfedge(Vertex(w), h);  // the last face's side into w
    }
    mesh.set_next(previous, first);
    mesh.set_halfedge(face, previous);  // from the last corner to the first
  }
  if (used != edge_count) return fail();
  // The border: at each vertex at most one border halfedge out (border_out, in first_edge's
  // room) and one in (becomes the vertex's halfedge), linked.
  std::vector<Index>& border_out = first_edge;
  std::fill(border_out.begin(), border_out.end(), none);
  const std::size_t halfedge_count = 2 * std::size_t(edge_count);
  for (std::size_t k = 0; k < halfedge_count; ++k) {
    const Halfedge b{Mesh::size_type(k)};
    if (mesh.face(b) != Face()) continue;
    Index& out = border_out[mesh.target(mesh.opposite(b)).idx()];
    if (out != none) return fail();  // two fans meet at a vertex
    out = Index(k);
  }
  for (std::size_t k = 0; k < halfedge_count; ++k) {
    const Halfedge b{Mesh::size_type(k)};
    if (mesh.face(b) != Face()) continue;
    const Vertex v = mesh.target(b);
    if (border_out[v.idx()] == none || mesh.face(mesh.halfedge(v)) == Face()) return fail();  // (two in)
    mesh.set_halfedge(v, b);
    mesh.set_next(b, Halfedge(border_out[v.idx()]));
  }
  // Each vertex's faces one fan: around every vertex from its halfedge, every halfedge is met.
  std::size_t met = 0;
  for (Vertex v : mesh.vertices()) {
    const Halfedge start = mesh.halfedge(v);
    if (start == Halfedge()) continue;  // isolated
    Halfedge h = start;
    do {
      h = mesh.opposite(mesh.next(h));
      if (++met > halfedge_count) return fail();
    } while (h != start);
  }
  if (met != halfedge_count) return fail();  // a vertex with more than one fan (one of them closed)
  return true;
}

}  // namespace auxmesh::internal
