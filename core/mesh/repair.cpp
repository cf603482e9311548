#include "core/mesh/repair.h"

namespace auxmesh {

std::string_view to_string(RepairAction action) {
  switch (action) {
    case RepairAction::moved_corners: return "moved_corners";
    case RepairAction::filled_narrow_faces: return "filled_narrow_faces";
    case RepairAction::clamped_narrow_faces: return "clamped_narrow_faces";
    case RepairAction::filled_curved_faces: return "filled_curved_faces";
    case RepairAction::straightened_walls: return "straightened_walls";
    case RepairAction::deepened_holes: return "deepened_holes";
    case RepairAction::filled_colliding_faces: return "filled_colliding_faces";
    case RepairAction::flush_border_loops: return "flush_border_loops";
    case RepairAction::thinned_vertices: return "thinned_vertices";
    case RepairAction::autorefined: return "autorefined";
    case RepairAction::wrapped_collisions: return "wrapped_collisions";
    case RepairAction::alpha_wrap: return "alpha_wrap";
    case RepairAction::removed_pieces: return "removed_pieces";
    case RepairAction::filled_openings: return "filled_openings";
  }
  return "unknown";
}

}  // namespace auxmesh
