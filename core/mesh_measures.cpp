#include "core/mesh_measures.h"

#include <cmath>

namespace auxmesh {
namespace {

// Calls triangle(a, b, c) for every triangle of the face's fan from its first corner.
template <typename TriangleFunction>
void for_each_fan_triangle(const Mesh& mesh, Face f, TriangleFunction triangle) {
  const Halfedge first = mesh.halfedge(f);
  const Point& a = mesh.point(mesh.source(first));
  for (Halfedge h = mesh.next(first); mesh.target(h) != mesh.source(first); h = mesh.next(h))
    triangle(a, mesh.point(mesh.source(h)), mesh.point(mesh.target(h)));
}

}  // namespace

double face_area(const Mesh& mesh, Face f) {
  double area = 0;
  for_each_fan_triangle(mesh, f, [&](const Point& a, const Point& b, const Point& c) {
    area += std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) / 2;
  });
  return area;
}

double surface_area(const Mesh& mesh) {
  double area = 0;
  for (Face f : mesh.faces()) area += face_area(mesh, f);
  return area;
}

double signed_volume(const Mesh& mesh) {
  double volume = 0;
  for (Face f : mesh.faces())
    for_each_fan_triangle(mesh, f, [&](const Point& a, const Point& b, const Point& c) {
      volume += CGAL::scalar_product(a - CGAL::ORIGIN, CGAL::cross_product(b - CGAL::ORIGIN, c - CGAL::ORIGIN)) / 6;
    });
  return volume;
}

}  // namespace auxmesh
