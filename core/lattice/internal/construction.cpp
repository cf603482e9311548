// The direct construction of the lattice solid. Topologically it is the boundary of a
// thickened "surface minus one hole per face", so it is closed and 2-manifold by
// construction; the geometry is checked exactly afterwards (core/lattice.cpp).
#include "core/lattice/internal/construction.h"

#include "core/mesh/errors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <unordered_set>

namespace auxmesh::internal {
namespace {

using Point2 = Kernel::Point_2;
using Segment2 = Kernel::Segment_2;

// A spike corner would push its inset point arbitrarily far: cap the distance at this many insets.
constexpr double max_inset_stretch = 4.0;
// An offset along a vertex normal is stretched at most this much to keep thickness at folds.
constexpr double max_mitre = 2.0;

Vector unit(const Vector& v) {
  const double length = std::sqrt(v.squared_length());
  return length > 0 ? v / length : v;
}

// An orthonormal frame of the plane with normal n, for 2D work in a face or tangent plane.
struct PlaneFrame {
  Point origin;
  Vector u, w;
  PlaneFrame(const Point& o, const Vector& n) : origin(o) {
    const Vector axis = std::abs(n.x()) < 0.6 ? Vector(1, 0, 0) : Vector(0, 1, 0);
    u = unit(CGAL::cross_product(n, axis));
    w = CGAL::cross_product(n, u);
  }
  Point2 project(const Point& p) const { return {(p - origin) * u, (p - origin) * w}; }
};

// The point at distance `inset` from both edges of the corner (prev, cur, next), on the left
// of prev -> cur -> next seen from n, as a displacement of cur in the plane normal to n.
// Reflex corners work the same way (angle > pi); spikes are capped at max_inset_stretch.
FaceHole::Direction inset_direction(const Point& prev, const Point& cur, const Point& next, const Vector& n) {
  const PlaneFrame plane(cur, n);
  const Point2 a2 = plane.project(prev), c2 = plane.project(next);
  const double a_len = std::hypot(a2.x(), a2.y()), c_len = std::hypot(c2.x(), c2.y());
  if (a_len == 0 || c_len == 0) return {};
  const double ax = a2.x() / a_len, ay = a2.y() / a_len, cx = c2.x() / c_len, cy = c2.y() / c_len;
  // Interior angle: counter-clockwise from the next edge to the previous one, in (0, 2 pi].
  double angle = std::atan2(cx * ay - cy * ax, cx * ax + cy * ay);
  if (angle <= 0) angle += 2 * std::numbers::pi;
  const double half = angle / 2;
  FaceHole::Direction direction;
  direction.moves = true;
  direction.u = plane.u;
  direction.w = plane.w;
  direction.divisor = std::max(std::sin(half), 1.0 / max_inset_stretch);
  direction.bx = cx * std::cos(half) - cy * std::sin(half);
  direction.by = cx * std::sin(half) + cy * std::cos(half);
  return direction;
}

Vector offset_at(const FaceHole::Direction& direction, double inset) {
  if (!direction.moves) return {0, 0, 0};
  const double distance = inset / direction.divisor;
  return direction.u * (direction.bx * distance) + direction.w * (direction.by * distance);
}

Point corner_point(const Mesh& mesh, Halfedge h) { return mesh.point(mesh.source(h)); }

// Inset displacement of corner i of ring r.
Vector ring_corner_offset(const Mesh& mesh, const Frame& frame, std::size_t r, std::size_t i, double inset) {
  const Ring& ring = frame.rings[r];
  const std::size_t k = ring.halfedges.size();
  const Halfedge h = ring.halfedges[i];
  const Point& prev = corner_point(mesh, ring.halfedges[(i + k - 1) % k]);
  const Point& cur = corner_point(mesh, h);
  const Point& next = mesh.point(mesh.target(h));
  // Faces: their (Newell) plane; border loops are not planar: the vertex's tangent plane.
  const Vector& n = ring.is_border ? frame.vertex_normal[mesh.source(h)] : frame.face_normal[r];
  return offset_at(inset_direction(prev, cur, next, n), inset);
}

// Face ring r as face_inset_2d needs it at any inset.
FaceHole face_hole_of_ring(const Mesh& mesh, const Frame& frame, std::size_t r) {
  const Ring& ring = frame.rings[r];
  const std::size_t k = ring.halfedges.size();
  const PlaneFrame plane(corner_point(mesh, ring.halfedges[0]), frame.face_normal[r]);
  FaceHole hole;
  hole.origin = plane.origin;
  hole.u = plane.u;
  hole.w = plane.w;
  hole.corners.reserve(k);
  for (std::size_t i = 0; i < k; ++i) {
    const Halfedge h = ring.halfedges[i];
    const Point p = corner_point(mesh, h);
    const Point& prev = corner_point(mesh, ring.halfedges[(i + k - 1) % k]);
    hole.corners.push_back(
        {p, plane.project(p), inset_direction(prev, p, mesh.point(mesh.target(h)), frame.face_normal[r])});
  }
  return hole;
}

// The 2D picture of a face ring: outer corners P, inset corners Q and the band's split.
struct FaceInset2D {
  std::vector<Point2> outer, inner;
  std::vector<bool> diagonal_from_outer;
  bool triangles_positive = true;
};

bool left_turn(const Point2& a, const Point2& b, const Point2& c) {
  return CGAL::orientation(a, b, c) == CGAL::LEFT_TURN;
}

FaceInset2D face_inset_2d(const FaceHole& hole, double inset) {
  const std::size_t k = hole.corners.size();
  const auto project = [&](const Point& p) { return Point2((p - hole.origin) * hole.u, (p - hole.origin) * hole.w); };
  FaceInset2D face;
  face.outer.reserve(k);
  face.inner.reserve(k);
  face.diagonal_from_outer.reserve(k);
  for (const FaceHole::Corner& corner : hole.corners) {
    face.outer.push_back(corner.projected);
    face.inner.push_back(project(corner.point + offset_at(corner.direction, inset)));
  }
  // Band quad (P_i, P_i+1, Q_i+1, Q_i): take the diagonal whose two triangles turn left,
  // the shorter one when both do.
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    const Point2 &p0 = face.outer[i], &p1 = face.outer[j], &q1 = face.inner[j], &q0 = face.inner[i];
    const bool from_outer_ok = left_turn(p0, p1, q1) && left_turn(p0, q1, q0);
    const bool from_inner_ok = left_turn(p0, p1, q0) && left_turn(p1, q1, q0);
    face.triangles_positive = face.triangles_positive && (from_outer_ok || from_inner_ok);
    const bool outer_shorter = CGAL::squared_distance(p0, q1) <= CGAL::squared_distance(p1, q0);
    face.diagonal_from_outer.push_back(from_outer_ok && (outer_shorter || !from_inner_ok));
  }
  return face;
}

FaceInset2D face_inset_2d(const Mesh& mesh, const Frame& frame, std::size_t r, double inset) {
  return face_inset_2d(face_hole_of_ring(mesh, frame, r), inset);
}

// A triangle with a corner within sliver_deg of 180 degrees (2D).
constexpr double sliver_deg = 1.0;
bool sliver(const Point2& a, const Point2& b, const Point2& c) {
  const std::array<Point2, 3> p{a, b, c};
  for (int i = 0; i < 3; ++i) {
    const Kernel::Vector_2 u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
    const double cross = u.x() * w.y() - u.y() * w.x(), dot = u * w;
    if (dot < 0 && std::abs(cross) < std::sin(sliver_deg * std::numbers::pi / 180) *
                                         std::sqrt(u.squared_length() * w.squared_length()))
      return true;
  }
  return false;
}

// An edge of the band's triangulation with its bounding box.
struct BandEdge {
  std::array<std::size_t, 2> ends;
  double min_x, max_x, min_y, max_y;
};

// Two edges of the band's triangulation meet only in a shared endpoint and do not overlap.
bool edges_conflict(const std::vector<Point2>& points, const BandEdge& s, const BandEdge& t) {
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      if (s.ends[i] == t.ends[j]) {
        const Point2 &shared = points[s.ends[i]], &a = points[s.ends[1 - i]], &b = points[t.ends[1 - j]];
        return CGAL::orientation(shared, a, b) == CGAL::COLLINEAR && (a - shared) * (b - shared) > 0;
      }
  // Disjoint bounding boxes (exact comparisons of the coordinates): no common point.
  if (s.max_x < t.min_x || t.max_x < s.min_x || s.max_y < t.min_y || t.max_y < s.min_y) return false;
  return CGAL::do_intersect(Segment2(points[s.ends[0]], points[s.ends[1]]),
                            Segment2(points[t.ends[0]], points[t.ends[1]]));
}

// The band triangles tile the annulus between the face and its hole iff they all turn left and
// no two of their edges cross (2D, exact predicates). O(k^2) for a face of k corners.
bool band_is_embedded(const FaceInset2D& face) {
  if (!face.triangles_positive) return false;
  const std::size_t k = face.outer.size();
  std::vector<Point2> points;
  points.reserve(2 * k);
  points.insert(points.end(), face.outer.begin(), face.outer.end());
  points.insert(points.end(), face.inner.begin(), face.inner.end());
  std::vector<BandEdge> edges;
  edges.reserve(4 * k);
  const auto add = [&](std::size_t a, std::size_t b) {
    const Point2 &p = points[a], &q = points[b];
    edges.push_back(
        {{a, b}, std::min(p.x(), q.x()), std::max(p.x(), q.x()), std::min(p.y(), q.y()), std::max(p.y(), q.y())});
  };
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t j = (i + 1) % k;
    add(i, j);
    add(k + i, k + j);
    add(i, k + i);
    if (face.diagonal_from_outer[i])
      add(i, k + j);
    else
      add(j, k + i);
  }
  // Sweep along x: two edges can only conflict when their x ranges overlap (a shared endpoint or
  // a crossing is a common point), so each edge meets only those that start before it ends.
  std::sort(edges.begin(), edges.end(), [](const BandEdge& s, const BandEdge& t) { return s.min_x < t.min_x; });
  for (std::size_t a = 0; a < edges.size(); ++a)
    for (std::size_t b = a + 1; b < edges.size() && edges[b].min_x <= edges[a].max_x; ++b)
      if (edges_conflict(points, edges[a], edges[b])) return false;
  return true;
}

