// auxmesh lattice IN -o OUT: quad mesh (extracted first) or bow tie / polygon mesh -> printable
// strut lattice, checked exactly before it is written.
#include "core/errors.h"
#include "core/lattice.h"
#include "io/write_3mf.h"
#include "io/write_mesh.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

#include <CGAL/boost/graph/helpers.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

namespace auxmesh::cli {
namespace {

bool all_quads(const Mesh& mesh) {
  return std::all_of(mesh.faces().begin(), mesh.faces().end(), [&](Face f) { return mesh.degree(f) == 4; });
}

double longest_side(const Mesh& mesh) {
  const CGAL::Bbox_3 box = CGAL::bbox_3(mesh.points().begin(), mesh.points().end());
  return std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
}

// Progress lines on stderr, rewritten in place, only when stderr is a terminal.
std::function<void(const std::string&)> terminal_progress() {
  if (!isatty(fileno(stderr))) return {};
  return [](const std::string& stage) { std::fprintf(stderr, "\r\033[K%s ...", stage.c_str()); };
}

void end_progress_line() {
  if (isatty(fileno(stderr))) std::fprintf(stderr, "\r\033[K");
}

nlohmann::json lattice_report(const LatticeResult& r, const LatticeOptions& options) {
  nlohmann::json repairs = nlohmann::json::array();
  for (const LatticeRepair& repair : r.repairs)
    repairs.push_back({{"action", repair.action}, {"count", repair.count}, {"reason", repair.reason}});
  return {{"closed", r.check.closed},
          {"manifold", r.check.manifold},
          {"self_intersecting", r.check.self_intersecting},
          {"bounds_volume", r.check.bounds_volume},
          {"outward_oriented", r.check.outward_oriented},
          {"components", r.check.components},
          {"triangles", r.solid.number_of_faces()},
          {"volume_mm3", r.check.volume},
          {"strut_width_mm", options.strut_width},
          {"strut_thickness_mm", options.strut_thickness},
          {"struts", r.struts},
          {"repairs", repairs},
          {"repair_rounds", r.repair_rounds},
          {"alpha_wrapped", r.wrapped},
          {"build_seconds", r.build_seconds},
          {"check_seconds", r.check_seconds}};
}

// The extraction keys, null when the input was taken as it is.
nlohmann::json no_extraction_report() {
  nlohmann::json j;
  for (const char* key : {"quads", "paired_quads", "internally_paired_quads", "bow_ties", "internal_bow_ties",
                          "gap_faces", "restarts", "seed"})
    j[key] = nullptr;
  return j;
}

struct LatticeCommand {
  std::filesystem::path input, output, report;
  ExtractOptions extract;
  LatticeOptions lattice;
  std::optional<double> size, scale;
  std::string narrow_faces = "fill";
  bool as_is = false, ascii = false, no_wrap = false;

  void run() {
    const auto start = std::chrono::steady_clock::now();
    check_output_path(input, output, {".stl", ".3mf", ".obj", ".off", ".ply"});
    if (!report.empty()) check_output_folder(report);
    lattice.narrow_faces = narrow_faces == "clamp" ? NarrowFacePolicy::clamp : NarrowFacePolicy::fill;
    lattice.allow_wrap = !no_wrap;
    lattice.progress = terminal_progress();

    MeshCheckOptions any_polygons;
    any_polygons.require_quads = false;
    Mesh mesh = load_mesh(input, any_polygons);
    const double factor = scale_factor(mesh);
    for (Vertex v : mesh.vertices()) mesh.point(v) = CGAL::ORIGIN + (mesh.point(v) - CGAL::ORIGIN) * factor;
    const double size_mm = longest_side(mesh);

    nlohmann::json j = no_extraction_report();
    double extract_seconds = 0;
    if (all_quads(mesh) && !as_is) {
      if (lattice.progress) lattice.progress("extracting bow ties from " + std::to_string(mesh.number_of_faces()) + " quads");
      ExtractResult extracted = extract_bow_ties(mesh, extract);
      end_progress_line();
      print_extraction_table(std::cerr, input.string(), extracted);
      j = extraction_report(extracted);
      extract_seconds = extracted.seconds;
      mesh = std::move(extracted.bow_tie_mesh);
    }

    const LatticeResult result = build_lattice(mesh, lattice);
    end_progress_line();
    if (!result.check.printable())  // build_lattice guarantees it; never write a broken solid
      throw TopologyError(input.string() + ": internal error: the lattice failed its exact check");
    if (lattice.progress) lattice.progress("writing " + output.string());
    write_solid(result.solid);
    end_progress_line();
    print_summary(result, factor);

    j.update(lattice_report(result, lattice));
    j["scale"] = factor;
    j["size_mm"] = size_mm;
    j["extract_seconds"] = extract_seconds;
    j["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!report.empty()) write_report(report, j);
  }

  double scale_factor(const Mesh& mesh) const {
    if (scale) return *scale;
    if (!size) return 1.0;
    const double longest = longest_side(mesh);
    if (!(longest > 0)) throw InvalidInputError(input.string() + ": the mesh has no extent to scale");
    return *size / longest;
  }

  void write_solid(const Mesh& solid) const {
    std::string ext = output.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext == ".3mf") {
      write_3mf(solid, output);
      return;
    }
    WriteOptions options;
    options.ascii_stl = ascii;
    write_mesh(solid, output, options);
  }

