// The global pairing's flat copy of the connectivity walks as the Surface_mesh does (every
// accessor, the faces' halfedge order, the stripe walks and corner moves on a real pairing), and
// the internal bow tie sites a Pairing keeps for the bow tie mesh are those of its pairing.
#include "core/extract/find_bow_tie_pairing.h"
#include "core/extract/internal/bow_tie_corners.h"
#include "core/extract/internal/flat_connectivity.h"
#include "core/extract/internal/stripe_walk.h"

#include "core/mesh/mesh_check.h"
#include "core/mesh/models.h"
#include "tests/support/random_quad_mesh.h"

#include <CGAL/boost/graph/iterator.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace auxmesh {
namespace {

// Quad meshes with borders, singular vertices and several components, and the built-in models.
std::vector<std::pair<std::string, Mesh>> test_meshes() {
  std::vector<std::pair<std::string, Mesh>> meshes;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    const test::RandomQuadMesh random = test::random_quad_mesh(seed, 200);
    meshes.emplace_back(random.description, build_checked_mesh(random.soup, random.description));
  }
  for (const std::string& name : model_names()) meshes.emplace_back(name, make_model(name, 7, 5));
  return meshes;
}

TEST(FlatConnectivity, walks_as_the_surface_mesh) {
  for (const auto& [name, mesh] : test_meshes()) {
    SCOPED_TRACE(name);
    const internal::FlatConnectivity flat(mesh);
    for (Halfedge h : mesh.halfedges()) {
      ASSERT_EQ(flat.next(h), mesh.next(h));
      ASSERT_EQ(flat.prev(h), mesh.prev(h));
      ASSERT_EQ(flat.opposite(h), mesh.opposite(h));
      ASSERT_EQ(flat.target(h), mesh.target(h));
      ASSERT_EQ(flat.source(h), mesh.source(h));
      ASSERT_EQ(flat.face(h), mesh.face(h));
      ASSERT_EQ(flat.is_border(h), mesh.is_border(h));
      ASSERT_EQ(flat.edge(h), mesh.edge(h));
    }
    for (Face f : mesh.faces()) {
      ASSERT_EQ(flat.halfedge(f), mesh.halfedge(f));
      std::vector<Halfedge> a, b;
      for (Halfedge h : flat.halfedges_around_face(f)) a.push_back(h);
      for (Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) b.push_back(h);
      ASSERT_EQ(a, b);
    }
    // The walks of a real pairing, on either mesh.
    const Pairing pairing = find_bow_tie_pairing(mesh);
    internal::BowTieUp up(mesh.number_of_faces());
    for (Face f : mesh.faces()) up[f.idx()] = pairing.up(f);
    for (Face f : mesh.faces()) {
      const Halfedge h = up[f.idx()];
      if (h == Halfedge()) continue;
      ASSERT_EQ(internal::step_up(flat, h), internal::step_up(mesh, h));
      ASSERT_EQ(internal::step_down(flat, h), internal::step_down(mesh, h));
      ASSERT_EQ(internal::stripe_left(flat, h), internal::stripe_left(mesh, h));
      ASSERT_EQ(internal::stripe_right(flat, h), internal::stripe_right(mesh, h));
      for (Halfedge k : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
        ASSERT_EQ(internal::corner_move(flat, up, f, mesh.target(k)),
                  internal::corner_move(mesh, up, f, mesh.target(k)));
        ASSERT_EQ(internal::on_shared_edge(flat, up, k), internal::on_shared_edge(mesh, up, k));
      }
    }
  }
}

TEST(FlatConnectivity, kept_internal_bow_tie_sites_are_those_of_the_pairing) {
  for (const auto& [name, mesh] : test_meshes())
    for (PairingMethod method : {PairingMethod::greedy, PairingMethod::global}) {
      SCOPED_TRACE(name + " " + to_string(method));
      PairingOptions options;
      options.method = method;
      const Pairing pairing = find_bow_tie_pairing(mesh, options);
      internal::BowTieUp up(mesh.number_of_faces());
      for (Face f : mesh.faces()) up[f.idx()] = pairing.up(f);
      const std::vector<internal::InternalBowTieSite> expected = internal::find_internal_bow_tie_sites(mesh, up);
      const std::vector<internal::InternalBowTieSite>& kept = pairing.internal_bow_tie_sites();
      ASSERT_EQ(kept.size(), expected.size());
      std::size_t below = 0;
      for (std::size_t i = 0; i < kept.size(); ++i) {
        EXPECT_EQ(kept[i].center, expected[i].center);
        for (int k = 0; k < 2; ++k) {
          EXPECT_EQ(kept[i].edges[k], expected[i].edges[k]);
          EXPECT_EQ(kept[i].below[k], expected[i].below[k]);
          below += kept[i].below[k] != Face() ? 1 : 0;
        }
      }
      EXPECT_EQ(below, pairing.counts().internally_paired_quads);
    }
}

}  // namespace
}  // namespace auxmesh
