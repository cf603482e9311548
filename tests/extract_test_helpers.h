// Test helpers for the extraction: small quad meshes built in code and checks of the
// invariants a bow tie mesh must keep.
#pragma once

#include "core/extract_bow_ties.h"
#include "core/mesh_types.h"

#include <gtest/gtest.h>

namespace auxmesh::testing {

// W x H torus (major radius 3, minor 1) whose face (i, j) has index j*W + i and corners
// (i,j),(i+1,j),(i+1,j+1),(i,j+1) (mod W, H); make_grid(W, H) is the open grid of unit quads
// with the same indexing.
Mesh torus_grid(int width, int height);

// Checks: valid polygon mesh, same components, boundary loops and Euler characteristic as
// `input`, no face of (near) zero area, every face oriented like the input surface nearby.
void expect_valid_bow_tie_mesh(const Mesh& input, const Mesh& bow_ties);

}  // namespace auxmesh::testing
