// The union steps of build_lattice (autorefinement, local wrap), in their own file: CGAL's
// corefinement is heavy to compile.
#include "core/lattice/internal/construction.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <iterator>
#include <utility>
#include <vector>

namespace auxmesh::internal {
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

// Faces below this area, as a fraction of the squared bounding box diagonal, are refused as
// degenerate by readers (core/mesh_check.cpp); the union's slivers are removed below the larger one.
constexpr double degenerate_area_fraction = 1e-12;
constexpr double sliver_area_fraction = 1e-10;

double squared_diagonal(const Mesh& mesh) {
  const CGAL::Bbox_3 box = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  return CGAL::square(box.x_span()) + CGAL::square(box.y_span()) + CGAL::square(box.z_span());
}

double squared_area(const Mesh& mesh, Face f) {
  const Halfedge h = mesh.halfedge(f);
  return CGAL::squared_area(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                            mesh.point(mesh.target(mesh.next(h))));
}

// Corefinement leaves slivers where intersection curves pass near vertices: CGAL collapses or
// flips them away (only those faces; check_solid judges the result).
void remove_slivers(Mesh& mesh) {
  const double diagonal2 = squared_diagonal(mesh);
  const double smallest = CGAL::square(sliver_area_fraction * diagonal2);
  std::vector<Face> slivers;
  for (Face f : mesh.faces())
    if (squared_area(mesh, f) < smallest) slivers.push_back(f);
  if (slivers.empty()) return;
  // Needle ratio 1: every sliver, needle or tiny, loses its shortest edge when it is that short.
  const double short_edge = std::sqrt(sliver_area_fraction * diagonal2);
  CGAL::Polygon_mesh_processing::experimental::remove_almost_degenerate_faces(
      slivers, mesh, std::cos(CGAL_PI * 179 / 180), 1.0, short_edge);
  mesh.collect_garbage();
}

// Compacts a union, removes its slivers, separates its pinched vertices and rounds it to float;
// nullopt when a face a reader would call degenerate is left.
std::optional<Mesh> finish_union(Mesh& united) {
  united.collect_garbage();
  remove_slivers(united);
  separate_pinched_vertices(united);
  for (Vertex v : united.vertices()) united.point(v) = float_point(united.point(v));
  const double smallest = CGAL::square(degenerate_area_fraction * squared_diagonal(united));
  for (Face f : united.faces())
    if (!(squared_area(united, f) >= smallest)) return std::nullopt;
  return std::move(united);
}

}  // namespace

