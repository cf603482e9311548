#include "core/remesh/internal/surface_projection.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

namespace auxmesh::internal {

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
  for (Face f : faces(triangles_)) normal_[f.idx()] = CGAL::Polygon_mesh_processing::compute_face_normal(f, triangles_);
}

SurfaceProjection::~SurfaceProjection() = default;

SurfaceProjection::Nearest SurfaceProjection::nearest(const Point& p, Face near) const {
  if (near == Face()) {
    const auto [point, face] = tree_->tree.closest_point_and_primitive(p);
    return {point, face};
  }
  // The triangle with its corners in the order the tree's primitives give them, so that the start
  // is exactly the point the search computes for that face.
  const Mesh& m = triangles_;
  const Halfedge h = m.halfedge(near);
  const Kernel::Triangle_3 triangle(m.point(m.target(h)), m.point(m.target(m.next(h))), m.point(m.source(h)));
  const Point start = Kernel().construct_projected_point_3_object()(triangle, p);
  const auto [point, face] = tree_->tree.closest_point_and_primitive(p, {start, near});
  return {point, face};
}

SurfaceProjection::Hit SurfaceProjection::closest(const Point& p) const {
  const auto [point, face] = nearest(p);
  return {point, normal_[face.idx()]};
}

double SurfaceProjection::squared_distance(const Point& p) const { return tree_->tree.squared_distance(p); }

}  // namespace auxmesh::internal
