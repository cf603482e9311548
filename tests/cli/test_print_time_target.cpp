// Issue 13's target, as the paper printed (no supports, no infill) at 100 mm: a lattice prints in at
// most half its solid's time with at most a quarter of its filament (PrusaSlicer). Measured with the
// settings docs/printing.md arrives at: single-wall struts (`lattice --single-wall`: 0.8 mm wide, one
// 0.4 mm line thick), the goblet's own quads and the vase remeshed at 26 mm cells, both meshes sliced
// with `estimate --thin-struts`. Four slices at 100 mm: about a minute here.
#include "core/mesh/mesh_check.h"
#include "core/mesh/solid_check.h"
#include "io/read_mesh.h"
#include "tests/support/commands.h"
#include "tests/support/expectations.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace auxmesh {
namespace {

// `absent_repairs`: repairs the lattice report must not list (each would change what is printed).
void expect_time_and_filament_ratios_at_most(const std::string& model, const std::string& lattice_flags,
                                             double time_at_most, double filament_at_most,
                                             const std::vector<std::string>& absent_repairs) {
  if (!test::tool_installed("prusa-slicer")) GTEST_SKIP() << "prusa-slicer not installed";
  test::ScratchFolder folder;
  const auto lattice = folder.file("lattice.stl"), solid = folder.file("solid.obj");
  const auto lattice_report = folder.file("lattice.json"), estimate_report = folder.file("estimate.json");
  const auto built = test::run_auxmesh("lattice " + test::shell_quoted(test::model_file(model + ".obj")) +
                                       " --size 100 " + lattice_flags + " --single-wall -o " +
                                       test::shell_quoted(lattice) + " --report " + test::shell_quoted(lattice_report));
  ASSERT_EQ(built.exit_code, 0) << built.output;
  const auto report = nlohmann::json::parse(test::file_bytes(lattice_report));
  EXPECT_DOUBLE_EQ(report["strut_width_mm"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(report["strut_thickness_mm"].get<double>(), 0.4);
  for (const auto& repair : report["repairs"])
    for (const std::string& absent : absent_repairs)
      EXPECT_FALSE(repair["action"] == absent && repair["count"].get<int>() > 0) << model << ": " << repair;
  // The lattice the slicer gets is a solid: checked exactly here, then by PrusaSlicer and admesh.
  const SolidCheck check =
      check_solid(build_checked_mesh(read_polygon_soup(lattice), lattice.string(), {.require_quads = false}));
  test::expect_printable(check);
  test::expect_prusa_slicer_finds_a_manifold(lattice);
  test::expect_admesh_finds_nothing_to_repair(lattice, check.components);

  ASSERT_EQ(test::run_auxmesh("model " + model + " --size 100 -o " + test::shell_quoted(solid)).exit_code, 0);
  const auto estimated =
      test::run_auxmesh("estimate " + test::shell_quoted(lattice) + " --compare " + test::shell_quoted(solid) +
                        " --thin-struts --report " + test::shell_quoted(estimate_report));
  ASSERT_EQ(estimated.exit_code, 0) << estimated.output;
  const auto e = nlohmann::json::parse(test::file_bytes(estimate_report));
  ASSERT_TRUE(e.contains("slicer") && e["compare"].contains("slicer")) << e;  // both sliced, not guessed
  const double time_ratio =
      e["slicer"]["print_seconds"].get<double>() / e["compare"]["slicer"]["print_seconds"].get<double>();
  const double filament_ratio =
      e["slicer"]["filament_mm"].get<double>() / e["compare"]["slicer"]["filament_mm"].get<double>();
  EXPECT_DOUBLE_EQ(time_ratio, e["ratios"]["print_time"].get<double>());
  EXPECT_LE(time_ratio, time_at_most) << model << ": " << estimated.output;
  EXPECT_LE(filament_ratio, filament_at_most) << model << ": " << estimated.output;
}

TEST(CliPrintTime, goblet_lattice_prints_in_half_the_solids_time_with_a_quarter_of_its_filament) {
  expect_time_and_filament_ratios_at_most("goblet", "", 0.5, 0.25, {});
}

// The vase at 26 mm cells: 0.480 of the solid's time, 0.044 of its filament. Lattices of the vase
// that close three or more faces for collisions (filled_colliding_faces: curved plates) print in
// 0.49-0.58 instead, those that close none in 0.45-0.50 (docs/printing.md, 2.2 "The vase's cell";
// the annealed pairing's 28 mm lattice closes 12: 0.584), so the vase's lattice must close none.
TEST(CliPrintTime, vase_lattice_prints_in_half_the_solids_time_with_a_quarter_of_its_filament) {
  expect_time_and_filament_ratios_at_most("vase", "--cell 26", 0.5, 0.25, {"filled_colliding_faces"});
}

}  // namespace
}  // namespace auxmesh
