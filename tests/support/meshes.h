// Meshes and soups built in code for the tests, beyond the models of core/mesh/models.h (grids,
// cylinders and tori come from there, as a Mesh or as polygon_soup_of(make_grid(...))): a
// cube and boxes, meshes given by their polygons, and the bow tie meshes of docs/method.md laid
// on a grid, a cylinder or a torus.
#pragma once

#include "core/mesh/mesh_types.h"
#include "core/mesh/polygon_soup.h"

#include <array>
#include <functional>
#include <vector>

namespace auxmesh::test {

PolygonSoup make_soup(std::vector<std::array<double, 3>> points, std::vector<std::vector<std::size_t>> faces);

// Unit cube [0,1]^3 as 6 quads oriented outwards.
PolygonSoup cube_soup();

// An octahedron subdivided `levels` times (each triangle into four) and pushed onto the sphere:
// vertices of valence 4 (the octahedron's six) and 6.
PolygonSoup sphere_soup(int levels, double radius);

// Both soups in one (b's vertices numbered after a's), b moved by `shift`.
PolygonSoup joined_soups(PolygonSoup a, const PolygonSoup& b, const std::array<double, 3>& shift);

using Polygon = std::vector<Point>;

// Faces given by their corner points (counter-clockwise from outside); corners with equal
// keys are one vertex. The key defaults to the point itself (exact coordinates).
Mesh mesh_from_polygons(const std::vector<Polygon>& polygons,
                        const std::function<std::array<long long, 3>(const Point&)>& key = {});

// Axis-aligned box [low, low + size] of 12 triangles, outward unless `inward`; vertex i is
// low + (i & 1 ? x : 0, i & 2 ? y : 0, i & 4 ? z : 0) of the size.
Mesh triangulated_box(const Point& low, const Vector& size, bool inward = false);

// Closed cube [0, size]^3 with n x n squares per side, outward.
Mesh quad_cube(int n, double size);

// The bow tie meshes of docs/method.md (method_bow_tie, method_internal_bow_tie: K bow ties
// around, H along, no gap faces) laid on a model's quads: a cell corner (x, y) lies on the
// model's edge from point (x, floor y) to (x, floor y + 1), at the fraction y - floor y.
// Flat open patch on make_grid(2K, H, side); internal bow ties only between its bow ties.
Mesh bow_tie_patch(int K, int H, double side);
// Open tube on make_cylinder(2K, H, radius, height); internal bow ties between its H rows.
Mesh bow_tie_cylinder(int K, int H, double radius, double height);
// Closed, on make_torus(2K, H, major_radius, minor_radius).
Mesh bow_tie_torus(int K, int H, double major_radius, double minor_radius);

}  // namespace auxmesh::test
