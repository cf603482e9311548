// Closest points on a fixed triangle surface (an AABB tree over its faces), behind a small
// interface so that the AABB headers are compiled in one file.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/surface_distance.h"

#include <cstdint>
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

  /// What nearest_by_walk keeps between calls, owned by the caller (one per thread): per face, a
  /// lower bound on the distance from its centroid to every face that shares no corner with it,
  /// found by one search of the tree the first time the face is walked to.
  struct WalkMemory {
    std::vector<double> clearance;
  };
  /// Exactly nearest(p, near): the same point and face, bit for bit. The faces around `start`'s
  /// corners are compared first (moving to the closest of them, a few times at most); where the
  /// closest is closer than every other face of that ring by a margin and than every face outside
  /// it (by its clearance), it is the tree's unique answer and no tree search is made. Otherwise
  /// (ties at shared edges and corners, a null `start`, too far a walk) the tree is searched.
  Nearest nearest_by_walk(const Point& p, Face start, Face near, WalkMemory& memory) const;

  struct Hit {
    Point point;
    Vector normal;  // unit normal of the face hit (outward when the surface is)
    Face face;
  };
  /// Safe to call from several threads at once: nothing is cached by a query.
  Hit closest(const Point& p) const;
  /// closest(p), through nearest_by_walk from `start` (e.g. the face of the last query nearby).
  Hit closest_by_walk(const Point& p, Face start, WalkMemory& memory) const;
  double squared_distance(const Point& p) const;

 private:
  struct Tree;
  const Mesh& triangles_;
  std::unique_ptr<Tree> tree_;
  // Unit normals of all faces, by face index, computed at construction (O(F), a small part of
  // building the tree): the relaxation asks for the same faces' normals sweep after sweep, and a
  // cache filled by queries would make the const queries unsafe to run in parallel.
  std::vector<Vector> normal_;
  std::vector<CGAL::Bbox_3> box_;  // of each face, by index: the walk's cheap lower bounds
  // Each face's ring, the faces sharing a corner with it (itself too), in compressed rows.
  std::vector<std::uint32_t> ring_start_, ring_;
  // Squared distances this much apart are told apart reliably by the walk (bounding-box scale
  // times 1e-8, squared): closer ones are left to the tree, which breaks ties its own way.
  double tie_margin2_ = 0;
  double clearance_slack_ = 0;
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
