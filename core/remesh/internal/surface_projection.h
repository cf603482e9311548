// Closest points on a fixed triangle surface (an AABB tree over its faces), behind a small
// interface so that the AABB headers are compiled in one file.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/surface_distance.h"

#include <memory>
#include <vector>

namespace auxmesh::internal {

class SurfaceProjection {
 public:
  /// \pre `triangles` is a triangle mesh; it must outlive this object and stay unchanged.
  explicit SurfaceProjection(const Mesh& triangles);
  ~SurfaceProjection();
  SurfaceProjection(const SurfaceProjection&) = delete;
  SurfaceProjection& operator=(const SurfaceProjection&) = delete;

  struct Nearest {
    Point point;
    Face face;
  };
  /// The closest point. With `near` (the face of a neighbouring query's answer) the search starts
  /// from p's closest point on that face: a tight first bound prunes the tree much sooner than
  /// the default start (a nearest stored point, found by a k-d tree search).
  Nearest nearest(const Point& p, Face near = Face()) const;

  struct Hit {
    Point point;
    Vector normal;  // unit normal of the face hit (outward when the surface is)
  };
  /// Safe to call from several threads at once: nothing is cached by a query.
  Hit closest(const Point& p) const;
  double squared_distance(const Point& p) const;

 private:
  struct Tree;
  const Mesh& triangles_;
  std::unique_ptr<Tree> tree_;
  // Unit normals of all faces, by face index, computed at construction (O(F), a small part of
  // building the tree): the relaxation asks for the same faces' normals sweep after sweep, and a
  // cache filled by queries would make the const queries unsafe to run in parallel.
  std::vector<Vector> normal_;
};

}  // namespace auxmesh::internal

namespace auxmesh {

/// surface_distance (core/remesh/surface_distance.h) with b's closest-point search already built
/// (`b_surface`, over `b`), which the remesher has for its input: the measure then builds one
/// search tree instead of two.
/// \pre `b` is a triangle mesh without removed elements.
SurfaceDistance surface_distance(const Mesh& a, const Mesh& b, const internal::SurfaceProjection& b_surface,
                                 double spacing);

}  // namespace auxmesh
