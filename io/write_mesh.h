// Writers: OBJ, OFF, PLY (faces coloured by prop::face_kind when present: bow ties red,
// internal bow ties green, gaps grey), STL (binary by default, ASCII on request; triangle
// meshes only), 3MF (triangle meshes, one object per connected part). Every file is written atomically: to a temporary file in the same folder, then
// renamed over the target, so an existing file is only replaced by a complete one.
// Errors: InvalidInputError for an unknown extension or a non-triangle mesh to STL, IOError
// when the folder is missing or the write fails (and then nothing is left behind).
#pragma once

#include "core/mesh_types.h"

#include <filesystem>
#include <functional>
#include <iosfwd>

namespace auxmesh {

struct WriteOptions {
  bool ascii_stl = false;
};

void write_mesh(const Mesh& mesh, const std::filesystem::path& file, const WriteOptions& options = {});

// Writes through a temporary file beside `file`, renamed over it once write() returned and the
// stream is flushed and closed without error. Removes the temporary file on any failure.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(std::ostream&)>& write);
// The same for writers that need a file name: write_to(temporary) fills the temporary file.
void write_file_atomically(const std::filesystem::path& file,
                           const std::function<void(const std::filesystem::path&)>& write_to);

}  // namespace auxmesh
