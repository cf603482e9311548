// The pairing on several threads (PairingOptions::threads, GlobalPairingOptions::threads): the
// same pairing, counts and bow tie mesh, byte for byte, with 1, 2 and 4 threads, on generated
// meshes and on every quad and quad-dominant mesh of ../shared/data. The result may depend only
// on the mesh, the options and the seed.
#include "core/extract/extract_bow_ties.h"
#include "core/extract/internal/bow_tie_corners.h"
#include "core/extract/internal/global_pairing.h"

#include "core/mesh/mesh_check.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"
#include "tests/support/files.h"
#include "tests/support/random_quad_mesh.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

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

// Every start of the global pairing annealed at once (anneal_every_start: up to four annealings
// run side by side), on the hand, where other starts qualify: the same pairing and the same moves.
TEST(PairingThreads, every_start_annealed_side_by_side_gives_the_same_pairing) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "hand_lowres_quadriflow.obj");
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  std::vector<internal::BowTieUp> proposals;
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    PairingOptions options;
    options.method = PairingMethod::greedy;
    options.restarts = 1;
    options.seed = seed;
    const Pairing greedy = find_bow_tie_pairing(quads, options);
    proposals.emplace_back(quads.number_of_faces());
    for (Face f : quads.faces()) proposals.back()[f.idx()] = greedy.up(f);
  }
  const auto improved = [&](std::size_t threads, internal::GlobalPairingStats& stats) {
    internal::BowTieUp up = proposals.front();
    stats = internal::improve_pairing_globally(
        quads, up, proposals, {.annealing_moves_per_quad = 2, .anneal_every_start = true, .threads = threads});
    return up;
  };
  internal::GlobalPairingStats one_stats, stats, alone_stats;
  const internal::BowTieUp one = improved(1, one_stats);
  internal::BowTieUp alone = proposals.front();
  alone_stats =
      internal::improve_pairing_globally(quads, alone, proposals, {.annealing_moves_per_quad = 2, .starts = 1});
  EXPECT_GT(one_stats.tried_moves, 2 * alone_stats.tried_moves) << "the test needs several starts annealed";
  for (std::size_t threads : {2u, 4u}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    EXPECT_EQ(improved(threads, stats), one);
    EXPECT_EQ(stats.tried_moves, one_stats.tried_moves);
    EXPECT_EQ(stats.accepted_moves, one_stats.accepted_moves);
    EXPECT_EQ(stats.passes, one_stats.passes);
  }
}

// The annealing in parts (GlobalPairingOptions::annealing_parts, off by default): four parts of
// the horse's 2,398 quads anneal side by side; the same pairing and moves on 1, 2 and 4 threads,
// never below the strict search's counts.
TEST(PairingThreads, annealing_in_parts_gives_the_same_pairing_on_1_2_and_4_threads) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "horse_quad.obj");
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  PairingOptions greedy_options;
  greedy_options.method = PairingMethod::greedy;
  const Pairing greedy = find_bow_tie_pairing(quads, greedy_options);
  internal::BowTieUp start(quads.number_of_faces());
  for (Face f : quads.faces()) start[f.idx()] = greedy.up(f);
  const auto improved = [&](std::size_t parts, std::size_t threads, internal::GlobalPairingStats& stats) {
    internal::BowTieUp up = start;
    stats = internal::improve_pairing_globally(quads, up, {},
                                               {.annealing_moves_per_quad = parts == 0 ? 0u : 10u,
                                                .threads = threads,
                                                .annealing_parts = parts,
                                                .annealing_quads_per_part = 500});
    return up;
  };
  const auto counts = [&](const internal::BowTieUp& up) {
    std::size_t paired = 0, inner = 0;
    for (Face f : quads.faces()) paired += up[f.idx()] != Halfedge() ? 1 : 0;
    for (const auto& site : internal::find_internal_bow_tie_sites(quads, up))
      for (Face f : site.below) inner += f != Face() ? 1 : 0;
    return std::pair{paired, inner};
  };
  internal::GlobalPairingStats strict_stats, one_stats, stats;
  const auto strict = counts(improved(0, 1, strict_stats));
  const internal::BowTieUp one = improved(4, 1, one_stats);
  EXPECT_GE(counts(one).first, strict.first);
  EXPECT_GE(counts(one).second, strict.second);
  for (std::size_t threads : {2u, 4u}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    EXPECT_EQ(improved(4, threads, stats), one);
    EXPECT_EQ(stats.tried_moves, one_stats.tried_moves);
    EXPECT_EQ(stats.accepted_moves, one_stats.accepted_moves);
  }
  internal::GlobalPairingStats whole_stats;
  EXPECT_NE(improved(1, 1, whole_stats), one) << "four parts should anneal otherwise than one";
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
