// The global pairing and the upper bound: the paper's model counts kept, never below greedy
// (paired and internally paired) on the models and on every quad and quad-dominant mesh of
// ../shared/data, the bound never below any result, the same output for the same seed, and a
// valid bow tie mesh.
#include "core/extract/extract_bow_ties.h"
#include "core/extract/internal/bow_tie_corners.h"
#include "core/extract/internal/global_pairing.h"

#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "io/read_mesh.h"
#include "tests/support/expectations.h"
#include "tests/support/files.h"
#include "tests/support/random_quad_mesh.h"

#include <CGAL/boost/graph/helpers.h>
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <utility>
#include <vector>

namespace auxmesh {
namespace {

using test::expect_valid_bow_tie_mesh;

PairingResult pair_with(Mesh quads, PairingMethod method, std::uint64_t seed = 1) {
  PairingOptions options;
  options.method = method;
  options.seed = seed;
  return find_bow_tie_pairing(quads, options).counts();
}

void expect_global_not_below_greedy(const Mesh& quads, std::uint64_t seed) {
  const PairingResult greedy = pair_with(quads, PairingMethod::greedy, seed);
  const PairingResult global = pair_with(quads, PairingMethod::global, seed);
  EXPECT_GE(global.paired_quads, greedy.paired_quads);
  EXPECT_GE(global.internally_paired_quads, greedy.internally_paired_quads);
  EXPECT_EQ(global.greedy_paired_quads, greedy.paired_quads);
  EXPECT_EQ(global.greedy_internally_paired_quads, greedy.internally_paired_quads);
  EXPECT_GE(global.internally_paired_upper_bound, global.internally_paired_quads);
  EXPECT_EQ(global.internally_paired_upper_bound, greedy.internally_paired_upper_bound);
}

// The paired and the internally paired quads of a pairing, counted as the results are.
std::pair<std::size_t, std::size_t> paired_and_internally_paired(const Mesh& quads, const internal::BowTieUp& up) {
  std::size_t paired = 0, inner = 0;
  for (Face f : quads.faces()) paired += up[f.idx()] != Halfedge() ? 1 : 0;
  for (const auto& site : internal::find_internal_bow_tie_sites(quads, up))
    for (Face f : site.below) inner += f != Face() ? 1 : 0;
  return {paired, inner};
}

// The pairing a search leaves, as the global pairing takes it.
internal::BowTieUp pairing_of(const Mesh& quads, const PairingOptions& options) {
  const Pairing pairing = find_bow_tie_pairing(quads, options);
  internal::BowTieUp up(quads.number_of_faces());
  for (Face f : quads.faces()) up[f.idx()] = pairing.up(f);
  return up;
}

// Single greedy restarts of seeds 1 .. count, as proposals for the global pairing.
std::vector<internal::BowTieUp> single_greedy_restarts(const Mesh& quads, std::uint64_t count) {
  std::vector<internal::BowTieUp> proposals;
  for (std::uint64_t seed = 1; seed <= count; ++seed) {
    PairingOptions options;
    options.method = PairingMethod::greedy;
    options.restarts = 1;
    options.seed = seed;
    proposals.push_back(pairing_of(quads, options));
  }
  return proposals;
}

// The paper's Table 2 stays as it was: goblet 896 / 896 / 896, vase 2784 / 2784 / 2752, and on
// the vase the bound shows that 2752 is the best any pairing can do.
TEST(GlobalPairing, goblet_and_vase_keep_the_papers_counts) {
  const PairingResult goblet = pair_with(make_goblet(), PairingMethod::global);
  EXPECT_EQ(goblet.quads, 896u);
  EXPECT_EQ(goblet.paired_quads, 896u);
  EXPECT_EQ(goblet.internally_paired_quads, 896u);
  EXPECT_EQ(goblet.internally_paired_upper_bound, 896u);
  const PairingResult vase = pair_with(make_vase(), PairingMethod::global);
  EXPECT_EQ(vase.quads, 2784u);
  EXPECT_EQ(vase.paired_quads, 2784u);
  EXPECT_EQ(vase.internally_paired_quads, 2752u);
  EXPECT_EQ(vase.internally_paired_upper_bound, 2752u);
}

TEST(GlobalPairing, is_the_default_and_reports_itself) {
  EXPECT_EQ(PairingOptions{}.method, PairingMethod::global);
  EXPECT_EQ(pair_with(make_goblet(), PairingMethod::global).method, PairingMethod::global);
  EXPECT_EQ(pair_with(make_goblet(), PairingMethod::greedy).method, PairingMethod::greedy);
  EXPECT_STREQ(to_string(PairingMethod::greedy), "greedy");
  EXPECT_STREQ(to_string(PairingMethod::global), "global");
}

TEST(GlobalPairing, regular_torus_stays_all_paired) {
  for (auto [W, H] : {std::pair{8, 6}, std::pair{32, 28}}) {
    const Mesh quads = make_torus(W, H);
    const ExtractResult r = extract_bow_ties(quads);
    EXPECT_EQ(r.pairing.paired_quads, std::size_t(W * H));
    EXPECT_EQ(r.pairing.internally_paired_quads, std::size_t(W * H));
    EXPECT_EQ(r.pairing.internally_paired_upper_bound, std::size_t(W * H));
    EXPECT_EQ(r.gap_faces, 0u);
  }
}

// Every built-in model at a few sizes, odd ones included (where columns cannot all pair).
TEST(GlobalPairing, models_never_below_greedy_nor_above_the_bound) {
  for (const std::string& name : model_names())
    for (auto [w, h] : {std::pair{6, 4}, std::pair{7, 5}, std::pair{9, 7}})
      for (std::uint64_t seed : {1u, 2u}) {
        SCOPED_TRACE(name + " " + std::to_string(w) + "x" + std::to_string(h) + " seed " + std::to_string(seed));
        const Mesh quads = make_model(name, w, h);
        expect_global_not_below_greedy(quads, seed);
        ExtractOptions options;
        options.pairing.seed = seed;
        expect_valid_bow_tie_mesh(quads, extract_bow_ties(quads, options).bow_tie_mesh);
      }
}

// The per-vertex count the local search uses agrees with the one the results are reported by.
TEST(GlobalPairing, vertex_credits_add_up_to_the_internally_paired_count) {
  for (const std::string& name : model_names()) {
    Mesh quads = make_model(name, 7, 5);
    const Pairing pairing = find_bow_tie_pairing(quads);
    internal::BowTieUp up(quads.number_of_faces());
    for (Face f : quads.faces()) up[f.idx()] = pairing.up(f);
    std::vector<Halfedge> scratch;
    std::size_t credited = 0;
    for (Vertex v : quads.vertices()) credited += std::size_t(internal::internal_bow_tie_credit(quads, up, v, scratch));
    EXPECT_EQ(credited, pairing.counts().internally_paired_quads) << name;
  }
}

// lost() as the search counted it before the kept tables: unpaired, or not one of the first two
// quads below the internal bow tie at its upper opposite corner.
bool lost_by_walking(const Mesh& quads, const internal::BowTieUp& up, Face f) {
  if (quads.degree(f) != 4) return false;
  const Halfedge h = up[f.idx()];
  if (h == Halfedge()) return true;
  const auto upper = [&](Face g) {
    const Halfedge u = up[g.idx()];
    return quads.face(u) == g ? quads.target(quads.next(u)) : quads.source(quads.prev(quads.opposite(u)));
  };
  const Vertex corner = upper(f);
  std::vector<Halfedge> corners;
  if (internal::internal_bow_tie_credit(quads, up, corner, corners) == 0) return true;
  int below = 0;
  for (Halfedge k : corners) {
    const Face g = quads.face(k);
    if (upper(g) != corner) continue;
    if (g == f) return below >= 2;
    ++below;
  }
  return false;
}

// The search keeps each vertex's credit, from a table where its star is a 2 x 2 grid, and which
// quads each site credits: both agree with the direct count on random meshes (singular vertices,
// borders, several components) under greedy pairings and under the same with random bow ties
// turned around or taken apart, so that every way of pairing a grid star's faces occurs.
TEST(GlobalPairing, kept_credits_and_lost_quads_agree_with_the_direct_count) {
  std::size_t sites = 0, lost_quads = 0;
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    const test::RandomQuadMesh random = test::random_quad_mesh(seed, 200);
    SCOPED_TRACE(random.description);
    Mesh quads = build_checked_mesh(random.soup, random.description);
    PairingOptions options;
    options.method = PairingMethod::greedy;
    options.seed = seed;
    const Pairing greedy = find_bow_tie_pairing(quads, options);
    std::mt19937_64 rng(seed);
    for (int variant = 0; variant < 3; ++variant) {
      internal::BowTieUp up(quads.number_of_faces());
      for (Face f : quads.faces()) up[f.idx()] = greedy.up(f);
      for (Face f : quads.faces()) {  // variant 0: as found; 1: a third turned; 2: also a third apart
        const Halfedge h = up[f.idx()];
        if (variant == 0 || h == Halfedge() || quads.face(h) != f) continue;
        const Face other = quads.face(quads.opposite(h));
        if (rng() % 3 == 0) up[f.idx()] = up[other.idx()] = quads.opposite(h);
        if (variant == 2 && rng() % 3 == 0) up[f.idx()] = up[other.idx()] = Halfedge();
      }
      const internal::KeptCounts kept = internal::kept_counts(quads, up);
      std::vector<Halfedge> scratch;
      for (Vertex v : quads.vertices()) {
        const int credit = internal::internal_bow_tie_credit(quads, up, v, scratch);
        ASSERT_EQ(kept.credit[v.idx()], credit) << "vertex " << v.idx() << ", variant " << variant;
        sites += credit > 0 ? 1 : 0;
      }
      for (Face f : quads.faces()) {
        ASSERT_EQ(bool(kept.lost[f.idx()]), lost_by_walking(quads, up, f))
            << "face " << f.idx() << ", variant " << variant;
        lost_quads += kept.lost[f.idx()] ? 1 : 0;
      }
    }
  }
  EXPECT_GT(sites, 1000u);  // the meshes are not all singular
  EXPECT_GT(lost_quads, 1000u);
}

TEST(GlobalPairing, same_seed_same_pairing) {
  const Mesh quads = make_model(model_names().front(), 9, 7);
  for (std::uint64_t seed : {1u, 5u}) {
    Mesh a = quads, b = quads;
    PairingOptions options;
    options.seed = seed;
    const Pairing pa = find_bow_tie_pairing(a, options), pb = find_bow_tie_pairing(b, options);
    EXPECT_EQ(pa.counts().internally_paired_quads, pb.counts().internally_paired_quads);
    EXPECT_EQ(pa.counts().global_moves, pb.counts().global_moves);
    for (Face f : a.faces()) EXPECT_EQ(pa.up(f), pb.up(f));
  }
}

// Random valid quad meshes (singular vertices, holes, any genus, several components): never below
// greedy, never above the bound, and the bow tie mesh keeps the topology.
TEST(GlobalPairing, random_quad_meshes_never_below_greedy_nor_above_the_bound) {
  for (std::uint64_t seed = 0; seed < 500; ++seed) {
    const test::RandomQuadMesh random = test::random_quad_mesh(seed, 200);
    SCOPED_TRACE(random.description);
    const Mesh quads = build_checked_mesh(random.soup, random.description);
    expect_global_not_below_greedy(quads, seed);
    const ExtractResult r = extract_bow_ties(quads);
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(r.bow_tie_mesh));
    test::expect_same_topology(quads, r.bow_tie_mesh);
  }
}

