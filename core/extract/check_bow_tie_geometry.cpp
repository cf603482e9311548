// The geometry check without an atan2 per corner where the answer is clear (issue 11, point 3):
// a corner's bounds are tested on its sine and cosine against precomputed tangents, and the
// winding is counted in quarter turns. Both give exactly what the angles would give: where a
// corner lies near a bound, or its sine and cosine are too inaccurate to count the turns, the
// angles are computed as before (docs/performance.md, "The geometry check without atan2").
#include "core/extract/check_bow_tie_geometry.h"

#include "core/mesh/mesh_measures.h"

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace auxmesh {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double degree = pi / 180;

bool closed_angle(double angle, const BowTieGeometryOptions& options) {
  const double min = options.min_corner_deg * degree;
  return angle < min || angle > 2 * pi - min;
}

bool flat_angle(double angle, const BowTieGeometryOptions& options) {
  return std::abs(angle - pi) < options.flat_band_deg * degree;
}

// Sine and cosine of the angle from a to b projected on the plane normal to `normal`, both times
// |normal|^2 (nn: normal * normal).
struct Trig {
  double sine, cosine;
};

Trig corner_trig(const Vector& a, const Vector& b, const Vector& normal, double nn) {
  return {(CGAL::cross_product(a, b) * normal) * std::sqrt(nn), (a * b) * nn - (a * normal) * (b * normal)};
}

// In [0, 2 pi): counter-clockwise from a to b.
double angle_of(const Trig& t) {
  const double angle = std::atan2(t.sine, t.cosine);
  return angle < 0 ? angle + 2 * pi : angle;
}

// The angle in quarter turns, in [0, 4), as the "diamond angle": exact at every quarter, off by
// less than 0.0453 of a quarter (0.0711 rad) in between, monotone. \pre not both zero.
double quarter_turns(const Trig& t) {
  const double s = t.sine, c = t.cosine;
  if (s >= 0) return c > 0 ? s / (s + c) : 1 + -c / (s - c);
  return c < 0 ? 2 + -s / (-s - c) : 3 + c / (c - s);
}
constexpr double quarter_error = 0.0453;
// Up to this many corners the errors add up to less than half a turn's worth of quarters.
constexpr std::size_t max_counted_corners = 32;

// The bounds of closed_angle and flat_angle on a corner's sine and cosine: tan(bound) times the
// cosine against the sine. Within `margin` (relative) of a bound, which is far more than the
// rounding of atan2, the angle decides.
class CornerTests {
 public:
  explicit CornerTests(const BowTieGeometryOptions& options)
      : options_(options),
        fast_(options.min_corner_deg > 0 && options.min_corner_deg < 45 && options.flat_band_deg > 0 &&
              options.flat_band_deg < 80),
        closed_tan_(tangent(options.min_corner_deg)),
        flat_tan_(tangent(options.flat_band_deg)) {}

  // closed_angle(angle_of(t)).
  bool closed(const Trig& t) const {
    if (fast_ && (t.sine != 0 || t.cosine != 0)) {
      if (t.cosine <= 0) return false;  // 90 to 270 degrees
      const double sine = std::abs(t.sine), bound = closed_tan_ * t.cosine;
      if (sine > bound * (1 + margin)) return false;
      if (sine < bound * (1 - margin)) return true;
    }
    return closed_angle(angle_of(t), options_);
  }

  // flat_angle(angle_of(t)).
  bool flat(const Trig& t) const {
    if (fast_ && (t.sine != 0 || t.cosine != 0)) {
      if (t.cosine >= 0) return false;  // -90 to 90 degrees
      const double sine = std::abs(t.sine), bound = flat_tan_ * -t.cosine;
      if (sine > bound * (1 + margin)) return false;
      if (sine < bound * (1 - margin)) return true;
    }
    return flat_angle(angle_of(t), options_);
  }

  // True when the winding can be counted from t in quarter turns: the corner is well clear of
  // 0 and 360 degrees (where atan2 jumps by a turn), and its sine and cosine are accurate to
  // about 1e-9 rad. (Their rounding is below 2e-15 |a| |b| nn; |(sine, cosine)| is
  // |a'| |b'| nn, a', b' the projections.) `scale` is |a|^2 |b|^2 nn^2.
  bool countable(const Trig& t, double scale) const {
    return fast_ && (t.cosine <= 0 || std::abs(t.sine) > 1e-3 * t.cosine) &&
           t.sine * t.sine + t.cosine * t.cosine > 1e-12 * scale;
  }

  const BowTieGeometryOptions& options() const { return options_; }

 private:
  static constexpr double margin = 1e-6;
  // tan of `deg` degrees; the last two asked for kept (the check asks for the same two per face and vertex).
  static double tangent(double deg) {
    thread_local double kept_deg[2] = {std::nan(""), std::nan("")}, kept_tan[2] = {0, 0};  // NaN: equal to nothing
    for (int i = 0; i < 2; ++i)
      if (kept_deg[i] == deg) return kept_tan[i];
    kept_deg[1] = kept_deg[0];
    kept_tan[1] = kept_tan[0];
    kept_deg[0] = deg;
    kept_tan[0] = std::tan(deg * degree);
    return kept_tan[0];
  }
  const BowTieGeometryOptions& options_;
  bool fast_;
  double closed_tan_, flat_tan_;
};

// Up to N items in place, more on the heap (the corners of a face or a fan: nearly always few).
template <typename T, std::size_t N>
class SmallVector {
 public:
  void push_back(const T& item) {
    if (size_ < N) {
      fixed_[size_] = item;
    } else {
      more_.push_back(item);
    }
    ++size_;
  }
  const T& operator[](std::size_t i) const { return i < N ? fixed_[i] : more_[i - N]; }
  std::size_t size() const { return size_; }

 private:
  std::array<T, N> fixed_;
  std::vector<T> more_;
  std::size_t size_ = 0;
};

// The corners of one face (about its Newell normal) or one fan (about the mean normal), added in
// the order the angles were summed before, so that where the angles are needed their sum is the
// same, bit for bit.
//
// Why counting quarter turns gives the same answer: in exact arithmetic the angles of a face's
// corners add up to (n - 2) pi plus whole turns, and those of an interior fan to whole turns
// (each corner's vector to its previous corner is, as a double, minus its neighbour's to its next
// one, or the same vector around a fan, so the projected directions telescope). The rounding of
// the sines and cosines moves each angle by less than 1e-9 rad where `countable` holds, so the
// tests of the summed angles (within 1e-6 per corner of one turn) come out as the whole turns do,
// and the quarter turns, off by less than half a turn in all, find those.
class CornerSum {
 public:
  CornerSum(const Vector& normal, const CornerTests& tests) : normal_(normal), nn_(normal * normal), tests_(tests) {}

  // Adds the corner from a (to its next corner) to b (to its previous one); returns its sine and cosine.
  Trig add(const Vector& a, const Vector& b) {
    const Trig t = corner_trig(a, b, normal_, nn_);
    trigs_.push_back(t);
    if (counted_) {
      counted_ = trigs_.size() <= max_counted_corners && tests_.countable(t, (a * a) * (b * b) * nn_ * nn_);
      quarters_ += counted_ ? quarter_turns(t) : 0;
    }
    return t;
  }

  std::size_t corners() const { return trigs_.size(); }
  // Every corner countable: the sum in quarter turns, each within quarter_error.
  bool counted() const { return counted_; }
  double quarters() const { return quarters_; }
  // The sum of the angles as atan2 gives them, in the order added.
  double angles() const {
    double sum = 0;
    for (std::size_t i = 0; i < trigs_.size(); ++i) sum += angle_of(trigs_[i]);
    return sum;
  }

 private:
  Vector normal_;
  double nn_;
  const CornerTests& tests_;
  SmallVector<Trig, max_counted_corners> trigs_;
  bool counted_ = true;
  double quarters_ = 0;
};

// Whether corners wind once around a face (or a vertex), and how many are closed.
struct Winding {
  bool winds_once = true;
  std::size_t closed_corners = 0;
};

// Newell's term of the side from a to b, as vector_area adds it.
void add_newell(const Point& a, const Point& b, double& x, double& y, double& z) {
  x += (a.y() - b.y()) * (a.z() + b.z());
  y += (a.z() - b.z()) * (a.x() + b.x());
  z += (a.x() - b.x()) * (a.y() + b.y());
}

// vector_area(mesh, face(h)) with the same sums in the same order (from the face's halfedge on).
Vector face_vector_area(const Mesh& mesh, Face f) {
  const Halfedge first = mesh.halfedge(f);
  double x = 0, y = 0, z = 0;
  Halfedge h = first;
  const Point* a = &mesh.point(mesh.source(h));
  do {
    const Point& b = mesh.point(mesh.target(h));
    add_newell(*a, b, x, y, z);
    a = &b;
    h = mesh.next(h);
  } while (h != first);
  return Vector(x, y, z) / 2;
}

// One walk around a face, then its corners in its own plane: `area` gets its vector area (as
// vector_area computes it); on_corner(h, trig, closed) for each corner.
template <typename OnCorner>
Winding measure_face(const Mesh& mesh, Face f, const CornerTests& tests, Vector& area, OnCorner&& on_corner) {
  SmallVector<const Point*, max_counted_corners> points;  // points[i]: target of the i-th halfedge
  SmallVector<Halfedge::size_type, max_counted_corners> halfedges;
  const Halfedge first = mesh.halfedge(f);
  Halfedge h = first;
  do {
    points.push_back(&mesh.point(mesh.target(h)));
    halfedges.push_back(h.idx());
    h = mesh.next(h);
  } while (h != first);
  const std::size_t n = points.size();
  double x = 0, y = 0, z = 0;
  for (std::size_t i = 0; i < n; ++i) add_newell(*points[i == 0 ? n - 1 : i - 1], *points[i], x, y, z);
  area = Vector(x, y, z) / 2;
  CornerSum sum(area, tests);
  Winding m;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = *points[i];
    const Trig t = sum.add(*points[i + 1 == n ? 0 : i + 1] - p, *points[i == 0 ? n - 1 : i - 1] - p);
    const bool closed = tests.closed(t);
    m.closed_corners += closed ? 1 : 0;
    on_corner(Halfedge(halfedges[i]), t, closed);
  }
  const double corners = double(n);
  if (sum.counted()) {
    // The turns off (n - 2) pi, in quarters: 0, or 4 per turn, each give or take quarter_error per corner.
    m.winds_once = std::abs(sum.quarters() - 2 * (corners - 2)) < 2;
  } else {
    // Each extra turn adds 2 pi; within 1e-6 of a turn is rounding.
    m.winds_once = std::abs(sum.angles() - (corners - 2) * pi) < 1e-6 * corners;
  }
  return m;
}

