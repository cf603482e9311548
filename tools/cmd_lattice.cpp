// auxmesh lattice IN -o OUT: quad mesh (extraction first) or any polygon mesh -> printable
// strut lattice, checked exactly before it is written.
#include "core/lattice/lattice.h"
#include "core/lattice/lattice_of_bow_ties.h"
#include "core/lattice/print_orientation.h"
#include "core/lattice/printable_struts.h"
#include "core/mechanics/bow_tie_mesh_mechanics.h"
#include "core/mechanics/materials.h"
#include "core/mesh/errors.h"
#include "core/mesh/mesh_measures.h"
#include "io/mesh_format.h"
#include "io/read_mesh.h"
#include "io/write_beam_3mf.h"
#include "io/write_mesh.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <tuple>

namespace auxmesh::cli {
namespace {

// How `lattice` takes a mesh when no flag says: by the sizes of most of its faces.
enum class Route {
  extract,          // quads, or mostly quads: extracted, the other faces become gap faces
  as_is,            // anything else (a bow tie mesh from extract: hexagons mostly): every edge a strut
  needs_remeshing,  // mostly triangles: no bow ties can be paired from them
};

Route route_of(const PolygonSoup& soup, std::size_t non_quads) {
  std::size_t triangles = 0;
  for (const auto& f : soup.faces) triangles += f.size() == 3 ? 1 : 0;
  const std::size_t quads = soup.faces.size() - non_quads;
  if (2 * quads > soup.faces.size()) return Route::extract;
  if (2 * triangles > soup.faces.size()) return Route::needs_remeshing;
  return Route::as_is;
}

struct LatticeCommand {
  std::filesystem::path input, output, report;
  ExtractOptions extract;
  MeshCheckOptions check;
  LatticeOptions lattice;
  std::optional<double> size, scale;
  bool ascii = false;
  bool as_is = false;
  bool beams = false;
  std::string narrow = "fill";
  std::optional<double> cell;
  TriangleRoute triangles;
  std::string material = "PLA";
  std::optional<double> modulus_mpa;
  std::string orient = "+z";
  std::string printer;  // empty: no printer's limits checked
  std::optional<double> nozzle;
  StrutPrinter strut_printer;
  bool width_given = false, thickness_given = false;
  bool single_wall = false;
  bool keep_corners = false;
  bool close_colliding_faces = false;
  bool straighten_walls = false;

  // --nozzle: struts of whole extrusion lines (two when no size is given); --printer or --nozzle:
  // struts the printer cannot make are refused before anything is built.
  void fit_struts_to_printer() {
    try {
      fit_struts();
    } catch (const InvalidOptionError& e) {
      // The printer's fields are this command's own flags (cli_common maps the strut fields).
      for (const auto& [field, flag] : {std::pair{"nozzle_diameter", "--nozzle"}, std::pair{"pixel_mm", "--pixel"},
                                        std::pair{"min_wall_mm", "--min-wall"}})
        if (e.field == field)
          throw InvalidInputError(flag + std::string(e.what()).substr(std::string(field).size() + 2));
      throw;
    }
  }

  void fit_struts() {
    if (single_wall) {
      // One line along the normal, two across the surface: half the filament and path length per
      // strut, so the slicer's per-hole costs dominate less (docs/printing.md).
      if (!printer.empty() && printer != "fdm")
        throw InvalidInputError("--single-wall is for --printer fdm, not " + printer);
      if (!nozzle) nozzle = strut_printer.nozzle_diameter;
      strut_printer.single_wall = true;
    }
    if (nozzle) {
      printer = printer.empty() ? "fdm" : printer;
      if (printer != "fdm") throw InvalidInputError("--nozzle is for --printer fdm, not " + printer);
      strut_printer.nozzle_diameter = *nozzle;
      minimum_strut_mm(strut_printer);  // refuses a nozzle that is not a positive size
      for (auto [size, given, flag] : {std::tuple{&lattice.strut_width, width_given, "--strut-width"},
                                       std::tuple{&lattice.strut_thickness, thickness_given, "--strut-thickness"}}) {
        const bool one_line = single_wall && size == &lattice.strut_thickness;
        const double lines = one_line ? *nozzle : given ? whole_extrusion_lines(*size, *nozzle) : 2 * *nozzle;
        if (given && std::abs(lines - *size) > 1e-9)
          std::fprintf(stderr, "%s %g mm -> %g mm: %g whole %g mm extrusion lines (--nozzle)\n", flag, *size, lines,
                       std::round(lines / *nozzle), *nozzle);
        *size = lines;
      }
    }
    if (printer.empty()) return;
    strut_printer.kind = printer == "fdm" ? StrutPrinter::Kind::fdm : StrutPrinter::Kind::resin;
    check_struts_printable(lattice.strut_width, lattice.strut_thickness, strut_printer);
  }

