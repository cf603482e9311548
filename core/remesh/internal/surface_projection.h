// Closest points on a fixed triangle surface (an AABB tree over its faces), behind a small
// interface so that the AABB headers are compiled in one file.
#pragma once

#include "core/mesh/mesh_types.h"

#include <memory>

namespace auxmesh::internal {

class SurfaceProjection {
 public:
  /// \pre `triangles` is a triangle mesh; it must outlive this object and stay unchanged.
  explicit SurfaceProjection(const Mesh& triangles);
  ~SurfaceProjection();
  SurfaceProjection(const SurfaceProjection&) = delete;
  SurfaceProjection& operator=(const SurfaceProjection&) = delete;

  struct Hit {
    Point point;
    Vector normal;  // unit normal of the face hit (outward when the surface is)
  };
  Hit closest(const Point& p) const;
  double squared_distance(const Point& p) const;

 private:
  struct Tree;
  const Mesh& triangles_;
  std::unique_ptr<Tree> tree_;
};

}  // namespace auxmesh::internal
