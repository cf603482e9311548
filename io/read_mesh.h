// Readers for the mesh formats auxmesh accepts: OBJ, OFF, PLY (ASCII and binary), STL (ASCII
// and binary). The format comes from the file extension (case-insensitive).
// Output: a polygon soup, unchecked beyond what parsing needs (indices resolved and in range).
// Errors: IOError when the file cannot be opened, InvalidInputError for malformed contents;
// every message starts with the file name and names the line or element where it applies.
#pragma once

#include "core/polygon_soup.h"

#include <filesystem>

namespace auxmesh {

PolygonSoup read_polygon_soup(const std::filesystem::path& file);

}  // namespace auxmesh
