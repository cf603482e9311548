// Opens narrow faces of a bow tie mesh by moving their corners along their input edges (a local
// search with the face's largest inset as its measure; docs/lattice.md).
#include "core/lattice/open_faces_by_moving_corners.h"

#include "core/lattice/internal/construction.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

namespace auxmesh {
namespace {

// Bisections of the inset that measure how far a narrow face is from opening.
constexpr int inset_bisections = 7;

class CornerOpener {
 public:
  CornerOpener(const Mesh& quads, Mesh& mesh, const CornerOpeningOptions& options)
      : quads_(quads), mesh_(mesh), options_(options), inset_(options.strut_width / 2) {}

  CornerOpening run() {
    CornerOpening result;
    auto origin = mesh_.property_map<Vertex, Vertex>(prop::origin_vertex);
    auto along = mesh_.property_map<Vertex, Halfedge>(prop::origin_halfedge);
    auto fraction = mesh_.property_map<Vertex, double>(prop::origin_fraction);
    auto kind = mesh_.property_map<Face, FaceKind>(prop::face_kind);
    if (!origin.second || !along.second || !fraction.second || !kind.second)
      return result;  // not a bow tie mesh: nothing to move along
    origin_ = origin.first;
    along_ = along.first;
    fraction_ = fraction.first;
    kind_ = kind.first;
    const internal::Frame frame = internal::make_frame(mesh_);
    opens_.assign(mesh_.num_faces(), false);
    std::vector<Face> narrow, leaning;
    std::vector<double> target(mesh_.num_faces(), 0);
    for (Face f : mesh_.faces()) {
      if (!frame.face_is_flat[f.idx()]) continue;  // curved: the lattice closes it whatever its corners
      target[f.idx()] = inset_ + lean(frame, f);
      const std::optional<internal::FaceHole> hole = internal::face_hole(mesh_, f);
      opens_[f.idx()] = hole && internal::face_hole_opens(*hole, inset_);
      if (!opens_[f.idx()])
        narrow.push_back(f);
      else if (options_.open_leaning_faces && !internal::face_hole_opens(*hole, target[f.idx()]))
        leaning.push_back(f);
    }
    result.narrow_faces = narrow.size();
    result.leaning_faces = leaning.size();
    if (narrow.empty() && leaning.empty()) return result;
    std::vector<Point> start(mesh_.points().begin(), mesh_.points().end());
    for (Face f : narrow) open_face(f, target[f.idx()]);
    for (Face f : leaning) open_face(f, target[f.idx()]);
    // As the lattice will judge them: flat (moves may bend a face; face_hole_opens is false for a
    // face that is not) and open at the strut's inset.
    for (Face f : narrow) result.opened_faces += internal::face_hole_opens(mesh_, f, inset_) ? 1 : 0;
    for (Face f : leaning) result.straightened_faces += internal::face_hole_opens(mesh_, f, target[f.idx()]) ? 1 : 0;
    for (Vertex v : mesh_.vertices()) result.moved_corners += mesh_.point(v) != start[v.idx()] ? 1 : 0;
    return result;
  }

 private:
  // How far the top or bottom of f's hole walls leans over in its plane: the walls stand on the
  // corners' vertex normals, strut_thickness / 2 (times the mitre) up and down.
  double lean(const internal::Frame& frame, Face f) const {
    const Vector& n = frame.face_normal[f.idx()];
    double most = 0;
    for (Vertex u : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) {
      const Vector& m = frame.vertex_normal[u.idx()];
      const Vector across = m - (m * n) * n;
      most = std::max(most, frame.mitre[u.idx()] * std::sqrt(across.squared_length()));
    }
    return options_.strut_thickness / 2 * most;
  }

  // The largest inset (up to `target`) at which f's hole opens, to within 2^-7 of it.
  double largest_inset(Face f, double target) const {
    return inset_above(f, target, -1, [] { return true; }).value_or(0);
  }

