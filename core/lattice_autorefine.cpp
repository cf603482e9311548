// The autorefinement step of build_lattice, in its own file: CGAL's corefinement is heavy to compile.
#include "core/lattice_construction.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>

#include <exception>
#include <iterator>

namespace auxmesh::lattice_detail {
namespace {

// Fraction of the way to its neighbours' centroid each copy of a pinched vertex moves.
constexpr double pinch_separation = 0.01;

// The union pinches where two parts touch in a single vertex (an intersection curve ends there):
// each umbrella gets its own copy of the vertex, moved slightly towards its own neighbours so
// that the parts no longer touch (check_solid judges the result).
void separate_pinched_vertices(Mesh& mesh) {
  std::vector<std::vector<Vertex>> pinched;
  CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices(
      mesh, CGAL::parameters::output_iterator(std::back_inserter(pinched)));
  for (const std::vector<Vertex>& copies : pinched) {
    std::vector<Point> moved;
    for (Vertex v : copies) {
      Vector sum(0, 0, 0);
      double count = 0;
      for (Vertex w : CGAL::vertices_around_target(mesh.halfedge(v), mesh)) {
        sum = sum + (mesh.point(w) - CGAL::ORIGIN);
        ++count;
      }
      const Point& p = mesh.point(v);
      moved.push_back(p + ((CGAL::ORIGIN + sum / count) - p) * pinch_separation);
    }
    for (std::size_t i = 0; i < copies.size(); ++i) mesh.point(copies[i]) = moved[i];
  }
}

}  // namespace

std::optional<Mesh> autorefine_union(const Mesh& triangles) {
  Mesh refined = triangles;
  try {
    if (!CGAL::Polygon_mesh_processing::experimental::autorefine_and_remove_self_intersections(refined))
      return std::nullopt;
  } catch (const std::exception&) {  // triple intersections of coplanar triangles, CGAL failures
    return std::nullopt;
  }
  refined.collect_garbage();
  separate_pinched_vertices(refined);
  for (Vertex v : refined.vertices()) refined.point(v) = float_point(refined.point(v));
  return refined;
}

}  // namespace auxmesh::lattice_detail
