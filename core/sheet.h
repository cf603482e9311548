// Flat auxetic sheets (`auxmesh sheet`): a graded bow tie pattern clipped to an outline, closed
// by a border strut, as an exact planar region and as an extruded solid printed flat.
// Pipeline: graded quad grid -> extract_bow_ties -> strut region (exact 2D Booleans) -> solid.
#pragma once

#include "core/graded_grid.h"
#include "core/mesh_types.h"
#include "core/sheet_outline.h"
#include "core/sheet_region.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace auxmesh {

struct SheetOptions {
  double cell_mm = 10;                      // bow tie width across the stripes (two quads)
  double aspect = 0.5;                      // bow tie pitch along the stripes / cell (0.5: square quads)
  double angle_deg = 0;                     // stripes turned counter-clockwise from the y axis
  double cell_end_mm = 0;                   // with grade: cell size at the far end; 0: uniform
  Grading grade = Grading::none;            // along what the cell size changes
  double shared_attraction = 3.0 / 8.0;     // as in extract (MergeOptions)
  double opposite_attraction = 1.0 / 8.0;   // as in extract (MergeOptions)
  double strut_width_mm = 1.0;              // width of every strut in the plane
  double thickness_mm = 1.2;                // height of the sheet printed flat
  std::optional<double> border_mm;          // band along the outline; unset: strut width; 0: none
};

// One kind of change made to keep one clean piece (the same fields as LatticeRepair).
struct SheetRepair {
  std::string action;  // "removed_pieces", "filled_openings"
  std::size_t count = 0;
  std::string reason;
};

struct SheetResult {
  Mesh solid;                 // closed triangle mesh, z from 0 to thickness
  Region region;              // the printed region in the plane (one piece)
  std::vector<SheetCell> cells;            // faces of the bow tie pattern
  std::vector<CellPlacement> placement;    // per cell
  std::size_t quads = 0;                   // quads of the graded grid
  std::size_t bow_ties = 0;                // complete bow ties inside the border
  std::size_t internal_bow_ties = 0;       // complete internal bow ties inside the border
  std::size_t cut_cells = 0;               // cells the border cuts (any kind)
  std::size_t closed_cells = 0;            // complete cells the struts fill entirely
  std::size_t openings = 0;                // holes in the region that come from cells
  double min_cell_mm = 0, max_cell_mm = 0;  // cell size (see cell_size) over complete cells
  double neighbour_ratio = 1;              // largest size ratio of neighbouring grid cells
  double outline_area_mm2 = 0, material_area_mm2 = 0;
  double porosity = 0;                     // 1 - material / outline area
  double border_mm = 0;                    // border actually used
  std::vector<SheetRepair> repairs;        // what was removed or filled to keep one clean piece
  double seconds = 0;
};

// Builds the sheet for an outline (see make_outline / rectangle_outline).
// Throws InvalidInputError naming the option (--cell, --cell-end, --grade, --strut-width,
// --border, --thickness, attractions) when it cannot be honoured; TopologyError on an internal failure.
SheetResult make_sheet(const PolygonWithHoles& outline, const SheetOptions& options = {});

// The shape of one cell of the pattern as the tests and the report see it.
struct CellShape {
  std::size_t corners = 0;
  std::size_t reflex_corners = 0;  // interior angle above 180 degrees
  double area_mm2 = 0;
  double width_mm = 0;  // distance between the midpoints of its two walls (across the stripes)
  double pitch_mm = 0;  // the grid row height it spans, from its wall length
};

// Measures a re-entrant hexagon; width and pitch are 0 unless it has 6 corners, 2 of them reflex.
CellShape measure_cell(const SheetCell& cell, const SheetOptions& options);

// The size that grading controls: width (no grading, x), pitch / aspect (y), or the square root
// of width * pitch / aspect (radial).
double cell_size(const CellShape& shape, const SheetOptions& options);

}  // namespace auxmesh
