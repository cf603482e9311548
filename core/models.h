// Built-in parametric quad meshes (`auxmesh model NAME`), used by tests, benchmarks and the
// sample files in models/. All are valid, consistently outward-oriented pure-quad meshes.
#pragma once

#include "core/mesh_types.h"

#include <string>
#include <vector>

namespace auxmesh {

// Open W x H plane of unit quads [i, i+1] x [j, j+1] in z = 0 (times spacing), normal +z.
Mesh make_grid(int width, int height, double spacing = 1.0);
// Open cylinder: `around` quads around the z axis, `rings` quads along it.
Mesh make_cylinder(int around, int rings, double radius = 1.0, double height = 2.0);
// Closed torus: `around` quads around the z axis (major), `tube` quads around the tube.
// Face (i, j) is index j * around + i, spanning vertices (i, j)..(i+1, j+1) mod (around, tube).
Mesh make_torus(int around, int tube, double major_radius = 2.0, double minor_radius = 0.75);
// Closed goblet: a closed profile revolved, 32 around x 28 along the profile = 896 quads.
Mesh make_goblet();
// Open vase: an open profile revolved, 32 around x 87 rings = 2784 quads.
Mesh make_vase();

// Names accepted by make_model, and a dispatcher with a width/height for grid, cylinder, torus.
std::vector<std::string> model_names();
Mesh make_model(const std::string& name, int width, int height);

}  // namespace auxmesh
