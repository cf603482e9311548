#include "core/remesh/internal/surface_projection.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace auxmesh::internal {
namespace {

// The triangle with its corners in the order the tree's primitives give them, so that a
// projection onto it is exactly the point the tree's search computes for that face.
Kernel::Triangle_3 triangle_of(const Mesh& m, Face f) {
  const Halfedge h = m.halfedge(f);
  return {m.point(m.target(h)), m.point(m.target(m.next(h))), m.point(m.source(h))};
}

double squared_distance_to_box(const Point& p, const CGAL::Bbox_3& box) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double c = p[k], below = box.min(k) - c, above = c - box.max(k);
    if (below > 0) d2 += below * below;
    if (above > 0) d2 += above * above;
  }
  return d2;
}

// The faces sharing a corner with f (f among them), as a range of `SurfaceProjection::ring_`.
struct Ring {
  const std::uint32_t* first;
  const std::uint32_t* last;
  bool contains(Face f) const { return std::find(first, last, std::uint32_t(f.idx())) != last; }
};

// A tree traversal finding the squared distance from `centre` to the closest face outside `ring`,
// or `best2` when none is nearer (a cap: the search then visits only the boxes near the face).
template <class Primitive>
struct ClearanceSearch {
  const Mesh& m;
  const Ring& ring;
  Point centre;
  double best2 = std::numeric_limits<double>::infinity();

  bool go_further() const { return true; }
  void intersection(const Point&, const Primitive& primitive) {
    if (ring.contains(primitive.id())) return;
    const Kernel::Triangle_3 t = triangle_of(m, primitive.id());
    if (squared_distance_to_box(centre, t.bbox()) < best2) best2 = std::min(best2, CGAL::squared_distance(centre, t));
  }
  template <class Node>
  bool do_intersect(const Point&, const Node& node) const {
    return squared_distance_to_box(centre, node.bbox()) < best2;
  }
};

}  // namespace

struct SurfaceProjection::Tree {
  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Traits = CGAL::AABB_traits<Kernel, Primitive>;
  CGAL::AABB_tree<Traits> tree;
};

SurfaceProjection::SurfaceProjection(const Mesh& triangles) : triangles_(triangles), tree_(std::make_unique<Tree>()) {
  tree_->tree.insert(faces(triangles_).first, faces(triangles_).second, triangles_);
  tree_->tree.build();
  tree_->tree.accelerate_distance_queries();
  normal_.resize(triangles_.num_faces());
  box_.resize(triangles_.num_faces());
  ring_start_.reserve(triangles_.num_faces() + 1);
  ring_start_.push_back(0);
  for (Face f : faces(triangles_)) {
    normal_[f.idx()] = CGAL::Polygon_mesh_processing::compute_face_normal(f, triangles_);
    box_[f.idx()] = triangle_of(triangles_, f).bbox();
    const std::size_t first = ring_.size();
    for (Vertex v : CGAL::vertices_around_face(triangles_.halfedge(f), triangles_))
      for (Face g : CGAL::faces_around_target(triangles_.halfedge(v), triangles_))
        if (g != Mesh::null_face() && std::find(ring_.begin() + first, ring_.end(), g.idx()) == ring_.end())
          ring_.push_back(g.idx());
    ring_start_.push_back(ring_.size());
  }
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(triangles_);
  const double scale = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin(), 1e-300});
  tie_margin2_ = (1e-8 * scale) * (1e-8 * scale);
  clearance_slack_ = 1e-9 * scale;
}

SurfaceProjection::~SurfaceProjection() = default;

SurfaceProjection::Nearest SurfaceProjection::nearest(const Point& p, Face near) const {
  if (near == Face()) {
    const auto [point, face] = tree_->tree.closest_point_and_primitive(p);
    return {point, face};
  }
  // The triangle with its corners in the order the tree's primitives give them, so that the start
  // is exactly the point the search computes for that face.
  const Point start = Kernel().construct_projected_point_3_object()(triangle_of(triangles_, near), p);
  const auto [point, face] = tree_->tree.closest_point_and_primitive(p, {start, near});
  return {point, face};
}

