// The pairing on several threads (PairingOptions::threads): the same pairing, counts and bow tie
// mesh, byte for byte, with 1, 2 and 4 threads, on generated meshes and on every quad and
// quad-dominant mesh of ../shared/data. The result may depend only on the mesh, the options and
// the seed. (The global pairing's own threads: GlobalPairingThreads in test_global_pairing.cpp.)
#include "core/extract/extract_bow_ties.h"

#include "core/mesh/mesh_check.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "tests/support/files.h"
#include "tests/support/random_quad_mesh.h"

#include <gtest/gtest.h>

#include <string>

namespace auxmesh {
namespace {

ExtractResult extract_on_threads(const Mesh& quads, std::size_t threads, std::uint64_t seed) {
  ExtractOptions options;
  options.pairing.threads = threads;
  options.pairing.seed = seed;
  return extract_bow_ties(quads, options);
}

// Everything the report says of the pairing and the bow tie mesh, but the time.
void expect_same_report(const ExtractResult& a, const ExtractResult& b) {
  const PairingResult &p = a.pairing, &q = b.pairing;
  EXPECT_EQ(p.quads, q.quads);
  EXPECT_EQ(p.paired_quads, q.paired_quads);
  EXPECT_EQ(p.internally_paired_quads, q.internally_paired_quads);
  EXPECT_EQ(p.internally_paired_upper_bound, q.internally_paired_upper_bound);
  EXPECT_EQ(p.greedy_paired_quads, q.greedy_paired_quads);
  EXPECT_EQ(p.greedy_internally_paired_quads, q.greedy_internally_paired_quads);
  EXPECT_EQ(p.bow_ties, q.bow_ties);
  EXPECT_EQ(p.internal_bow_ties, q.internal_bow_ties);
  EXPECT_EQ(p.best_restart, q.best_restart);
  EXPECT_EQ(p.global_moves, q.global_moves);
  EXPECT_EQ(a.bow_tie_faces, b.bow_tie_faces);
  EXPECT_EQ(a.internal_bow_tie_faces, b.internal_bow_tie_faces);
  EXPECT_EQ(a.gap_faces, b.gap_faces);
}

// Extraction with 1, 2 and 4 threads: the same report and the same PLY bytes.
void expect_the_same_on_1_2_and_4_threads(const Mesh& quads, std::uint64_t seed) {
  const test::ScratchFolder folder;
  const ExtractResult one = extract_on_threads(quads, 1, seed);
  write_mesh(one.bow_tie_mesh, folder.file("1.ply"));
  const std::string one_bytes = test::file_bytes(folder.file("1.ply"));
  for (std::size_t threads : {2u, 4u}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    const ExtractResult more = extract_on_threads(quads, threads, seed);
    expect_same_report(one, more);
    const std::string name = std::to_string(threads) + ".ply";
    write_mesh(more.bow_tie_mesh, folder.file(name));
    EXPECT_TRUE(test::file_bytes(folder.file(name)) == one_bytes) << "the bow tie meshes differ";
  }
}

// Random valid quad meshes (singular vertices, holes, any genus, several components), where
// restarts stop early on some (all internally paired) and not on others.
TEST(PairingThreads, generated_meshes_give_the_same_pairing_and_bow_tie_mesh_on_1_2_and_4_threads) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const test::RandomQuadMesh random = test::random_quad_mesh(seed, 300);
    SCOPED_TRACE(random.description);
    const Mesh quads = build_checked_mesh(random.soup, random.description);
    expect_the_same_on_1_2_and_4_threads(quads, seed);
    PairingOptions options;
    options.seed = seed;
    options.threads = 1;
    const Pairing one = find_bow_tie_pairing(quads, options);
    options.threads = 3;
    const Pairing three = find_bow_tie_pairing(quads, options);
    for (Face f : quads.faces()) ASSERT_EQ(one.up(f), three.up(f)) << "face " << f.idx();
  }
}

class PairingThreadsSharedMesh : public ::testing::TestWithParam<std::string> {};
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(PairingThreadsSharedMesh);

TEST_P(PairingThreadsSharedMesh, same_report_and_bow_tie_mesh_on_1_2_and_4_threads) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string(), {.allow_non_quads = true});
  expect_the_same_on_1_2_and_4_threads(quads, 1);
}

INSTANTIATE_TEST_SUITE_P(SharedData, PairingThreadsSharedMesh,
                         ::testing::ValuesIn(test::shared_meshes({"quad", "quad_dominant"})));

}  // namespace
}  // namespace auxmesh
