// `auxmesh lattice` and `auxmesh estimate` run as a user would, on every built-in model and every
// quad mesh of the shared data: the written file is read back and checked here with CGAL's exact
// predicates, then by PrusaSlicer and admesh (third-party tools) when they are installed.
#include "core/mesh/mesh_check.h"
#include "core/mesh/solid_check.h"
#include "io/read_mesh.h"
#include "tests/support/commands.h"
#include "tests/support/expectations.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <tuple>
#include <utility>

namespace auxmesh {
namespace {

using test::file_bytes;
using test::model_file;
using test::run_auxmesh;
using test::ScratchFolder;
using test::shell_quoted;

// The written solid, read back as a printer would get it and checked exactly, then by the
// slicer's and admesh's repairs (none may be needed). Returns the exact check.
SolidCheck expect_printable_file(const std::filesystem::path& file) {
  const SolidCheck check =
      check_solid(build_checked_mesh(read_polygon_soup(file), file.string(), {.require_quads = false}));
  test::expect_printable(check);
  if (file.extension() != ".stl") return check;
  test::expect_prusa_slicer_finds_a_manifold(file);
  test::expect_admesh_finds_nothing_to_repair(file, check.components);
  return check;
}

// Runs the lattice command with a report; the parsed report, or null when the command failed.
nlohmann::json lattice(const std::filesystem::path& in, const std::filesystem::path& out, const std::string& flags,
                       const ScratchFolder& folder) {
  const auto report = folder.file(out.filename().string() + ".json");
  const auto result = run_auxmesh("lattice " + shell_quoted(in) + " -o " + shell_quoted(out) + " --report " +
                                  shell_quoted(report) + " " + flags);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  if (result.exit_code != 0) return {};
  return nlohmann::json::parse(file_bytes(report));
}

// The report says the solid is printable, and agrees with the exact check of the file read back.
void expect_report_agrees(const nlohmann::json& report, const SolidCheck& check) {
  ASSERT_FALSE(report.is_null());
  for (const char* key : {"quads",
                          "paired_quads",
                          "internally_paired_quads",
                          "bow_ties",
                          "internal_bow_ties",
                          "gap_faces",
                          "restarts",
                          "seed",
                          "starts",
                          "seconds",
                          "closed",
                          "manifold",
                          "self_intersecting",
                          "bounds_volume",
                          "outward_oriented",
                          "components",
                          "triangles",
                          "volume_mm3",
                          "strut_width_mm",
                          "strut_thickness_mm",
                          "repairs",
                          "autorefined",
                          "locally_wrapped",
                          "wrapped"})
    EXPECT_TRUE(report.contains(key)) << key;
  for (const char* key : {"closed", "manifold", "bounds_volume", "outward_oriented"})
    EXPECT_EQ(report[key], true) << key;
  EXPECT_EQ(report["self_intersecting"], false);
  EXPECT_EQ(report["components"].get<std::size_t>(), check.components);
  EXPECT_NEAR(report["volume_mm3"].get<double>(), check.volume, 1e-3 * check.volume) << "float rounding only";
}

// Checks the lattice of `input` at `flags` (a size) by the file it writes; unless `may_wrap`,
// without the whole-lattice wrap.
void expect_printable_lattice(const std::filesystem::path& input, const std::string& flags, bool may_wrap = false) {
  ScratchFolder folder;
  const auto stl = folder.file("lattice.stl");
  const nlohmann::json report = lattice(input, stl, flags, folder);
  ASSERT_FALSE(report.is_null());
  expect_report_agrees(report, expect_printable_file(stl));
  // Local repairs and unions of what still collides suffice for the quad meshes: the whole-lattice
  // wrap (slow, rounds every strut) stays the last resort. The quad-dominant control meshes
  // (penguin at 60 and 200 mm) still need it.
  if (!may_wrap) {
    EXPECT_EQ(report["wrapped"], false) << report["repairs"].dump();
  }
}

class CliLatticeOfEveryModel : public ::testing::TestWithParam<std::string> {};

TEST_P(CliLatticeOfEveryModel, is_a_printable_solid) { expect_printable_lattice(GetParam(), "--size 100"); }

INSTANTIATE_TEST_SUITE_P(Models, CliLatticeOfEveryModel,
                         ::testing::Values(model_file("goblet.obj").string(), model_file("vase.obj").string(),
                                           model_file("cylinder.obj").string(), model_file("torus.obj").string(),
                                           model_file("grid.obj").string()));

// Every quad and quad-dominant mesh of the shared data's manifest at 60, 100 and 200 mm (only at
// 100 mm under the sanitizers, ten times slower).
std::vector<int> sizes_mm() {
  return test::built_with_address_sanitizer() ? std::vector{100} : std::vector{60, 100, 200};
}

class CliLatticeOfSharedMesh : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(CliLatticeOfSharedMesh, is_a_printable_solid) {
  AUXMESH_SHARED_FILE_OR_SKIP(input, std::get<0>(GetParam()));
  const std::vector<std::string> quad_meshes = test::shared_meshes({"quad"});
  const bool quad = std::count(quad_meshes.begin(), quad_meshes.end(), std::get<0>(GetParam())) > 0;
  expect_printable_lattice(input, "--size " + std::to_string(std::get<1>(GetParam())), !quad);
}

// The quad-dominant meshes are remeshed first, and the remeshed spot needs the whole-lattice
// wrap at 100 mm (90 s here, far more under the sanitizers): under the sanitizers the quad
// meshes only.
std::vector<std::string> lattice_meshes() {
  return test::built_with_address_sanitizer() ? test::shared_meshes({"quad"})
                                              : test::shared_meshes({"quad", "quad_dominant"});
}

INSTANTIATE_TEST_SUITE_P(SharedData, CliLatticeOfSharedMesh,
                         ::testing::Combine(::testing::ValuesIn(lattice_meshes()), ::testing::ValuesIn(sizes_mm())));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CliLatticeOfSharedMesh);  // without the shared data

// Broken meshes are refused: one line naming the file, exit code 1, nothing written.
TEST(CliLattice, refuses_every_broken_mesh_of_the_manifest) {
  AUXMESH_SHARED_FILE_OR_SKIP(folder_path, "manifest.tsv");
  ScratchFolder folder;
  const auto out = folder.file("lattice.stl");
  for (const std::string& name : test::shared_meshes({"broken"})) {
    const auto input = test::shared_data(name);
    const auto result = run_auxmesh("lattice " + shell_quoted(input) + " -o " + shell_quoted(out));
    EXPECT_EQ(result.exit_code, 1) << name << ": " << result.output;
    EXPECT_EQ(result.output.rfind("auxmesh: " + input.string() + ": ", 0), 0u) << result.output;
    EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << name;
  }
}

// Triangle meshes are remeshed to quads at the default cell (16 strut widths) and give a
// printable lattice at 100 mm; the filled fraction is printed (docs/performance.md has the figures).
class CliLatticeOfTriangleMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(CliLatticeOfTriangleMesh, is_remeshed_and_printable) {
  AUXMESH_SHARED_FILE_OR_SKIP(input, GetParam());
  ScratchFolder folder;
  const auto stl = folder.file("lattice.stl");
  const nlohmann::json report = lattice(input, stl, "--size 100", folder);
  ASSERT_FALSE(report.is_null());
  expect_report_agrees(report, expect_printable_file(stl));
  ASSERT_TRUE(report.contains("remesh")) << report.dump();
  EXPECT_DOUBLE_EQ(report["remesh"]["cell_mm"].get<double>(), 16 * 0.8);
  EXPECT_EQ(report["remesh"]["euler_characteristic"][0], report["remesh"]["euler_characteristic"][1]);
  std::size_t filled = 0;
  for (const auto& repair : report["repairs"])
    if (repair["action"].get<std::string>().rfind("filled_", 0) == 0) filled += repair["count"].get<std::size_t>();
  const std::size_t faces = report["bow_ties"].get<std::size_t>() + report["internal_bow_ties"].get<std::size_t>() +
                            report["gap_faces"].get<std::size_t>();
  std::cout << GetParam() << ": " << filled << " of " << faces << " faces filled at 100 mm\n";
}

// Under the sanitizers (ten times slower) only the smallest file.
std::vector<std::string> triangle_meshes() {
  std::vector<std::string> names = test::shared_meshes({"triangle"});
  if (test::built_with_address_sanitizer() && names.size() > 1) {
    const auto size = [](const std::string& name) { return std::filesystem::file_size(test::shared_data(name)); };
    names = {*std::min_element(names.begin(), names.end(),
                               [&](const std::string& a, const std::string& b) { return size(a) < size(b); })};
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(SharedData, CliLatticeOfTriangleMesh, ::testing::ValuesIn(triangle_meshes()));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CliLatticeOfTriangleMesh);

TEST(CliLattice, goblet_keeps_the_pairing_counts_sizes_and_one_part) {
  ScratchFolder folder;
  const auto out = folder.file("goblet.stl");
  const nlohmann::json report =
      lattice(model_file("goblet.obj"), out, "--size 200 --strut-width 1.2 --strut-thickness 1", folder);
  expect_report_agrees(report, expect_printable_file(out));
  EXPECT_EQ(report["quads"], 896);
  EXPECT_EQ(report["paired_quads"], 896);
  EXPECT_EQ(report["components"], 1);
  EXPECT_EQ(report["strut_width_mm"], 1.2);
  EXPECT_EQ(report["strut_thickness_mm"], 1.0);
  EXPECT_EQ(report["triangles"].get<std::size_t>() * 50 + 84, file_bytes(out).size());  // binary STL
  // The bow tie mesh's geometry counts are extract's for the same mesh (the goblet's rim has flat corners).
  const auto extracted = folder.file("goblet.json");
  ASSERT_EQ(run_auxmesh(test::extract_arguments(model_file("goblet.obj"), folder.file("goblet.ply"),
                                                " --report " + shell_quoted(extracted)))
                .exit_code,
            0);
  const nlohmann::json extract_report = nlohmann::json::parse(file_bytes(extracted));
  EXPECT_GT(extract_report["flat_corners"].get<std::size_t>(), 0);
  for (const char* key : {"adjusted_corners", "folded_vertices", "overlapping_faces", "closed_corners", "flat_corners"})
    EXPECT_EQ(report[key], extract_report[key]) << key;
  // The predicted elasticity of its bow ties (PLA by default), all of them re-entrant.
  const auto& m = report["mechanics"];
  EXPECT_EQ(m["bow_ties"], 448);
  EXPECT_EQ(m["material"], "PLA");
  EXPECT_LE(m["nu_xy"]["p10"].get<double>(), m["nu_xy"]["median"].get<double>());
  EXPECT_LT(m["nu_xy"]["p90"].get<double>(), 0);
  EXPECT_GT(m["E_x_mpa"]["p10"].get<double>(), 0);
}

TEST(CliLattice, thick_struts_on_a_fine_mesh_name_their_repair) {
  ScratchFolder folder;
  const auto out = folder.file("vase.stl");
  // At 60 mm the vase's bow tie waists are far narrower than 2 mm struts (no corner can open them:
  // --keep-corners spares the search, minutes under the sanitizers).
  const auto report_file = folder.file("vase.json");
  const auto result = run_auxmesh("lattice " + shell_quoted(model_file("vase.obj")) + " -o " + shell_quoted(out) +
                                  " --size 60 --strut-width 2 --keep-corners --report " + shell_quoted(report_file));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json report = nlohmann::json::parse(file_bytes(report_file));
  expect_report_agrees(report, expect_printable_file(out));
  bool named = false;
  for (const auto& repair : report["repairs"]) named = named || repair["action"] == "filled_narrow_faces";
  EXPECT_TRUE(named) << report["repairs"].dump();
  EXPECT_NE(result.output.find("filled_narrow_faces"), std::string::npos) << result.output;
}

// The count of `action` in a lattice report's repairs (0 when it is not there).
std::size_t repair_count(const nlohmann::json& report, const std::string& action) {
  for (const auto& repair : report["repairs"])
    if (repair["action"] == action) return repair["count"].get<std::size_t>();
  return 0;
}

// The goblet at 100 mm with 1.2 x 1.6 mm struts: 32 faces' hole walls or bands collide at the full
// inset (their holes are closed with --close-colliding-faces). Inset deeper, 16 of them (one ring
// of the goblet's 16-fold symmetry) no longer collide and stay open, with a hole at least a strut
// wide; only the others are closed, and both solids are valid.
TEST(CliLattice, colliding_faces_open_with_deeper_holes) {
  ScratchFolder folder;
  const std::string sizes = "--size 100 --strut-width 1.2 --strut-thickness 1.6";
  const auto closed_stl = folder.file("closed.stl"), deeper_stl = folder.file("deeper.stl");
  const nlohmann::json closed =
      lattice(model_file("goblet.obj"), closed_stl, sizes + " --close-colliding-faces", folder);
  const nlohmann::json deeper = lattice(model_file("goblet.obj"), deeper_stl, sizes, folder);
  ASSERT_FALSE(closed.is_null());
  ASSERT_FALSE(deeper.is_null());
  expect_report_agrees(closed, expect_printable_file(closed_stl));
  expect_report_agrees(deeper, expect_printable_file(deeper_stl));
  const std::size_t closed_before = repair_count(closed, "filled_colliding_faces");
  EXPECT_EQ(repair_count(closed, "deepened_holes"), 0u);
  EXPECT_GT(closed_before, 0u);
  const std::size_t deepened = repair_count(deeper, "deepened_holes");
  EXPECT_GT(deepened, 0u) << deeper["repairs"].dump();
  // The deepened faces are among those closed before: every other face is built as it was.
  EXPECT_EQ(repair_count(deeper, "filled_colliding_faces") + deepened, closed_before) << deeper["repairs"].dump();
  EXPECT_EQ(repair_count(deeper, "filled_narrow_faces"), repair_count(closed, "filled_narrow_faces"));
  // Fewer plates: less material, the deeper holes' wider struts included.
  EXPECT_LT(deeper["volume_mm3"].get<double>(), closed["volume_mm3"].get<double>());
  EXPECT_FALSE(deeper["locally_wrapped"].get<bool>() || deeper["wrapped"].get<bool>());
}

// The goblet at 100 mm with the default struts: faces of its cup whose hole walls, standing on the
// vertex normals, collide (closed even with deeper holes). With --straighten-walls their walls
// stand on the face normal first, and fewer faces are closed for collisions; both solids valid.
TEST(CliLattice, straightened_walls_open_faces_closed_for_collisions) {
  ScratchFolder folder;
  const auto leaning_stl = folder.file("leaning.stl"), straight_stl = folder.file("straight.stl");
  const nlohmann::json leaning = lattice(model_file("goblet.obj"), leaning_stl, "--size 100", folder);
  const nlohmann::json straight =
      lattice(model_file("goblet.obj"), straight_stl, "--size 100 --straighten-walls", folder);
  ASSERT_FALSE(leaning.is_null());
  ASSERT_FALSE(straight.is_null());
  expect_report_agrees(leaning, expect_printable_file(leaning_stl));
  expect_report_agrees(straight, expect_printable_file(straight_stl));
  EXPECT_EQ(repair_count(leaning, "straightened_walls"), 0u);
  EXPECT_GT(repair_count(leaning, "filled_colliding_faces"), 0u);
  EXPECT_GT(repair_count(straight, "straightened_walls"), 0u) << straight["repairs"].dump();
  EXPECT_LT(repair_count(straight, "filled_colliding_faces"), repair_count(leaning, "filled_colliding_faces"));
  EXPECT_EQ(repair_count(straight, "filled_narrow_faces"), repair_count(leaning, "filled_narrow_faces"));
}

TEST(CliLattice, bow_tie_mesh_from_extract_is_taken_as_it_is) {
  ScratchFolder folder;
  const auto bow_ties = folder.file("goblet.ply"), out = folder.file("goblet.3mf");
  ASSERT_EQ(run_auxmesh(test::extract_arguments(model_file("goblet.obj"), bow_ties)).exit_code, 0);
  const nlohmann::json report = lattice(bow_ties, out, "--scale 2", folder);
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report["quads"], 0);  // no extraction ran: the hexagons are the struts' faces
  EXPECT_FALSE(report.contains("mechanics"));
  EXPECT_EQ(report["scale"], 2.0);
  EXPECT_EQ(report["struts"], 3 * 896);           // 896 hexagons on a closed mesh: 6 * 896 / 2 edges
  EXPECT_EQ(file_bytes(out).substr(0, 2), "PK");  // a zip package
  test::expect_prusa_slicer_finds_a_manifold(out);
}

TEST(CliLattice, writes_ascii_stl_obj_off_and_ply) {
  ScratchFolder folder;
  for (const char* name : {"t.stl", "t.obj", "t.off", "t.ply"}) {
    const auto out = folder.file(name);
    const nlohmann::json report =
        lattice(model_file("torus.obj"), out,
                std::string("--size 80") + (name == std::string("t.stl") ? " --ascii" : ""), folder);
    ASSERT_FALSE(report.is_null()) << name;
    if (name == std::string("t.stl")) {
      EXPECT_EQ(file_bytes(out).rfind("solid", 0), 0u);
    }
    expect_report_agrees(report, expect_printable_file(out));
  }
}

// As in the paper's Table 1. At 100 mm with the default struts (the README's demo) the lattice
// slices to 0.96 of the solid goblet's time and 0.25 of its filament; smaller goblets take longer
// as lattices (1.2x at 60 mm: many short perimeters), so the size matters here. The half
// time is not reached (docs/printing.md: 0.87 with --thin-struts, and why), so it is not asserted.
TEST(CliEstimate, lattice_takes_less_time_and_filament_than_the_original) {
  if (!test::tool_installed("prusa-slicer")) GTEST_SKIP() << "prusa-slicer not installed: geometric estimate only";
  ScratchFolder folder;
  const auto report = folder.file("e.json");
  const auto goblet = folder.file("goblet.obj"), goblet_lattice = folder.file("goblet_lattice.stl");
  ASSERT_EQ(run_auxmesh("model goblet --size 100 -o " + shell_quoted(goblet)).exit_code, 0);
  ASSERT_FALSE(lattice(goblet, goblet_lattice, "", folder).is_null());
  const auto result = run_auxmesh("estimate " + shell_quoted(goblet_lattice) + " --compare " + shell_quoted(goblet) +
                                  " --report " + shell_quoted(report));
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
