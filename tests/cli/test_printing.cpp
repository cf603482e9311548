// Printing as a user would: struts a printer cannot make refused before building, --nozzle's whole
// extrusion lines, --orient, and `estimate` with supports (FDM) and on a resin printer (SLA), with
// the one-line message when the model does not fit. Small models only: every slice costs seconds.
#include "tests/support/commands.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace auxmesh {
namespace {

using test::file_bytes;
using test::run_auxmesh;
using test::ScratchFolder;
using test::shell_quoted;

TEST(CliPrinting, lattice_refuses_struts_the_printer_cannot_make_before_building) {
  ScratchFolder folder;
  const auto out = folder.file("l.stl");
  const std::string goblet = shell_quoted(test::model_file("goblet.obj"));
  for (const auto& [flags, message] : {
           std::pair{"--printer fdm --strut-width 0.5",
                     "--strut-width 0.5 mm is thinner than the printer can make: "
                     "at least 0.8 mm (two 0.4 mm extrusion lines)"},
           std::pair{"--nozzle 0.6 --strut-thickness 0.8", "--strut-thickness 0.8 mm -> 1.2 mm"},
           std::pair{"--printer sla --strut-thickness 0.3", "at least 0.4 mm (the resin printer's 0.4 mm minimum wall"},
           std::pair{"--printer sla --nozzle 0.4", "--nozzle is for --printer fdm, not sla"},
           std::pair{"--printer sla --pixel 0", "--pixel must be a positive number of mm"},
           std::pair{"--nozzle -1", "--nozzle must be a positive number of mm"},
           std::pair{"--single-wall --printer sla", "--single-wall is for --printer fdm, not sla"},
           std::pair{"--single-wall --strut-thickness 0.8", "--strut-thickness excludes --single-wall"},
           std::pair{"--single-wall --strut-width 0.5", "--strut-width 0.5 mm -> 0.8 mm"},
       }) {
    std::filesystem::remove(out);
    const auto run = run_auxmesh("lattice " + goblet + " --size 60 -o " + shell_quoted(out) + " " + flags);
    EXPECT_NE(run.output.find(message), std::string::npos) << flags << "\n" << run.output;
    if (std::string(message).find(" -> ") == std::string::npos) {  // refused: nothing written
      EXPECT_NE(run.exit_code, 0) << flags;
      EXPECT_FALSE(std::filesystem::exists(out)) << flags;
    }
  }
}

TEST(CliPrinting, nozzle_makes_whole_lines_and_orient_auto_reports_the_least_overhang) {
  ScratchFolder folder;
  const auto out = folder.file("l.stl"), report = folder.file("l.json");
  const auto run =
      run_auxmesh("lattice " + shell_quoted(test::model_file("goblet.obj")) + " --size 60 -o " + shell_quoted(out) +
                  " --nozzle 0.5 --strut-width 1.4 --orient auto --report " + shell_quoted(report));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json j = nlohmann::json::parse(file_bytes(report));
  EXPECT_DOUBLE_EQ(j["strut_width_mm"].get<double>(), 1.5);      // three 0.5 mm lines
  EXPECT_DOUBLE_EQ(j["strut_thickness_mm"].get<double>(), 1.0);  // two, as none was asked for
  const auto& o = j["orientation"];
  ASSERT_EQ(o["candidates"].size(), 6u);
  for (const auto& c : o["candidates"])
    EXPECT_GE(c["overhang_area_mm2"].get<double>(), o["overhang_area_mm2"].get<double>()) << c;
  EXPECT_TRUE(o["auto"].get<bool>());
  EXPECT_GT(o["overhang_area_mm2"].get<double>(), 0);  // a goblet needs some support any way up
  EXPECT_TRUE(j["closed"].get<bool>() && !j["self_intersecting"].get<bool>());
}

TEST(CliPrinting, thin_strut_settings_and_slicer_settings_reach_the_report) {
  ScratchFolder folder;
  const auto torus = folder.file("torus.obj"), report = folder.file("e.json");
  ASSERT_EQ(run_auxmesh("model torus --size 30 -o " + shell_quoted(torus)).exit_code, 0);
  const auto run = run_auxmesh("estimate " + shell_quoted(torus) +
                               " --no-slicer --thin-struts --machine mk3s --slicer-set retract_length=0.5 --report " +
                               shell_quoted(report));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(file_bytes(report));
  EXPECT_EQ(j["machine"], "mk3s");
  const auto settings = j["slicer_settings"].get<std::vector<std::string>>();
  ASSERT_GE(settings.size(), 2u);
  EXPECT_EQ(settings.front(), "small_perimeter_speed = 100%");
  // The machine's limits after the thin-strut profile, the user's setting after both: it wins.
  const auto mk3s_axes = std::find(settings.begin(), settings.end(), "machine_max_acceleration_x = 1000");
  const auto flavour = std::find(settings.begin(), settings.end(), "gcode_flavor = marlin2");
  const auto thin = std::find(settings.begin(), settings.end(), "retract_before_travel = 10");
  EXPECT_TRUE(thin < flavour && flavour < mk3s_axes && mk3s_axes < settings.end() - 1);
  EXPECT_EQ(settings.back(), "retract_length = 0.5");
  const auto bad = run_auxmesh("estimate " + shell_quoted(torus) + " --no-slicer --slicer-set retract_length");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--slicer-set retract_length: expected KEY=VALUE"), std::string::npos) << bad.output;
}

// A --slicer-set key that --thin-struts (or auxmesh itself) also sets replaces it: PrusaSlicer
// refuses a config with a key twice, and this slice fell back to the geometric estimate.
TEST(CliPrinting, slicer_set_replaces_a_thin_strut_setting) {
  if (!test::tool_installed("prusa-slicer")) GTEST_SKIP() << "prusa-slicer not installed";
  ScratchFolder folder;
  const auto torus = folder.file("torus.obj"), report = folder.file("e.json");
  ASSERT_EQ(run_auxmesh("model torus --size 30 -o " + shell_quoted(torus)).exit_code, 0);
  const auto run = run_auxmesh("estimate " + shell_quoted(torus) +
                               " --thin-struts --slicer-set retract_before_travel=2 --slicer-set layer_height=0.3"
                               " --report " +
                               shell_quoted(report));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto j = nlohmann::json::parse(file_bytes(report));
  ASSERT_TRUE(j.contains("slicer")) << j;
  EXPECT_FALSE(j.contains("slicer_note")) << j["slicer_note"];
  // The torus is 8.18 mm high: a 0.2 mm first layer, then the user's 0.3 mm layers: 1 + 27 (at
  // estimate's own 0.2 mm it would be 41).
  EXPECT_EQ(j["slicer"]["gcode"]["layers"].get<int>(), 28);
  EXPECT_NE(run.output.find(", 0.3 mm layers,"), std::string::npos) << "the summary names the layers sliced\n"
                                                                    << run.output;
}

// A remeshed lattice that closes faces for collisions says so with its count and suggests another
// cell (closed faces are plates: docs/printing.md, 2.2 "The vase's cell"); one that closes none is quiet.
// The vase at 100 mm closes some at 28 mm cells and none at 26 mm.
TEST(CliPrinting, lattice_hints_another_cell_when_it_closes_faces_for_collisions) {
  ScratchFolder folder;
  const auto lattice = folder.file("vase.stl"), report = folder.file("vase.json");
  auto build = [&](const std::string& cell) {
    const auto run =
        run_auxmesh("lattice " + shell_quoted(test::model_file("vase.obj")) + " --size 100 --cell " + cell +
                    " --single-wall -o " + shell_quoted(lattice) + " --report " + shell_quoted(report));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    std::size_t closed = 0;
    const auto j = nlohmann::json::parse(file_bytes(report));
    for (const auto& repair : j["repairs"])
      if (repair["action"] == "filled_colliding_faces") closed = repair["count"].get<std::size_t>();
    return std::make_pair(closed, run.output);
  };
  const auto [closed_at_28, output_at_28] = build("28");
  ASSERT_GT(closed_at_28, 0u) << output_at_28;
  EXPECT_NE(output_at_28.find("hint: " + std::to_string(closed_at_28) +
                              " faces were closed for collisions (plates, slower to print): a --cell near 28 may "
                              "close none"),
            std::string::npos)
      << output_at_28;
  const auto [closed_at_26, output_at_26] = build("26");
  EXPECT_EQ(closed_at_26, 0u);
  EXPECT_EQ(output_at_26.find("closed for collisions"), std::string::npos) << output_at_26;
}

// The printers' machine limits reach PrusaSlicer and the planner: lower accelerations, a longer
// print, and the planner that times the moves with the same limits stays close to PrusaSlicer.
TEST(CliPrinting, machine_limits_slow_the_print_as_they_say) {
  if (!test::tool_installed("prusa-slicer")) GTEST_SKIP() << "prusa-slicer not installed";
  ScratchFolder folder;
  const auto torus = folder.file("torus.obj"), report = folder.file("e.json");
  ASSERT_EQ(run_auxmesh("model torus --size 30 -o " + shell_quoted(torus)).exit_code, 0);
  auto seconds = [&](const std::string& machine) {
    const auto run =
        run_auxmesh("estimate " + shell_quoted(torus) + " --machine " + machine + " --report " + shell_quoted(report));
    EXPECT_EQ(run.exit_code, 0) << run.output;
    const auto slicer = nlohmann::json::parse(file_bytes(report))["slicer"];
    const double prusa = slicer["print_seconds"].get<double>(),
                 planned = slicer["gcode"]["planned_seconds"].get<double>();
    EXPECT_NEAR(planned, prusa, 0.1 * prusa) << machine;
    return prusa;
  };
  const double mk3s = seconds("mk3s"), standard = seconds("default"), vcore3 = seconds("vcore3");
  EXPECT_GT(mk3s, standard);    // 1000 mm/s^2 axes against 1500 mm/s^2
  EXPECT_LT(vcore3, standard);  // 4000 mm/s^2 travel and axes, 9000 mm/s^2 extruding
  const auto sla = run_auxmesh("estimate " + shell_quoted(torus) + " --printer sla --machine mk3s");
  EXPECT_NE(sla.exit_code, 0);
  EXPECT_NE(sla.output.find("--machine is for --printer fdm, not sla"), std::string::npos) << sla.output;
}

// A 30 mm torus lying flat: its lower half overhangs, so supports add time and filament.
TEST(CliPrinting, estimate_with_fdm_supports_and_on_a_resin_printer) {
  if (!test::tool_installed("prusa-slicer") || !test::tool_installed("unzip"))
    GTEST_SKIP() << "prusa-slicer or unzip not installed";
  ScratchFolder folder;
  const auto torus = folder.file("torus.obj"), report = folder.file("e.json");
  ASSERT_EQ(run_auxmesh("model torus --size 30 -o " + shell_quoted(torus)).exit_code, 0);
  auto estimate = [&](const std::string& flags) {
    const auto run = run_auxmesh("estimate " + shell_quoted(torus) + " --report " + shell_quoted(report) + " " + flags);
    EXPECT_EQ(run.exit_code, 0) << run.output;
    return run.exit_code == 0 ? nlohmann::json::parse(file_bytes(report)) : nlohmann::json();
  };
  const nlohmann::json fdm = estimate("--supports");
  ASSERT_TRUE(fdm.contains("slicer_supported")) << fdm;
  EXPECT_GT(fdm["slicer_supported"]["filament_mm"].get<double>(), fdm["slicer"]["filament_mm"].get<double>());
  EXPECT_GT(fdm["slicer_supported"]["print_seconds"].get<double>(), fdm["slicer"]["print_seconds"].get<double>());
  EXPECT_GT(fdm["slicer"]["gcode"]["layers"].get<int>(), 0);

  const nlohmann::json sla = estimate("--printer sla --supports --resin-layer-height 0.1");
  ASSERT_TRUE(sla.contains("slicer_supported")) << sla;
  EXPECT_EQ(sla["printer"], "sla");
  // Without supports the resin is the solid's volume (ml = 1000 mm^3); supports and pad add to it.
  EXPECT_NEAR(sla["slicer"]["resin_ml"].get<double>(), sla["volume_mm3"].get<double>() / 1000,
              0.03 * sla["volume_mm3"].get<double>() / 1000);
  EXPECT_GT(sla["slicer_supported"]["resin_ml"].get<double>(), sla["slicer"]["resin_ml"].get<double>());
  EXPECT_GT(sla["slicer_supported"]["print_seconds"].get<double>(), sla["slicer"]["print_seconds"].get<double>());

  std::filesystem::remove(report);
  const auto too_big = run_auxmesh("estimate " + shell_quoted(torus) + " --printer sla --display-width 20 --report " +
                                   shell_quoted(report));
  EXPECT_NE(too_big.exit_code, 0);
  EXPECT_NE(too_big.output.find("does not fit the resin printer's 20 x 68 mm display"), std::string::npos)
      << too_big.output;
  EXPECT_EQ(std::count(too_big.output.begin(), too_big.output.end(), '\n'), 1) << too_big.output;
  EXPECT_FALSE(std::filesystem::exists(report));
}

}  // namespace
}  // namespace auxmesh
