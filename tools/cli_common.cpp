#include "tools/cli_common.h"
#include "tools/cli_output.h"

#include "core/extract/check_bow_tie_geometry.h"
#include "core/mesh/errors.h"
#include "core/mesh/mesh_measures.h"
#include "io/read_mesh.h"
#include "io/write_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <ostream>
#include <string_view>

namespace auxmesh::cli {

std::string with_flags(const std::string& library_message) {
  // Option fields of the library (core/, io/) and the flags that set them.
  static const std::map<std::string, std::string, std::less<>> flag_of_field = {
      {"allow_non_quads", "--allow-non-quads"},
      {"angle_deg", "--angle"},
      {"aspect", "--aspect"},
      {"border_mm", "--border"},
      {"cell", "--cell"},
      {"cell_end_mm", "--cell-end"},
      {"cell_mm", "--cell"},
      {"chord_tolerance_mm", "--chord-tolerance"},
      {"density", "--density"},
      {"direction", "--direction"},
      {"filament_diameter", "--filament-diameter"},
      {"grade", "--grade"},
      {"height_mm", "--height"},
      {"layer_height", "--layer-height"},
      {"material", "--material"},
      {"lattice_flow", "--lattice-flow"},
      {"method", "--pairing"},
      {"modulus_mpa", "--modulus"},
      {"opposite_attraction", "--opposite-attraction"},
      {"pair_face", "--pair-face"},
      {"quads", "--quads"},
      {"relaxation_sweeps", "--relaxation-sweeps"},
      {"restarts", "--restarts"},
      {"shared_attraction", "--shared-attraction"},
      {"sharp_angle_deg", "--sharp-angle"},
      {"split", "--split"},
      {"target_nu_xy", "--poisson"},
      {"start_face", "--start-face"},
      {"strut_thickness", "--strut-thickness"},
      {"strut_width", "--strut-width"},
      {"strut_width_mm", "--strut-width"},
      {"thickness_mm", "--thickness"},
      {"width_mm", "--width"},
  };
  std::string text;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = library_message.find('`', at);
    const std::size_t close = open == std::string::npos ? open : library_message.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string_view field(library_message.data() + open + 1, close - open - 1);
    const auto flag = flag_of_field.find(field);
    text.append(library_message, at, open - at);
    text += flag != flag_of_field.end() ? flag->second : "`" + std::string(field) + "`";
    at = close + 1;
  }
  return text.append(library_message, at);
}

namespace {
nlohmann::json topology_json(const TopologyStats& t) {
  return {{"euler_characteristic", t.euler_characteristic},
          {"components", t.components},
          {"boundary_loops", t.boundary_loops},
          {"faces", t.faces},
          {"vertices", t.vertices}};
}
}  // namespace

nlohmann::json remesh_report(const RemeshResult& r, double scale) {
  return {{"quads", r.quads.number_of_faces()},
          {"method", r.field_aligned ? "field" : "pairing"},
          {"vertices", r.quads.number_of_vertices()},
          {"irregular_vertices", r.irregular_vertices},
          {"regular_fraction", r.regular_fraction},
          {"cell_mm", r.cell},
          {"edge_length_mm",
           {{"target", r.target_edge},
            {"mean", r.edge_length.mean},
            {"min", r.edge_length.min},
            {"max", r.edge_length.max}}},
          {"hausdorff_mm", r.hausdorff},
          {"mean_distance_mm", r.mean_distance},
          {"unpaired_triangles", r.unpaired_triangles},
          {"folded_faces", r.folded_faces},
          {"rotated_edges", r.rotated_edges},
          {"cancelled_singular_pairs", {{"rotations", r.cancelling_rotations}, {"collapses", r.cancelling_collapses}}},
          {"sharp_edges", r.sharp_edges},
          {"small_components", r.small_components},
          {"input", topology_json(r.input_topology)},
          {"output", topology_json(r.output_topology)},
          {"euler_characteristic", {r.input_topology.euler_characteristic, r.output_topology.euler_characteristic}},
          {"components", {r.input_topology.components, r.output_topology.components}},
          {"boundary_loops", {r.input_topology.boundary_loops, r.output_topology.boundary_loops}},
          {"scale", scale},
          {"seconds", r.seconds}};
}

