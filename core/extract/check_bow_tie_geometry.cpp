#include "core/extract/check_bow_tie_geometry.h"

#include "core/mesh/mesh_measures.h"

#include <cmath>
#include <numbers>

namespace auxmesh {
namespace {

constexpr double degree = std::numbers::pi / 180;

bool closed(double angle, const BowTieGeometryOptions& options) {
  const double min = options.min_corner_deg * degree;
  return angle < min || angle > 2 * std::numbers::pi - min;
}

bool flat(double angle, const BowTieGeometryOptions& options) {
  return std::abs(angle - std::numbers::pi) < options.flat_band_deg * degree;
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
  const Vector a = mesh.point(mesh.target(mesh.next(h))) - p;  // to the next corner
  const Vector b = mesh.point(mesh.source(h)) - p;             // to the previous corner
  // Sine and cosine of the angle between a and b projected on the plane normal to `normal`,
  // both times |normal|^2.
  const double nn = normal * normal;
  const double sine = (CGAL::cross_product(a, b) * normal) * std::sqrt(nn);
  const double cosine = (a * b) * nn - (a * normal) * (b * normal);
  const double angle = std::atan2(sine, cosine);
  return angle < 0 ? angle + 2 * std::numbers::pi : angle;
}

double face_corner_angle(const Mesh& mesh, Halfedge h) {
  return corner_angle(mesh, h, vector_area(mesh, mesh.face(h)));
}

namespace {

// Whether corners wind once around a face (or a vertex), and how many are closed.
struct Winding {
  bool winds_once = true;
  std::size_t closed_corners = 0;
};

// One pass over a face in its own plane.
Winding measure_face(const Mesh& mesh, Face f, const BowTieGeometryOptions& options) {
  const Vector normal = vector_area(mesh, f);
  double sum = 0;
  std::size_t corners = 0;
  Winding m;
  for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
    const double angle = corner_angle(mesh, h, normal);
    sum += angle;
    m.closed_corners += closed(angle, options) ? 1 : 0;
    ++corners;
  }
  // Each extra turn adds 2 pi; within 1e-6 of a turn is rounding.
  m.winds_once = std::abs(sum - (double(corners) - 2) * std::numbers::pi) < 1e-6 * double(corners);
  return m;
}

// One pass over a vertex's fan about its mean normal.
Winding measure_fan(const Mesh& mesh, Vertex v, const BowTieGeometryOptions& options) {
  const Vector normal = mean_normal(mesh, v);
  double turn = 0;
  bool turned_over = false;
  Winding m;
  for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
    if (mesh.is_border(h)) continue;
    turned_over = turned_over || vector_area(mesh, mesh.face(h)) * normal <= 0;  // a face turned over
    const double angle = corner_angle(mesh, h, normal);
    turn += angle;
    m.closed_corners += closed(angle, options) ? 1 : 0;
  }
  // Interior: the corners add up to one full turn exactly when the fan winds once (each fold
  // adds a turn). Border: an open fan, less than a turn.
  const double turns = turn / (2 * std::numbers::pi);
  m.winds_once = !turned_over && (mesh.is_border(v) ? turns < 1 + 1e-9 : std::abs(turns - 1) < 1e-6);
  return m;
}

}  // namespace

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
  BowTieGeometryCheck check;
  for (Face f : mesh.faces())
    if (!face_winds_once(mesh, f)) check.overlapping_faces.push_back(f);
  for (Vertex v : mesh.vertices()) {
    if (mesh.is_isolated(v)) continue;
    if (!fan_winds_once(mesh, v)) check.folded_vertices.push_back(v);
    const Vector normal = mean_normal(mesh, v);
    for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      if (mesh.is_border(h)) continue;
      const double about_vertex = corner_angle(mesh, h, normal), in_face = face_corner_angle(mesh, h);
      // Along a straight border, corners of 180 degrees are what the border is.
      if (!mesh.is_border(v) && (flat(about_vertex, options) || flat(in_face, options)))
        check.flat_corners.push_back(h);
      if (closed(about_vertex, options) || closed(in_face, options)) check.closed_corners.push_back(h);
    }
  }
  return check;
}

}  // namespace auxmesh