// Triangulates a polygon (a face, possibly curved or folded) with the least total 3D area
// (dynamic programming over chords, O(k^3)), every triangle facing the way its corners' normals
// do: `faces_up(i, m, j)`. For a planar face tested in its plane this is exactly a valid
// triangulation (the triangles' windings add up to the polygon's, so positive ones tile it);
// on curved or folded faces least area follows the surface instead of cutting under it, so
// the caps offset above and below do not meet. Returns false when no such triangulation exists.
bool triangulate_least_area(const std::vector<Point>& points,
                            const std::function<bool(std::size_t, std::size_t, std::size_t)>& faces_up,
                            std::vector<std::array<std::size_t, 3>>& triangles) {
  const std::size_t k = points.size();
  constexpr double none = std::numeric_limits<double>::infinity();
  std::vector<double> cost(k * k, none);
  std::vector<std::size_t> apex(k * k, 0);
  for (std::size_t i = 0; i + 1 < k; ++i) cost[i * k + i + 1] = 0;
  for (std::size_t span = 2; span < k; ++span)
    for (std::size_t i = 0; i + span < k; ++i) {
      const std::size_t j = i + span;
      for (std::size_t m = i + 1; m < j; ++m) {
        if (cost[i * k + m] == none || cost[m * k + j] == none || !faces_up(i, m, j)) continue;
        const double area =
            std::sqrt(CGAL::cross_product(points[m] - points[i], points[j] - points[i]).squared_length());
        const double total = cost[i * k + m] + cost[m * k + j] + area;
        if (total < cost[i * k + j]) {
          cost[i * k + j] = total;
          apex[i * k + j] = m;
        }
      }
    }
  if (cost[k - 1] == none) return false;
  std::vector<std::array<std::size_t, 2>> todo{{0, k - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j < i + 2) continue;
    const std::size_t m = apex[i * k + j];
    triangles.push_back({i, m, j});
    todo.push_back({i, m});
    todo.push_back({m, j});
  }
  return true;
}

}  // namespace