void print_remesh_table(std::FILE* out, const std::string& name, const RemeshResult& r, double scale) {
  std::fprintf(out, "%s: remeshed to %zu quads (cell %.3g mm at scale %g, %s), %.2f s\n", name.c_str(),
               std::size_t(r.quads.number_of_faces()), r.cell, scale,
               r.field_aligned ? "field-aligned lattice" : "triangle pairing", r.seconds);
  std::fprintf(out, "  irregular vertices %zu of %zu (regular %.1f%%), %zu lone triangles split in three\n",
               r.irregular_vertices, std::size_t(r.quads.number_of_vertices()), 100 * r.regular_fraction,
               r.unpaired_triangles);
  if (r.cancelling_rotations + r.cancelling_collapses > 0)
    std::fprintf(out, "  singular pairs cancelled by %zu edge rotation(s) and %zu diagonal collapse(s)\n",
                 r.cancelling_rotations, r.cancelling_collapses);
  std::fprintf(out, "  edge length mean %.3g mm (target %.3g, min %.3g, max %.3g); Hausdorff %.3g mm, mean %.3g mm\n",
               r.edge_length.mean, r.target_edge, r.edge_length.min, r.edge_length.max, r.hausdorff, r.mean_distance);
  std::fprintf(out, "  topology kept: Euler characteristic %ld, %zu component(s), %zu boundary loop(s)",
               r.output_topology.euler_characteristic, r.output_topology.components, r.output_topology.boundary_loops);
  if (r.small_components) std::fprintf(out, "; %zu component(s) smaller than a cell", r.small_components);
  if (r.folded_faces) std::fprintf(out, "; %zu quad(s) folded against the input", r.folded_faces);
  std::fprintf(out, "\n");
}

RemeshResult remesh_before_extraction(const Mesh& mesh, std::optional<double> cell, double default_cell,
                                      std::size_t non_quads, std::size_t faces, const std::string& name, double scale) {
  if (cell && !(*cell > 0 && std::isfinite(*cell))) throw InvalidInputError("--cell must be a positive length");
  const std::string why = cell ? "--cell"
                               : std::to_string(non_quads) + " of " + std::to_string(faces) +
                                     " faces are not quads (--allow-non-quads keeps them as gap faces)";
  RemeshOptions options;
  options.cell = cell.value_or(default_cell);
  // At bow tie cells a model is only some ten lattice cells across, too coarse for the field's
  // lattice to follow its shape: the triangle pairing leaves fewer filled faces there
  // (docs/remesh.md measures both).
  options.method = RemeshMethod::triangle_pairing;
  // Without the singularity cancellation: at this cell its more regular quads do not give fewer
  // filled faces (the five triangle meshes at 100 mm: 1319 of 4778 filled without, 1362 of 4727
  // with; docs/performance.md).
  options.cancel_singular_pairs = false;
  std::fprintf(stderr, "%s: %s: remeshed to quads at a %g mm cell first\n", name.c_str(), why.c_str(), *options.cell);
  RemeshResult result = remesh_to_quads(mesh, options);
  print_remesh_table(stderr, name, result, scale);
  return result;
}

void check_size_and_scale(std::optional<double> size, std::optional<double> scale) {
  if (size && !(*size > 0 && std::isfinite(*size))) throw InvalidInputError("--size must be a positive number of mm");
  if (scale && !(*scale > 0 && std::isfinite(*scale))) throw InvalidInputError("--scale must be a positive factor");
}

double scale_mesh(Mesh& mesh, std::optional<double> size, std::optional<double> scale) {
  double factor = scale.value_or(1.0);
  if (size) {
    const double longest = longest_side(mesh);
    if (!(longest > 0)) throw InvalidInputError("--size: the model has no extent to scale");
    factor = *size / longest;
  }
  if (factor != 1.0) scale_about_origin(mesh, factor);
  return factor;
}

Mesh load_mesh(const std::filesystem::path& file, const MeshCheckOptions& options) {
  return build_checked_mesh(read_polygon_soup(file), file.string(), options);
}