// ---------------------------------------------------------------- shared meshes (the manifest)

class GlobalPairingSharedMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(GlobalPairingSharedMesh, never_below_greedy_and_keeps_a_valid_bow_tie_mesh) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, GetParam());
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string(), {.allow_non_quads = true});
  for (std::uint64_t seed : {1u, 7u}) expect_global_not_below_greedy(quads, seed);

  const ExtractResult r = extract_bow_ties(quads);
  EXPECT_EQ(r.bow_tie_faces * 2, r.pairing.paired_quads);
  bool all_quads = true;
  for (Face f : quads.faces()) all_quads = all_quads && quads.degree(f) == 4;
  if (all_quads) {
    expect_valid_bow_tie_mesh(quads, r.bow_tie_mesh);
  } else {  // as ExtractQuadDominantMesh: the topology only (faces may fold next to non-quads)
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(r.bow_tie_mesh));
    test::expect_same_topology(quads, r.bow_tie_mesh);
  }
}

// The annealing (GlobalPairingOptions::annealing_moves_per_quad) starts from the strict local
// search's result and keeps the best pairing it meets: never below it, the same for the same seed.
TEST(GlobalPairingAnnealing, never_below_the_strict_search_and_deterministic) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "fandisk_quads.off");
  Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  PairingOptions greedy_options;
  greedy_options.method = PairingMethod::greedy;
  const internal::BowTieUp start = pairing_of(quads, greedy_options);
  const auto improved = [&](std::size_t moves_per_quad, std::uint64_t seed) {
    internal::BowTieUp up = start;
    internal::improve_pairing_globally(quads, up, {}, {.seed = seed, .annealing_moves_per_quad = moves_per_quad});
    return up;
  };
  const auto counts = [&](const internal::BowTieUp& up) { return paired_and_internally_paired(quads, up); };
  const auto strict = counts(improved(0, 1));
  for (std::uint64_t seed : {1u, 3u}) {
    const internal::BowTieUp a = improved(20, seed);
    const auto annealed = counts(a);
    EXPECT_GE(annealed.first, strict.first);
    EXPECT_GE(annealed.second, strict.second);
    EXPECT_EQ(a, improved(20, seed)) << "seed " << seed;
  }
}

