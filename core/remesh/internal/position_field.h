// A 4-direction position field on the vertices of a triangle mesh (after Jakob et al., "Instant
// Field-Aligned Meshes", 2015): every vertex gets the point of a square lattice of a given
// spacing nearest to it, the lattice following the cross field and agreeing, up to whole lattice
// steps, with its neighbours' lattices. Vertices whose lattice points coincide belong to one
// vertex of the field-aligned quad mesh (collapse_to_lattice).
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/cross_field.h"

#include <array>
#include <cstdint>
#include <vector>

namespace auxmesh::internal {

struct PositionFieldOptions {
  double spacing = 1;         // the lattice's step: the quad edge to extract
  int smoothing_sweeps = 20;  // on the finest level (the mesh's vertices)
  int sweeps_per_level = 10;  // on each coarser level of the hierarchy
  std::uint64_t seed = 1;     // order of the sweeps
};

struct PositionField {
  double spacing = 0;
  std::vector<Vector> normal;        // per vertex index, unit
  std::vector<Vector> direction;     // per vertex index: one of the cross field's four directions, unit, tangent
  std::vector<Point> lattice_point;  // per vertex index: the nearest point of its lattice, in its tangent plane
};

/// \pre `triangles` is a valid triangle mesh without removed elements, `field` its cross field;
///      `fixed` per vertex index: on a feature, where the field's direction is kept (elsewhere
///      it is only the start of a smoother field's search).
PositionField smooth_position_field(const Mesh& triangles, const CrossField& field, const std::vector<bool>& fixed,
                                    const PositionFieldOptions& options);

/// Every vertex's lattice point replaced by the point of the same lattice (its point, its
/// directions) nearest to the vertex: after the lattice points were solved to follow given
/// steps, a vertex more than half a step from its point goes to the neighbouring one.
PositionField snapped_to_nearest_lattice_points(const Mesh& triangles, PositionField field);

/// The step between the lattice points of neighbouring vertices i and j, in lattice units along
/// i's directions with j's cross turned to match: (0, 0) when they are the same point.
std::array<int, 2> lattice_step(const Mesh& triangles, const PositionField& field, std::size_t i, std::size_t j);

/// The quarter turns k (0 to 3) that bring j's direction closest to i's: j's cross turned k times
/// about j's normal is the one lattice_step compares with i's. Around a triangle the three turns
/// sum to a multiple of 4 unless the cross field has a singularity inside it.
int quarter_turns(const PositionField& field, std::size_t i, std::size_t j);

}  // namespace auxmesh::internal
