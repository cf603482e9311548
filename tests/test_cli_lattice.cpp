// `auxmesh lattice` and `auxmesh estimate` run as a user would, on every built-in model and every
// quad mesh of the shared data: the written file is read back and checked here with CGAL's exact
// predicates, then by PrusaSlicer and admesh (third-party tools) when they are installed.
#include "core/mesh_check.h"
#include "core/solid_check.h"
#include "io/read_mesh.h"
#include "mesh_test_helpers.h"
#include "tests/lattice_test_helpers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

namespace auxmesh {
namespace {

using mesh_testing::file_bytes;
using mesh_testing::run_command;
using mesh_testing::ScratchFolder;
using mesh_testing::tool_installed;

const std::string binary = AUXMESH_BINARY;
const std::filesystem::path models = AUXMESH_MODELS_DIR;

// The number after "key = " (prusa-slicer --info) or "key : " (admesh) in text, or -1.
double reported(const std::string& text, const std::string& key) {
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(key + R"(\s*[=:]\s*(-?[0-9.]+))"))) return -1;
  return std::stod(match[1]);
}

// The written solid, read back as a printer would get it and checked exactly, then by the
// slicer's and admesh's repairs (none may be needed). Returns the exact check.
SolidCheck expect_printable_file(const std::filesystem::path& file) {
  MeshCheckOptions any_polygons;
  any_polygons.require_quads = false;
  const SolidCheck check = check_solid(build_checked_mesh(read_polygon_soup(file), file.string(), any_polygons));
  test::expect_printable(check);
  if (file.extension() != ".stl") return check;
  if (tool_installed("prusa-slicer")) {
    const auto info = run_command("prusa-slicer --info '" + file.string() + "' 2>/dev/null");
    EXPECT_EQ(info.exit_code, 0) << info.output;
    EXPECT_NE(info.output.find("manifold = yes"), std::string::npos) << info.output;
    for (const char* repair : {"edges_fixed", "facets_removed", "facets_reversed", "backwards_edges"})
      EXPECT_LE(reported(info.output, repair), 0) << repair << " in\n" << info.output;  // absent (-1) or 0
  }
  if (tool_installed("admesh")) {
    const auto admesh = run_command("admesh '" + file.string() + "'");
    EXPECT_EQ(admesh.exit_code, 0) << admesh.output;
    EXPECT_EQ(reported(admesh.output, "Number of parts"), double(check.components)) << admesh.output;
    for (const char* label : {"Total disconnected facets", "Degenerate facets", "Edges fixed", "Facets removed",
                              "Facets reversed", "Backwards edges"})
      EXPECT_EQ(reported(admesh.output, label), 0) << label << "\n" << admesh.output;
  }
  return check;
}

// Runs the lattice command with a report; the parsed report, or null when the command failed.
nlohmann::json lattice(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& flags,
                       const ScratchFolder& folder) {
  const auto report = folder.file(out.filename().string() + ".json");
  const auto result = run_command(binary + " lattice '" + in.string() + "' -o '" + out.string() + "' --report '" +
                                  report.string() + "' " + flags);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  if (result.exit_code != 0) return {};
  return nlohmann::json::parse(file_bytes(report));
}

// The report says the solid is printable, and agrees with the exact check of the file read back.
void expect_report_agrees(const nlohmann::json& report, const SolidCheck& check) {
  ASSERT_FALSE(report.is_null());
  for (const char* key : {"quads", "paired_quads", "internally_paired_quads", "bow_ties", "internal_bow_ties",
                          "gap_faces", "restarts", "seed", "seconds", "closed", "manifold", "self_intersecting",
                          "bounds_volume", "outward_oriented", "components", "triangles", "volume_mm3",
                          "strut_width_mm", "strut_thickness_mm", "repairs", "autorefined", "locally_wrapped", "wrapped"})
    EXPECT_TRUE(report.contains(key)) << key;
  for (const char* key : {"closed", "manifold", "bounds_volume", "outward_oriented"}) EXPECT_EQ(report[key], true) << key;
  EXPECT_EQ(report["self_intersecting"], false);
  EXPECT_EQ(report["components"].get<std::size_t>(), check.components);
  EXPECT_NEAR(report["volume_mm3"].get<double>(), check.volume, 1e-3 * check.volume) << "float rounding only";
}

class CliLatticeOfEveryMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(CliLatticeOfEveryMesh, is_a_printable_solid) {
  std::filesystem::path input = GetParam();
  if (input.is_relative()) {
    input = mesh_testing::shared_data(GetParam());
    if (input.empty()) GTEST_SKIP() << "no shared test data folder " << AUXMESH_SHARED_DATA;
  }
  ScratchFolder folder;
  const auto stl = folder.file("lattice.stl");
  const nlohmann::json report = lattice(input, stl, "--size 100", folder);
  ASSERT_FALSE(report.is_null());
  expect_report_agrees(report, expect_printable_file(stl));
  // Local repairs and unions of what still collides suffice for all of them: the whole-lattice
  // wrap (slow, rounds every strut) stays the last resort.
  EXPECT_EQ(report["wrapped"], false) << report["repairs"].dump();
}

INSTANTIATE_TEST_SUITE_P(Models, CliLatticeOfEveryMesh,
                         ::testing::Values((models / "goblet.obj").string(), (models / "vase.obj").string(),
                                           (models / "cylinder.obj").string(), (models / "torus.obj").string(),
                                           (models / "grid.obj").string()));