  void run() {
    check_output_path(input, output, {".stl", ".3mf", ".obj", ".off", ".ply"});
    if (!report.empty()) check_output_path(input, report, {".json"});
    check_size_and_scale(size, scale);
    if (beams && lowercase_extension(output) != ".3mf") throw InvalidInputError("--beams needs a .3mf output");
    lattice.narrow_faces = narrow == "clamp" ? NarrowFacePolicy::clamp : NarrowFacePolicy::fill;
    lattice.deepen_colliding_holes = !close_colliding_faces;
    lattice.straighten_colliding_walls = straighten_walls;
    if (isatty(STDERR_FILENO))
      lattice.progress = [](const std::string& stage) { std::cerr << "  ... " << stage << "\n"; };

    check_lattice_options(lattice);
    if (!modulus_mpa) material_preset(material);  // refuses an unknown material before any work
    if (modulus_mpa && !(*modulus_mpa > 0)) throw InvalidInputError("--modulus must be positive");
    if (triangles.direct && (cell || as_is))
      throw InvalidInputError(std::string(cell ? "--cell remeshes to quads" : "--as-is takes the mesh as it is") +
                              ": it does not go with --triangles direct");
    fit_struts_to_printer();
    const PolygonSoup soup = read_polygon_soup(input);
    std::size_t non_quads = 0;
    for (const auto& f : soup.faces) non_quads += f.size() != 4 ? 1 : 0;
    Route route = as_is ? Route::as_is : check.allow_non_quads ? Route::extract : route_of(soup, non_quads);
    Mesh mesh = build_checked_mesh(soup, input.string(), {.allow_non_quads = true, .require_quads = false});
    const auto start = std::chrono::steady_clock::now();
    // The paper's triangle route: its bow tie mesh is then taken as it is.
    std::optional<TriangleExtractResult> direct;
    if (triangles.direct) {
      refuse_non_triangles_unless_allowed(soup, input.string(), check.allow_non_quads);
      direct = extract_triangle_bow_ties(mesh, triangles.with(extract));
      print_triangle_extraction_table(std::cerr, input.string(), *direct);
      mesh = direct->bow_tie_mesh;
      route = Route::as_is;
    }
    // Triangle and quad-dominant meshes, and any mesh with --cell, are remeshed to quads at the
    // print size first, so that the cell is in mm there.
    const bool remesh = !as_is && !direct &&
                        (cell || route == Route::needs_remeshing ||
                         (route == Route::extract && non_quads > 0 && !check.allow_non_quads));
    double factor = 1.0;
    std::optional<RemeshResult> remeshed;
    if (remesh) {
      factor = scale_mesh(mesh, size, scale);
      remeshed = remesh_before_extraction(mesh, cell, default_cell_per_strut_width * lattice.strut_width, non_quads,
                                          soup.faces.size(), input.string(), factor);
      mesh = remeshed->quads;
      route = Route::extract;
      non_quads = 0;
    }
    std::optional<ExtractResult> extracted;
    // Taken before the bow tie mesh moves into `mesh` (its geometry counts are read from that mesh).
    // A mesh taken as it is had no extraction: its extraction counts are all zero.
    nlohmann::json extraction = extraction_report(ExtractResult{});
    std::vector<BowTieCell> cells;  // each bow tie's own pattern, for the predicted elasticity
    Mesh quads;                     // what the bow tie mesh was extracted from (its corners move along its edges)
    if (route == Route::extract) {
      if (non_quads > 0)
        std::cerr << input.string() << ": " << non_quads << " of " << soup.faces.size()
                  << " faces are not quads: they become gap faces\n";
      extracted = extract_bow_ties(mesh, extract);
      print_extraction_table(std::cerr, input.string(), *extracted);
      if (wants_report(report)) extraction = extraction_report(*extracted);
      quads = std::move(mesh);
      mesh = std::move(extracted->bow_tie_mesh);
    } else if (!direct) {
      std::cerr << input.string() << ": " << (as_is ? "--as-is" : "not a quad mesh") << ": its "
                << mesh.number_of_faces() << " faces are taken as they are (every edge a strut)\n";
    }
    if (!remesh) {
      factor = scale_mesh(mesh, size, scale);
      if (factor != 1.0 && extracted) scale_about_origin(quads, factor);
    }
    check_extent(longest_side(mesh));
    BowTieLatticeOptions bow_tie_lattice{.lattice = lattice, .move_corners = extracted && !keep_corners};
    BowTieLatticeResult built = build_lattice_of_bow_ties(quads, mesh, bow_tie_lattice);
    if (built.moves_undone)
      std::cerr << input.string()
                << ": the corners moved to open narrow faces made the lattice need a whole alpha wrap: they are "
                   "put back\n";
    LatticeResult& result = built.lattice;
    const std::optional<CornerOpening>& opening = built.opening;
    // At the print size, with the corners where the lattice put them.
    if (extracted) cells = local_bow_tie_cells(quads, mesh, lattice.strut_width);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Overhangs for each candidate direction; --orient auto turns the solid (exactly: axis swaps)
    // so that the one needing the least support is up.
    const OrientationChoice orientation = choose_print_direction(result.solid, mesh);
    std::size_t chosen = 0;
    if (orient == "auto")
      chosen = orientation.best;
    else
      while (to_string(orientation.candidates[chosen].direction) != orient) ++chosen;
    const OverhangStats& up = orientation.candidates[chosen];
    turn_up(result.solid, up.direction);
    WriteOptions write;
    write.ascii_stl = ascii;
    if (beams) {  // round beams inscribed in the rectangular struts, turned up as the solid is
      Mesh struts = mesh;
      turn_up(struts, up.direction);
      write_3mf_with_beams(result.solid,
                           beam_lattice_of(struts, std::min(lattice.strut_width, lattice.strut_thickness) / 2), output);
    } else {
      write_mesh(result.solid, output, write);
    }
    print_summary(result, factor, seconds);
    std::fprintf(stderr,
                 "  print direction %s%s: overhangs %.0f mm2 of %.0f mm2 (%.1f %%), %zu of %zu struts flatter than "
                 "45 degrees (bridges, longest %.1f mm)\n",
                 to_string(up.direction).c_str(), orient == "auto" ? " (--orient auto: least overhang of 6)" : "",
                 up.overhang_area_mm2, up.area_mm2, 100 * up.overhang_area_mm2 / up.area_mm2, up.flat_struts, up.struts,
                 up.longest_flat_strut_mm);
    if (extracted && !remesh) hint_cell_if_mostly_filled(result, mesh.number_of_faces());
    if (direct) hint_cell_if_mostly_filled(result, mesh.number_of_faces(), " without --triangles direct");
    if (remeshed)
      hint_cell_if_faces_closed_for_collisions(result,
                                               cell.value_or(default_cell_per_strut_width * lattice.strut_width));
    if (wants_report(report)) {
      nlohmann::json j = lattice_report(extraction, extracted.has_value(), result, factor, seconds);
      if (remeshed) j["remesh"] = remesh_report(*remeshed, factor);
      if (opening)
        j["corner_opening"] = {{"moves_undone", built.moves_undone},
                               {"narrow_faces", opening->narrow_faces},
                               {"opened_faces", opening->opened_faces},
                               {"leaning_faces", opening->leaning_faces},
                               {"straightened_faces", opening->straightened_faces},
                               {"moved_corners", opening->moved_corners}};
      if (direct) {
        for (const char* quad_key : {"quads", "paired_quads", "internally_paired_quads"}) j.erase(quad_key);
        nlohmann::json t = triangle_extraction_report(*direct);
        t.erase("seconds");
        j.update(t);
        j["extracted"] = true;
        j["extract_seconds"] = direct->seconds;
      }
      nlohmann::json candidates = nlohmann::json::array();
      for (const OverhangStats& o : orientation.candidates)
        candidates.push_back({{"up", to_string(o.direction)},
                              {"overhang_area_mm2", o.overhang_area_mm2},
                              {"overhang_faces", o.overhang_faces},
                              {"area_mm2", o.area_mm2},
                              {"flat_struts", o.flat_struts},
                              {"longest_flat_strut_mm", o.longest_flat_strut_mm}});
      j["orientation"] = {{"up", to_string(up.direction)},           {"auto", orient == "auto"},
                          {"max_overhang_deg", up.max_overhang_deg}, {"overhang_area_mm2", up.overhang_area_mm2},
                          {"flat_struts", up.flat_struts},           {"candidates", candidates}};
      if (!cells.empty()) j["mechanics"] = mechanics_report(cells);
      write_report(report, j);
    }
  }

