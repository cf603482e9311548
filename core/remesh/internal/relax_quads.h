// Tangential relaxation of a quad mesh on the surface it approximates: each free vertex moves
// towards the mean of its faces' centres, within its tangent plane, then onto the surface. A
// move is kept only if every face around the vertex stays convex, does not turn (further) against
// the surface's normal, and its sharpest corner gets no sharper than it was (or than 30 degrees).
// Last, every face that ends folded against the surface or not convex, though it was neither
// before, takes its corners back to where they started: the relaxation folds no quad.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/surface_projection.h"

#include <vector>

namespace auxmesh::internal {

/// \pre `quads` is a valid polygon mesh without removed elements; `fixed` per vertex index
///      (boundary vertices are never moved).
void relax_quads(Mesh& quads, const std::vector<bool>& fixed, const SurfaceProjection& surface, double edge_length,
                 int sweeps);

struct FaceShape {
  bool convex = true;     // in the plane of its Newell normal, turning the normal's way at every corner
  double sharpest = 180;  // smallest corner angle, degrees
  Vector normal;          // Newell normal (length: twice the projected area)
};
FaceShape shape_of_polygon(const std::vector<Point>& corners);

/// Whether a face with these corners is turned against `surface`: its normal points away from the
/// surface's normal at the point closest to its centre (what surface_distance counts as folded).
/// With `start`, the search walks from that face (the same answer, see nearest_by_walk).
bool faces_against(const std::vector<Point>& corners, const SurfaceProjection& surface);
bool faces_against(const std::vector<Point>& corners, const SurfaceProjection& surface, Face start,
                   SurfaceProjection::WalkMemory& memory);

/// The mean of the points.
Point mean_point(const std::vector<Point>& points);

/// The points of f's corners, in order; with `moved`, that corner at `at` instead.
std::vector<Point> corners_of(const Mesh& mesh, Face f);
std::vector<Point> corners_of(const Mesh& mesh, Face f, Vertex moved, const Point& at);

/// Whether the face is convex in the plane of its Newell normal, with that normal's orientation.
bool is_convex_face(const Mesh& mesh, Face f);

}  // namespace auxmesh::internal