INSTANTIATE_TEST_SUITE_P(SharedData, CliLatticeOfEveryMesh,
                         ::testing::Values("blub_quadrangulated.obj", "fandisk_quads.off", "quadknot.obj",
                                           "bamboo_pen.obj", "horse_quad.obj", "inspired_mesh_quads_Conjugate.off",
                                           "tiling_square.obj", "cube_fholes.obj"));

TEST(CliLattice, goblet_keeps_the_pairing_counts_sizes_and_one_part) {
  ScratchFolder folder;
  const auto out = folder.file("goblet.stl");
  const nlohmann::json report = lattice(models / "goblet.obj", out, "--size 200 --strut-width 1.2 --strut-thickness 1", folder);
  expect_report_agrees(report, expect_printable_file(out));
  EXPECT_EQ(report["quads"], 896);
  EXPECT_EQ(report["paired_quads"], 896);
  EXPECT_EQ(report["components"], 1);
  EXPECT_EQ(report["strut_width_mm"], 1.2);
  EXPECT_EQ(report["strut_thickness_mm"], 1.0);
  EXPECT_EQ(report["triangles"].get<std::size_t>() * 50 + 84, file_bytes(out).size());  // binary STL
}

TEST(CliLattice, thick_struts_on_a_fine_mesh_name_their_repair) {
  ScratchFolder folder;
  const auto out = folder.file("vase.stl");
  // At 60 mm the vase's bow tie waists are far narrower than 2 mm struts.
  const auto report_file = folder.file("vase.json");
  const auto result = run_command(binary + " lattice '" + (models / "vase.obj").string() + "' -o '" + out.string() +
                                  "' --size 60 --strut-width 2 --report '" + report_file.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json report = nlohmann::json::parse(file_bytes(report_file));
  expect_report_agrees(report, expect_printable_file(out));
  bool named = false;
  for (const auto& repair : report["repairs"]) named = named || repair["action"] == "filled_narrow_faces";
  EXPECT_TRUE(named) << report["repairs"].dump();
  EXPECT_NE(result.output.find("filled_narrow_faces"), std::string::npos) << result.output;
}

TEST(CliLattice, bow_tie_mesh_from_extract_is_taken_as_it_is) {
  ScratchFolder folder;
  const auto bow_ties = folder.file("goblet.ply"), out = folder.file("goblet.3mf");
  ASSERT_EQ(run_command(binary + " extract '" + (models / "goblet.obj").string() + "' -o '" + bow_ties.string() + "'").exit_code, 0);
  const nlohmann::json report = lattice(bow_ties, out, "--scale 2", folder);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["quads"], 0);  // no extraction ran: the hexagons are the struts' faces
  EXPECT_EQ(report["scale"], 2.0);
  EXPECT_EQ(report["struts"], 3 * 896);  // 896 hexagons on a closed mesh: 6 * 896 / 2 edges
  EXPECT_EQ(file_bytes(out).substr(0, 2), "PK");  // a zip package
  if (tool_installed("prusa-slicer")) {
    EXPECT_NE(run_command("prusa-slicer --info '" + out.string() + "'").output.find("manifold = yes"), std::string::npos);
  }
}

TEST(CliLattice, writes_ascii_stl_obj_off_and_ply) {
  ScratchFolder folder;
  for (const char* name : {"t.stl", "t.obj", "t.off", "t.ply"}) {
    const auto out = folder.file(name);
    const nlohmann::json report = lattice(models / "torus.obj", out, std::string("--size 80") + (name == std::string("t.stl") ? " --ascii" : ""), folder);
    ASSERT_FALSE(report.is_null()) << name;
    if (name == std::string("t.stl")) {
      EXPECT_EQ(file_bytes(out).rfind("solid", 0), 0u);
    }
    expect_report_agrees(report, expect_printable_file(out));
  }
}

// As in the paper's Table 1. At 100 mm with the default struts (the README's demo) the lattice
// slices to 0.96 of the solid goblet's time and 0.25 of its filament; smaller goblets take longer
// as lattices (1.2x at 60 mm: many short perimeters), so the size matters here.
TEST(CliEstimate, lattice_takes_less_time_and_filament_than_the_original) {
  if (!tool_installed("prusa-slicer")) GTEST_SKIP() << "prusa-slicer not installed: geometric estimate only";
  ScratchFolder folder;
  const auto report = folder.file("e.json");
  const auto goblet = folder.file("goblet.obj"), goblet_lattice = folder.file("goblet_lattice.stl");
  ASSERT_EQ(run_command(binary + " model goblet --size 100 -o '" + goblet.string() + "'").exit_code, 0);
  ASSERT_FALSE(lattice(goblet, goblet_lattice, "", folder).is_null());
  const auto result = run_command(binary + " estimate '" + goblet_lattice.string() + "' --compare '" + goblet.string() +
                                  "' --report '" + report.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json j = nlohmann::json::parse(file_bytes(report));
  ASSERT_FALSE(j["slicer"].is_null()) << result.output;
  ASSERT_FALSE(j["compare"]["slicer"].is_null()) << result.output;
  EXPECT_LT(j["slicer"]["filament_mm"].get<double>(), j["compare"]["slicer"]["filament_mm"].get<double>());
  EXPECT_LT(j["slicer"]["print_seconds"].get<double>(), j["compare"]["slicer"]["print_seconds"].get<double>());
  EXPECT_LT(j["volume_mm3"].get<double>(), j["compare"]["volume_mm3"].get<double>());
}

}  // namespace
}  // namespace auxmesh
