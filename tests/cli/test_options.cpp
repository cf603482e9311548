// Options are checked like files: negative, absurd or malformed values, unknown formats, an
// output in a missing folder or equal to the input end the command with a message naming the
// option or path, before any work, and nothing is written.
#include "tests/support/commands.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

namespace auxmesh {
namespace {

using test::file_bytes;
using test::folder_listing;
using test::run_auxmesh;
using test::ScratchFolder;
using test::shell_quoted;

struct Refusal {
  std::string arguments;  // after `auxmesh`; {in} and {folder} are replaced by paths
  std::string message;    // a fragment of the error
};

std::string expanded(std::string text, const std::filesystem::path& in, const std::filesystem::path& folder) {
  text = std::regex_replace(text, std::regex("\\{in\\}"), test::shell_quoted(in));
  return std::regex_replace(text, std::regex("\\{folder\\}"), folder.string());
}

// Every refusal: non-zero exit, the message, and the folder still holding only what it held.
void expect_refusals(const std::vector<Refusal>& refusals, const std::filesystem::path& in,
                     const ScratchFolder& folder) {
  const std::vector<std::string> before = folder_listing(folder.path());
  for (const Refusal& refusal : refusals) {
    const std::string arguments = expanded(refusal.arguments, in, folder.path());
    const auto result = run_auxmesh(arguments);
    EXPECT_NE(result.exit_code, 0) << arguments << ": " << result.output;
    EXPECT_NE(result.exit_code, 3) << arguments << " is an internal error: " << result.output;
    EXPECT_NE(result.output.find(refusal.message), std::string::npos)
        << arguments << ": '" << refusal.message << "' is missing in: " << result.output;
    // Errors of auxmesh itself are one line; those of the option parser add a hint line.
    if (result.output.rfind("auxmesh: ", 0) == 0) {
      EXPECT_EQ(result.exit_code, 1) << arguments;
      EXPECT_EQ(std::count(result.output.begin(), result.output.end(), '\n'), 1) << arguments << ": " << result.output;
    }
    EXPECT_EQ(folder_listing(folder.path()), before) << arguments << " wrote something";
  }
}

const std::filesystem::path goblet = test::model_file("goblet.obj");

TEST(CliOptions, extract_refuses_attractions_outside_zero_to_one_half) {
  std::vector<Refusal> refusals;
  for (const char* option : {"--shared-attraction", "--opposite-attraction"})
    for (const char* value : {"0", "0.5", "-0.1", "0.7", "1e308", "nan", "inf", "-inf"})
      refusals.push_back({std::string("extract {in} -o {folder}/out.obj ") + option + " " + value,
                          std::string(option) + " must lie strictly between 0 and 1/2"});
  refusals.push_back({"extract {in} -o {folder}/out.obj --shared-attraction three", "--shared-attraction"});
  refusals.push_back({"extract {in} -o {folder}/out.obj --opposite-attraction 0.1.2", "--opposite-attraction"});
  expect_refusals(refusals, goblet, ScratchFolder());
}

TEST(CliOptions, extract_refuses_bad_restarts_faces_and_seeds) {
  expect_refusals(
      {
          {"extract {in} -o {folder}/out.obj --restarts 0", "--restarts: Value 0 not in range 1 to 1000000"},
          {"extract {in} -o {folder}/out.obj --restarts -3", "--restarts"},
          {"extract {in} -o {folder}/out.obj --restarts 1000000000000", "--restarts"},
          {"extract {in} -o {folder}/out.obj --restarts many", "--restarts"},
          {"extract {in} -o {folder}/out.obj --seed lucky", "--seed"},
          {"extract {in} -o {folder}/out.obj --seed 1e3", "--seed"},
          {"extract {in} -o {folder}/out.obj --starts 0", "--starts: Value 0 not in range 1 to 1000000"},
          {"extract {in} -o {folder}/out.obj --starts -1", "--starts"},
          {"extract {in} -o {folder}/out.obj --starts four", "--starts"},
          {"extract {in} -o {folder}/out.obj --start-face -1", "--start-face: a face index cannot be negative"},
          {"extract {in} -o {folder}/out.obj --start-face 896", "--start-face 896 does not exist"},
          {"extract {in} -o {folder}/out.obj --start-face 18446744073709551616", "--start-face"},
          {"extract {in} -o {folder}/out.obj --start-face 0 --pair-face -2",
           "--pair-face: a face index cannot be negative"},
          {"extract {in} -o {folder}/out.obj --pair-face 1", "--pair-face requires --start-face"},
          {"extract {in} -o {folder}/out.obj --start-face 0 --pair-face 0", "--pair-face 0 is not an edge neighbour"},
          {"extract {in} -o {folder}/out.obj --frobnicate", "The following argument was not expected: --frobnicate"},
          {"extract {in}", "--output is required"},
      },
      goblet, ScratchFolder());
}

TEST(CliOptions, extract_refuses_unknown_formats_missing_folders_and_overwriting_the_input) {
  ScratchFolder folder;
  const auto in = folder.write("in.obj", file_bytes(goblet));
  const auto link = folder.file("link.obj");
  std::filesystem::create_hard_link(in, link);
  expect_refusals(
      {
          {"extract {in} -o {folder}/out.stl", "unknown output format '.stl' (use .obj, .ply, .off)"},
          {"extract {in} -o {folder}/out", "unknown output format '' (use .obj, .ply, .off)"},
          {"extract {in} -o {folder}/no/such/folder/out.obj", "/no/such/folder does not exist"},
          {"extract {in} -o {in}", "the output would overwrite the input"},
          {"extract {in} -o " + (folder.path() / "." / "in.obj").string(), "the output would overwrite the input"},
          {"extract {in} -o " + link.string(), "the output would overwrite the input"},
          {"extract {in} -o {folder}/out.obj --report {in}", "unknown output format '.obj' (use .json)"},
          {"extract {in} -o {folder}/out.obj --report {folder}/report.txt", "unknown output format '.txt' (use .json)"},
          {"extract {in} -o {folder}/out.obj --report {folder}/missing/report.json", "/missing does not exist"},
          {"extract {folder}/missing.obj -o {folder}/out.obj", "missing.obj: cannot open"},
          {"extract {folder}/in.xyz -o {folder}/out.obj", "cannot read '.xyz' files"},
          {"extract {folder} -o {folder}/out.obj", "cannot read '' files"},
      },
      in, folder);
  EXPECT_TRUE(file_bytes(in) == file_bytes(goblet)) << "the input was changed";
}

TEST(CliOptions, model_refuses_bad_counts_sizes_names_and_outputs) {
  expect_refusals(
      {
          {"model grid --width 0 -o {folder}/m.obj", "--width must be at least 1 (got 0)"},
          {"model grid --height -4 -o {folder}/m.obj", "--height must be at least 1 (got -4)"},
          {"model grid --width 100000 --height 100000 -o {folder}/m.obj", "--width must be at most 2000 (got 100000)"},
          {"model torus --height 2001 -o {folder}/m.obj", "--height must be at most 2000 (got 2001)"},
          {"model grid --width 10000000000 -o {folder}/m.obj", "--width"},
          {"model grid --width wide -o {folder}/m.obj", "--width"},
          {"model torus --width 2 -o {folder}/m.obj", "at least 3"},
          {"model vase --size 0 -o {folder}/m.obj", "--size must be a positive number of millimetres"},
          {"model vase --size -30 -o {folder}/m.obj", "(got -30)"},
          {"model vase --size nan -o {folder}/m.obj", "(got nan)"},
          {"model vase --size inf -o {folder}/m.obj", "(got inf)"},
          {"model vase --size 1e300 -o {folder}/m.obj", "from 0.001 to 1000000 (got 1e+300)"},
          {"model vase --size 1e-9 -o {folder}/m.obj", "(got 1e-09)"},
          {"model teapot -o {folder}/m.obj", "unknown model \"teapot\""},
          {"model grid -o {folder}/m.xyz", "cannot write '.xyz' files"},
          {"model grid -o {folder}/missing/m.obj", "missing does not exist"},
          {"model grid", "--output is required"},
      },
      goblet, ScratchFolder());
}

TEST(CliOptions, lattice_refuses_bad_strut_sizes_scales_and_outputs) {
  ScratchFolder folder;
  const auto in = folder.write("in.obj", file_bytes(goblet));  // 81 mm tall
  const std::string lattice = "lattice {in} -o {folder}/out.stl ";
  expect_refusals(
      {
          {lattice + "--strut-width 0", "--strut-width and --strut-thickness must be positive (got 0"},
          {lattice + "--strut-width -1", "must be positive (got -1"},
          {lattice + "--strut-width 1 --strut-thickness nan", "must be positive (got 1.000000 and nan mm)"},
          {lattice + "--strut-width 100 --strut-thickness 1",
           "--strut-width 100 mm and --strut-thickness 1 mm: a strut as wide as the model"},
          {lattice + "--strut-thickness 1e9", "a strut as wide as the model (its longest side is 80.875 mm)"},
          {lattice + "--size 0.5", "a strut as wide as the model (its longest side is 0.5 mm)"},
          {lattice + "--size 0", "--size must be a positive number of mm"},
          {lattice + "--size 1e200", "the model would be 1e+200 mm long, more than 1000000 mm"},
          {lattice + "--scale 1e300", "more than 1000000 mm (check --size or --scale)"},
          {lattice + "--scale -2", "--scale must be a positive factor"},
          {lattice + "--size 10 --scale 2", "--size excludes --scale"},
          {lattice + "--narrow-faces sometimes", "--narrow-faces: sometimes not in {fill,clamp}"},
          {lattice + "--shared-attraction 0.6", "--shared-attraction must lie strictly between 0 and 1/2"},
          {lattice + "--report {in}", "unknown output format '.obj' (use .json)"},
          {"lattice {in} -o {folder}/out.svg", "unknown output format '.svg'"},
          {"lattice {in} -o {in}", "the output would overwrite the input"},
          {"lattice {in} -o {folder}/missing/out.3mf", "missing does not exist"},
      },
      in, folder);
}

TEST(CliOptions, sheet_refuses_bad_cells_angles_and_outlines) {
  ScratchFolder folder;
  const auto outline =
      folder.write("outline.svg",
                   "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"60mm\" height=\"40mm\" viewBox=\"0 0 60 40\">"
                   "<rect x=\"0\" y=\"0\" width=\"60\" height=\"40\"/></svg>\n");
  folder.write("huge_number.svg",
               "<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M 0 0 L 1e999 0 L 0 10 Z\"/></svg>");
  const std::string sheet = "sheet -o {folder}/out.stl --width 50 --height 50 ";
  expect_refusals(
      {
          {sheet + "--cell 0", "--cell must be a positive number"},
          {sheet + "--cell nan", "--cell must be a positive number"},
          {sheet + "--cell 1e-6", "need 1e+16 quads (at most 4000000)"},
          {sheet + "--cell 1e9", "--cell 1e+09 mm, --aspect 0.5: no complete bow tie fits in the outline"},
          {sheet + "--aspect 1e9", "no complete bow tie fits in the outline"},
          {sheet + "--aspect -1", "--aspect must be a positive number"},
          {sheet + "--angle nan", "--angle must be a finite number of degrees"},
          {sheet + "--thickness 0", "--thickness must be a positive length in mm"},
          {sheet + "--border -1", "--border -1 mm"},
          {sheet + "--grade sideways", "--grade: unknown grading 'sideways'"},
          {"sheet -o {folder}/out.stl --width nan --height 50", "--width must be a positive length in mm"},
          {"sheet -o {folder}/out.stl --outline {folder}/missing.svg", "missing.svg: cannot open"},
          {"sheet -o {folder}/out.stl --outline {folder}/huge_number.svg", "number out of range"},
          {"sheet -o {folder}/out.stl --outline {in} --report {in}", "unknown output format '.svg' (use .json)"},
          {"sheet -o {in} --outline {in}", "the output would overwrite the input"},
      },
      outline, folder);
}

TEST(CliOptions, estimate_refuses_bad_materials_layers_and_reports) {
  ScratchFolder folder;
  const auto in = folder.write("in.obj", file_bytes(goblet));
  expect_refusals(
      {
          {"estimate {in} --no-slicer --density -1", "--density must be a positive number of g/cm^3"},
          {"estimate {in} --no-slicer --filament-diameter 0", "--filament-diameter must be a positive number of mm"},
          {"estimate {in} --no-slicer --layer-height 0", "--layer-height must be a positive number of mm"},
          {"estimate {in} --no-slicer --layer-height 1", "at most the nozzle's 0.4 mm"},
          {"estimate {in} --no-slicer --report {in}", "unknown output format '.obj' (use .json)"},
          {"estimate {in} --no-slicer --compare {folder}/missing.stl", "missing.stl: cannot open"},
      },
      in, folder);
  EXPECT_TRUE(file_bytes(in) == file_bytes(goblet)) << "the input was changed";
}

TEST(CliOptions, info_refuses_unknown_formats_and_missing_files) {
  expect_refusals({{"info {folder}/m.xyz", "cannot read '.xyz' files"},
                   {"info {folder}/missing.obj", "missing.obj: cannot open"},
                   {"info", "IN is required"}},
                  goblet, ScratchFolder());
}

// Without the flag a mixed mesh is remeshed to quads first; with it, its non-quads become gaps.
TEST(CliOptions, allow_non_quads_keeps_mixed_polygons_as_gaps_else_they_are_remeshed) {
  ScratchFolder folder;
  const auto mixed = folder.write("mixed.obj",
                                  "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 2 0 0\nv 2 1 0\nv 3 0 0\nv 3.5 0.5 0\n"
                                  "v 3 1 0\nf 1 2 3\nf 2 4 5 3\nf 4 6 7 8 5\n");
  const auto out = folder.file("out.obj");
  const std::string extract = test::extract_arguments(mixed, out);
  const auto remeshed = run_auxmesh(extract);
  ASSERT_EQ(remeshed.exit_code, 0) << remeshed.output;
  EXPECT_NE(remeshed.output.find("2 of 3 faces are not quads (--allow-non-quads keeps them as gap faces): remeshed"),
            std::string::npos)
      << remeshed.output;
  const auto allowed = run_auxmesh(extract + " --allow-non-quads");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_NE(allowed.output.find("gap faces                3"), std::string::npos) << allowed.output;
}

// --pairing picks the search on extract and lattice alike; anything else is refused by name.
TEST(CliOptions, pairing_is_greedy_or_global) {
  ScratchFolder folder;
  const auto out = folder.file("out.ply"), report = folder.file("r.json");
  for (const std::string method : {"greedy", "global"}) {
    const auto run =
        run_auxmesh(test::extract_arguments(goblet, out, " --pairing " + method + " --report " + shell_quoted(report)));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_EQ(nlohmann::json::parse(file_bytes(report))["pairing"], method);
  }
  const auto refused = run_auxmesh(test::extract_arguments(goblet, out, " --pairing 1"));
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("--pairing"), std::string::npos) << refused.output;
  const auto lattice =
      run_auxmesh("lattice " + shell_quoted(goblet) + " -o " + shell_quoted(folder.file("l.stl")) + " --pairing best");
  EXPECT_NE(lattice.exit_code, 0);
  EXPECT_NE(lattice.output.find("--pairing"), std::string::npos) << lattice.output;
}

}  // namespace
}  // namespace auxmesh
