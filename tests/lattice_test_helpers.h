// Polygon meshes built in code for the lattice, solid-check and estimate tests, and check
// helpers that make each test read like its claim.
#pragma once

#include "core/mesh_types.h"
#include "core/solid_check.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <vector>

namespace auxmesh::test {

using Polygon = std::vector<Point>;

// Faces given by their corner points (counter-clockwise from outside); corners with equal
// keys are one vertex. The key defaults to the point itself (exact coordinates).
inline Mesh mesh_from_polygons(const std::vector<Polygon>& polygons,
                               const std::function<std::array<long long, 3>(const Point&)>& key = {}) {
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

// Flat W x H grid of squares of side `side` in z = 0, normal +z.
inline Mesh flat_grid(int width, int height, double side) {
  std::vector<Polygon> squares;
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i)
      squares.push_back({Point(i * side, j * side, 0), Point((i + 1) * side, j * side, 0),
                         Point((i + 1) * side, (j + 1) * side, 0), Point(i * side, (j + 1) * side, 0)});
  return mesh_from_polygons(squares);
}

// The bow tie and internal bow tie cells of ../shared/method.md ("exact geometry on a regular
// grid"), in grid units, before any mapping: bow ties of quads (2k, j), (2k+1, j) for k < K,
// j < H and the internal bow ties between them (centred on (2k, j+1)) where `internal(k, j)`.
inline std::vector<std::vector<std::array<double, 2>>> bow_tie_cells(int K, int H,
                                                                     const std::function<bool(int, int)>& internal) {
  std::vector<std::vector<std::array<double, 2>>> cells;
  for (int j = 0; j < H; ++j)
    for (int k = 0; k < K; ++k) {
      const double x = 2.0 * k, y = j;
      cells.push_back({{x, y + 1.0 / 8}, {x + 1, y + 3.0 / 8}, {x + 2, y + 1.0 / 8},
                       {x + 2, y + 7.0 / 8}, {x + 1, y + 5.0 / 8}, {x, y + 7.0 / 8}});
      if (internal(k, j))
        cells.push_back({{x - 1, y + 5.0 / 8}, {x, y + 7.0 / 8}, {x + 1, y + 5.0 / 8},
                         {x + 1, y + 11.0 / 8}, {x, y + 9.0 / 8}, {x - 1, y + 11.0 / 8}});
    }
  return cells;
}

// Flat open patch of K x H bow ties and their internal bow ties, grid unit `side` mm.
inline Mesh bow_tie_patch(int K, int H, double side) {
  std::vector<Polygon> polygons;
  for (const auto& cell : bow_tie_cells(K, H, [&](int k, int j) { return k > 0 && j + 1 < H; })) {
    Polygon polygon;
    for (const auto& [x, y] : cell) polygon.emplace_back(x * side, y * side, 0);
    polygons.push_back(polygon);
  }
  return mesh_from_polygons(polygons);
}

// The bow tie grid wrapped onto a torus (closed) or a cylinder (open, H rings): 2K quads
// around, H along. Vertices are identified in grid coordinates (multiples of 1/8) modulo
// the periods, so the mesh closes exactly as the periodic grid of method.md does.
inline Mesh bow_tie_tube(int K, int H, bool closed, double major_radius, double minor_radius) {
  const int W = 2 * K;
  std::vector<Polygon> polygons;
  const auto place = [&](double x, double y) {
    const double u = 2 * std::numbers::pi * x / W;
    if (!closed) return Point(minor_radius * std::cos(u), minor_radius * std::sin(u), y * major_radius / H);
    const double v = 2 * std::numbers::pi * y / H;
    const double ring = major_radius + minor_radius * std::cos(v);
    return Point(ring * std::cos(u), ring * std::sin(u), minor_radius * std::sin(v));
  };
  const auto grid_key = [&](double x, double y) {
    const long long period_x = 8LL * W, period_y = 8LL * H;
    const long long gx = ((std::llround(8 * x) % period_x) + period_x) % period_x;
    long long gy = std::llround(8 * y);
    if (closed) gy = ((gy % period_y) + period_y) % period_y;
    return std::array<long long, 3>{gx, gy, 0};
  };
  std::map<Point, std::array<long long, 3>> key_of;
  for (const auto& cell : bow_tie_cells(K, H, [&](int, int j) { return closed || j + 1 < H; })) {
    Polygon polygon;
    for (const auto& [x, y] : cell) {
      polygon.push_back(place(x, y));
      key_of[polygon.back()] = grid_key(x, y);
    }
    polygons.push_back(polygon);
  }
  return mesh_from_polygons(polygons, [&](const Point& p) { return key_of.at(p); });
}

// Closed cube [0, size]^3 with n x n squares per side, outward.
inline Mesh quad_cube(int n, double size) {
  std::vector<Polygon> squares;
  const double h = size / n;
  // Each side: origin corner o, in-plane axes a, b with a x b pointing outwards.
  const std::array<std::array<Vector, 3>, 6> sides = {{
      {Vector(0, 0, 0), Vector(0, 1, 0), Vector(1, 0, 0)},          // z = 0, normal -z
      {Vector(0, 0, size), Vector(1, 0, 0), Vector(0, 1, 0)},       // z = size, +z
      {Vector(0, 0, 0), Vector(1, 0, 0), Vector(0, 0, 1)},          // y = 0, -y
      {Vector(0, size, 0), Vector(0, 0, 1), Vector(1, 0, 0)},       // y = size, +y
      {Vector(0, 0, 0), Vector(0, 0, 1), Vector(0, 1, 0)},          // x = 0, -x
      {Vector(size, 0, 0), Vector(0, 1, 0), Vector(0, 0, 1)},       // x = size, +x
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

// Area of the mitred offset of a simple counter-clockwise polygon by d (negative: inwards),
// valid while no edge vanishes: A + P d + d^2 sum tan(turn/2).
inline double mitred_offset_area(const std::vector<std::array<double, 2>>& polygon, double d) {
  double area = 0, perimeter = 0, tangents = 0;
  const std::size_t k = polygon.size();
  for (std::size_t i = 0; i < k; ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % k];
    const auto& o = polygon[(i + k - 1) % k];
    area += (p[0] * q[1] - q[0] * p[1]) / 2;
    perimeter += std::hypot(q[0] - p[0], q[1] - p[1]);
    const double turn = std::atan2((p[0] - o[0]) * (q[1] - p[1]) - (p[1] - o[1]) * (q[0] - p[0]),
                                   (p[0] - o[0]) * (q[0] - p[0]) + (p[1] - o[1]) * (q[1] - p[1]));
    tangents += std::tan(turn / 2);
  }
  return area + perimeter * d + d * d * tangents;
}

inline void expect_printable(const SolidCheck& check) {
  EXPECT_TRUE(check.triangles);
  EXPECT_TRUE(check.closed);
  EXPECT_TRUE(check.manifold);
  EXPECT_FALSE(check.self_intersecting);
  EXPECT_TRUE(check.bounds_volume);
  EXPECT_TRUE(check.outward_oriented);
  EXPECT_GT(check.volume, 0);
}

// Verified again here, independently of what build_lattice reported.
inline void expect_valid_solid(const Mesh& solid) {
  const SolidCheck check = check_solid(solid);
  expect_printable(check);
}

}  // namespace auxmesh::test