  void print_summary(const LatticeResult& r, double factor) const {
    std::fprintf(stderr, "%s\n", output.string().c_str());
    std::fprintf(stderr, "  struts                   %zu (width %.3g mm, thickness %.3g mm, scale %.6g)\n", r.struts,
                 lattice.strut_width, lattice.strut_thickness, factor);
    std::fprintf(stderr, "  solid                    %zu triangles, %zu part%s, volume %.6g mm3\n",
                 static_cast<std::size_t>(r.solid.number_of_faces()), r.check.components,
                 r.check.components == 1 ? "" : "s", r.check.volume);
    std::fprintf(stderr, "  exact check (CGAL PMP)   closed, 2-manifold, no self-intersection, bounds a volume, "
                         "outward\n");
    for (const LatticeRepair& repair : r.repairs)
      std::fprintf(stderr, "  repair %-17s %zu: %s\n", repair.action.c_str(), repair.count, repair.reason.c_str());
    std::fprintf(stderr, "  time                     %.3f s build, %.3f s exact check\n", r.build_seconds,
                 r.check_seconds);
  }
};

void add_lattice(CLI::App& app) {
  auto command = std::make_shared<LatticeCommand>();
  CLI::App* sub = app.add_subcommand("lattice", "quad or bow tie mesh -> printable strut lattice (STL, 3MF, ...)");
  sub->add_option("input", command->input,
                  "quad mesh (bow ties are extracted first), bow tie mesh or any polygon mesh")
      ->required();
  sub->add_option("-o,--output", command->output, "solid (.stl binary, .3mf, .obj, .off, .ply)")->required();
  sub->add_option("--report", command->report, "write checks, sizes and repairs as JSON to this file");
  auto* size = sub->add_option("--size", command->size, "scale the model so that its longest side is this many mm")
                   ->check(CLI::PositiveNumber);
  sub->add_option("--scale", command->scale, "scale the model by this factor (default: coordinates are mm)")
      ->check(CLI::PositiveNumber)
      ->excludes(size);
  sub->add_option("--strut-width", command->lattice.strut_width, "strut width in the surface, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--strut-thickness", command->lattice.strut_thickness, "strut thickness along the normal, mm")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--narrow-faces", command->narrow_faces,
                  "faces too narrow for the strut width: fill them, or clamp the struts around them")
      ->check(CLI::IsMember({"fill", "clamp"}))
      ->capture_default_str();
  sub->add_flag("--as-is", command->as_is, "take a quad mesh as it is (no bow tie extraction)");
  sub->add_flag("--ascii", command->ascii, "ASCII STL instead of binary");
  sub->add_flag("--no-wrap", command->no_wrap, "fail instead of using the alpha-wrap last resort");
  add_extract_options(*sub, command->extract);
  sub->callback([command] { command->run(); });
}

const Registration registration{40, add_lattice};

}  // namespace
}  // namespace auxmesh::cli
