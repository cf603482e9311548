// Internal: a proven upper bound on the internally paired quads of any pairing of a mesh
// (docs/method.md, "An upper bound"), from two maximum matchings.
#pragma once

#include "core/mesh/mesh_types.h"

#include <cstddef>

namespace auxmesh::internal {

// No pairing of `mesh` internally pairs more quads than this. The least of: twice a maximum
// matching of the quads' dual graph (an internally paired quad is paired); the quads with a corner
// where an internal bow tie can form at all; twice the size of the largest set of such corners no
// two of which are diagonal in a quad (each internal bow tie credits at most two quads), bounded
// on the odd cycles around vertices of odd valence by (k - 1) / 2 each, and elsewhere by their
// number minus a maximum matching of the "diagonal" graph between them.
std::size_t internally_paired_upper_bound(const Mesh& mesh);

}  // namespace auxmesh::internal
