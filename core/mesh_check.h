// Checks a polygon soup and turns it into a Surface_mesh, refusing with a clear message
// anything auxmesh cannot process: non-finite coordinates, degenerate faces (repeated vertex,
// zero area), duplicate faces, non-manifold edges or vertices, inconsistent orientation, and
// (unless allowed) faces that are not quads. Unreferenced vertices are dropped.
#pragma once

#include "core/mesh_types.h"
#include "core/polygon_soup.h"

#include <string>

namespace auxmesh {

struct MeshCheckOptions {
  bool allow_non_quads = false;  // accept triangles, pentagons... (they become gap faces)
  bool require_quads = true;     // false: any polygon mesh (lattice of a bow tie mesh)
};

// source names the input in messages ("vase.obj: face 12 is not a quad (3 corners) ...").
// Throws InvalidInputError naming source and the first offending face, edge or vertex.
Mesh build_checked_mesh(const PolygonSoup& soup, const std::string& source,
                        const MeshCheckOptions& options = {});

}  // namespace auxmesh
