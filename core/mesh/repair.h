// What the lattice and the sheet builders changed to reach a valid solid, for their reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace auxmesh {

enum class RepairAction : std::uint8_t {
  // Lattice (core/lattice/lattice.h), in the order they are tried.
  moved_corners,           // bow tie corners moved along their input edges to open narrow faces
  filled_narrow_faces,     // faces whose hole cannot open at the full strut width, closed
  clamped_narrow_faces,    // ... or opened smaller (NarrowFacePolicy::clamp)
  filled_curved_faces,     // faces too curved for an inset hole, closed by a least-area cap
  straightened_walls,      // faces whose bands or walls collided, open with walls on the face normal
  deepened_holes,          // faces whose bands or walls collided, open with a smaller hole inset deeper
  filled_colliding_faces,  // faces whose bands or walls collide, closed
  flush_border_loops,      // border loops whose outer walls collide, built flush
  thinned_vertices,        // nodes whose colliding sides were thinned
  autorefined,             // what still collides, united by CGAL autorefinement
  wrapped_collisions,      // ... or united with an alpha wrap of the region around it
  alpha_wrap,              // the last resort: an alpha wrap of the whole lattice
  removed_pieces,          // lattice and sheet: pieces not connected to the rest, removed
  // Sheet (core/sheet/sheet.h).
  filled_openings,  // slits the border cuts from openings, filled
};

/// The action's name in reports ("filled_narrow_faces").
std::string_view to_string(RepairAction action);

struct Repair {
  RepairAction action = RepairAction::filled_narrow_faces;
  std::size_t count = 0;  // faces, vertices, loops, pieces... that it changed
  std::string reason;     // one sentence for the user
};

}  // namespace auxmesh