  // The predicted elasticity of the bow ties (docs/mechanics.md), as a spread over them.
  nlohmann::json mechanics_report(const std::vector<BowTieCell>& cells) const {
    const double modulus = modulus_mpa ? *modulus_mpa : material_preset(material).modulus_mpa;
    const BowTieMeshMechanics m = bow_tie_mesh_mechanics(cells, modulus);
    auto spread = [](const Spread& s) { return nlohmann::json{{"p10", s.p10}, {"median", s.median}, {"p90", s.p90}}; };
    return {{"method", "frame model: the periodic cell of each bow tie's own two quads, in its tangent plane"},
            {"material", modulus_mpa ? std::string("custom") : material_preset(material).name},
            {"modulus_mpa", modulus},
            {"bow_ties", m.bow_ties},
            {"nu_xy", spread(m.nu_xy)},
            {"nu_yx", spread(m.nu_yx)},
            {"E_x_mpa", spread(m.E_x)},
            {"E_y_mpa", spread(m.E_y)},
            {"G_xy_mpa", spread(m.G_xy)}};
  }

  // Faces filled because their holes could not open: when that is most of them, the cells are too
  // small for the struts, and remeshing at the default cell would open them.
  // (The direct triangle route keeps the input's triangles as cells: only remeshing changes them.)
  void hint_cell_if_mostly_filled(const LatticeResult& r, std::size_t faces, const char* route = "") const {
    std::size_t filled = 0;
    for (const Repair& repair : r.repairs)
      if (std::string(to_string(repair.action)).rfind("filled_", 0) == 0) filled += repair.count;
    if (2 * filled > faces)
      std::fprintf(stderr,
                   "hint: %zu of %zu bow tie faces are filled (cells too small for %g mm struts): --cell %g%s "
                   "remeshes to cells that open\n",
                   filled, faces, lattice.strut_width, default_cell_per_strut_width * lattice.strut_width, route);
  }