// More starts (GlobalPairingOptions::starts, 4 by default): the strict search also from the
// proposals that internally pair more quads than the start, the best of them annealed too. Never
// below the start alone (which anneals exactly as with one start), never below the start's
// counts, deterministic. On hand_lowres_quadriflow the greedy search's single restarts differ by
// a factor of 2 in lost quads, so that another start can win there.
TEST(GlobalPairingStarts, never_below_one_start_and_deterministic) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "hand_lowres_quadriflow.obj");
  Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  // (internally paired, paired): compared in this order.
  const auto counts = [&](const internal::BowTieUp& up) {
    const auto [paired, inner] = paired_and_internally_paired(quads, up);
    return std::pair{inner, paired};
  };
  // Single greedy restarts as proposals; the start is the one with the most paired quads.
  const std::vector<internal::BowTieUp> proposals = single_greedy_restarts(quads, 16);
  std::size_t first = 0;
  for (std::size_t i = 1; i < proposals.size(); ++i)
    if (counts(proposals[i]).second > counts(proposals[first]).second) first = i;
  const auto start = counts(proposals[first]);
  bool other_start_better = false;
  for (const internal::BowTieUp& proposal : proposals) other_start_better |= counts(proposal).first > start.first;
  EXPECT_TRUE(other_start_better) << "the test needs a proposal better than the start";
  internal::GlobalPairingStats stats;
  const auto improved = [&](std::size_t starts, std::uint64_t seed, bool every = false) {
    internal::BowTieUp up = proposals[first];
    stats = internal::improve_pairing_globally(
        quads, up, proposals,
        {.seed = seed, .annealing_moves_per_quad = 2, .starts = starts, .anneal_every_start = every});
    return up;
  };
  // Whether a is at least b: more internally paired, or as many and at least as many paired.
  const auto at_least = [](std::pair<std::size_t, std::size_t> a, std::pair<std::size_t, std::size_t> b) {
    return a.first > b.first || (a.first == b.first && a.second >= b.second);
  };
  for (std::uint64_t seed : {1u, 7u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const internal::BowTieUp one = improved(1, seed), four = improved(4, seed);
    const std::size_t tried_with_four = stats.tried_moves;
    const auto a = counts(one), b = counts(four);
    EXPECT_GE(a.first, start.first);
    EXPECT_GE(a.second, start.second);
    EXPECT_GE(b.first, start.first);
    EXPECT_GE(b.second, start.second);
    EXPECT_TRUE(at_least(b, a)) << "four starts " << b.first << " / " << b.second << ", one " << a.first << " / "
                                << a.second;
    EXPECT_EQ(four, improved(4, seed));
    // Every qualifying start annealed (GlobalPairingOptions::anneal_every_start): more annealing
    // here, never below the best other start alone, deterministic.
    const internal::BowTieUp every = improved(4, seed, true);
    EXPECT_GT(stats.tried_moves, tried_with_four) << "the test needs more than one other start annealed";
    const auto c = counts(every);
    EXPECT_GE(c.second, start.second);
    EXPECT_TRUE(at_least(c, b)) << "every start " << c.first << " / " << c.second << ", four " << b.first << " / "
                                << b.second;
    EXPECT_EQ(every, improved(4, seed, true));
  }
}

