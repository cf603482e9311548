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
}

SurfaceProjection::~SurfaceProjection() = default;

SurfaceProjection::Hit SurfaceProjection::closest(const Point& p) const {
  const auto [point, face] = tree_->tree.closest_point_and_primitive(p);
  return {point, CGAL::Polygon_mesh_processing::compute_face_normal(face, triangles_)};
}

double SurfaceProjection::squared_distance(const Point& p) const { return tree_->tree.squared_distance(p); }

}  // namespace auxmesh::internal
