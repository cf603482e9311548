// Moves corners of a bow tie mesh back where the fixed attractions fold it (a local search with
// the geometry check as its measure; docs/method.md, "Corners moved back").
#include "core/extract/adjust_bow_tie_corners.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace auxmesh {
namespace {

class CornerAdjuster {
 public:
  CornerAdjuster(const Mesh& quads, Mesh& mesh, const CornerAdjustmentOptions& options)
      : quads_(quads),
        mesh_(mesh),
        options_(options),
        origin_(mesh.property_map<Vertex, Vertex>(prop::origin_vertex).first),
        along_(mesh.property_map<Vertex, Halfedge>(prop::origin_halfedge).first),
        fraction_(mesh.property_map<Vertex, double>(prop::origin_fraction).first) {}

  CornerAdjustment run() {
    CornerAdjustment result;
    result.defects_before = result.defects_after = total_defects();
    if (result.defects_before == 0) return result;  // nothing broken: nothing moves
    const std::size_t n = mesh_.num_vertices();
    start_.resize(n);
    base_fraction_.resize(n);
    scale_.assign(n, 1.0);
    nudges_.assign(n, 0);
    for (Vertex v : mesh_.vertices()) {
      start_[v.idx()] = mesh_.point(v);
      base_fraction_[v.idx()] = fraction_[v];
    }
    // What is broken, found once; later rounds look only there and where moves were made.
    for (Face f : mesh_.faces())
      if (face_defects(mesh_, f, options_.geometry) > 0) watched_faces_.push_back(f);
    for (int round = 0; round < options_.max_rounds; ++round) {
      bool improved = false;
      const std::vector<Face> faces = unique(watched_faces_);
      for (Face f : faces)
        if (face_defects(mesh_, f, options_.geometry) > 0) improved |= improve(corners_of(f));
      if (!improved) break;
    }
    for (Vertex v : mesh_.vertices()) result.adjusted_corners += mesh_.point(v) != start_[v.idx()] ? 1 : 0;
    result.defects_after = total_defects();
    return result;
  }

 private:
  // A change of some vertices: new positions and, for moved corners, their new scales.
  struct Move {
    std::vector<Vertex> vertices;
    std::vector<Point> points;
    std::vector<double> scales;  // negative: a corner that stays (nudged, no scale)
  };

  std::size_t total_defects() const {
    std::size_t defects = 0;
    for (Face f : mesh_.faces()) defects += face_defects(mesh_, f, options_.geometry);
    for (Vertex v : mesh_.vertices()) defects += vertex_defects(mesh_, v, options_.geometry);
    return defects;
  }

  template <typename T>
  static std::vector<T> unique(std::vector<T> items) {
    std::sort(items.begin(), items.end());
    items.erase(std::unique(items.begin(), items.end()), items.end());
    return items;
  }

  std::vector<Vertex> corners_of(Face f) const {
    std::vector<Vertex> corners;
    for (Vertex v : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) corners.push_back(v);
    return corners;
  }

  // The defects a move of `vertices` can change: the faces at them and the fans of those faces' corners.
  struct Region {
    std::vector<Face> faces;
    std::vector<Vertex> corners;
  };
  Region region_of(const std::vector<Vertex>& vertices) const {
    Region region;
    for (Vertex v : vertices)
      for (Face f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_))
        if (f != Face()) region.faces.push_back(f);
    region.faces = unique(std::move(region.faces));
    for (Face f : region.faces)
      for (Vertex u : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) region.corners.push_back(u);
    region.corners = unique(std::move(region.corners));
    return region;
  }
  bool flipped(Face f) const { return turned_against_input(quads_, mesh_, origin_, f); }

  // The defects in the region; a face turned against the input outweighs any of them (none is
  // turned before: build_bow_tie_mesh guarantees it, and no move may turn one).
  std::size_t defects_in(const Region& region) const {
    std::size_t defects = 0;
    for (Face f : region.faces) defects += face_defects(mesh_, f, options_.geometry) + (flipped(f) ? 1000 : 0);
    for (Vertex u : region.corners) defects += vertex_defects(mesh_, u, options_.geometry);
    return defects;
  }

  bool moved(Vertex v) const { return along_[v] != Halfedge(); }

  Point at_scale(Vertex v, double scale) const {
    const Point& a = quads_.point(quads_.source(along_[v]));
    const Point& b = quads_.point(quads_.target(along_[v]));
    return a + base_fraction_[v.idx()] * scale * (b - a);
  }

  void halve(Move& move, Vertex v) const {
    const double scale = scale_[v.idx()] / 2;
    move.vertices.push_back(v);
    move.points.push_back(at_scale(v, scale));
    move.scales.push_back(scale);
  }

  template <typename Vertices>
  Point mean_point(const Vertices& vertices) const {
    Vector sum(0, 0, 0);
    std::size_t count = 0;
    for (Vertex u : vertices) {
      sum = sum + (mesh_.point(u) - CGAL::ORIGIN);
      ++count;
    }
    return CGAL::ORIGIN + sum / double(count);
  }