// STL and 3MF store 32-bit floats: the solid is built, and so checked, in exactly the
// coordinates those files will hold.
Point float_point(const Point& p) {
  // volatile: written as a plain cast round trip, union results (CGAL corefinement) came out with
  // their doubles kept (GCC 12, -O3 -frounding-math; measured, cause not found), so a binary STL
  // of them was not the solid that was checked. Through memory the rounding cannot be dropped.
  volatile float x = static_cast<float>(p.x()), y = static_cast<float>(p.y()), z = static_cast<float>(p.z());
  return Point(double(x), double(y), double(z));
}

namespace {

// Adds the solid's triangles and remembers who made each one, for the repair loop.
class SolidBuilder {
 public:
  explicit SolidBuilder(Construction& out) : out_(out) {}
  Vertex add_point(const Point& p, Vertex source) {
    out_.source.push_back(source);
    return out_.solid.add_vertex(float_point(p));
  }
  void triangle(Vertex a, Vertex b, Vertex c, TriangleOwner owner) {
    if (out_.solid.add_face(a, b, c) == Mesh::null_face())
      throw TopologyError("lattice: internal error: the construction is not 2-manifold at ring " +
                          std::to_string(owner.ring));
    out_.owner.push_back(owner);
  }
  // Quad a b c d (counter-clockwise), split along a-c or b-d.
  void quad(std::array<Vertex, 4> q, bool split_ac, TriangleOwner owner) {
    if (split_ac) {
      triangle(q[0], q[1], q[2], owner);
      triangle(q[0], q[2], q[3], owner);
    } else {
      triangle(q[0], q[1], q[3], owner);
      triangle(q[1], q[2], q[3], owner);
    }
  }
  // The shorter diagonal: better shaped triangles on walls, where either split is valid.
  void quad_shorter_split(std::array<Vertex, 4> q, TriangleOwner owner) {
    const Mesh& m = out_.solid;
    quad(q,
         CGAL::squared_distance(m.point(q[0]), m.point(q[2])) <= CGAL::squared_distance(m.point(q[1]), m.point(q[3])),
         owner);
  }