// Why the walk's answer is the tree's: the tree's search keeps the point of smallest distance
// among the faces whose boxes it visits, and it visits every box nearer than its current best.
// When one face's projection is nearer than every other face's by more than rounding can
// account for (the tie margin), that face is visited from any start and no other can replace
// it, so the search returns its projection, computed as here. Faces outside the ring are at
// least (clearance - |p - centroid|) away. Ties (p nearest a shared edge or corner) are broken
// by the order of the search, so they go to the tree.
SurfaceProjection::Nearest SurfaceProjection::nearest_by_walk(const Point& p, Face start, Face near,
                                                              WalkMemory& memory) const {
  const Mesh& m = triangles_;
  if (start == Face()) return nearest(p, near);
  if (memory.clearance.size() != m.num_faces()) memory.clearance.assign(m.num_faces(), -1);
  const auto project = Kernel().construct_projected_point_3_object();
  // Squared distances this much apart are not taken for a tie.
  const auto separated = [&](double d2) { return d2 + 1e-9 * d2 + tie_margin2_; };
  Face centre = start;
  Point centre_point = project(triangle_of(m, centre), p);
  double centre2 = CGAL::squared_distance(p, centre_point);
  for (int step = 0; step < 4; ++step) {
    const Ring ring{ring_.data() + ring_start_[centre.idx()], ring_.data() + ring_start_[centre.idx() + 1]};
    Face best = centre;
    Point best_point = centre_point;
    double best2 = centre2, second2 = std::numeric_limits<double>::infinity();
    for (const std::uint32_t* k = ring.first; k != ring.last; ++k) {
      const Face f(*k);
      if (f == centre) continue;
      // A face whose box is clearly farther than the best so far is farther: no projection.
      const double box2 = squared_distance_to_box(p, box_[f.idx()]);
      if (box2 > separated(best2)) {
        second2 = std::min(second2, box2);
        continue;
      }
      const Point q = project(triangle_of(m, f), p);
      const double d2 = CGAL::squared_distance(p, q);
      if (d2 < best2) {
        second2 = best2, best2 = d2, best = f, best_point = q;
      } else {
        second2 = std::min(second2, d2);
      }
    }
    if (best != centre) {  // a closer face: walk there and compare its ring
      centre = best, centre_point = best_point, centre2 = best2;
      continue;
    }
    const double needed2 = separated(best2);
    if (!(second2 > needed2)) break;
    // The tree's start without a hint is a corner of some face: it must not tie either.
    bool corner_ties = false;
    for (Vertex v : CGAL::vertices_around_face(m.halfedge(centre), m))
      corner_ties = corner_ties || !(CGAL::squared_distance(p, m.point(v)) > needed2);
    if (corner_ties) break;
    const Kernel::Triangle_3 t = triangle_of(m, centre);
    const Point centroid = CGAL::centroid(t[0], t[1], t[2]);
    double& clearance = memory.clearance[centre.idx()];
    if (clearance < 0) {
      // Searched up to twice the face's radius about its centroid: a query whose closest face
      // this is lies about within that radius, and beyond it the clearance is not needed.
      const double radius2 = std::max({CGAL::squared_distance(centroid, t[0]), CGAL::squared_distance(centroid, t[1]),
                                       CGAL::squared_distance(centroid, t[2])});
      ClearanceSearch<Tree::Primitive> search{m, ring, centroid, 4 * radius2};
      tree_->tree.traversal(centroid, search);
      clearance = std::max(0.0, std::sqrt(search.best2) * (1 - 1e-7) - clearance_slack_);
    }
    const double outside = clearance - std::sqrt(CGAL::squared_distance(p, centroid));
    if (!(outside > 0 && outside * outside > needed2)) break;
    return {best_point, centre};
  }
  return nearest(p, near);
}

SurfaceProjection::Hit SurfaceProjection::closest_by_walk(const Point& p, Face start, WalkMemory& memory) const {
  const auto [point, face] = nearest_by_walk(p, start, Face(), memory);
  return {point, normal_[face.idx()], face};
}

SurfaceProjection::Hit SurfaceProjection::closest(const Point& p) const {
  const auto [point, face] = nearest(p);
  return {point, normal_[face.idx()], face};
}

double SurfaceProjection::squared_distance(const Point& p) const { return tree_->tree.squared_distance(p); }

}  // namespace auxmesh::internal
