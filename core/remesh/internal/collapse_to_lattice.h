// The field-aligned quad mesh's vertices made from a fine triangle mesh: every edge whose lattice
// step is zero (its two vertices share a lattice point of the position field) is collapsed (where the link condition
// allows, so the topology is kept by construction), and each vertex left is moved to its lattice
// point on the surface. The coarse triangles that remain are halves of lattice squares, which
// pair_triangles joins across their diagonals.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/remesh/internal/consistent_lattice_steps.h"
#include "core/remesh/internal/position_field.h"
#include "core/remesh/internal/surface_projection.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace auxmesh::internal {

struct LatticeMesh {
  Mesh triangles;                   // valid triangle mesh, no removed elements, the input's topology
  std::vector<bool> feature_edge;   // per edge index: boundary or sharp edge
  std::vector<bool> feature_point;  // per vertex index: on a boundary or sharp edge (never moved)
  std::vector<bool> diagonal;       // per edge index: a diagonal of a lattice square, between its two halves
};

struct LatticeCollapseOptions {
  // Collapses refused for a corner under 12 degrees are tried again with this bound (with
  // consistent steps, groups stretch where the flow moved a tear and need it).
  std::optional<double> second_pass_corner_deg;
};

/// \pre `triangles` is a valid triangle mesh without removed elements, `field` its position field,
///      `feature_edge` per edge index (boundary edges included); `edge_step` per edge index, as
///      edge_lattice_steps (or consistent_lattice_steps); `surface` the surface to stay on.
/// \returns nothing when some face stays degenerate with its vertices where the collapses left
///          them (the caller then takes the triangle pairing).
std::optional<LatticeMesh> collapse_to_lattice(const Mesh& triangles, const std::vector<bool>& feature_edge,
                                               const PositionField& field, const std::vector<LatticeStep>& edge_step,
                                               const SurfaceProjection& surface,
                                               const LatticeCollapseOptions& options = {});

}  // namespace auxmesh::internal
