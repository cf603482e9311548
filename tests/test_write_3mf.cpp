// 3MF output: a valid package that a slicer reads back with the same triangles and volume.
#include "core/errors.h"
#include "core/mesh_check.h"
#include "io/write_3mf.h"
#include "io/write_mesh.h"
#include "mesh_test_helpers.h"

#include <gtest/gtest.h>

namespace auxmesh {
namespace {

using mesh_testing::run_command;
using mesh_testing::ScratchFolder;

// Two separate boxes of 2 x 3 x 4 mm, triangulated: two parts.
Mesh two_boxes() {
  Mesh mesh;
  for (double shift : {0.0, 10.0}) {
    std::vector<Vertex> v;
    for (int i = 0; i < 8; ++i) v.push_back(mesh.add_vertex(Point(shift + 2 * (i & 1), 3 * ((i >> 1) & 1), 4 * (i >> 2))));
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}};
    for (const auto& q : quads) {
      mesh.add_face(v[q[0]], v[q[1]], v[q[2]]);
      mesh.add_face(v[q[0]], v[q[2]], v[q[3]]);
    }
  }
  return mesh;
}

TEST(Write3mf, slicer_reads_back_the_parts) {
  ScratchFolder folder;
  const auto file = folder.file("boxes.3mf");
  write_mesh(two_boxes(), file);
  const std::string bytes = mesh_testing::file_bytes(file);
  ASSERT_GE(bytes.size(), 4u);
  EXPECT_EQ(bytes.substr(0, 2), "PK");  // a zip package
  if (!mesh_testing::tool_installed("prusa-slicer"))
    GTEST_SKIP() << "prusa-slicer not installed: package written but not read back";
  const auto info = run_command("prusa-slicer --info '" + file.string() + "' 2>/dev/null");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  // PrusaSlicer reports each object of the package: both boxes, each closed, 24 mm^3.
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (std::size_t at = info.output.find(what); at != std::string::npos; at = info.output.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("number_of_facets = 12\n"), 2u) << info.output;
  EXPECT_EQ(count("manifold = yes\n"), 2u) << info.output;
  EXPECT_EQ(count("volume = 24.0"), 2u) << info.output;
  EXPECT_EQ(count("min_x = 10.000000\n"), 1u) << info.output;
}

TEST(Write3mf, refuses_polygons_and_leaves_no_file) {
  ScratchFolder folder;
  const auto file = folder.file("quads.3mf");
  EXPECT_THROW(write_3mf(build_checked_mesh(mesh_testing::cube_soup(), "cube"), file), InvalidInputError);
  EXPECT_FALSE(std::filesystem::exists(file));
}

}  // namespace
}  // namespace auxmesh
