#include "tests/support/meshes.h"

#include "core/mesh/models.h"
#include "tests/support/pattern.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace auxmesh::test {

PolygonSoup make_soup(std::vector<std::array<double, 3>> points, std::vector<std::vector<std::size_t>> faces) {
  return PolygonSoup{std::move(points), std::move(faces)};
}

PolygonSoup cube_soup() {
  return make_soup({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                   {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}});
}

// An octahedron subdivided n times and pushed onto the sphere.
PolygonSoup sphere_soup(int levels, double radius) {
  PolygonSoup s{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}},
                {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> middle;
    auto mid = [&](std::size_t a, std::size_t b) {
      auto [it, added] = middle.try_emplace({std::min(a, b), std::max(a, b)}, s.points.size());
      if (added) {
        std::array<double, 3> p;
        for (int i = 0; i < 3; ++i) p[i] = 0.5 * (s.points[a][i] + s.points[b][i]);
        s.points.push_back(p);
      }
      return it->second;
    };
    std::vector<std::vector<std::size_t>> faces;
    for (const auto& f : s.faces) {
      const std::size_t ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      faces.push_back({f[0], ab, ca});
      faces.push_back({ab, f[1], bc});
      faces.push_back({ca, bc, f[2]});
      faces.push_back({ab, bc, ca});
    }
    s.faces = std::move(faces);
  }
  for (auto& p : s.points) {
    const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (double& c : p) c *= radius / n;
  }
  return s;
}

PolygonSoup joined_soups(PolygonSoup a, const PolygonSoup& b, const std::array<double, 3>& shift) {
  const std::size_t offset = a.points.size();
  for (const auto& p : b.points) a.points.push_back({p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]});
  for (auto face : b.faces) {
    for (auto& v : face) v += offset;
    a.faces.push_back(face);
  }
  return a;
}

Mesh mesh_from_polygons(const std::vector<Polygon>& polygons,
                        const std::function<std::array<long long, 3>(const Point&)>& key) {
  Mesh mesh;
  std::map<std::array<long long, 3>, Vertex> by_key;
  std::map<Point, Vertex> by_point;
  for (const Polygon& polygon : polygons) {
    std::vector<Vertex> corners;
    for (const Point& p : polygon) {
      if (key) {
        auto [it, added] = by_key.try_emplace(key(p), Vertex());
        if (added) it->second = mesh.add_vertex(p);
        corners.push_back(it->second);
      } else {
        auto [it, added] = by_point.try_emplace(p, Vertex());
        if (added) it->second = mesh.add_vertex(p);
        corners.push_back(it->second);
      }
    }
    EXPECT_NE(mesh.add_face(corners), Mesh::null_face()) << "test mesh is not a valid polygon mesh";
  }
  return mesh;
}

Mesh triangulated_box(const Point& low, const Vector& size, bool inward) {
  Mesh mesh;
  std::array<Vertex, 8> v;
  for (int i = 0; i < 8; ++i)
    v[i] = mesh.add_vertex(low + Vector((i & 1) ? size.x() : 0, (i & 2) ? size.y() : 0, (i & 4) ? size.z() : 0));
  const int triangles[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : triangles)
    inward ? mesh.add_face(v[t[0]], v[t[2]], v[t[1]]) : mesh.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return mesh;
}

Mesh quad_cube(int n, double size) {
  std::vector<Polygon> squares;
  const double h = size / n;
  // Each side: origin corner o, in-plane axes a, b with a x b pointing outwards.
  const std::array<std::array<Vector, 3>, 6> sides = {{
      {Vector(0, 0, 0), Vector(0, 1, 0), Vector(1, 0, 0)},     // z = 0, normal -z
      {Vector(0, 0, size), Vector(1, 0, 0), Vector(0, 1, 0)},  // z = size, +z
      {Vector(0, 0, 0), Vector(1, 0, 0), Vector(0, 0, 1)},     // y = 0, -y
      {Vector(0, size, 0), Vector(0, 0, 1), Vector(1, 0, 0)},  // y = size, +y
      {Vector(0, 0, 0), Vector(0, 0, 1), Vector(0, 1, 0)},     // x = 0, -x
      {Vector(size, 0, 0), Vector(0, 1, 0), Vector(0, 0, 1)},  // x = size, +x
  }};
  for (const auto& side : sides) {
    const Vector &o = side[0], &a = side[1], &b = side[2];  // not a structured binding: clang 14 cannot capture one
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const auto corner = [&](int di, int dj) { return CGAL::ORIGIN + o + a * ((i + di) * h) + b * ((j + dj) * h); };
        squares.push_back({corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)});
      }
  }
  return mesh_from_polygons(squares);
}

namespace {

// The bow tie cells of K x H bow ties (and their internal bow ties) on `model`, a lattice of
// points (i, j) = vertex j * columns + i as core/mesh/models.h lays them out, periodic around
// (i) and along (j) as the model is. Corners are identified in grid coordinates (multiples of
// 1/8) modulo the periods, so a closed model gives a closed bow tie mesh.
Mesh bow_ties_on(const Mesh& model, int K, int H, bool periodic_around, bool periodic_along) {
  const int columns = periodic_around ? 2 * K : 2 * K + 1, rows = periodic_along ? H : H + 1;
  const auto wrapped = [](long long value, long long period) { return ((value % period) + period) % period; };
  const auto grid_key = [&](const Flat& corner) {
    long long gx = std::llround(8 * corner[0]), gy = std::llround(8 * corner[1]);
    if (periodic_around) gx = wrapped(gx, 8LL * columns);
    if (periodic_along) gy = wrapped(gy, 8LL * rows);
    return std::array<long long, 3>{gx, gy, 0};
  };
  const auto point = [&](long long i, long long j) {
    if (periodic_around) i = wrapped(i, columns);
    if (periodic_along) j = wrapped(j, rows);
    return model.point(Vertex(static_cast<Mesh::size_type>(j * columns + i)));
  };
  const auto place = [&](const Flat& corner) {
    const long long i = std::llround(corner[0]), j = static_cast<long long>(std::floor(corner[1]));
    const double fraction = corner[1] - double(j);
    const Point low = point(i, j);
    return fraction == 0 ? low : low + fraction * (point(i, j + 1) - low);
  };
  std::map<Point, std::array<long long, 3>> key_of;
  std::vector<Polygon> polygons;
  const auto add = [&](const Cell& cell) {
    Polygon polygon;
    for (const Flat& corner : cell) {
      polygon.push_back(place(corner));
      key_of[polygon.back()] = grid_key(corner);
    }
    polygons.push_back(polygon);
  };
  for (int j = 0; j < H; ++j)
    for (int k = 0; k < K; ++k) {
      add(method_bow_tie(k, j));
      if ((periodic_around || k > 0) && (periodic_along || j + 1 < H)) add(method_internal_bow_tie(k, j));
    }
  return mesh_from_polygons(polygons, [&](const Point& p) { return key_of.at(p); });
}

}  // namespace

Mesh bow_tie_patch(int K, int H, double side) { return bow_ties_on(make_grid(2 * K, H, side), K, H, false, false); }

Mesh bow_tie_cylinder(int K, int H, double radius, double height) {
  return bow_ties_on(make_cylinder(2 * K, H, radius, height), K, H, true, false);
}

Mesh bow_tie_torus(int K, int H, double major_radius, double minor_radius) {
  return bow_ties_on(make_torus(2 * K, H, major_radius, minor_radius), K, H, true, true);
}

}  // namespace auxmesh::test
