// Corners of the feature polylines (boundary and sharp edges): where features meet or end, or
// where one turns sharply. The remeshing steps keep them where they are, so that a corner of the
// input is a vertex of the output (isotropic remeshing and the lattice's collapses would
// otherwise cut it off).
#pragma once

#include "core/mesh/mesh_types.h"

#include <cmath>
#include <numbers>

namespace auxmesh::internal {

/// True when a feature polyline through before, p, after turns at p by more than `turn_deg` (a
/// vertex with one feature edge or more than two is a corner too).
inline bool feature_turns_sharply(const Point& before, const Point& p, const Point& after, double turn_deg) {
  const Vector in = p - before, out = after - p;
  return in * out < std::cos(turn_deg * std::numbers::pi / 180) * std::sqrt(in.squared_length() * out.squared_length());
}

}  // namespace auxmesh::internal