// One pass over a vertex's fan about its mean normal, `area(face)` each face's vector area;
// on_corner(h, trig, closed) for each corner.
template <typename Area, typename OnCorner>
Winding measure_fan(const Mesh& mesh, Vertex v, Area&& area, const CornerTests& tests, OnCorner&& on_corner) {
  struct FanFace {
    Halfedge::size_type h;  // into v
    Vector area;
  };
  SmallVector<FanFace, 16> faces;
  Vector normal(0, 0, 0);  // mean_normal, from the same areas in the same order
  for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
    if (mesh.is_border(h)) continue;
    faces.push_back({h.idx(), area(mesh.face(h))});
    normal = normal + faces[faces.size() - 1].area;
  }
  CornerSum sum(normal, tests);
  bool turned_over = false;
  Winding m;
  const Point& p = mesh.point(v);
  for (std::size_t i = 0; i < faces.size(); ++i) {
    const Halfedge h(faces[i].h);
    turned_over = turned_over || faces[i].area * normal <= 0;  // a face turned over
    const Trig t = sum.add(mesh.point(mesh.target(mesh.next(h))) - p, mesh.point(mesh.source(h)) - p);
    const bool closed = tests.closed(t);
    m.closed_corners += closed ? 1 : 0;
    on_corner(h, t, closed);
  }
  // Interior: the corners add up to one full turn exactly when the fan winds once (each fold
  // adds a turn). Border: an open fan, less than a turn.
  const bool border = mesh.is_border(v);
  const double slack = quarter_error * double(sum.corners()) + 1e-3;
  if (sum.counted() && (!border || std::abs(sum.quarters() - 4) > slack)) {
    m.winds_once = !turned_over && (border ? sum.quarters() < 4 : std::abs(sum.quarters() - 4) < 2);
  } else {
    const double turns = sum.angles() / (2 * pi);
    m.winds_once = !turned_over && (border ? turns < 1 + 1e-9 : std::abs(turns - 1) < 1e-6);
  }
  return m;
}

