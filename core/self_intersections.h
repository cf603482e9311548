// Lists every pair of intersecting triangles of a mesh (exact predicates), for the repair loop
// of the lattice and for counting Blender's defects. Defined in solid_check.cpp so that CGAL's
// self-intersection code is compiled once.
#pragma once

#include "core/mesh_types.h"

#include <utility>
#include <vector>

namespace auxmesh {

// Input: a triangle mesh (precondition). Output: pairs of faces that intersect other than in a
// shared edge or vertex; a degenerate (zero-area) triangle f is listed as (f, f).
std::vector<std::pair<Face, Face>> find_self_intersections(const Mesh& triangles);

}  // namespace auxmesh