 private:
  Construction& out_;
};

struct TopBottom {
  Vertex top, bottom;
};

// Frame::face_is_flat of the polygon `points` with Newell normal `newell`; `triangles` gets its
// least-area triangulation (of curved faces: their caps). Least area with every triangle facing
// the side of the Newell normal; for faces whose Newell normal means little (a band around a
// tube: curved faces), least area alone.
bool polygon_is_flat(const std::vector<Point>& points, const Vector& newell,
                     std::vector<std::array<std::size_t, 3>>& triangles) {
  const auto twice_area = [&](const std::array<std::size_t, 3>& t) {
    return std::sqrt(CGAL::cross_product(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]).squared_length());
  };
  const auto triangulate = [&](bool facing_newell) {
    triangles.clear();
    const bool done = triangulate_least_area(
        points,
        [&](std::size_t a, std::size_t b, std::size_t c) {
          const Vector normal = CGAL::cross_product(points[b] - points[a], points[c] - points[a]);
          return facing_newell ? normal * newell > 0 : normal.squared_length() > 0;
        },
        triangles);
    double area = 0;
    for (const auto& t : triangles) area += twice_area(t);
    return done ? area : 0.0;
  };
  const double newell_area = std::sqrt(newell.squared_length());
  constexpr double min_flat_ratio = 0.5;  // cos 60 degrees
  double area = triangulate(true);
  if (area == 0 || newell_area < min_flat_ratio * area) area = triangulate(false);
  // Flat faces are capped in their plane by construct(); so is a face with no triangulation
  // at all (degenerate), with its fan.
  return area == 0 || newell_area >= min_flat_ratio * area;
}

