// `auxmesh info IN [--allow-non-quads]`: the topology of a mesh file, and whether
// `auxmesh extract` can process it (and if not, why; a valid mesh that is not pure quads it
// remeshes first). Exit code 1 when it cannot.
#include "core/mesh/errors.h"
#include "core/mesh/mesh_check.h"
#include "core/mesh/mesh_topology.h"
#include "core/remesh/quad_mesh_quality.h"
#include "core/remesh/surface_distance.h"
#include "io/read_mesh.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>

namespace auxmesh::cli {
namespace {

struct InfoArguments {
  std::string input;
  bool allow_non_quads = false;
  bool quality = false;     // also the quad mesh measures (valences, edges, corners)
  std::string distance_to;  // a surface to measure the distance to (e.g. what was remeshed)
};

std::string face_size_name(std::size_t corners, std::size_t count) {
  static const std::map<std::size_t, std::string> names{{3, "triangle"}, {4, "quad"}, {5, "pentagon"}, {6, "hexagon"}};
  const auto name = names.find(corners);
  const std::string singular = name != names.end() ? name->second : std::to_string(corners) + "-gon";
  return std::to_string(count) + " " + singular + (count == 1 ? "" : "s");
}

void print_faces_by_size(const std::map<std::size_t, std::size_t>& faces_by_size) {
  std::cout << "faces by size:";
  const char* separator = " ";
  for (const auto& [corners, count] : faces_by_size) {
    std::cout << separator << face_size_name(corners, count);
    separator = ", ";
  }
  std::cout << "\n";
}

void run_info(const InfoArguments& arguments) {
  const PolygonSoup soup = read_polygon_soup(arguments.input);  // unreadable: error and exit 1
  std::map<std::size_t, std::size_t> faces_by_size;
  for (const auto& face : soup.faces) ++faces_by_size[face.size()];
  std::cout << "file: " << arguments.input << "\n";
  print_faces_by_size(faces_by_size);

  MeshCheckOptions options;
  options.allow_non_quads = arguments.allow_non_quads;
  Mesh mesh;
  // A valid mesh with faces other than quads is what extract remeshes to quads first.
  bool remeshed_first = false;
  try {
    try {
      mesh = build_checked_mesh(soup, arguments.input, options);
    } catch (const InvalidOptionError& not_quads) {
      if (not_quads.field != "allow_non_quads") throw;
      mesh = build_checked_mesh(soup, arguments.input, {.allow_non_quads = true});
      remeshed_first = true;
    }
  } catch (const InvalidInputError& error) {
    std::cout << "vertices in the file: " << soup.points.size() << "\n"
              << "faces: " << soup.faces.size() << "\n"
              << "auxmesh extract cannot process it: " << with_flags(error.what()) << "\n";
    print_json({{"file", arguments.input},
                {"vertices", soup.points.size()},
                {"faces", soup.faces.size()},
                {"extract_can_process", false},
                {"reason", with_flags(error.what())}});
    throw CLI::RuntimeError(1);  // exit code 1; the reason is already printed
  }
  const TopologyStats stats = topology_stats(mesh);
  std::cout << "vertices: " << stats.vertices << "\n"
            << "edges: " << stats.edges << "\n"
            << "faces: " << stats.faces << "\n"
            << "components: " << stats.components << "\n"
            << "boundary loops: " << stats.boundary_loops << "\n"
            << "Euler characteristic: " << stats.euler_characteristic << "\n"
            << "genus: " << stats.genus << "\n"
            << "auxmesh extract can process it"
            << (remeshed_first              ? ": it remeshes it to quads first (--allow-non-quads keeps its faces)"
                : arguments.allow_non_quads ? " with --allow-non-quads"
                                            : "")
            << "\n";
  nlohmann::json json = {{"file", arguments.input},
                         {"vertices", stats.vertices},
                         {"edges", stats.edges},
                         {"faces", stats.faces},
                         {"components", stats.components},
                         {"boundary_loops", stats.boundary_loops},
                         {"euler_characteristic", stats.euler_characteristic},
                         {"genus", stats.genus},
                         {"extract_can_process", true},
                         {"remeshed_to_quads_first", remeshed_first}};
  if (!arguments.quality && arguments.distance_to.empty()) return print_json(json);
  const QuadMeshQuality quality = measure_quad_mesh(mesh);
  json.update({{"irregular_vertices", quality.irregular_vertices}, {"regular_fraction", quality.regular_fraction}});
  std::printf("irregular vertices: %zu (regular fraction %.4f)\nedge length: mean %g, min %g, max %g\n",
              quality.irregular_vertices, quality.regular_fraction, quality.edge_mean, quality.edge_min,
              quality.edge_max);
  std::printf("non-convex faces: %zu; corners %.1f to %.1f degrees\n", quality.non_convex_faces,
              quality.smallest_corner_deg, quality.largest_corner_deg);
  if (!arguments.distance_to.empty()) {
    const Mesh reference = load_mesh(arguments.distance_to, {.allow_non_quads = true, .require_quads = false});
    const SurfaceDistance d = surface_distance(mesh, reference, quality.edge_mean / 4);
    std::printf("distance to %s: Hausdorff %g, mean %g\nfaces turned against it: %zu\n", arguments.distance_to.c_str(),
                d.hausdorff, d.mean, d.faces_against);
    json.update({{"hausdorff", d.hausdorff}, {"mean_distance", d.mean}});
  }
  print_json(json);
}

void add_info(CLI::App& app) {
  auto arguments = std::make_shared<InfoArguments>();
  CLI::App* info =
      app.add_subcommand("info", "Print a mesh file's topology and whether `auxmesh extract` can process it");
  info->add_option("IN", arguments->input, "mesh file (.obj, .off, .ply, .stl)")->required();
  info->add_flag("--allow-non-quads", arguments->allow_non_quads,
                 "accept faces that are not quads (as `auxmesh extract --allow-non-quads` does)");
  info->add_flag("--quality", arguments->quality,
                 "also print irregular vertices, edge lengths and corner angles (as remesh reports them)");
  info->add_option(
      "--distance-to", arguments->distance_to,
      "also print those and the two-sided Hausdorff and mean distance to this surface (e.g. the mesh remeshed)");
  info->callback([arguments] { run_info(*arguments); });
}

const Registration registration{20, add_info};

}  // namespace
}  // namespace auxmesh::cli