  // Faces closed because their holes hit other struts are curved plates: on the remeshed vase three or
  // more cost a tenth of the print time (docs/printing.md, 2.2 "The vase's cell"), and which faces
  // collide changes with the cell, so a cell near this one may close none.
  void hint_cell_if_faces_closed_for_collisions(const LatticeResult& r, double cell_mm) const {
    for (const Repair& repair : r.repairs)
      if (repair.action == RepairAction::filled_colliding_faces && repair.count > 0)
        std::fprintf(stderr,
                     "hint: %zu faces were closed for collisions (plates, slower to print): a --cell near %g may "
                     "close none\n",
                     repair.count, cell_mm);
  }

  // Struts as wide as the whole model leave no lattice, and beyond a kilometre (no printer) the
  // millimetre offsets of the struts drown in the coordinates' rounding: refused before building.
  void check_extent(double longest) const {
    char text[160];
    if (!(longest <= 1e6)) {
      std::snprintf(text, sizeof text, "the model would be %g mm long, more than 1000000 mm (check --size or --scale)",
                    longest);
      throw InvalidInputError(text);
    }
    const double widest = std::max(lattice.strut_width, lattice.strut_thickness);
    if (!(widest < longest)) {
      std::snprintf(text, sizeof text,
                    "--strut-width %g mm and --strut-thickness %g mm: a strut as wide as the model "
                    "(its longest side is %g mm) leaves no lattice",
                    lattice.strut_width, lattice.strut_thickness, longest);
      throw InvalidInputError(text);
    }
  }

