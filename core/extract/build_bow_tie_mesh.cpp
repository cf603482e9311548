// The bow tie mesh of a paired quad mesh (paper §3.2, merging operator; docs/method.md).
//
// Every corner of a paired quad moves along one of its edges (ends of the shared edge along
// it by s, ends of the opposite edge along that by t); corners of unpaired faces stay. An
// output vertex is therefore named by a key: the input halfedge it moved along, or the input
// vertex it stayed at. Corners that move along the same edge become one vertex.
// The faces are those of a Doo-Sabin-like complex on these keys:
//   - a bow tie per pair (its two quads, the shared edge removed),
//   - an unpaired face as it is (a gap),
//   - an "edge gap" per edge between the images of its two sides,
//   - a "vertex gap" per vertex between the images of its corners,
// where gaps whose corners coincide vanish (their edges are identified). Two edge gaps that
// meet at a regular four-bow-tie vertex form an internal bow tie. The result covers the same
// surface, with the same topology, as the input.
#include "core/extract/build_bow_tie_mesh.h"
#include "core/extract/internal/bow_tie_corners.h"
#include "core/extract/internal/polygon_complex.h"
#include "core/mesh/errors.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

namespace auxmesh {
namespace {

using internal::BowTieUp;
using internal::Key;
using internal::newell;
using internal::remove_repeats;
using Polygon = internal::KeyPolygon;

class BowTieMeshBuilder {
 public:
  BowTieMeshBuilder(const Mesh& quads, const Pairing& pairing, const MergeOptions& options)
      : in_(quads),
        pairing_(pairing),
        options_(options),
        up_(quads.number_of_faces()),
        vertex_key_base_(static_cast<Key>(quads.num_halfedges())) {
    for (Face f : quads.faces()) up_[f.idx()] = pairing.up(f);
  }

  Mesh build() {
    // About one polygon per face, edge and vertex: reserved, so that they are not moved as they come.
    polygons_.reserve(in_.number_of_faces() + in_.number_of_edges() + in_.number_of_vertices());
    add_bow_ties_and_unpaired_faces();
    add_edge_gaps();
    add_vertex_gaps();
    form_internal_bow_ties();
    join_border_edge_gaps();
    absorb_degenerate_gaps();
    return assemble();
  }

 private:
  Key vertex_key(Vertex v) const { return vertex_key_base_ + static_cast<Key>(v.idx()); }
  Key corner_key(Face f, Vertex v) const {
    const Halfedge move = internal::corner_move(in_, up_, f, v);
    return move == Halfedge() ? vertex_key(v) : static_cast<Key>(move.idx());
  }
  bool paired(Face f) const { return up_[f.idx()] != Halfedge(); }
  // Both corners of this side of the edge (h in its face) lie on the edge itself.
  bool side_on_edge(Halfedge h) const {
    const Face f = in_.face(h);
    if (!paired(f)) return true;
    const Halfedge move = internal::corner_move(in_, up_, f, in_.source(h));
    return in_.edge(move) == in_.edge(h);
  }

  std::size_t add_polygon(std::vector<Key> keys, FaceKind kind) {
    polygons_.push_back({std::move(keys), kind, true, false});
    return polygons_.size() - 1;
  }

  void add_bow_ties_and_unpaired_faces() {
    for (Face q : in_.faces()) {
      const Halfedge h = up_[q.idx()];
      if (h == Halfedge()) {
        // Unpaired: its corners stay; a side along which the neighbour's corners move gets
        // those two points too (the edge gap between them would have no area).
        std::vector<Key> keys;
        keys.reserve(2 * in_.degree(q));  // at most: each side may add two points
        for (Halfedge k : CGAL::halfedges_around_face(in_.halfedge(q), in_)) {
          keys.push_back(vertex_key(in_.source(k)));
          const Halfedge o = in_.opposite(k);
          if (!in_.is_border(o) && paired(in_.face(o)) && side_on_edge(o)) {
            keys.push_back(static_cast<Key>(k.idx()));
            keys.push_back(static_cast<Key>(o.idx()));
          }
        }
        add_polygon(std::move(keys), FaceKind::gap);
        continue;
      }
      if (in_.face(h) != q) continue;  // each bow tie once, from its first face
      const Face r = in_.face(in_.opposite(h));
      std::vector<Key> keys;
      keys.reserve(6);
      Halfedge k = h;
      for (int i = 0; i < 4; ++i, k = in_.next(k)) keys.push_back(corner_key(q, in_.target(k)));
      k = in_.next(in_.opposite(h));
      for (int i = 0; i < 2; ++i, k = in_.next(k)) keys.push_back(corner_key(r, in_.target(k)));
      if (internal::has_repeated_key(keys))
        throw TopologyError("bow tie of faces " + std::to_string(q.idx()) + " and " + std::to_string(r.idx()) +
                            " is degenerate");
      add_polygon(std::move(keys), FaceKind::bow_tie);
    }
  }

  void add_edge_gaps() {
    edge_gap_.assign(in_.number_of_edges(), -1);
    for (Edge e : in_.edges()) {
      Halfedge hf = in_.halfedge(e);
      if (in_.is_border(hf)) hf = in_.opposite(hf);
      const Halfedge hg = in_.opposite(hf);
      const Vertex u = in_.source(hf), w = in_.target(hf);
      const Face f = in_.face(hf);
      if (internal::on_shared_edge(in_, up_, hf)) continue;  // inside a bow tie
      std::vector<Key> keys;
      if (in_.is_border(hg)) {
        if (side_on_edge(hf)) continue;  // the face's own edge is the border
        keys = {corner_key(f, w), corner_key(f, u), vertex_key(u), vertex_key(w)};
      } else {
        if (side_on_edge(hf) && side_on_edge(hg)) continue;  // no area between the sides
        const Face g = in_.face(hg);
        keys = {corner_key(f, w), corner_key(f, u), corner_key(g, u), corner_key(g, w)};
      }
      remove_repeats(keys);
      if (keys.size() >= 3) edge_gap_[e.idx()] = static_cast<long>(add_polygon(std::move(keys), FaceKind::gap));
    }
  }