  // largest_inset(f, target) when it is above `floor` and `wanted()` holds, else nullopt; wanted
  // is asked once the inset is known to be above floor. The bisection's result never exceeds its
  // upper end, so it stops as soon as that end is at most floor, or once wanted() says no: the
  // same moves as a full bisection before the comparison, with fewer checks of the face.
  template <class Wanted>
  std::optional<double> inset_above(Face f, double target, double floor, Wanted wanted) const {
    if (floor >= target) return std::nullopt;
    const std::optional<internal::FaceHole> face = internal::face_hole(mesh_, f);
    if (!face) return floor < 0 && wanted() ? std::optional<double>(0) : std::nullopt;  // opens at no inset
    if (internal::face_hole_opens(*face, target)) return wanted() ? std::optional<double>(target) : std::nullopt;
    double lo = 0, hi = target;
    bool asked = false;
    for (int i = 0; i < inset_bisections; ++i) {
      if (hi <= floor) return std::nullopt;
      if (!asked && lo > floor) {
        if (!wanted()) return std::nullopt;
        asked = true;
      }
      const double mid = (lo + hi) / 2;
      (internal::face_hole_opens(*face, mid) ? lo : hi) = mid;
    }
    if (!(lo > floor) || (!asked && !wanted())) return std::nullopt;
    return lo;
  }

  Point at_fraction(Vertex v, double t) const {
    const Point& a = quads_.point(quads_.source(along_[v]));
    const Point& b = quads_.point(quads_.target(along_[v]));
    return a + t * (b - a);
  }

  // A corner that moved along an input edge and still lies where its fraction puts it (and, unless
  // allowed, off the border: a border corner moves the border's outer walls too).
  bool movable(Vertex v) const {
    if (along_[v] == Halfedge() || (mesh_.is_border(v) && !options_.move_border_corners)) return false;
    const double length2 =
        CGAL::squared_distance(quads_.point(quads_.source(along_[v])), quads_.point(quads_.target(along_[v])));
    return CGAL::squared_distance(mesh_.point(v), at_fraction(v, fraction_[v])) <= 1e-18 * length2;
  }

  // What a move of v must keep, measured before it: per face and fan around it.
  struct Region {
    std::vector<Face> faces;
    std::vector<Vertex> corners;
    std::vector<std::size_t> face_defects, vertex_defects;
    std::vector<bool> opens, reentrant;
  };

  Region region_of(Vertex v) const {
    Region region;
    for (Face f : CGAL::faces_around_target(mesh_.halfedge(v), mesh_))
      if (f != Face()) region.faces.push_back(f);
    for (Face f : region.faces)
      for (Vertex u : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) region.corners.push_back(u);
    std::sort(region.corners.begin(), region.corners.end());
    region.corners.erase(std::unique(region.corners.begin(), region.corners.end()), region.corners.end());
    for (Face f : region.faces) {
      region.face_defects.push_back(face_defects(mesh_, f, options_.geometry));
      region.opens.push_back(opens_[f.idx()]);
      region.reentrant.push_back(reentrant(f));
    }
    for (Vertex u : region.corners) region.vertex_defects.push_back(vertex_defects(mesh_, u, options_.geometry));
    return region;
  }

  // The region as it is now keeps every invariant it had (`narrow`: the face being opened).
  bool keeps(const Region& region, Face narrow) const {
    for (std::size_t i = 0; i < region.faces.size(); ++i) {
      const Face f = region.faces[i];
      if (face_defects(mesh_, f, options_.geometry) > region.face_defects[i] ||
          turned_against_input(quads_, mesh_, origin_, f))
        return false;
      if (f != narrow && region.opens[i] && !internal::face_hole_opens(mesh_, f, inset_)) return false;
      if (region.reentrant[i] && !reentrant(f)) return false;
    }
    for (std::size_t i = 0; i < region.corners.size(); ++i)
      if (vertex_defects(mesh_, region.corners[i], options_.geometry) > region.vertex_defects[i]) return false;
    return true;
  }