void add_extract_options(CLI::App& command, ExtractOptions& options) {
  // CLI11 reads "-1" into an unsigned index as the largest one: refuse it as what it is.
  const CLI::Validator face_index(
      [](std::string& value) { return value.rfind('-', 0) == 0 ? "a face index cannot be negative" : std::string(); },
      "FACE");
  PairingOptions& p = options.pairing;
  command.add_option("--pairing", p.method, "greedy (the paper's search) or global (greedy, then improved)")
      ->transform(CLI::Validator(
          [](std::string& value) {  // the names only (not the enum's numbers)
            if (value != "greedy" && value != "global") return value + " is not greedy or global";
            value = std::to_string(int(value == "greedy" ? PairingMethod::greedy : PairingMethod::global));
            return std::string();
          },
          "greedy|global"))
      ->default_str("global");
  command.add_option("--restarts", p.restarts, "searches from random start quads; the best is kept")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  command.add_option("--seed", p.seed, "seed of the random starts (same seed, same output)")->capture_default_str();
  command
      .add_option("--starts", p.starts,
                  "global: restarts the improvement starts from (the kept one and up to N-1 that internally pair "
                  "more); 1 is fastest")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, std::size_t{1000000}));
  auto* start =
      command.add_option("--start-face", p.start_face, "face index the first search starts from")->check(face_index);
  command.add_option("--pair-face", p.pair_face, "edge neighbour of --start-face to pair it with")
      ->needs(start)
      ->check(face_index);
  command
      .add_option("--shared-attraction", options.merge.shared_attraction,
                  "fraction of the shared edge its ends move towards each other, in (0, 1/2)")
      ->capture_default_str();
  command
      .add_option("--opposite-attraction", options.merge.opposite_attraction,
                  "fraction of the opposite edges their ends move towards each other, in (0, 1/2)")
      ->capture_default_str();
  command.add_flag_function(
      "--fixed-attractions", [&options](std::int64_t) { options.merge.adjust_corners = false; },
      "keep every corner where the attractions put it, even where the bow tie mesh folds");
}

void check_output_path(const std::filesystem::path& input, const std::filesystem::path& output,
                       std::initializer_list<const char*> allowed) {
  std::string ext = output.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (std::find(allowed.begin(), allowed.end(), ext) == allowed.end()) {
    std::string list;
    for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
    throw InvalidInputError(output.string() + ": unknown output format '" + ext + "' (use " + list + ")");
  }
  check_output_folder(output);
  std::error_code ec;
  if (std::filesystem::equivalent(input, output, ec))
    throw InvalidInputError(output.string() + ": the output would overwrite the input");
}

void check_output_folder(const std::filesystem::path& file) {
  const std::filesystem::path folder = file.parent_path();
  if (!folder.empty() && !std::filesystem::is_directory(folder))
    throw IOError(file.string() + ": folder " + folder.string() + " does not exist");
}

nlohmann::json extraction_report(const ExtractResult& r) {
  const BowTieGeometryCheck geometry = check_bow_tie_geometry(r.bow_tie_mesh);
  return {{"quads", r.pairing.quads},
          {"paired_quads", r.pairing.paired_quads},
          {"internally_paired_quads", r.pairing.internally_paired_quads},
          {"bow_ties", r.bow_tie_faces},
          {"internal_bow_ties", r.internal_bow_tie_faces},
          {"gap_faces", r.gap_faces},
          {"adjusted_corners", r.corners.adjusted_corners},
          {"folded_vertices", geometry.folded_vertices.size()},
          {"overlapping_faces", geometry.overlapping_faces.size()},
          {"closed_corners", geometry.closed_corners.size()},
          {"flat_corners", geometry.flat_corners.size()},
          {"restarts", r.pairing.restarts},
          {"seed", r.pairing.seed},
          {"starts", r.pairing.starts},
          {"seconds", r.seconds}};
}

namespace {
// " (12.5%)": n of `of`.
std::string percent_of(std::size_t n, std::size_t of) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, " (%.1f%%)", of ? 100.0 * n / of : 0.0);
  return buffer;
}
}  // namespace

void print_extraction_table(std::ostream& out, const std::string& name, const ExtractResult& r) {
  auto percent = [&](std::size_t n) { return percent_of(n, r.pairing.quads); };
  char time[32];
  std::snprintf(time, sizeof time, "%.3f s", r.seconds);
  out << name << "\n"
      << "  quads                    " << r.pairing.quads << "\n"
      << "  paired quads             " << r.pairing.paired_quads << percent(r.pairing.paired_quads) << "\n"
      << "  internally paired quads  " << r.pairing.internally_paired_quads
      << percent(r.pairing.internally_paired_quads) << "\n"
      << "  bow ties                 " << r.bow_tie_faces << "\n"
      << "  internal bow ties        " << r.internal_bow_tie_faces << "\n"
      << "  gap faces                " << r.gap_faces << "\n"
      << "  corners moved back       " << r.corners.adjusted_corners << " (geometry defects "
      << r.corners.defects_before << " -> " << r.corners.defects_after << ")\n"
      << "  restarts                 " << r.pairing.restarts << " (kept run " << r.pairing.best_restart + 1
      << "), seed " << r.pairing.seed << "\n"
      << "  time                     " << time << " (search and bow tie mesh)\n";
}

