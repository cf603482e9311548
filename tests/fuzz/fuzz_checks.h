// What the fuzz targets check on one input, shared with the unit tests that replay the corpus
// (tests/test_bad_input_corpus.cpp). Each returns an empty string when auxmesh behaved, and
// otherwise says what went wrong; exceptions other than InvalidInputError are left to escape.
#pragma once

#include "core/errors.h"
#include "core/extract_bow_ties.h"
#include "core/mesh_check.h"
#include "core/mesh_topology.h"
#include "io/read_formats.h"

#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace auxmesh::fuzzing {

using Reader = PolygonSoup (*)(const std::string&, std::string_view);

// Reads the bytes, then checks the soup: either may refuse, with InvalidInputError only. What
// the check accepts must be a valid polygon mesh without isolated vertices.
inline std::string check_reading(Reader reader, std::string_view bytes) {
  try {
    const PolygonSoup soup = reader("fuzz", bytes);
    const Mesh mesh = build_checked_mesh(soup, "fuzz", {.allow_non_quads = true, .require_quads = false});
    if (!CGAL::is_valid_polygon_mesh(mesh)) return "the check accepted a soup that is not a valid polygon mesh";
    for (const Vertex v : mesh.vertices())
      if (mesh.is_isolated(v)) return "the checked mesh keeps an isolated vertex";
  } catch (const InvalidInputError&) {
  }
  return {};
}

// Reads fuzz bytes as a small quad mesh and extraction options, one field after the other;
// missing bytes read as zero. The mesh is a W x H grid of quads (W, H in 1..8), open, closed
// around x (a cylinder) or both ways (a torus), with faces left out, split into triangles and
// vertices moved as the bytes say, so that most inputs pass the check and reach the extraction.
class QuadMeshDecoder {
 public:
  explicit QuadMeshDecoder(std::string_view bytes) : bytes_(bytes) {}

  PolygonSoup soup() {
    const int width = 1 + next() % 8, height = 1 + next() % 8;
    const std::uint8_t shape = next();
    const bool around_x = (shape & 1) && width >= 3;
    const bool around_y = around_x && (shape & 2) && height >= 3;
    const int columns = around_x ? width : width + 1, rows = around_y ? height : height + 1;
    PolygonSoup soup;
    constexpr double pi = 3.14159265358979323846;
    for (int j = 0; j < rows; ++j)
      for (int i = 0; i < columns; ++i) {
        const double bump = (static_cast<int>(next()) - 128) / 256.0;  // moves a vertex off the surface
        const double u = 2 * pi * i / width, v = 2 * pi * j / height;
        if (around_y)
          soup.points.push_back({(2 + std::cos(v)) * std::cos(u), (2 + std::cos(v)) * std::sin(u), std::sin(v) + bump});
        else if (around_x)
          soup.points.push_back({2 * std::cos(u), 2 * std::sin(u), j + bump});
        else
          soup.points.push_back({double(i), double(j), bump});
      }
    const auto at = [&](int i, int j) { return static_cast<std::size_t>((j % rows) * columns + i % columns); };
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i) {
        const std::uint8_t what = next();  // 0..1 leave the face out, 2..3 split it, else keep it
        const std::array<std::size_t, 4> quad{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)};
        if (what % 16 < 2) continue;
        if (what % 16 < 4) {
          soup.faces.push_back({quad[0], quad[1], quad[2]});
          soup.faces.push_back({quad[0], quad[2], quad[3]});
        } else {
          soup.faces.push_back({quad.begin(), quad.end()});
        }
      }
    return soup;
  }

  ExtractOptions options(std::size_t faces) {
    ExtractOptions options;
    options.pairing.restarts = 1 + next() % 4;
    options.pairing.seed = next() | (std::uint64_t{next()} << 8);
    const std::uint8_t start = next();
    if (start % 2 && faces > 0) {
      options.pairing.start_face = (start / 2) % faces;
      const std::uint8_t pair = next();
      if (pair % 2) options.pairing.pair_face = (pair / 2) % faces;  // may not be a neighbour
    }
    // Attractions strictly inside (0, 1/2), as the command line demands.
    options.merge.shared_attraction = (1 + next()) / 514.0;
    options.merge.opposite_attraction = (1 + next()) / 514.0;
    return options;
  }

 private:
  std::uint8_t next() { return position_ < bytes_.size() ? static_cast<std::uint8_t>(bytes_[position_++]) : 0; }

  std::string_view bytes_;
  std::size_t position_ = 0;
};

// Extraction on the decoded mesh (when the check accepts it) must keep the surface's topology
// and give a valid polygon mesh whose faces all carry a kind.
inline std::string check_extraction(std::string_view bytes) {
  QuadMeshDecoder decoder(bytes);
  const PolygonSoup soup = decoder.soup();
  Mesh quads;
  try {
    quads = build_checked_mesh(soup, "fuzz", {.allow_non_quads = true});
  } catch (const InvalidInputError&) {
    return {};  // holes left a non-manifold vertex, or nothing: not the extraction's business
  }
  const ExtractOptions options = decoder.options(quads.number_of_faces());
  ExtractResult result;
  try {
    result = extract_bow_ties(quads, options);
  } catch (const InvalidInputError&) {
    return {};  // a --pair-face that is not a neighbour of --start-face
  }
  const Mesh& bow_ties = result.bow_tie_mesh;
  if (!CGAL::is_valid_polygon_mesh(bow_ties)) return "the bow tie mesh is not a valid polygon mesh";
  const TopologyStats before = topology_stats(quads), after = topology_stats(bow_ties);
  if (before.components != after.components || before.boundary_loops != after.boundary_loops ||
      before.euler_characteristic != after.euler_characteristic)
    return "the bow tie mesh changed the topology: components " + std::to_string(before.components) + " -> " +
           std::to_string(after.components) + ", boundary loops " + std::to_string(before.boundary_loops) + " -> " +
           std::to_string(after.boundary_loops) + ", Euler characteristic " +
           std::to_string(before.euler_characteristic) + " -> " + std::to_string(after.euler_characteristic);
  if (result.bow_tie_faces + result.internal_bow_tie_faces + result.gap_faces != bow_ties.number_of_faces())
    return "the face kinds do not add up to the faces of the bow tie mesh";
  if (!bow_ties.property_map<Face, FaceKind>(prop::face_kind).second)
    return "the bow tie mesh has no face kinds";
  return {};
}

// What a fuzz target does with a check's answer: a problem is reported and aborts (libFuzzer
// then saves the input as a crash).
inline int abort_on_problem(const char* target, const std::string& problem) {
  if (!problem.empty()) {
    std::fprintf(stderr, "%s: %s\n", target, problem.c_str());
    std::abort();
  }
  return 0;
}

inline std::string_view bytes_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace auxmesh::fuzzing
