// The extraction on every built-in model and on the real meshes of ../shared/data: the
// counts the method predicts and the invariants of the bow tie mesh.
#include "core/errors.h"
#include "core/extract_bow_ties.h"
#include "core/mesh_check.h"
#include "core/models.h"
#include "extract_test_helpers.h"
#include "io/read_mesh.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace auxmesh {
namespace {

using testing::expect_valid_bow_tie_mesh;

TEST(ExtractModels, open_cylinder_pairs_all_and_internally_all_but_one_ring) {
  // method.md: W around (even), H rings (odd): W*H paired, W*(H-1) internally paired.
  for (auto [W, H] : {std::pair{32, 87}, std::pair{8, 5}, std::pair{12, 3}}) {
    const Mesh quads = make_cylinder(W, H);
    const ExtractResult r = extract_bow_ties(quads);
    EXPECT_EQ(r.pairing.paired_quads, std::size_t(W * H)) << W << " x " << H;
    EXPECT_EQ(r.pairing.internally_paired_quads, std::size_t(W * (H - 1))) << W << " x " << H;
    expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
  }
}

// The paper's Table 2: goblet 896 quads, all paired and internally paired (no gap); vase 2784
// quads, 2784 paired, 2752 internally paired.
TEST(ExtractModels, goblet_and_vase_match_the_papers_counts) {
  struct Expected {
    const char* name;
    Mesh quads;
    std::size_t count, paired, internally_paired;
  };
  for (const Expected& model : {Expected{"goblet", make_goblet(), 896, 896, 896},
                                Expected{"vase", make_vase(), 2784, 2784, 2752}}) {
    SCOPED_TRACE(model.name);
    const ExtractResult r = extract_bow_ties(model.quads);
    EXPECT_EQ(r.pairing.quads, model.count);
    EXPECT_EQ(r.pairing.paired_quads, model.paired);
    EXPECT_EQ(r.pairing.internally_paired_quads, model.internally_paired);
    if (model.internally_paired == model.count) {
      EXPECT_EQ(r.gap_faces, 0u);
    }
    expect_valid_bow_tie_mesh(model.quads, r.bow_tie_mesh);
  }
}

TEST(ExtractModels, every_model_keeps_the_invariants) {
  for (const std::string& name : model_names()) {
    for (auto [w, h] : {std::pair{6, 4}, std::pair{7, 5}, std::pair{3, 3}}) {
      SCOPED_TRACE(name + " " + std::to_string(w) + "x" + std::to_string(h));
      const Mesh quads = make_model(name, w, h);
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        ExtractOptions options;
        options.pairing.seed = seed;
        options.pairing.restarts = 2;
        expect_valid_bow_tie_mesh(quads, extract_bow_ties(quads, options).bow_tie_mesh);
      }
    }
  }
}

class ExtractRealMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(ExtractRealMesh, keeps_the_invariants) {
  const std::filesystem::path file = std::filesystem::path(AUXMESH_SHARED_DATA) / GetParam();
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not found (../shared/data absent)";
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  for (std::uint64_t seed : {1u, 7u}) {
    ExtractOptions options;
    options.pairing.seed = seed;
    const ExtractResult r = extract_bow_ties(quads, options);
    EXPECT_GT(r.pairing.paired_quads, r.pairing.quads * 9 / 10);
    EXPECT_EQ(r.bow_tie_faces * 2, r.pairing.paired_quads);
    expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, ExtractRealMesh,
                         ::testing::Values("blub_quadrangulated.obj", "fandisk_quads.off", "quadknot.obj",
                                           "bamboo_pen.obj", "horse_quad.obj",
                                           "inspired_mesh_quads_Conjugate.off", "tiling_square.obj",
                                           "cube_fholes.obj"));

TEST(ExtractRealMesh, quad_dominant_mesh_with_non_quads_as_gaps) {
  const std::filesystem::path file = std::filesystem::path(AUXMESH_SHARED_DATA) / "spot_control_mesh.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " not found (../shared/data absent)";
  const PolygonSoup soup = read_polygon_soup(file);
  EXPECT_THROW(build_checked_mesh(soup, file.string()), InvalidInputError);
  MeshCheckOptions allow;
  allow.allow_non_quads = true;
  const Mesh mesh = build_checked_mesh(soup, file.string(), allow);
  const ExtractResult r = extract_bow_ties(mesh);
  EXPECT_EQ(r.pairing.quads, 160u);
  expect_valid_bow_tie_mesh(mesh, r.bow_tie_mesh);
}

}  // namespace
}  // namespace auxmesh