// The global pairing on several threads (GlobalPairingOptions::threads; the extraction on threads:
// test_pairing_threads.cpp). Every start annealed at once (anneal_every_start: up to four annealings
// run side by side), on the hand, where other starts qualify: the same pairing and the same moves.
TEST(GlobalPairingThreads, every_start_annealed_side_by_side_gives_the_same_pairing) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "hand_lowres_quadriflow.obj");
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  const std::vector<internal::BowTieUp> proposals = single_greedy_restarts(quads, 16);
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
TEST(GlobalPairingThreads, annealing_in_parts_gives_the_same_pairing_on_1_2_and_4_threads) {
  AUXMESH_SHARED_FILE_OR_SKIP(file, "horse_quad.obj");
  const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
  PairingOptions greedy_options;
  greedy_options.method = PairingMethod::greedy;
  const internal::BowTieUp start = pairing_of(quads, greedy_options);
  const auto improved = [&](std::size_t parts, std::size_t threads, internal::GlobalPairingStats& stats) {
    internal::BowTieUp up = start;
    stats = internal::improve_pairing_globally(quads, up, {},
                                               {.annealing_moves_per_quad = parts == 0 ? 0u : 10u,
                                                .threads = threads,
                                                .annealing_parts = parts,
                                                .annealing_quads_per_part = 500});
    return up;
  };
  const auto counts = [&](const internal::BowTieUp& up) { return paired_and_internally_paired(quads, up); };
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

// The improvement measured on the manifest's quad meshes (docs/performance.md, default seed):
// quads not internally paired, at most this many with the global pairing (measured, plus a
// margin), against greedy's. Skull is the one where the lost quads are halved; hand and koala
// meet issue 11's own targets (331 and 371) since starts = 4 is the default (362 and 444 with one
// start), so their bounds are those targets.
TEST(GlobalPairingAnnealing, lost_quads_on_real_meshes) {
  struct Row {
    const char* file;
    std::size_t greedy_lost, global_lost_at_most;  // measured global: 428, 325, 272, 490, 327, 368
  };
  for (const Row& row : {Row{"skull_low_resolution_quadriflow.obj", 952, 476}, Row{"blub_quadrangulated.obj", 564, 360},
                         Row{"hand_lowres_quadriflow.obj", 663, 331}, Row{"horse_quad.obj", 752, 520},
                         Row{"bunny_quadriflow.obj", 471, 350}, Row{"koala_low_resolution_quadriflow.obj", 743, 371}}) {
    SCOPED_TRACE(row.file);
    AUXMESH_SHARED_FILE_OR_SKIP(file, row.file);
    const Mesh quads = build_checked_mesh(read_polygon_soup(file), file.string());
    const PairingResult greedy = pair_with(quads, PairingMethod::greedy);
    const PairingResult global = pair_with(quads, PairingMethod::global);
    EXPECT_EQ(greedy.quads - greedy.internally_paired_quads, row.greedy_lost);
    EXPECT_LE(global.quads - global.internally_paired_quads, row.global_lost_at_most);
    EXPECT_GE(global.paired_quads, greedy.paired_quads);
    EXPECT_GE(global.internally_paired_upper_bound, global.internally_paired_quads);
  }
}

INSTANTIATE_TEST_SUITE_P(SharedData, GlobalPairingSharedMesh,
                         ::testing::ValuesIn(test::shared_meshes({"quad", "quad_dominant"})));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GlobalPairingSharedMesh);

}  // namespace
}  // namespace auxmesh
