// `auxmesh extract` run as a user would: output, report keys, determinism, refusals.
#include "tests/support/commands.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace auxmesh {
namespace {

using test::extract_arguments;
using test::file_bytes;
using test::run_auxmesh;
using test::ScratchFolder;
using test::shell_quoted;

const std::filesystem::path goblet = test::model_file("goblet.obj");

TEST(CliExtract, writes_the_bow_tie_mesh_and_the_report) {
  ScratchFolder folder;
  const auto out = folder.file("goblet.ply"), report = folder.file("goblet.json");
  const auto result = run_auxmesh(extract_arguments(goblet, out, " --report " + shell_quoted(report)));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("paired quads             896 (100.0%)"), std::string::npos) << result.output;
  const nlohmann::json json = nlohmann::json::parse(file_bytes(report));
  for (const char* key : {"quads", "paired_quads", "internally_paired_quads", "bow_ties", "internal_bow_ties",
                          "gap_faces", "folded_vertices", "closed_corners", "restarts", "seed", "starts", "seconds"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_EQ(json["quads"], 896);
  EXPECT_EQ(json["paired_quads"], 896);
  EXPECT_EQ(json["internally_paired_quads"], 896);
  EXPECT_EQ(json["bow_ties"], 448);
  EXPECT_EQ(json["internal_bow_ties"], 448);
  EXPECT_EQ(json["gap_faces"], 0);
  EXPECT_EQ(json["folded_vertices"], 0);
  const std::string ply = file_bytes(out);
  EXPECT_EQ(ply.rfind("ply\n", 0), 0u);
  EXPECT_NE(ply.find("element face 896\n"), std::string::npos);
}

TEST(CliExtract, same_seed_gives_the_same_bytes) {
  ScratchFolder folder;
  const std::filesystem::path vase = test::model_file("vase.obj");
  for (const char* ext : {".obj", ".ply", ".off"}) {
    const auto a = folder.file(std::string("a") + ext), b = folder.file(std::string("b") + ext);
    ASSERT_EQ(run_auxmesh(extract_arguments(vase, a, " --seed 5")).exit_code, 0);
    ASSERT_EQ(run_auxmesh(extract_arguments(vase, b, " --seed 5")).exit_code, 0);
    EXPECT_EQ(file_bytes(a), file_bytes(b)) << ext;
  }
}

TEST(CliExtract, start_and_pair_face_choose_the_first_bow_tie) {
  ScratchFolder folder;
  const auto grid = folder.file("grid.obj"), out = folder.file("out.obj"), report = folder.file("r.json");
  ASSERT_EQ(run_auxmesh("model grid --width 6 --height 4 -o " + shell_quoted(grid)).exit_code, 0);
  // Pairing face 0 with its upper neighbour 6 makes stripes run along x: 4 rows pair fully.
  const auto result = run_auxmesh(
      extract_arguments(grid, out, " --restarts 1 --start-face 0 --pair-face 6 --report " + shell_quoted(report)));
  ASSERT_EQ(result.exit_code, 0) << result.output;
  const nlohmann::json json = nlohmann::json::parse(file_bytes(report));
  EXPECT_EQ(json["paired_quads"], 24);
  // Internal bow ties sit on the interior vertices between stripes: (H/2 - 1) x (W - 1) = 5,
  // each counted for two quads.
  EXPECT_EQ(json["internally_paired_quads"], 10);
}

// --starts: the global pairing's strict search also from up to N - 1 other restarts that
// internally pair more (4 by default), the best annealed too if it beats the kept restart's. On the hand the greedy
// restarts differ by a factor of 2 in lost quads, and 4 starts meet issue 11's target there (at most 331 lost; 362 with
// one start).
TEST(CliExtract, more_starts_lose_fewer_quads_on_the_hand) {
  AUXMESH_SHARED_FILE_OR_SKIP(hand, "hand_lowres_quadriflow.obj");
  ScratchFolder folder;
  const auto out = folder.file("hand.ply");
  const auto report = [&](const std::string& flags) {
    const auto json = folder.file("hand" + std::to_string(flags.size()) + ".json");
    const auto result = run_auxmesh(extract_arguments(hand, out, flags + " --report " + shell_quoted(json)));
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return nlohmann::json::parse(file_bytes(json));
  };
  const nlohmann::json one = report(" --starts 1"), four = report("");
  EXPECT_EQ(one["starts"], 1);
  EXPECT_EQ(four["starts"], 4);
  // Internally paired first: never fewer than one start's; paired quads never fewer than greedy's
  // (the other start may pair a few fewer than the kept one: 2356 against 2358 here).
  EXPECT_GT(four["internally_paired_quads"], one["internally_paired_quads"]);
  EXPECT_GE(four["paired_quads"], four["greedy_paired_quads"]);
  EXPECT_LE(four["quads"].get<int>() - four["internally_paired_quads"].get<int>(), 331);
}

TEST(CliExtract, refusals_name_the_problem_and_write_nothing) {
  ScratchFolder folder;
  const auto out = folder.file("out.obj");
  struct Case {
    std::string flags, message;
  } cases[] = {
      {" --shared-attraction 0.5", "--shared-attraction must lie strictly between 0 and 1/2"},
      {" --opposite-attraction -1", "--opposite-attraction must lie strictly between 0 and 1/2"},
      {" --start-face 100000", "--start-face 100000 does not exist"},
      {" --start-face 0 --pair-face 500", "--pair-face 500 is not an edge neighbour"},
  };
  for (const Case& c : cases) {
    const auto result = run_auxmesh(extract_arguments(goblet, out, c.flags));
    EXPECT_EQ(result.exit_code, 1) << c.flags << ": " << result.output;
    EXPECT_NE(result.output.find(c.message), std::string::npos) << result.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.flags;
  }
  const auto stl = run_auxmesh(extract_arguments(goblet, folder.file("out.xyz")));
  EXPECT_EQ(stl.exit_code, 1);
  EXPECT_NE(stl.output.find("unknown output format '.xyz'"), std::string::npos) << stl.output;
  const auto same = run_auxmesh(extract_arguments(goblet, goblet));
  EXPECT_EQ(same.exit_code, 1);
  EXPECT_NE(same.output.find("the output would overwrite the input"), std::string::npos) << same.output;
  const auto missing_folder = run_auxmesh(extract_arguments(goblet, folder.file("no/such/folder/out.obj")));
  EXPECT_EQ(missing_folder.exit_code, 1) << missing_folder.output;
}

}  // namespace
}  // namespace auxmesh
