// 3MF output through CGAL's 3MF support (lib3mf): a triangle mesh, one mesh object per
// connected part, in mm. Written atomically (see write_file_atomically).
// Errors: InvalidInputError for a non-triangle face, IOError when lib3mf fails.
#pragma once

#include "core/mesh_types.h"

#include <filesystem>

namespace auxmesh {

void write_3mf(const Mesh& triangles, const std::filesystem::path& file);

}  // namespace auxmesh
