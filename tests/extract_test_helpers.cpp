#include "extract_test_helpers.h"

#include <cmath>
#include <numbers>
#include <queue>
#include <vector>

namespace auxmesh::testing {

namespace {

Mesh grid_mesh(int width, int height, bool periodic) {
  Mesh mesh;
  const int columns = periodic ? width : width + 1, rows = periodic ? height : height + 1;
  std::vector<Vertex> v;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < columns; ++i) {
      if (!periodic) {
        v.push_back(mesh.add_vertex(Point(i, j, 0)));
        continue;
      }
      const double a = 2 * std::numbers::pi * i / width, b = 2 * std::numbers::pi * j / height;
      const double r = 3 + std::cos(b);
      v.push_back(mesh.add_vertex(Point(r * std::cos(a), r * std::sin(a), std::sin(b))));
    }
  auto at = [&](int i, int j) { return v[(j % rows) * columns + (i % columns)]; };
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
  return mesh;
}

long components(const Mesh& m) {
  std::vector<char> seen(m.num_faces(), 0);
  long count = 0;
  for (Face f : m.faces()) {
    if (seen[f.idx()]) continue;
    ++count;
    std::queue<Face> todo;
    todo.push(f);
    seen[f.idx()] = 1;
    while (!todo.empty()) {
      const Face g = todo.front();
      todo.pop();
      for (Halfedge h : CGAL::halfedges_around_face(m.halfedge(g), m)) {
        const Halfedge o = m.opposite(h);
        if (m.is_border(o) || seen[m.face(o).idx()]) continue;
        seen[m.face(o).idx()] = 1;
        todo.push(m.face(o));
      }
    }
  }
  return count;
}

long boundary_loops(const Mesh& m) {
  std::vector<char> seen(m.num_halfedges(), 0);
  long count = 0;
  for (Halfedge h : m.halfedges()) {
    if (!m.is_border(h) || seen[h.idx()]) continue;
    ++count;
    for (Halfedge g = h; !seen[g.idx()]; g = m.next(g)) seen[g.idx()] = 1;
  }
  return count;
}

long euler(const Mesh& m) {
  return long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces());
}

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

Mesh torus_grid(int width, int height) { return grid_mesh(width, height, true); }
Mesh plane_grid(int width, int height) { return grid_mesh(width, height, false); }

void expect_valid_bow_tie_mesh(const Mesh& input, const Mesh& out) {
  ASSERT_TRUE(out.is_valid(false));
  for (Vertex v : out.vertices()) {
    // One fan per vertex: walking around it visits every incident halfedge.
    std::size_t around = 0;
    for (Halfedge h : CGAL::halfedges_around_target(out.halfedge(v), out)) { (void)h; ++around; }
    EXPECT_EQ(around, out.degree(v));
  }
  EXPECT_EQ(components(out), components(input));
  EXPECT_EQ(boundary_loops(out), boundary_loops(input));
  EXPECT_EQ(euler(out), euler(input));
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