// A face's halfedges from mesh.halfedge(f), their source points, and Newell's normal (not unit):
// well defined for non-planar and non-convex polygons.
struct FacePolygon {
  Ring ring;
  std::vector<Point> points;
  Vector newell{0, 0, 0};
};
FacePolygon face_polygon(const Mesh& mesh, Face f) {
  FacePolygon face;
  for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
    face.ring.halfedges.push_back(h);
    face.points.push_back(mesh.point(mesh.source(h)));
  }
  const std::vector<Point>& points = face.points;
  const std::size_t k = points.size();
  for (std::size_t i = 0; i < k; ++i)
    face.newell = face.newell + CGAL::cross_product(points[i] - points[0], points[(i + 1) % k] - points[0]);
  return face;
}

}  // namespace

Frame make_frame(const Mesh& mesh) {
  Frame frame;
  frame.faces = mesh.number_of_faces();
  frame.face_normal.resize(frame.faces);
  frame.face_is_flat.assign(frame.faces, true);
  frame.curved_face_triangles.resize(frame.faces);
  const std::size_t n = mesh.number_of_vertices();
  // Per vertex: (corner angle, unit normal) of every facet around it: a flat face, or a
  // triangle of a curved face.
  std::vector<std::vector<std::pair<double, Vector>>> facets(n);
  const auto add_corner = [&](Vertex v, const Point& prev, const Point& next, const Vector& normal) {
    const Vector a = prev - mesh.point(v), c = next - mesh.point(v);
    facets[v].emplace_back(std::atan2(std::sqrt(CGAL::cross_product(a, c).squared_length()), a * c), normal);
  };
  for (Face f : mesh.faces()) {
    auto [ring, points, newell] = face_polygon(mesh, f);
    const std::size_t k = points.size();
    frame.face_normal[f] = unit(newell);
    std::vector<std::array<std::size_t, 3>> triangles;
    frame.face_is_flat[f] = polygon_is_flat(points, newell, triangles);
    if (frame.face_is_flat[f]) {
      for (std::size_t i = 0; i < k; ++i)
        add_corner(mesh.source(ring.halfedges[i]), points[(i + k - 1) % k], points[(i + 1) % k], frame.face_normal[f]);
    } else {
      for (const auto& t : triangles) {
        const Vector normal = unit(CGAL::cross_product(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]));
        for (int c = 0; c < 3; ++c)
          add_corner(mesh.source(ring.halfedges[t[c]]), points[t[(c + 2) % 3]], points[t[(c + 1) % 3]], normal);
      }
      frame.curved_face_triangles[f] = std::move(triangles);
    }
    frame.rings.push_back(std::move(ring));
  }
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  for (Halfedge start : mesh.halfedges()) {
    if (!mesh.is_border(start) || seen[start]) continue;
    Ring ring;
    ring.is_border = true;
    for (Halfedge h : CGAL::halfedges_around_face(start, mesh)) {
      seen[h] = true;
      ring.halfedges.push_back(h);
    }
    frame.rings.push_back(std::move(ring));
  }

  // Vertex normals weighted by corner angle; the mitre factor stretches the offset so that it
  // stays strut_thickness/2 away from each facet's plane on average (Blender's "even thickness").
  frame.vertex_normal.assign(n, Vector(0, 0, 0));
  frame.mitre.assign(n, 1.0);
  std::vector<Vertex> on_border_lines;
  for (Vertex v : mesh.vertices()) {
    if (facets[v].empty()) continue;
    Vector sum(0, 0, 0);
    double angle_sum = 0;
    for (const auto& [angle, normal] : facets[v]) {
      sum = sum + normal * angle;
      angle_sum += angle;
    }
    const Vector normal = sum.squared_length() > 0 ? unit(sum) : facets[v].front().second;
    frame.vertex_normal[v] = normal;
    double cosine = 0;
    for (const auto& [angle, facet_normal] : facets[v]) cosine += angle * (normal * facet_normal);
    cosine = angle_sum > 0 ? cosine / angle_sum : 1.0;
    frame.mitre[v] = cosine > 1.0 / max_mitre ? std::max(1.0, 1.0 / cosine) : max_mitre;
    if (mesh.is_border(v) && mesh.degree(v) == 2 && angle_sum > std::numbers::pi / 2) on_border_lines.push_back(v);
  }
  // A border vertex with one face whose corner there is obtuse lies on the border between its two
  // neighbours, and that face's plane near it is spanned by two edges closer to a line than to a
  // right angle: the border's bending out of the surface sets it more than the surface does (its
  // osculating plane, for the thin gap triangle at a border vertex whose two neighbours slid along
  // the border's input edges: 60 degrees off the faces beside it on the hand at starts = 4). Walls
  // along that normal cross the cap of the face next to it, a few hundredths of a millimetre away,
  // at any thickness. Such a vertex takes its neighbours' normals (and mitre 1), as the surface
  // turns from one to the other along its border edges. Neighbours that are such vertices too
  // (still their own face's normal here) are left out.
  std::vector<bool> on_border_line(n, false);
  for (Vertex v : on_border_lines) on_border_line[v] = true;
  std::vector<Vector> from_neighbours(on_border_lines.size(), Vector(0, 0, 0));
  for (std::size_t i = 0; i < on_border_lines.size(); ++i)
    for (Vertex u : CGAL::vertices_around_target(mesh.halfedge(on_border_lines[i]), mesh))
      if (!on_border_line[u]) from_neighbours[i] = from_neighbours[i] + frame.vertex_normal[u];
  for (std::size_t i = 0; i < on_border_lines.size(); ++i) {
    const Vertex v = on_border_lines[i];
    if (!(from_neighbours[i] * frame.vertex_normal[v] > 0)) continue;  // none, or against its face
    frame.vertex_normal[v] = unit(from_neighbours[i]);
    frame.mitre[v] = 1.0;
  }
  return frame;
}