  // A move of v alone, `share` of the way to `target` (no scale: the corner leaves where its
  // attraction put it).
  void add_move_towards(std::vector<Move>& moves, Vertex v, const Point& target, double share) const {
    Move& m = moves.emplace_back();
    m.vertices.push_back(v);
    m.points.push_back(mesh_.point(v) + share * (target - mesh_.point(v)));
    m.scales.push_back(-1);
  }

  // Moves of v a share of the way towards the centre of each of its faces.
  void add_nudges(std::vector<Move>& moves, Vertex v, double nudge) const {
    if (nudge <= 0 || nudges_[v.idx()] >= options_.max_nudges) return;
    for (Face f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_))
      if (f != Face())
        add_move_towards(moves, v, mean_point(CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)), nudge);
  }

  // Moves of an interior vertex towards the mean of its neighbours, half-way and all the way (the
  // step that untangles a face folded over itself, where no attraction along the input edges does).
  void add_smoothing(std::vector<Move>& moves, Vertex v) const {
    if (mesh_.is_border(v) || nudges_[v.idx()] >= options_.max_nudges) return;
    const Point mean = mean_point(CGAL::vertices_around_target(mesh_.halfedge(v), mesh_));
    for (double share : {0.5, 1.0}) add_move_towards(moves, v, mean, share);
  }

  // The candidate moves among `vertices`: halve one moved corner's attraction, or all of theirs
  // together; nudge one corner towards the centre of one of its faces: a corner that stays, or
  // one that slid along an interior input edge (off that edge: where the input edge it slid along
  // is collinear with the one its neighbour slid along, on either side of their input vertex, no
  // attraction takes it off their line; on the border that vertex cannot move far).
  std::vector<Move> candidates(const std::vector<Vertex>& vertices) const {
    std::vector<Move> moves;
    Move all;
    for (Vertex v : vertices) {
      if (moved(v)) {
        if (scale_[v.idx()] / 2 < options_.min_scale) continue;
        halve(moves.emplace_back(), v);
        halve(all, v);
        continue;
      }
      // A border vertex moves less: the border's shape moves with it.
      add_nudges(moves, v, mesh_.is_border(v) ? options_.border_nudge : options_.nudge);
    }
    if (all.vertices.size() > 1) moves.push_back(std::move(all));
    // Then the moves off the input edges, smoothing last: earlier moves win ties, so these are
    // taken only where the attractions and the nudges of corners that stay do worse.
    for (Vertex v : vertices)
      if (moved(v) && !mesh_.is_border(v)) add_nudges(moves, v, options_.slid_nudge);
    for (Vertex v : vertices) add_smoothing(moves, v);
    return moves;
  }

  // Swaps the move's points with the mesh's (applying it, or undoing it when applied again).
  void swap_points(Move& move) {
    for (std::size_t i = 0; i < move.vertices.size(); ++i) std::swap(mesh_.point(move.vertices[i]), move.points[i]);
  }

  // Takes the candidate that leaves the fewest defects around `vertices`, if fewer than now.
  bool improve(const std::vector<Vertex>& vertices) {
    const Region region = region_of(vertices);
    const std::size_t now = defects_in(region);
    if (now == 0) return false;  // already cleared by an earlier move
    std::vector<Move> moves = candidates(vertices);
    std::size_t best = now, best_move = moves.size();
    for (std::size_t i = 0; i < moves.size(); ++i) {
      swap_points(moves[i]);
      const std::size_t defects = defects_in(region);
      swap_points(moves[i]);
      if (defects < best) best = defects, best_move = i;
    }
    if (best_move == moves.size()) return false;
    Move& move = moves[best_move];
    swap_points(move);
    watched_faces_.insert(watched_faces_.end(), region.faces.begin(), region.faces.end());
    for (std::size_t i = 0; i < move.vertices.size(); ++i) {
      const Vertex v = move.vertices[i];
      if (move.scales[i] < 0) {
        ++nudges_[v.idx()];
        continue;
      }
      scale_[v.idx()] = move.scales[i];
      fraction_[v] = base_fraction_[v.idx()] * move.scales[i];
    }
    return true;
  }

  const Mesh& quads_;
  Mesh& mesh_;
  const CornerAdjustmentOptions& options_;
  Mesh::Property_map<Vertex, Vertex> origin_;
  Mesh::Property_map<Vertex, Halfedge> along_;
  Mesh::Property_map<Vertex, double> fraction_;
  std::vector<Point> start_;
  std::vector<double> base_fraction_, scale_;
  std::vector<int> nudges_;
  std::vector<Face> watched_faces_;  // found broken, or in the region of a move
};

}  // namespace

CornerAdjustment adjust_bow_tie_corners(const Mesh& quads, Mesh& bow_ties, const CornerAdjustmentOptions& options) {
  return CornerAdjuster(quads, bow_ties, options).run();
}

}  // namespace auxmesh