Winding measure_face(const Mesh& mesh, Face f, const BowTieGeometryOptions& options) {
  Vector area;
  return measure_face(mesh, f, CornerTests(options), area, [](Halfedge, const Trig&, bool) {});
}

Winding measure_fan(const Mesh& mesh, Vertex v, const BowTieGeometryOptions& options) {
  return measure_fan(
      mesh, v, [&](Face f) { return face_vector_area(mesh, f); }, CornerTests(options),
      [](Halfedge, const Trig&, bool) {});
}

}  // namespace

Vector mean_normal(const Mesh& mesh, Vertex v) {
  Vector n(0, 0, 0);
  for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
    if (!mesh.is_border(h)) n = n + vector_area(mesh, mesh.face(h));
  return n;
}

double corner_angle(const Mesh& mesh, Halfedge h, const Vector& normal) {
  const Point& p = mesh.point(mesh.target(h));
  return angle_of(
      corner_trig(mesh.point(mesh.target(mesh.next(h))) - p, mesh.point(mesh.source(h)) - p, normal, normal * normal));
}

double face_corner_angle(const Mesh& mesh, Halfedge h) {
  return corner_angle(mesh, h, vector_area(mesh, mesh.face(h)));
}

bool face_winds_once(const Mesh& mesh, Face f) { return measure_face(mesh, f, {}).winds_once; }