  void print_summary(const LatticeResult& r, double factor, double seconds) const {
    std::fprintf(
        stderr,
        "lattice: %zu struts, %zu triangles, %zu part(s) (input: %zu), %zu cavities, volume %.1f mm3, scale %g\n",
        r.struts, std::size_t(r.solid.number_of_faces()), r.check.pieces, r.input_components, r.check.cavities,
        r.check.volume, factor);
    std::fprintf(stderr, "  checks: closed %s, manifold %s, self-intersecting %s, bounds a volume %s, outward %s\n",
                 r.check.closed ? "yes" : "NO", r.check.manifold ? "yes" : "NO",
                 r.check.self_intersecting ? "YES" : "no", r.check.bounds_volume ? "yes" : "NO",
                 r.check.outward_oriented ? "yes" : "NO");
    for (const Repair& repair : r.repairs)
      std::fprintf(stderr, "  repair: %s x%zu (%s)\n", std::string(to_string(repair.action)).c_str(), repair.count,
                   repair.reason.c_str());
    std::fprintf(stderr, "  strut width %g mm, thickness %g mm; %.2f s (build %.2f s, exact check %.2f s)\n",
                 lattice.strut_width, lattice.strut_thickness, seconds, r.build_seconds, r.check_seconds);
    std::fprintf(stderr, "wrote %s\n", output.string().c_str());
  }

