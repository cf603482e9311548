// Area and enclosed volume of a polygon mesh, each face taken as the fan of triangles from its
// first corner (exact for planar faces and for triangles).
#pragma once

#include "core/mesh_types.h"

namespace auxmesh {

// Area of one face.
double face_area(const Mesh& mesh, Face f);
// Sum of the face areas.
double surface_area(const Mesh& mesh);
// Signed volume by the divergence theorem (sum of the tetrahedra from the origin to every fan
// triangle): the enclosed volume, positive when outward oriented, for a closed mesh.
double signed_volume(const Mesh& mesh);

}  // namespace auxmesh