InsetCheck check_face_inset(const Mesh& mesh, const Frame& frame, std::size_t r, double inset) {
  if (!frame.face_is_flat[r]) return {false, {}};
  FaceInset2D face = face_inset_2d(mesh, frame, r, inset);
  return {band_is_embedded(face), std::move(face.diagonal_from_outer)};
}

std::optional<FaceHole> face_hole(const Mesh& mesh, Face f) {
  FacePolygon face = face_polygon(mesh, f);
  std::vector<std::array<std::size_t, 3>> triangles;
  if (!(face.newell.squared_length() > 0) || !polygon_is_flat(face.points, face.newell, triangles)) return std::nullopt;
  Frame frame;
  frame.faces = 1;
  frame.rings.push_back(std::move(face.ring));
  frame.face_normal.push_back(unit(face.newell));
  frame.face_is_flat.push_back(true);
  return face_hole_of_ring(mesh, frame, 0);
}

bool face_hole_opens(const FaceHole& hole, double inset) { return band_is_embedded(face_inset_2d(hole, inset)); }

bool face_hole_opens(const Mesh& mesh, Face f, double inset) {
  const std::optional<FaceHole> hole = face_hole(mesh, f);
  return hole && face_hole_opens(*hole, inset);
}

Construction construct(const Mesh& mesh, const Frame& frame, const Parameters& parameters, double strut_width,
                       double strut_thickness) {
  Construction out;
  SolidBuilder builder(out);
  const std::size_t n = mesh.number_of_vertices();
  out.solid.reserve(static_cast<Mesh::size_type>(10 * n), static_cast<Mesh::size_type>(30 * n),
                    static_cast<Mesh::size_type>(20 * n));

  // Offsets of each input vertex's points above (top) and below (bottom) the surface.
  std::vector<Vector> up(n), down(n);
  std::vector<TopBottom> node(n);
  for (Vertex v : mesh.vertices()) {
    const Vector half = frame.vertex_normal[v] * (strut_thickness / 2 * frame.mitre[v]);
    up[v] = half * parameters.top_scale[v];
    down[v] = -half * parameters.bottom_scale[v];
    node[v] = {builder.add_point(mesh.point(v) + up[v], v), builder.add_point(mesh.point(v) + down[v], v)};
  }

  // Pairs of input vertices whose nodes an edge of the solid joins (top to top, and likewise
  // bottom to bottom): the input's edges, then every chord a filled face's caps use. A cap may
  // only add a chord between nodes not joined yet: two faces sharing two consecutive edges (at
  // a vertex of degree 2) would otherwise both cut their ear there along the same chord, and an
  // edge of the solid would have four triangles.
  std::unordered_set<std::uint64_t> joined;
  const auto pair_key = [](Vertex a, Vertex b) {
    const std::uint64_t lo = std::min(a.idx(), b.idx()), hi = std::max(a.idx(), b.idx());
    return lo << 32 | hi;
  };
  for (Edge e : mesh.edges()) joined.insert(pair_key(mesh.vertex(e, 0), mesh.vertex(e, 1)));

  for (std::size_t r = 0; r < frame.rings.size(); ++r) {
    const Ring& ring = frame.rings[r];
    const std::size_t k = ring.halfedges.size();
    const auto corner_vertex = [&](std::size_t i) { return mesh.source(ring.halfedges[i % k]); };
    const auto owner = [&](std::size_t i, Part part) {
      return TriangleOwner{static_cast<std::uint32_t>(r), static_cast<std::uint32_t>(i), part};
    };

    if (parameters.state[r] == RingState::filled) {
      std::vector<Point> points;
      for (std::size_t i = 0; i < k; ++i) points.push_back(mesh.point(corner_vertex(i)));
      const PlaneFrame plane(points[0], frame.face_normal[r]);
      std::vector<Point2> polygon;
      for (const Point& p : points) polygon.push_back(plane.project(p));
      // Flat faces: least area among the triangulations valid in the face plane (exact
      // orientations); curved faces: their least-area triangulation from make_frame.
      const auto faces_up = [&](std::size_t a, std::size_t b, std::size_t c) {
        return left_turn(polygon[a], polygon[b], polygon[c]);
      };
      // Triangle (a, b, c) of the DP (a < b < c): its sides that are not the polygon's are chords.
      const auto chord_is_new = [&](std::size_t a, std::size_t b) {
        return b == a + 1 || (a == 0 && b == k - 1) || !joined.count(pair_key(corner_vertex(a), corner_vertex(b)));
      };
      const auto chords_are_new = [&](std::size_t a, std::size_t b, std::size_t c) {
        return chord_is_new(a, b) && chord_is_new(b, c) && chord_is_new(a, c);
      };
      const auto all_chords_new = [&](const std::vector<std::array<std::size_t, 3>>& triangles) {
        for (auto t : triangles) {
          std::sort(t.begin(), t.end());
          if (!chords_are_new(t[0], t[1], t[2])) return false;
        }
        return true;
      };
      const bool curved = !frame.curved_face_triangles[r].empty();
      std::vector<std::array<std::size_t, 3>> triangles = frame.curved_face_triangles[r];
      // A corner of about 180 degrees (a slid corner on a straight edge of a gap face) is where
      // least area cuts a sliver ear: its chord runs along the corner's two edges, and once the
      // nodes are offset along their differing normals the sliver turns over and the caps of the
      // faces meeting at that corner cross the chord. Slivers are avoided where a triangulation
      // without them exists.
      const auto well_shaped = [&](std::size_t a, std::size_t b, std::size_t c) {
        return !sliver(polygon[a], polygon[b], polygon[c]) && faces_up(a, b, c);
      };
      bool capped = curved || triangulate_least_area(points, well_shaped, triangles) ||
                    triangulate_least_area(points, faces_up, triangles);
      if (capped && !all_chords_new(triangles)) {
        // The least-area caps with new chords only (curved faces: any non-degenerate triangles).
        triangles.clear();
        capped = triangulate_least_area(
            points,
            [&](std::size_t a, std::size_t b, std::size_t c) {
              const bool up =
                  curved ? CGAL::cross_product(points[b] - points[a], points[c] - points[a]).squared_length() > 0
                         : faces_up(a, b, c);
              return up && chords_are_new(a, b, c);
            },
            triangles);
      }
      if (capped) {
        for (const auto& t : triangles)
          for (int e = 0; e < 3; ++e) joined.insert(pair_key(corner_vertex(t[e]), corner_vertex(t[(e + 1) % 3])));
        for (const auto& t : triangles) {
          const Vertex a = corner_vertex(t[0]), b = corner_vertex(t[1]), c = corner_vertex(t[2]);
          builder.triangle(node[a].top, node[b].top, node[c].top, owner(t[0], Part::top_cap));
          builder.triangle(node[c].bottom, node[b].bottom, node[a].bottom, owner(t[0], Part::bottom_cap));
        }
      } else {
        // No triangulation faces up everywhere: a fan around the centroid (the exact check judges it).
        Point centroid = CGAL::ORIGIN;
        Vector mean_up(0, 0, 0), mean_down(0, 0, 0);
        for (std::size_t i = 0; i < k; ++i) {
          centroid = centroid + (points[i] - CGAL::ORIGIN) / static_cast<double>(k);
          mean_up = mean_up + up[corner_vertex(i)] / static_cast<double>(k);
          mean_down = mean_down + down[corner_vertex(i)] / static_cast<double>(k);
        }
        const TopBottom hub{builder.add_point(centroid + mean_up, Vertex()),
                            builder.add_point(centroid + mean_down, Vertex())};
        for (std::size_t i = 0; i < k; ++i) {
          const Vertex a = corner_vertex(i), b = corner_vertex(i + 1);
          builder.triangle(node[a].top, node[b].top, hub.top, owner(i, Part::top_cap));
          builder.triangle(hub.bottom, node[b].bottom, node[a].bottom, owner(i, Part::bottom_cap));
        }
      }
      continue;
    }

    // Ring points: inset corners (open) or the nodes themselves (flush border).
    std::vector<TopBottom> ring_point(k);
    const bool open = parameters.state[r] == RingState::open;
    const double inset = parameters.inset_scale[r] * strut_width / 2;
    const bool straight = open && r < parameters.straight_walls.size() && parameters.straight_walls[r];
    for (std::size_t i = 0; i < k; ++i) {
      const Vertex v = corner_vertex(i);
      if (!open) {
        ring_point[i] = node[v];
        continue;
      }
      const Point q = mesh.point(v) + ring_corner_offset(mesh, frame, r, i, inset);
      if (straight) {
        const Vector half = frame.face_normal[r] * (strut_thickness / 2);
        ring_point[i] = {builder.add_point(q + half * parameters.top_scale[v], v),
                         builder.add_point(q - half * parameters.bottom_scale[v], v)};
        continue;
      }
      ring_point[i] = {builder.add_point(q + up[v], v), builder.add_point(q + down[v], v)};
    }
    if (open) {
      std::vector<bool> split_from_outer;
      if (!ring.is_border) split_from_outer = face_inset_2d(mesh, frame, r, inset).diagonal_from_outer;
      for (std::size_t i = 0; i < k; ++i) {
        const std::size_t j = (i + 1) % k;
        const TopBottom &p0 = node[corner_vertex(i)], &p1 = node[corner_vertex(j)];
        const TopBottom &q0 = ring_point[i], &q1 = ring_point[j];
        const Mesh& s = out.solid;
        const bool split = ring.is_border ? CGAL::squared_distance(s.point(p0.top), s.point(q1.top)) <=
                                                CGAL::squared_distance(s.point(p1.top), s.point(q0.top))
                                          : static_cast<bool>(split_from_outer[i]);
        builder.quad({p0.top, p1.top, q1.top, q0.top}, split, owner(i, Part::top_band));
        builder.quad({p0.bottom, q0.bottom, q1.bottom, p1.bottom}, split, owner(i, Part::bottom_band));
      }
    }
    for (std::size_t i = 0; i < k; ++i) {
      const TopBottom &a = ring_point[i], &b = ring_point[(i + 1) % k];
      builder.quad_shorter_split({a.top, b.top, b.bottom, a.bottom}, owner(i, Part::wall));
    }
  }
  return out;
}

}  // namespace auxmesh::internal