bool fan_winds_once(const Mesh& mesh, Vertex v) { return measure_fan(mesh, v, {}).winds_once; }

std::size_t vertex_defects(const Mesh& mesh, Vertex v, const BowTieGeometryOptions& options) {
  if (mesh.is_isolated(v)) return 0;
  const Winding m = measure_fan(mesh, v, options);
  return (m.winds_once ? 0 : 1) + m.closed_corners;
}

std::size_t face_defects(const Mesh& mesh, Face f, const BowTieGeometryOptions& options) {
  const Winding m = measure_face(mesh, f, options);
  return (m.winds_once ? 0 : 1) + m.closed_corners;
}

BowTieGeometryCheck check_bow_tie_geometry(const Mesh& mesh, const BowTieGeometryOptions& options) {
  const CornerTests tests(options);
  BowTieGeometryCheck check;
  // Each face's vector area and, per corner, whether it is flat or closed in the face's plane.
  std::vector<Vector> area(mesh.num_faces(), Vector(0, 0, 0));
  enum : unsigned char { flat_in_face = 1, closed_in_face = 2 };
  std::vector<unsigned char> in_face(mesh.num_halfedges(), 0);
  for (Face f : mesh.faces()) {
    const Winding m = measure_face(mesh, f, tests, area[f.idx()], [&](Halfedge h, const Trig& t, bool closed) {
      in_face[h.idx()] = (tests.flat(t) ? flat_in_face : 0) | (closed ? closed_in_face : 0);
    });
    if (!m.winds_once) check.overlapping_faces.push_back(f);
  }
  const auto face_area = [&](Face f) { return area[f.idx()]; };
  for (Vertex v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    const bool border = mesh.is_border(v);
    // Each corner about the vertex's mean normal and in its face's plane.
    const Winding m = measure_fan(mesh, v, face_area, tests, [&](Halfedge h, const Trig& t, bool closed) {
      // Along a straight border, corners of 180 degrees are what the border is.
      if (!border && ((in_face[h.idx()] & flat_in_face) || tests.flat(t))) check.flat_corners.push_back(h);
      if (closed || (in_face[h.idx()] & closed_in_face)) check.closed_corners.push_back(h);
    });
    if (!m.winds_once) check.folded_vertices.push_back(v);
  }
  return check;
}

bool turned_against_input(const Mesh& quads, const Mesh& bow_ties, const Mesh::Property_map<Vertex, Vertex>& origin,
                          Face f) {
  const Vector n = vector_area(bow_ties, f);
  for (Vertex u : CGAL::vertices_around_face(bow_ties.halfedge(f), bow_ties))
    for (Face g : CGAL::faces_around_target(quads.halfedge(origin[u]), quads))
      if (g != Face() && n * vector_area(quads, g) > 0) return false;
  return true;
}

}  // namespace auxmesh
