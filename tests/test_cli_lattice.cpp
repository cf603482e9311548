// `auxmesh lattice` and `auxmesh estimate` run as a user would, the solid checked by CGAL in
// the command and by PrusaSlicer and admesh (third-party tools) when installed.
#include "core/mesh_check.h"
#include "core/solid_check.h"
#include "io/read_mesh.h"
#include "mesh_test_helpers.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace auxmesh {
namespace {

using mesh_testing::file_bytes;
using mesh_testing::run_command;
using mesh_testing::ScratchFolder;

const std::string binary = AUXMESH_BINARY;
const std::filesystem::path models = AUXMESH_MODELS_DIR;

bool tool_available(const std::string& name) { return run_command("command -v " + name).exit_code == 0; }

// The third-party verdicts: PrusaSlicer's manifold flag with no repairs, admesh's disconnected
// facets and repairs.
void expect_third_party_tools_accept(const std::filesystem::path& stl) {
  if (tool_available("prusa-slicer")) {
    const auto info = run_command("prusa-slicer --info '" + stl.string() + "' 2>/dev/null");
    EXPECT_EQ(info.exit_code, 0) << info.output;
    EXPECT_NE(info.output.find("manifold = yes"), std::string::npos) << info.output;
    for (const char* repair : {"edges_fixed", "facets_removed", "facets_reversed", "backwards_edges"}) {
      if (info.output.find(repair) != std::string::npos) {
        EXPECT_NE(info.output.find(std::string(repair) + " = 0"), std::string::npos) << info.output;
      }
    }
  }
  if (tool_available("admesh")) {
    const auto report = run_command("admesh '" + stl.string() + "'");
    for (const char* line : {"Total disconnected facets        :     0", "Edges fixed           :     0",
                             "Facets removed        :     0", "Facets reversed       :     0",
                             "Backwards edges       :     0"})
      EXPECT_NE(report.output.find(line), std::string::npos) << line << "\n" << report.output;
  }
}

nlohmann::json lattice(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& flags,
                       const ScratchFolder& folder) {
  const auto report = folder.file(out.stem().string() + ".json");
  const auto result = run_command(binary + " lattice '" + in.string() + "' -o '" + out.string() + "' --report '" +
                                  report.string() + "'" + flags);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  if (result.exit_code != 0) return {};
  return nlohmann::json::parse(file_bytes(report));
}

void expect_printable_report(const nlohmann::json& j) {
  ASSERT_FALSE(j.is_null());
  for (const char* key : {"quads", "paired_quads", "internally_paired_quads", "bow_ties", "internal_bow_ties",
                          "gap_faces", "restarts", "seed", "seconds", "closed", "manifold", "self_intersecting",
                          "bounds_volume", "outward_oriented", "components", "triangles", "volume_mm3",
                          "strut_width_mm", "strut_thickness_mm", "repairs"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["manifold"], true);
  EXPECT_EQ(j["self_intersecting"], false);
  EXPECT_EQ(j["bounds_volume"], true);
  EXPECT_EQ(j["outward_oriented"], true);
  EXPECT_GT(j["volume_mm3"].get<double>(), 0);
}

// The written file itself, read back and checked exactly.
void expect_file_is_printable(const std::filesystem::path& file) {
  MeshCheckOptions any;
  any.require_quads = false;
  const SolidCheck check = check_solid(build_checked_mesh(read_polygon_soup(file), file.string(), any));
  EXPECT_TRUE(check.printable()) << file;
}

TEST(CliLattice, goblet_gives_one_printable_part) {
  ScratchFolder folder;
  const auto out = folder.file("goblet.stl");
  const nlohmann::json j = lattice(models / "goblet.obj", out, " --size 100 --strut-width 1 --strut-thickness 1.2", folder);
  expect_printable_report(j);
  EXPECT_EQ(j["components"], 1);
  EXPECT_EQ(j["paired_quads"], 896);
  EXPECT_EQ(j["strut_width_mm"], 1.0);
  EXPECT_EQ(j["strut_thickness_mm"], 1.2);
  expect_file_is_printable(out);
  expect_third_party_tools_accept(out);
}

TEST(CliLattice, open_models_close_their_border_struts) {
  ScratchFolder folder;
  for (const char* model : {"cylinder.obj", "grid.obj", "vase.obj"}) {
    const auto out = folder.file(std::string(model) + ".stl");
    const nlohmann::json j = lattice(models / model, out, " --size 80", folder);
    expect_printable_report(j);
    expect_file_is_printable(out);
    expect_third_party_tools_accept(out);
  }
}

TEST(CliLattice, thick_struts_on_a_fine_mesh_are_repaired_and_reported) {
  ScratchFolder folder;
  const auto out = folder.file("thick.stl");
  // 30 mm torus of 24 x 12 quads: a bow tie waist is ~1 mm; 2 mm struts cannot leave holes there.
  const nlohmann::json j = lattice(models / "torus.obj", out, " --size 30 --strut-width 2 --strut-thickness 1", folder);
  expect_printable_report(j);
  ASSERT_FALSE(j["repairs"].empty());
  EXPECT_FALSE(j["repairs"][0]["action"].get<std::string>().empty());
  expect_file_is_printable(out);
}

TEST(CliLattice, bow_tie_mesh_and_3mf_output) {
  ScratchFolder folder;
  const auto bow_ties = folder.file("torus_bowties.ply");
  ASSERT_EQ(run_command(binary + " extract '" + (models / "torus.obj").string() + "' -o '" + bow_ties.string() + "'").exit_code, 0);
  const auto out = folder.file("torus.3mf");
  const nlohmann::json j = lattice(bow_ties, out, " --size 60", folder);
  expect_printable_report(j);
  EXPECT_EQ(j["quads"], 0);  // taken as it is: no extraction
  EXPECT_EQ(file_bytes(out).substr(0, 2), "PK");
}

TEST(CliLattice, refusals_write_nothing) {
  ScratchFolder folder;
  const auto out = folder.file("x.stl");
  for (const std::string flags : {" --strut-width 0", " --strut-thickness -1", " --size 0", " --scale -2"}) {
    const auto result = run_command(binary + " lattice '" + (models / "grid.obj").string() + "' -o '" + out.string() + "'" + flags);
    EXPECT_NE(result.exit_code, 0) << flags << ": " << result.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << flags;
  }
}

TEST(CliEstimate, lattice_takes_less_filament_than_the_original) {
  if (!tool_available("prusa-slicer")) GTEST_SKIP() << "prusa-slicer not installed: geometric estimate only";
  ScratchFolder folder;
  const auto report = folder.file("e.json");
  const auto goblet = folder.file("goblet.obj"), goblet_lattice = folder.file("goblet_lattice.stl");
  ASSERT_EQ(run_command(binary + " model goblet --size 60 -o '" + goblet.string() + "'").exit_code, 0);
  lattice(goblet, goblet_lattice, "", folder);
  const auto result = run_command(binary + " estimate '" + goblet_lattice.string() + "' --compare '" + goblet.string() +
                                  "' --report '" + report.string() + "'");
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json j = nlohmann::json::parse(file_bytes(report));
  ASSERT_FALSE(j["slicer"].is_null()) << result.output;
  ASSERT_FALSE(j["compare"]["slicer"].is_null()) << result.output;
  EXPECT_LT(j["slicer"]["filament_mm"].get<double>(), j["compare"]["slicer"]["filament_mm"].get<double>());
  EXPECT_LT(j["volume_mm3"].get<double>(), j["compare"]["volume_mm3"].get<double>());
}

}  // namespace
}  // namespace auxmesh
