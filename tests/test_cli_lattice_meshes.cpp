// `auxmesh lattice` on every built-in model and every quad mesh of the shared data, as a user
// would run it: the written file is read back and checked here with CGAL, and with
// prusa-slicer --info and admesh when they are installed.
#include "core/mesh_check.h"
#include "core/solid_check.h"
#include "io/read_mesh.h"
#include "mesh_test_helpers.h"
#include "tests/lattice_test_helpers.h"

#include <nlohmann/json.hpp>

#include <regex>

namespace auxmesh {
namespace {

using mesh_testing::CommandResult;
using mesh_testing::file_bytes;
using mesh_testing::run_command;
using mesh_testing::ScratchFolder;

const std::filesystem::path models = AUXMESH_MODELS_DIR;

CommandResult lattice(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& flags) {
  return run_command(std::string(AUXMESH_BINARY) + " lattice '" + in.string() + "' -o '" + out.string() + "' " + flags);
}

bool installed(const char* program) {
  return run_command(std::string("command -v ") + program + " >/dev/null").exit_code == 0;
}

// The number after "key = " (prusa-slicer --info) or "key : " (admesh) in text, or -1.
double reported(const std::string& text, const std::string& key) {
  std::smatch match;
  if (!std::regex_search(text, match, std::regex(key + R"(\s*[=:]\s*(-?[0-9.]+))"))) return -1;
  return std::stod(match[1]);
}

// The written solid, read back and checked exactly, then by the slicer's and admesh's repairs.
void expect_printable_file(const std::filesystem::path& stl) {
  MeshCheckOptions any_polygons;
  any_polygons.require_quads = false;
  const Mesh solid = build_checked_mesh(read_polygon_soup(stl), stl.string(), any_polygons);
  test::expect_valid_solid(solid);
  if (installed("prusa-slicer")) {
    const std::string info = run_command("prusa-slicer --info '" + stl.string() + "'").output;
    EXPECT_NE(info.find("manifold = yes"), std::string::npos) << info;
    for (const char* repair : {"edges_fixed", "facets_removed", "facets_reversed", "backwards_edges"})
      EXPECT_LE(reported(info, repair), 0) << repair << " in\n" << info;  // absent (-1) or 0
  }
  if (installed("admesh")) {
    const std::string report = run_command("admesh '" + stl.string() + "'").output;
    EXPECT_EQ(reported(report, "Total disconnected facets"), 0) << report;
  }
}

nlohmann::json read_report(const std::filesystem::path& file) { return nlohmann::json::parse(file_bytes(file)); }

void expect_valid_report(const nlohmann::json& report) {
  for (const char* key : {"quads", "paired_quads", "internally_paired_quads", "bow_ties", "internal_bow_ties",
                          "gap_faces", "restarts", "seed", "seconds", "closed", "manifold", "self_intersecting",
                          "bounds_volume", "outward_oriented", "components", "triangles", "volume_mm3",
                          "strut_width_mm", "strut_thickness_mm", "repairs"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_EQ(report["closed"], true);
  EXPECT_EQ(report["manifold"], true);
  EXPECT_EQ(report["self_intersecting"], false);
  EXPECT_EQ(report["bounds_volume"], true);
  EXPECT_EQ(report["outward_oriented"], true);
  EXPECT_GT(report["volume_mm3"].get<double>(), 0);
}

class LatticeOfEveryMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(LatticeOfEveryMesh, is_a_printable_solid) {
  std::filesystem::path input = GetParam();
  if (input.is_relative()) {
    input = mesh_testing::shared_data(GetParam());
    if (input.empty()) GTEST_SKIP() << "no shared test data folder " << AUXMESH_SHARED_DATA;
  }
  ScratchFolder folder;
  const auto stl = folder.file("lattice.stl"), report = folder.file("lattice.json");
  const CommandResult result = lattice(input, stl, "--size 100 --report '" + report.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json json = read_report(report);
  expect_valid_report(json);
  expect_printable_file(stl);
}

INSTANTIATE_TEST_SUITE_P(Models, LatticeOfEveryMesh,
                         ::testing::Values((models / "goblet.obj").string(), (models / "vase.obj").string(),
                                           (models / "cylinder.obj").string(), (models / "torus.obj").string(),
                                           (models / "grid.obj").string()));
INSTANTIATE_TEST_SUITE_P(SharedData, LatticeOfEveryMesh,
                         ::testing::Values("blub_quadrangulated.obj", "fandisk_quads.off", "quadknot.obj",
                                           "bamboo_pen.obj", "horse_quad.obj", "inspired_mesh_quads_Conjugate.off",
                                           "tiling_square.obj", "cube_fholes.obj"));

TEST(CliLatticeMeshes, goblet_lattice_keeps_the_pairing_counts_and_sizes) {
  ScratchFolder folder;
  const auto out = folder.file("goblet.stl"), report = folder.file("goblet.json");
  const auto result = lattice(models / "goblet.obj", out,
                              "--size 200 --strut-width 1.2 --strut-thickness 0.8 --report '" + report.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json json = read_report(report);
  expect_valid_report(json);
  EXPECT_EQ(json["quads"], 896);
  EXPECT_EQ(json["paired_quads"], 896);
  EXPECT_EQ(json["components"], 1);
  EXPECT_EQ(json["strut_width_mm"], 1.2);
  EXPECT_EQ(json["strut_thickness_mm"], 0.8);
  EXPECT_EQ(json["triangles"].get<std::size_t>() * 50 + 84, file_bytes(out).size());  // binary STL
}

TEST(CliLatticeMeshes, thick_struts_on_a_fine_mesh_name_their_repair) {
  ScratchFolder folder;
  const auto out = folder.file("vase.stl"), report = folder.file("vase.json");
  // At 60 mm the vase's bow tie waists are far narrower than 2 mm struts.
  const auto result = lattice(models / "vase.obj", out, "--size 60 --strut-width 2 --report '" + report.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json json = read_report(report);
  expect_valid_report(json);
  bool named = false;
  for (const auto& repair : json["repairs"]) named = named || repair["action"] == "filled_narrow_faces";
  EXPECT_TRUE(named) << json["repairs"].dump();
  EXPECT_NE(result.output.find("filled_narrow_faces"), std::string::npos) << result.output;
  expect_printable_file(out);
}

TEST(CliLatticeMeshes, bow_tie_mesh_from_extract_is_taken_as_it_is) {
  ScratchFolder folder;
  const auto bow_ties = folder.file("goblet.ply"), out = folder.file("goblet.stl"), report = folder.file("r.json");
  ASSERT_EQ(run_command(std::string(AUXMESH_BINARY) + " extract '" + (models / "goblet.obj").string() + "' -o '" +
                        bow_ties.string() + "'")
                .exit_code,
            0);
  const auto result = lattice(bow_ties, out, "--scale 2 --report '" + report.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json json = read_report(report);
  expect_valid_report(json);
  EXPECT_EQ(json["quads"], 0);  // no extraction ran: the hexagons are the struts' faces
  EXPECT_EQ(json["scale"], 2.0);
  EXPECT_EQ(json["struts"], 3 * 896);  // 896 hexagons on a closed mesh: 6 * 896 / 2 edges
}

TEST(CliLatticeMeshes, writes_3mf_ascii_stl_obj_off_and_ply) {
  ScratchFolder folder;
  for (const char* name : {"t.3mf", "t.stl", "t.obj", "t.off", "t.ply"}) {
    const auto out = folder.file(name);
    const auto result = lattice(models / "torus.obj", out, std::string("--size 80") + (name == std::string("t.stl") ? " --ascii" : ""));
    ASSERT_EQ(result.exit_code, 0) << name << "\n" << result.output;
    const std::string bytes = file_bytes(out);
    ASSERT_FALSE(bytes.empty()) << name;
    if (name == std::string("t.3mf")) {
      EXPECT_EQ(bytes.rfind("PK", 0), 0u);  // a zip package
      if (installed("prusa-slicer")) {
        EXPECT_NE(run_command("prusa-slicer --info '" + out.string() + "'").output.find("manifold = yes"),
                  std::string::npos);
      }
    } else if (name == std::string("t.stl")) {
      EXPECT_EQ(bytes.rfind("solid", 0), 0u);
      expect_printable_file(out);
    } else {
      MeshCheckOptions any_polygons;
      any_polygons.require_quads = false;
      test::expect_valid_solid(build_checked_mesh(read_polygon_soup(out), out.string(), any_polygons));
    }
  }
}

TEST(CliLatticeMeshes, refuses_bad_options_and_writes_nothing) {
  ScratchFolder folder;
  const auto out = folder.file("x.stl");
  const auto goblet = models / "goblet.obj";
  EXPECT_NE(lattice(goblet, folder.file("x.xyz"), "").exit_code, 0);
  EXPECT_NE(lattice(goblet, out, "--size 100 --scale 2").exit_code, 0);
  EXPECT_NE(lattice(goblet, out, "--strut-width -1").exit_code, 0);
  EXPECT_NE(lattice(goblet, out, "--narrow-faces sometimes").exit_code, 0);
  const auto missing = lattice(folder.file("missing.obj"), out, "");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("missing.obj"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace auxmesh