  void add_vertex_gaps() {
    std::vector<Halfedge> corners;
    for (Vertex v : in_.vertices()) {
      if (in_.is_isolated(v)) continue;
      internal::incoming_ccw(in_, v, corners);
      std::vector<Key> keys;
      keys.reserve(corners.size() + 1);
      if (in_.is_border(v)) keys.push_back(vertex_key(v));
      for (Halfedge h : corners) keys.push_back(corner_key(in_.face(h), v));
      remove_repeats(keys);
      internal::add_vertex_gap(
          std::move(keys), vertex_key(v), [&] { return surface_normal(v); }, [this](Key k) { return position(k); },
          polygons_);
    }
  }

  // The input surface's normal at v: the sum of its faces' (area-weighted) normals.
  Vector surface_normal(Vertex v) const {
    Vector n(0, 0, 0);
    for (Halfedge h : CGAL::halfedges_around_target(in_.halfedge(v), in_)) {
      if (in_.is_border(h)) continue;
      std::vector<Point> pts;
      for (Vertex u : CGAL::vertices_around_face(h, in_)) pts.push_back(in_.point(u));
      n = n + newell(pts);
    }
    return n;
  }

  void form_internal_bow_ties() {
    for (const auto& site : pairing_.internal_bow_tie_sites())
      internal::merge_gaps(polygons_, edge_gap_[site.edges[0].idx()], edge_gap_[site.edges[1].idx()],
                           FaceKind::internal_bow_tie);
  }

  // On a border vertex where the two faces' corners meet (the end of a wall), the two border
  // edge gaps form half an internal bow tie: one gap face instead of two slivers.
  void join_border_edge_gaps() {
    std::vector<Halfedge> corners;
    for (Vertex v : in_.vertices()) {
      if (!in_.is_border(v) || in_.degree(v) != 3) continue;
      internal::incoming_ccw(in_, v, corners);
      if (corners.size() != 2) continue;
      const Key a = corner_key(in_.face(corners[0]), v), b = corner_key(in_.face(corners[1]), v);
      if (a != b || a >= vertex_key_base_) continue;
      const Halfedge first_border = in_.next(corners[0]);  // out of v, along the border
      internal::merge_gaps(polygons_, edge_gap_[in_.edge(first_border).idx()], edge_gap_[in_.edge(corners[1]).idx()],
                           FaceKind::gap);
    }
  }

  Point position(Key key) const {
    if (key >= vertex_key_base_) return in_.point(Vertex(key - vertex_key_base_));
    const Halfedge h(key);
    const double t = internal::on_shared_edge(in_, up_, h) ? options_.shared_attraction : options_.opposite_attraction;
    const Point &a = in_.point(in_.source(h)), &b = in_.point(in_.target(h));
    return a + t * (b - a);
  }

  // A gap with (nearly) no area, as where a straight border passes a vertex, joins a gap
  // beside it instead of becoming a sliver face.
  void absorb_degenerate_gaps() {
    internal::absorb_degenerate_gaps(polygons_, [this](Key k) { return position(k); });
  }

  Mesh assemble() {
    const long chi_in = long(in_.number_of_vertices()) - long(in_.number_of_edges()) + long(in_.number_of_faces());
    return internal::assemble_key_polygons(
        polygons_, vertex_key_base_ + in_.num_vertices(), [this](Key k) { return position(k); },
        [this](Key key) {
          if (key >= vertex_key_base_) return internal::KeyOrigin{Vertex(key - vertex_key_base_), Halfedge(), 0.0};
          const Halfedge h(key);
          return internal::KeyOrigin{
              in_.source(h), h,
              internal::on_shared_edge(in_, up_, h) ? options_.shared_attraction : options_.opposite_attraction};
        },
        chi_in);
  }

  const Mesh& in_;
  const Pairing& pairing_;
  MergeOptions options_;
  BowTieUp up_;
  const Key vertex_key_base_;  // keys below: moved along that halfedge; from here: a vertex
  std::vector<Polygon> polygons_;
  std::vector<long> edge_gap_;  // per input edge: its edge gap polygon, or -1
};

}  // namespace

Mesh build_bow_tie_mesh(const Mesh& quads, const Pairing& pairing, const MergeOptions& options) {
  if (&pairing.quads() != &quads) throw InvalidInputError("build_bow_tie_mesh: the pairing was found on another mesh");
  auto in_range = [](double a) { return a > 0.0 && a < 0.5; };
  if (!in_range(options.shared_attraction))
    throw InvalidOptionError("shared_attraction", "`shared_attraction` must lie strictly between 0 and 1/2, got " +
                                                      std::to_string(options.shared_attraction));
  if (!in_range(options.opposite_attraction))
    throw InvalidOptionError("opposite_attraction", "`opposite_attraction` must lie strictly between 0 and 1/2, got " +
                                                        std::to_string(options.opposite_attraction));
  return BowTieMeshBuilder(quads, pairing, options).build();
}

}  // namespace auxmesh