TriangleExtractOptions TriangleRoute::with(const ExtractOptions& quad) const {
  TriangleExtractOptions o = options;
  o.pairing.restarts = quad.pairing.restarts;
  o.pairing.seed = quad.pairing.seed;
  o.merge.opposite_attraction = quad.merge.opposite_attraction;
  return o;
}

void refuse_non_triangles_unless_allowed(const PolygonSoup& soup, const std::string& name, bool allowed) {
  std::size_t others = 0, first = 0;
  for (std::size_t i = soup.faces.size(); i-- > 0;)
    if (soup.faces[i].size() != 3) ++others, first = i;
  if (others > 0 && !allowed)
    throw InvalidInputError(name + ": face " + std::to_string(first) + " has " +
                            std::to_string(soup.faces[first].size()) + " corners, and " + std::to_string(others) +
                            " of " + std::to_string(soup.faces.size()) +
                            " faces are not triangles (--triangles direct pairs triangles; --allow-non-quads keeps "
                            "the others as gap faces)");
}

void add_triangle_options(CLI::App& command, TriangleRoute& route) {
  CLI::Option* triangles = command.add_option_function<std::string>(
      "--triangles", [&route](const std::string& value) { route.direct = value == "direct"; },
      "a triangle mesh: remesh (to quads first, the default) or direct (the paper's triangle pairs, Figure 3b)");
  triangles->check(CLI::IsMember({"remesh", "direct"}));
  command
      .add_option_function<std::string>(
          "--direction",
          [&route](const std::string& value) {
            const std::map<std::string, TriangleDirection> names = {{"automatic", TriangleDirection::automatic},
                                                                    {"diagonal", TriangleDirection::diagonal},
                                                                    {"horizontal", TriangleDirection::horizontal},
                                                                    {"vertical", TriangleDirection::vertical}};
            route.options.pairing.direction = names.at(value);
          },
          "--triangles direct: which pairing of a regular grid to grow (Figure 4b-d), or the best of the three")
      ->check(CLI::IsMember({"automatic", "diagonal", "horizontal", "vertical"}))
      ->default_str("automatic")
      ->needs(triangles);
  command
      .add_option("--split", route.options.merge.split,
                  "--triangles direct: fraction of its edges each copy of the shared vertex slides, in (0, 1/2); "
                  "re-entrant below 1/4")
      ->capture_default_str()
      ->needs(triangles);
}

nlohmann::json triangle_extraction_report(const TriangleExtractResult& r) {
  return {{"route", "triangles_direct"},
          {"triangles", r.triangles},
          {"paired_triangles", r.paired_triangles},
          {"internally_paired_triangles", r.internally_paired_triangles},
          {"bow_ties", r.bow_tie_faces},
          {"internal_bow_ties", r.internal_bow_tie_faces},
          {"gap_faces", r.gap_faces},
          {"dropped_sites", r.dropped_sites},
          {"direction", to_string(r.pairing.direction)},
          {"restarts", r.pairing.restarts},
          {"seed", r.pairing.seed},
          {"seconds", r.seconds}};
}

void print_triangle_extraction_table(std::ostream& out, const std::string& name, const TriangleExtractResult& r) {
  auto percent = [&](std::size_t n) { return percent_of(n, r.triangles); };
  char time[32];
  std::snprintf(time, sizeof time, "%.3f s", r.seconds);
  out << name << " (triangles, direct)\n"
      << "  triangles                    " << r.triangles << "\n"
      << "  paired triangles             " << r.paired_triangles << percent(r.paired_triangles) << "\n"
      << "  internally paired triangles  " << r.internally_paired_triangles << percent(r.internally_paired_triangles)
      << "\n"
      << "  bow ties                     " << r.bow_tie_faces << " (direction " << to_string(r.pairing.direction)
      << ", " << r.dropped_sites << " dropped)\n"
      << "  gap faces                    " << r.gap_faces << "\n"
      << "  time                         " << time << " (pairing and bow tie mesh)\n";
}

void write_report(const std::filesystem::path& file, const nlohmann::json& report) {
  print_json(report);
  if (!file.empty()) write_file_atomically(file, [&](std::ostream& out) { out << report.dump(2) << "\n"; });
}

}  // namespace auxmesh::cli
