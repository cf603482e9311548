// A smooth 4-direction (cross) field on the faces of a triangle mesh: aligned with boundary and
// sharp edges (hard), with principal curvature directions where the surface is anisotropic
// (soft), and as smooth as possible elsewhere (docs/remesh.md).
#pragma once

#include "core/mesh/mesh_types.h"

#include <vector>

namespace auxmesh::internal {

struct CrossField {
  std::vector<Vector> direction;  // per face index: one of the field's four unit tangent directions
};

/// \pre `triangles` is a valid triangle mesh without removed elements; `sharp` holds, per edge
///      index, whether the edge is a feature the field must follow (boundary edges always are).
CrossField smooth_cross_field(const Mesh& triangles, const std::vector<bool>& sharp);

/// How far `edge` is from the field's directions in face f: sin^2 of twice the angle between
/// them (0: along one of the four directions, 1: at 45 degrees).
double misalignment(const CrossField& field, const Mesh& triangles, Face f, const Vector& edge);

}  // namespace auxmesh::internal