namespace {

// The refined mesh as bytes: vertex count, face count, 3 doubles per vertex, 3 indices per face.
std::vector<char> serialized(const Mesh& mesh) {
  std::vector<char> bytes;
  const auto put = [&](const void* data, std::size_t size) {
    const std::size_t at = bytes.size();
    bytes.resize(at + size);
    std::memcpy(bytes.data() + at, data, size);
  };
  const std::uint64_t counts[2] = {mesh.number_of_vertices(), mesh.number_of_faces()};
  put(counts, sizeof counts);
  std::vector<std::uint64_t> index(mesh.num_vertices());
  std::uint64_t next = 0;
  for (Vertex v : mesh.vertices()) {
    index[v.idx()] = next++;
    const double xyz[3] = {mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()};
    put(xyz, sizeof xyz);
  }
  for (Face f : mesh.faces()) {
    std::uint64_t corners[3] = {0, 0, 0};
    int k = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
      if (k < 3) corners[k++] = index[v.idx()];
    put(corners, sizeof corners);
  }
  return bytes;
}

std::optional<Mesh> deserialized(const std::vector<char>& bytes) {
  std::size_t at = 0;
  const auto get = [&](void* data, std::size_t size) {
    if (at + size > bytes.size()) return false;
    std::memcpy(data, bytes.data() + at, size);
    at += size;
    return true;
  };
  std::uint64_t counts[2];
  if (!get(counts, sizeof counts)) return std::nullopt;
  Mesh mesh;
  std::vector<Vertex> vertex(counts[0]);
  for (auto& v : vertex) {
    double xyz[3];
    if (!get(xyz, sizeof xyz)) return std::nullopt;
    v = mesh.add_vertex(Point(xyz[0], xyz[1], xyz[2]));
  }
  for (std::uint64_t i = 0; i < counts[1]; ++i) {
    std::uint64_t c[3];
    if (!get(c, sizeof c) || c[0] >= counts[0] || c[1] >= counts[0] || c[2] >= counts[0]) return std::nullopt;
    if (mesh.add_face(vertex[c[0]], vertex[c[1]], vertex[c[2]]) == Face()) return std::nullopt;
  }
  return mesh;
}

// CGAL 5.5's autorefinement can crash (a segmentation fault, not an exception) on inputs with
// nearly coplanar or nearly degenerate triangles: fandisk's lattice at 100 mm after its float
// rounding, degenerate triangles before (found by the random-mesh property test). It runs in a
// child process, so that a crash there only means "no union".
std::optional<Mesh> autorefined_in_child(const Mesh& triangles) {
  int channel[2];
  if (pipe(channel) != 0) return std::nullopt;
  const pid_t child = fork();
  if (child < 0) {
    close(channel[0]);
    close(channel[1]);
    return std::nullopt;
  }
  if (child == 0) {
    close(channel[0]);
    int status = 1;
    try {
      Mesh refined = triangles;
      if (CGAL::Polygon_mesh_processing::experimental::autorefine_and_remove_self_intersections(refined)) {
        refined.collect_garbage();
        const std::vector<char> bytes = serialized(refined);
        std::size_t written = 0;
        while (written < bytes.size()) {
          const ssize_t n = write(channel[1], bytes.data() + written, bytes.size() - written);
          if (n <= 0) break;
          written += std::size_t(n);
        }
        status = written == bytes.size() ? 0 : 1;
      }
    } catch (...) {  // triple intersections of coplanar triangles, CGAL failures
    }
    close(channel[1]);
    _exit(status);
  }
  close(channel[1]);
  std::vector<char> bytes;
  char buffer[1 << 16];
  for (ssize_t n; (n = read(channel[0], buffer, sizeof buffer)) > 0;) {
    const std::size_t at = bytes.size();
    bytes.resize(at + std::size_t(n));
    std::memcpy(bytes.data() + at, buffer, std::size_t(n));
  }
  close(channel[0]);
  int status = 0;
  if (waitpid(child, &status, 0) != child || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return std::nullopt;
  return deserialized(bytes);
}

}  // namespace

std::optional<Mesh> autorefine_union(const Mesh& triangles) {
  // CGAL's coplanar intersection code dereferences a line-line intersection that a degenerate
  // (collinear) triangle does not have: such a solid is left to the wraps without trying.
  for (Face f : triangles.faces())
    if (CGAL::Polygon_mesh_processing::is_degenerate_triangle_face(f, triangles)) return std::nullopt;
  std::optional<Mesh> refined = autorefined_in_child(triangles);
  if (!refined) return std::nullopt;
  return finish_union(*refined);
}

std::optional<Mesh> unite_with_local_wrap(const Mesh& triangles, const std::vector<Face>& region, double alpha,
                                          double offset) {
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> soup;
  for (Face f : region) {
    std::array<std::size_t, 3> corners{};
    std::size_t i = 0;
    for (Vertex v : CGAL::vertices_around_face(triangles.halfedge(f), triangles)) {
      points.push_back(triangles.point(v));
      corners[i++] = points.size() - 1;
    }
    soup.push_back(corners);
  }
  try {
    Mesh wrap = alpha_wrap_soup(points, soup, alpha, offset);
    Mesh lattice = triangles, united;
    if (!CGAL::Polygon_mesh_processing::corefine_and_compute_union(lattice, wrap, united)) return std::nullopt;
    return finish_union(united);
  } catch (const std::exception&) {  // CGAL failures
    return std::nullopt;
  }
}

}  // namespace auxmesh::internal
