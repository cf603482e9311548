#include "core/lattice/lattice_of_bow_ties.h"

#include "core/mesh/errors.h"

#include <string>
#include <utility>

namespace auxmesh {

BowTieLatticeResult build_lattice_of_bow_ties(const Mesh& quads, Mesh& bow_ties, const BowTieLatticeOptions& options) {
  BowTieLatticeResult result;
  if (!options.move_corners) {
    result.lattice = build_lattice(bow_ties, options.lattice);
    return result;
  }
  CornerOpeningOptions corner_opening;
  corner_opening.strut_width = options.lattice.strut_width;
  corner_opening.strut_thickness = options.lattice.strut_thickness;
  Mesh unmoved = bow_ties;
  const CornerOpening& opening = result.opening.emplace(open_faces_by_moving_corners(quads, bow_ties, corner_opening));
  if (opening.moved_corners == 0 || !options.lattice.allow_wrap) {
    result.lattice = build_lattice(bow_ties, options.lattice);
  } else {
    LatticeOptions without_wrap = options.lattice;
    without_wrap.allow_wrap = false;
    try {
      result.lattice = build_lattice(bow_ties, without_wrap);
    } catch (const TopologyError&) {
      bow_ties = std::move(unmoved);
      result.moves_undone = true;
      result.lattice = build_lattice(bow_ties, options.lattice);
      return result;
    }
  }
  if (opening.moved_corners > 0)
    result.lattice.repairs.insert(
        result.lattice.repairs.begin(),
        {RepairAction::moved_corners, opening.moved_corners,
         "warning: bow tie corners moved along their quad edges (their attraction changed locally) so that " +
             std::to_string(opening.opened_faces) + " of " + std::to_string(opening.narrow_faces) +
             " faces too narrow for the struts open, and " + std::to_string(opening.straightened_faces) + " of " +
             std::to_string(opening.leaning_faces) +
             " whose hole walls leaned into each other no longer do (--keep-corners: not moved)"});
  return result;
}

}  // namespace auxmesh