  // A bow tie's waist (its two corners on the shared input edge, opposite in the hexagon) is
  // shorter than both its ends; true for other faces.
  bool reentrant(Face f) const {
    if (kind_[f] != FaceKind::bow_tie || mesh_.degree(f) != 6) return true;
    std::vector<Vertex> c;
    for (Vertex u : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_)) c.push_back(u);
    const auto on_edge = [&](Vertex u) { return along_[u] == Halfedge() ? Edge() : quads_.edge(along_[u]); };
    const auto length2 = [&](std::size_t a, std::size_t b) {
      return CGAL::squared_distance(mesh_.point(c[a % 6]), mesh_.point(c[b % 6]));
    };
    for (std::size_t i = 0; i < 3; ++i)
      if (on_edge(c[i]) != Edge() && on_edge(c[i]) == on_edge(c[i + 3])) {
        const double waist = length2(i, i + 3);
        return waist < length2(i + 1, i + 2) && waist < length2(i + 4, i + 5);
      }
    return true;
  }

  void place(Vertex v, double t) {
    mesh_.point(v) = at_fraction(v, t);
    fraction_[v] = t;
  }

  // Moves one corner of f at a time, the move that widens f's largest inset most (the smallest
  // step among equals), until its hole opens at `target`; if no sequence of moves gets there,
  // they are all undone (a face that stays narrow keeps its corners).
  void open_face(Face f, double target) {
    std::vector<Vertex> corners;
    for (Vertex u : CGAL::vertices_around_face(mesh_.halfedge(f), mesh_))
      if (movable(u)) corners.push_back(u);
    struct Undo {
      Vertex v;
      Point point;
      double fraction;
    };
    std::vector<Undo> undo;
    double now = largest_inset(f, target);
    for (int move = 0; move < options_.max_moves_per_face && now < target; ++move) {
      double best = now, best_fraction = 0;
      Vertex best_corner;
      for (Vertex u : corners) {
        const double t0 = fraction_[u];
        const Point p0 = mesh_.point(u);  // restored as it was (at_fraction may round it differently)
        std::optional<Region> region;     // measured with u where it is, once a move needs it
        for (double goal : {0.0, options_.max_fraction})
          for (double step : options_.steps) {
            const double t = t0 + step * (goal - t0);
            place(u, t);
            const auto region_kept = [&] {
              if (!region) {
                mesh_.point(u) = p0;
                fraction_[u] = t0;
                region = region_of(u);
                place(u, t);
              }
              return keeps(*region, f);
            };
            if (const std::optional<double> inset = inset_above(f, target, best, region_kept))
              best = *inset, best_fraction = fraction_[u], best_corner = u;
            mesh_.point(u) = p0;
            fraction_[u] = t0;
          }
      }
      if (best_corner == Vertex()) break;
      undo.push_back({best_corner, mesh_.point(best_corner), fraction_[best_corner]});
      place(best_corner, best_fraction);
      now = best;
    }
    if (now < target)
      for (auto u = undo.rbegin(); u != undo.rend(); ++u) {
        mesh_.point(u->v) = u->point;
        fraction_[u->v] = u->fraction;
      }
    opens_[f.idx()] = internal::face_hole_opens(mesh_, f, inset_);
  }

  const Mesh& quads_;
  Mesh& mesh_;
  const CornerOpeningOptions& options_;
  const double inset_;
  Mesh::Property_map<Vertex, Vertex> origin_;
  Mesh::Property_map<Vertex, Halfedge> along_;
  Mesh::Property_map<Vertex, double> fraction_;
  Mesh::Property_map<Face, FaceKind> kind_;
  std::vector<bool> opens_;  // by face: its hole opens at the strut's inset (flat faces only)
};

}  // namespace

CornerOpening open_faces_by_moving_corners(const Mesh& quads, Mesh& bow_ties, const CornerOpeningOptions& options) {
  return CornerOpener(quads, bow_ties, options).run();
}

}  // namespace auxmesh
