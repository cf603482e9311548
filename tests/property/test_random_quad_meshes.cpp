// The property beyond the corpus, on 1000 random valid quad meshes (singular vertices, holes,
// thin parts, any genus, several components: tests/support/random_quad_mesh.h):
// - extract gives a valid bow tie mesh with the input's components, boundary loops and Euler
//   characteristic;
// - lattice (local repairs and CGAL autorefinement; the alpha wraps off, they take seconds to
//   minutes here) never fails with an internal error: it returns a printable solid or refuses
//   with "no valid solid" (how many it refuses is printed: docs/robustness.md).
#include "core/extract/extract_bow_ties.h"
#include "core/lattice/lattice.h"
#include "core/mesh/errors.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_measures.h"
#include "tests/support/commands.h"
#include "tests/support/expectations.h"
#include "tests/support/random_quad_mesh.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/helpers.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <exception>
#include <string>

namespace auxmesh::test {
namespace {

// Meshes per test case (ten cases, so that ctest runs them in parallel); fewer under the
// sanitizers, which are ten times slower.
int meshes_per_case() { return built_with_address_sanitizer() ? 4 : 100; }

class RandomQuadMeshes : public ::testing::TestWithParam<int> {};

TEST_P(RandomQuadMeshes, extract_keeps_the_topology_and_lattice_never_fails_internally) {
  const int count = meshes_per_case();
  int refused = 0;
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = std::uint64_t(GetParam()) * 1000 + std::uint64_t(i);
    const RandomQuadMesh random = random_quad_mesh(seed, 60);
    SCOPED_TRACE(random.description);
    Mesh quads;
    ASSERT_NO_THROW(quads = build_checked_mesh(random.soup, random.description));

    ExtractOptions extract;
    extract.pairing.restarts = 1 + int(seed % 4);
    extract.pairing.seed = seed;
    ExtractResult extracted;
    ASSERT_NO_THROW(extracted = extract_bow_ties(quads, extract));
    const Mesh& bow_ties = extracted.bow_tie_mesh;
    EXPECT_TRUE(CGAL::is_valid_polygon_mesh(bow_ties));
    test::expect_same_topology(quads, bow_ties);

    // Struts 0.4 to 1.2 mm wide and thick; the mesh 20 to 140 mm long, and at least 12 struts
    // across its thinnest side (thinner parts collide through the inside: a job for the wraps).
    LatticeOptions lattice;
    lattice.strut_width = 0.4 + 0.2 * double(seed % 5);
    lattice.strut_thickness = 0.4 + 0.2 * double((seed / 5) % 5);
    lattice.allow_wrap = false;
    lattice.allow_local_wrap = false;
    Mesh scaled = bow_ties;
    const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(scaled);
    const double shortest = std::min({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
    const double longest = longest_side(scaled);
    const double strut = std::max(lattice.strut_width, lattice.strut_thickness);
    const double size =
        std::max(20.0 + double(seed % 7) * 20, 12 * strut * longest / std::max(shortest, 1e-3 * longest));
    scale_about_origin(scaled, size / longest);
    try {
      const LatticeResult result = build_lattice(scaled, lattice);
      EXPECT_TRUE(result.check.printable());
      EXPECT_GT(result.check.volume, 0);
      EXPECT_EQ(result.check.pieces, result.input_components);
    } catch (const TopologyError& error) {
      const std::string message = error.what();
      EXPECT_EQ(message.find("internal error"), std::string::npos) << message;
      ++refused;
    } catch (const std::exception& error) {
      ADD_FAILURE() << "lattice (width " << lattice.strut_width << ", thickness " << lattice.strut_thickness
                    << "): " << error.what();
    }
  }
  std::printf("%d of %d lattices refused without the alpha wraps\n", refused, count);
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomQuadMeshes, ::testing::Range(0, 10));

}  // namespace
}  // namespace auxmesh::test
