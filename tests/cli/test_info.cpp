// `auxmesh info`: the report, the verdict line and the exit codes, run as a user would.
#include "tests/support/commands.h"
#include "tests/support/files.h"

#include <gtest/gtest.h>

#include <sstream>

namespace auxmesh {
namespace {

using test::run_auxmesh;
using test::ScratchFolder;

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

test::CommandResult info(const std::filesystem::path& file, const std::string& flags = "") {
  return run_auxmesh("info " + test::shell_quoted(file) + flags);
}

const char* const cube_obj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

TEST(CliInfo, reports_the_topology_of_a_valid_quad_mesh) {
  ScratchFolder folder;
  const auto file = folder.write("cube.obj", cube_obj);
  const auto result = info(file);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_EQ(lines_of(result.output),
            (std::vector<std::string>{"file: " + file.string(), "faces by size: 6 quads", "vertices: 8", "edges: 12",
                                      "faces: 6", "components: 1", "boundary loops: 0", "Euler characteristic: 2",
                                      "genus: 0", "auxmesh extract can process it"}));
}

TEST(CliInfo, a_valid_mesh_that_is_not_pure_quads_is_remeshed_first_or_kept_with_the_flag) {
  ScratchFolder folder;
  const auto file = folder.write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3 4\nf 2 5 3\n");
  const auto remeshed = info(file);
  EXPECT_EQ(remeshed.exit_code, 0) << remeshed.output;
  const auto lines = lines_of(remeshed.output);
  ASSERT_GE(lines.size(), 3u) << remeshed.output;
  EXPECT_EQ(lines[1], "faces by size: 1 triangle, 1 quad");
  EXPECT_NE(remeshed.output.find("\nboundary loops: 1\n"), std::string::npos) << remeshed.output;
  EXPECT_EQ(lines.back(),
            "auxmesh extract can process it: it remeshes it to quads first (--allow-non-quads keeps its faces)");

  const auto allowed = info(file, " --allow-non-quads");
  EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
  EXPECT_EQ(lines_of(allowed.output).back(), "auxmesh extract can process it with --allow-non-quads");
}

TEST(CliInfo, explains_why_extract_cannot_process_a_mesh_and_exits_1) {
  ScratchFolder folder;
  // Faces 0 and 2 both use the edge from vertex 2 to 3 the same way: not consistently oriented.
  const auto file = folder.write("flipped.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\nf 2 3 4\n");
  const auto refused = info(file);
  EXPECT_EQ(refused.exit_code, 1) << refused.output;
  const auto lines = lines_of(refused.output);
  ASSERT_GE(lines.size(), 3u) << refused.output;
  EXPECT_EQ(lines.back().rfind("auxmesh extract cannot process it: " + file.string() + ": ", 0), 0u) << refused.output;
}

TEST(CliInfo, unreadable_files_are_an_error_with_exit_code_1) {
  ScratchFolder folder;
  const auto missing = info(folder.file("missing.obj"));
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("missing.obj: cannot open"), std::string::npos) << missing.output;

  const auto broken = info(folder.write("broken.off", "OFF\n3 1 0\n0 0 0\n"));
  EXPECT_EQ(broken.exit_code, 1);
  EXPECT_NE(broken.output.find("broken.off: line 3: unexpected end of file"), std::string::npos) << broken.output;
  EXPECT_EQ(broken.output.find("faces by size"), std::string::npos) << broken.output;
}

TEST(CliInfo, shared_file_with_a_non_manifold_edge) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "nonmanifold_edge.obj");
  const auto result = info(file);
  EXPECT_EQ(result.exit_code, 1);
  EXPECT_NE(result.output.find("faces by size: 3 quads\n"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("cannot process it: " + file.string() + ": edge (3, 5) is shared by 3 faces"),
            std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace auxmesh