  nlohmann::json lattice_report(nlohmann::json j, bool extracted, const LatticeResult& r, double factor,
                                double seconds) const {
    j["extracted"] = extracted;
    j["extract_seconds"] = j["seconds"];
    nlohmann::json repairs = nlohmann::json::array();
    for (const Repair& repair : r.repairs)
      repairs.push_back({{"action", to_string(repair.action)}, {"count", repair.count}, {"reason", repair.reason}});
    j.update({{"closed", r.check.closed},
              {"manifold", r.check.manifold},
              {"self_intersecting", r.check.self_intersecting},
              {"bounds_volume", r.check.bounds_volume},
              {"outward_oriented", r.check.outward_oriented},
              {"components", r.check.components},
              {"input_components", r.input_components},
              {"pieces", r.check.pieces},
              {"cavities", r.check.cavities},
              {"triangles", r.solid.number_of_faces()},
              {"volume_mm3", r.check.volume},
              {"strut_width_mm", lattice.strut_width},
              {"strut_thickness_mm", lattice.strut_thickness},
              {"scale", factor},
              {"struts", r.struts},
              {"autorefined", r.autorefined},
              {"locally_wrapped", r.locally_wrapped},
              {"wrapped", r.wrapped},
              {"repairs", repairs},
              {"build_seconds", r.build_seconds},
              {"check_seconds", r.check_seconds},
              {"seconds", seconds}});
    return j;
  }
};

void add_lattice(CLI::App& app) {
  auto command = std::make_shared<LatticeCommand>();
  CLI::App* sub =
      app.add_subcommand("lattice", "quad or bow tie mesh -> printable strut lattice (STL, 3MF, OBJ, OFF, PLY)");
  sub->add_option("input", command->input,
                  "quad or quad-dominant mesh (extracted first), bow tie mesh or other polygon mesh (as it is)")
      ->required();
  sub->add_option("-o,--output", command->output, "solid: .stl (binary), .3mf, .obj, .off, .ply")->required();
  auto* size = sub->add_option("--size", command->size, "scale so the longest bounding-box side is this many mm");
  sub->add_option("--scale", command->scale, "scale by this factor (the input is then in mm)")->excludes(size);
  sub->add_option("--strut-width", command->lattice.strut_width, "strut width in the surface, mm")
      ->capture_default_str();
  sub->add_option("--strut-thickness", command->lattice.strut_thickness, "strut thickness along the normal, mm")
      ->capture_default_str();
  sub->add_option("--narrow-faces", command->narrow, "where a hole cannot open at full strut width: fill or clamp")
      ->check(CLI::IsMember({"fill", "clamp"}))
      ->capture_default_str();
  sub->add_flag("--ascii", command->ascii, "ASCII STL instead of binary");
  sub->add_flag("--beams", command->beams, "3MF: also one beam per strut (3MF Beam Lattice), with the triangles");
  sub->add_option("--report", command->report, "write the counts and checks as JSON to this file");
  auto* extract_all = sub->add_flag("--allow-non-quads", command->check.allow_non_quads,
                                    "extract even when fewer than half the faces are quads (non-quads become gaps)");
  sub->add_flag("--as-is", command->as_is, "struts along every edge of the mesh as it is, without extraction")
      ->excludes(extract_all);
  sub->add_option("--cell", command->cell,
                  "remesh to quads first, at this bow tie width in mm at the print size; triangle and quad-dominant "
                  "meshes are remeshed anyway, at 16 strut widths")
      ->excludes("--as-is");
  sub->add_option("--orient", command->orient,
                  "print direction (up): +z (as modelled), -z, +x, -x, +y, -y, or auto (the one with the least "
                  "overhang area)")
      ->check(CLI::IsMember({"+z", "-z", "+x", "-x", "+y", "-y", "auto"}))
      ->capture_default_str();
  sub->add_option(
         "--printer", command->printer,
         "refuse struts this printer cannot make: fdm (two extrusion lines; one thick with --single-wall) or sla "
         "(resin: SLA, DLP, MSLA)")
      ->check(CLI::IsMember({"fdm", "sla"}));
  sub->add_option("--nozzle", command->nozzle,
                  "fdm nozzle, mm: struts of whole extrusion lines (two unless --strut-width/--strut-thickness say "
                  "more)");
  sub->add_flag("--single-wall", command->single_wall,
                "fdm: struts one extrusion line thick along the normal (--nozzle, 0.4 mm unless given), two wide")
      ->excludes("--strut-thickness");
  sub->add_option("--pixel", command->strut_printer.pixel_mm, "sla: the display's pixel, mm")->capture_default_str();
  sub->add_option("--min-wall", command->strut_printer.min_wall_mm, "sla: thinnest wall the resin holds, mm")
      ->capture_default_str();
  sub->add_flag("--keep-corners", command->keep_corners,
                "keep the bow tie corners where the attractions put them (no corner moved to open a narrow face)");
  sub->add_flag("--close-colliding-faces", command->close_colliding_faces,
                "close a face whose hole walls collide at once (no smaller, deeper inset hole tried first)");
  sub->add_flag("--straighten-walls", command->straighten_walls,
                "experimental: a face whose hole walls collide first gets walls on its face normal (not leaning with "
                "the vertex normals)");
  add_extract_options(*sub, command->extract);
  add_triangle_options(*sub, command->triangles);
  sub->add_option("--material", command->material,
                  "base material for the report's predicted elasticity: PLA, PETG, TPU or resin")
      ->capture_default_str();
  sub->add_option("--modulus", command->modulus_mpa, "base material's tensile modulus in MPa (overrides --material)");
  sub->callback([command, sub] {
    command->width_given = sub->get_option("--strut-width")->count() > 0;
    command->thickness_given = sub->get_option("--strut-thickness")->count() > 0;
    command->run();
  });
}

const Registration registration{40, add_lattice};

}  // namespace
}  // namespace auxmesh::cli
