// Print estimates of a closed mesh (sizes in mm): volume, surface, filament and mass from the
// geometry, and, when PrusaSlicer is installed, its own estimate from a real slice with no
// supports and no infill (the paper's Table 1 settings).
#pragma once

#include "core/mesh_types.h"

#include <optional>
#include <string>

namespace auxmesh {

struct PrintEstimateOptions {
  double filament_diameter = 1.75;  // mm
  double density = 1.24;            // g/cm^3 (PLA)
  double layer_height = 0.2;        // mm, for the slicer
  double nozzle_diameter = 0.4;     // mm, for the slicer
  bool use_slicer = true;           // slice with prusa-slicer when it is on the PATH
};

struct SlicerEstimate {
  double print_seconds = 0;
  double filament_mm = 0;
  double filament_g = 0;
};

struct PrintEstimate {
  bool closed = false;      // no border edges: otherwise the volume means little
  double volume_mm3 = 0;    // enclosed volume (signed: positive when outward oriented)
  double area_mm2 = 0;
  double filament_mm = 0;   // length of filament holding the volume
  double mass_g = 0;
  std::optional<SlicerEstimate> slicer;
  std::string slicer_note;  // why there is no slicer estimate, when there is none
};

// Inputs: a closed polygon mesh (faces are fan-triangulated), sizes in mm.
// Throws InvalidInputError for non-positive diameter or density; a slicer failure is not an
// error: it leaves `slicer` empty and says why in `slicer_note`.
PrintEstimate estimate_print(const Mesh& mesh, const PrintEstimateOptions& options = {});

}  // namespace auxmesh
