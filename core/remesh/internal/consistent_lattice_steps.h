// The integer lattice steps of a position field along the edges of its triangle mesh, made
// consistent by a minimum-cost flow (after Huang et al., "QuadriFlow: A Scalable and Robust
// Method for Quadrangulation", 2018): around every triangle without a singularity of the cross
// field the steps must sum to zero, or the lattice is torn there (a position singularity, which
// leaves a lone triangle and a 3-5 pair of vertices in the quad mesh). The flow changes as few
// steps as it can, by whole lattice steps, so that the torn triangles' sums cancel in pairs or
// move into the cross field's singular triangles and the mesh's border.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/position_field.h"

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace auxmesh::internal {

using LatticeStep = std::array<int, 2>;

/// Per edge index e: lattice_step from vertex(e, 0) to vertex(e, 1), along vertex(e, 0)'s directions.
std::vector<LatticeStep> edge_lattice_steps(const Mesh& triangles, const PositionField& field);

struct FaceStepSums {
  std::vector<LatticeStep> sum;  // per face index: the steps around it, along its first vertex's directions
  std::vector<bool> singular;    // per face index: the cross field turns around it (its sum need not be zero)
};

/// The steps around every face (its halfedges from m.halfedge(f) on, each step turned into the
/// directions of that halfedge's source vertex, then into those of the face's first vertex).
FaceStepSums face_step_sums(const Mesh& triangles, const PositionField& field, const std::vector<LatticeStep>& step);

struct ConsistentLatticeSteps {
  std::vector<LatticeStep> step;      // per edge index, as edge_lattice_steps
  std::size_t torn_faces_before = 0;  // faces not singular with a nonzero sum, before the flow
  std::size_t torn_faces_after = 0;   // and after it (those the flow could not reach)
  std::size_t changed_edges = 0;      // edges whose step the flow changed
};

struct LatticeStepFlowOptions {
  // What leaving a torn face's sum as it is costs, per unit, in the flow's units (a unit change
  // of a step costs 0.2 at least): a tear is mended only where that is cheaper. Tears far from
  // any partner are mended by long lines of changed steps that add or take away half a row of
  // lattice cells, which stretches the cells along them. None: every tear the flow reaches is mended.
  std::optional<double> torn_face_cost;
};

/// \pre `triangles` is a valid triangle mesh without removed elements, `field` its position field,
///      `step` per edge index (edge_lattice_steps of the field, or any other integer steps).
ConsistentLatticeSteps consistent_lattice_steps(const Mesh& triangles, const PositionField& field,
                                                std::vector<LatticeStep> step,
                                                const LatticeStepFlowOptions& options = {});

struct ZeroStepGroups {
  std::vector<int> group;  // per vertex index: 0 to count - 1
  int count = 0;
};

/// The vertices joined by edges of zero step (`step` per edge index): each group shares one
/// lattice point and becomes one vertex of the quad mesh.
ZeroStepGroups zero_step_groups(const Mesh& triangles, const std::vector<LatticeStep>& step);

/// The position field with its lattice points solved again to follow `step` (QuadriFlow's last
/// solve): vertices joined by zero steps share one point, and the points of neighbouring groups
/// lie their steps apart in the least-squares sense, weakly held where the field had them.
PositionField lattice_points_following(const Mesh& triangles, const PositionField& field,
                                       const std::vector<LatticeStep>& step);

}  // namespace auxmesh::internal
