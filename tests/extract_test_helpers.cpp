#include "extract_test_helpers.h"

#include "core/mesh_topology.h"
#include "core/models.h"

#include <cmath>

namespace auxmesh::testing {

namespace {

Vector newell(const Mesh& m, Face f) {
  Vector n(0, 0, 0);
  for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
    const Point &p = m.point(m.source(h)), &q = m.point(m.target(h));
    n = n + Vector((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                   (p.x() - q.x()) * (p.y() + q.y()));
  }
  return n;
}

}  // namespace

Mesh torus_grid(int width, int height) { return make_torus(width, height, 3.0, 1.0); }

void expect_valid_bow_tie_mesh(const Mesh& input, const Mesh& out) {
  ASSERT_TRUE(out.is_valid(false));
  for (Vertex v : out.vertices()) {
    // One fan per vertex: walking around it visits every incident halfedge.
    std::size_t around = 0;
    for (Halfedge h : CGAL::halfedges_around_target(out.halfedge(v), out)) { (void)h; ++around; }
    EXPECT_EQ(around, out.degree(v));
  }
  const TopologyStats before = topology_stats(input), after = topology_stats(out);
  EXPECT_EQ(after.components, before.components);
  EXPECT_EQ(after.boundary_loops, before.boundary_loops);
  EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
  ASSERT_TRUE((out.property_map<Face, FaceKind>(prop::face_kind).second));
  const auto origin = out.property_map<Vertex, Vertex>(prop::origin_vertex).first;
  std::size_t thin = 0, flipped = 0;
  for (Face f : out.faces()) {
    const Vector n = newell(out, f);
    double longest = 0;
    // Flipped: against every input face at its corners' origins (one agreeing face is
    // enough, since an edge gap at a sharp crease lies in one face only).
    bool agrees = false;
    for (Halfedge h : CGAL::halfedges_around_face(out.halfedge(f), out)) {
      longest = std::max(longest, CGAL::squared_distance(out.point(out.source(h)), out.point(out.target(h))));
      const Vertex source = origin[out.target(h)];
      for (Halfedge g : CGAL::halfedges_around_target(input.halfedge(source), input))
        if (!input.is_border(g)) agrees = agrees || n * newell(input, input.face(g)) > 0;
    }
    if (std::sqrt(n.squared_length()) <= 1e-6 * longest) ++thin;
    if (!agrees) ++flipped;
  }
  EXPECT_EQ(thin, 0u) << "faces of (near) zero area";
  EXPECT_EQ(flipped, 0u) << "faces oriented against the input surface";
}

}  // namespace auxmesh::testing
