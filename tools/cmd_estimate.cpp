// auxmesh estimate MESH [--compare OTHER]: print time and material, from the geometry and, when
// PrusaSlicer is installed, from a real slice (no supports, no infill), side by side.
#include "core/estimate/print_estimate.h"
#include "core/estimate/slicer.h"
#include "core/mesh/errors.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace auxmesh::cli {
namespace {

nlohmann::json breakdown_report(const GcodeBreakdown& b) {
  nlohmann::json features = nlohmann::json::array();
  for (const GcodeFeature& f : b.features)
    features.push_back({{"name", f.name},
                        {"moves", f.moves},
                        {"paths", f.paths},
                        {"length_mm", f.length_mm},
                        {"filament_mm", f.filament_mm},
                        {"seconds", f.seconds}});
  return {{"layers", b.layers},
          {"features", features},
          {"travel_moves", b.travel_moves},
          {"travel_mm", b.travel_mm},
          {"travel_seconds", b.travel_seconds},
          {"retractions", b.retractions},
          {"retraction_seconds", b.retraction_seconds},
          {"other_seconds", b.other_seconds},
          {"planned_seconds", b.planned_seconds()}};
}

nlohmann::json estimate_report(const PrintEstimate& e, bool sla, const std::vector<std::string>& settings) {
  nlohmann::json j = {{"closed", e.closed},           {"volume_mm3", e.volume_mm3}, {"area_mm2", e.area_mm2},
                      {"filament_mm", e.filament_mm}, {"mass_g", e.mass_g},         {"slicer", nullptr}};
  auto slice = [&](const SlicerEstimate& s) -> nlohmann::json {
    if (sla)
      return {
          {"print_seconds", s.print_seconds}, {"resin_ml", s.resin_ml}, {"resin_g", s.resin_g}, {"layers", s.layers}};
    return {{"print_seconds", s.print_seconds},
            {"filament_mm", s.filament_mm},
            {"filament_g", s.filament_g},
            {"gcode", breakdown_report(s.breakdown)}};
  };
  j["printer"] = sla ? "sla" : "fdm";
  j["slicer_settings"] = settings;
  if (e.slicer) j["slicer"] = slice(*e.slicer);
  if (e.slicer_supported) j["slicer_supported"] = slice(*e.slicer_supported);
  if (!e.slicer || !e.slicer_note.empty()) j["slicer_note"] = e.slicer_note;
  return j;
}

std::string minutes(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f min", seconds / 60);
  return buffer;
}

// Where the time goes, from the G-code: the planner's seconds, shown as shares of PrusaSlicer's own total.
void print_breakdown(const std::string& name, const SlicerEstimate& e) {
  const GcodeBreakdown& b = e.breakdown;
  const double planned = b.planned_seconds();
  std::printf("  %s: %zu layers; G-code moves timed by a look-ahead planner: %.1f min (PrusaSlicer %.1f min)\n",
              name.c_str(), b.layers, planned / 60, e.print_seconds / 60);
  std::printf("    %-22s %8s %9s %10s %9s %6s\n", "", "paths", "moves", "length m", "min", "share");
  auto row = [&](const std::string& what, std::size_t paths, std::size_t moves, double mm, double seconds) {
    std::printf("    %-22s %8zu %9zu %10.2f %9.1f %5.1f%%\n", what.c_str(), paths, moves, mm / 1000, seconds / 60,
                planned > 0 ? 100 * seconds / planned : 0.0);
  };
  for (const GcodeFeature& f : b.features) row(f.name, f.paths, f.moves, f.length_mm, f.seconds);
  row("travel", 0, b.travel_moves, b.travel_mm, b.travel_seconds);
  row("retractions", 0, b.retractions, 0, b.retraction_seconds);
  row("z and other", 0, 0, 0, b.other_seconds);
}

// What the slicer is told for `key`, in mm: `fallback` (auxmesh's own value) unless a later
// setting ("key = value", from --slicer-set or a machine) replaces it, as it does in the config.
std::string slicer_mm(const std::vector<std::string>& settings, const std::string& key, double fallback,
                      const char* format) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, fallback);
  std::string value = buffer;
  const std::string prefix = key + " = ";
  for (const std::string& setting : settings)
    if (setting.compare(0, prefix.size(), prefix) == 0) value = setting.substr(prefix.size());
  return value;
}

struct EstimateCommand {
  std::filesystem::path mesh, compare, report;
  PrintEstimateOptions options;
  bool no_slicer = false, breakdown = false, thin_struts = false;
  std::vector<std::string> slicer_settings;
  std::string printer = "fdm", machine = "default";

  void run() {
    options.use_slicer = !no_slicer;
    options.printer = printer == "sla" ? PrinterKind::sla : PrinterKind::fdm;
    if (machine != "default" && options.printer != PrinterKind::fdm)
      throw InvalidInputError("--machine is for --printer fdm, not " + printer);
    if (thin_struts) options.slicer_settings = thin_strut_slicer_settings();
    for (const FdmMachine& m : fdm_machines())
      if (m.name == machine) {
        options.slicer_settings.insert(options.slicer_settings.end(), m.slicer_settings.begin(),
                                       m.slicer_settings.end());
        options.planner = m.planner;
      }
    for (const std::string& setting : slicer_settings) {
      const auto equals = setting.find('=');
      if (equals == std::string::npos || equals == 0 || setting.find('\n') != std::string::npos)
        throw InvalidInputError("--slicer-set " + setting + ": expected KEY=VALUE (a PrusaSlicer setting)");
      options.slicer_settings.push_back(setting.substr(0, equals) + " = " + setting.substr(equals + 1));
    }
    if (!report.empty()) {  // like an output: --report MESH would overwrite the mesh
      check_output_path(mesh, report, {".json"});
      if (!compare.empty()) check_output_path(compare, report, {".json"});
    }
    MeshCheckOptions any_polygons;
    any_polygons.require_quads = false;
    const PrintEstimate a = estimate_print(load_mesh(mesh, any_polygons), options);
    std::optional<PrintEstimate> b;
    if (!compare.empty()) b = estimate_print(load_mesh(compare, any_polygons), options);
    print(a, b);
    if (!wants_report(report)) return;
    const bool sla = options.printer == PrinterKind::sla;
    nlohmann::json j = estimate_report(a, sla, options.slicer_settings);
    if (!sla) j["machine"] = machine;
    if (b) {
      j["compare"] = estimate_report(*b, sla, options.slicer_settings);
      j["ratios"] = {{"volume", a.volume_mm3 / b->volume_mm3}, {"mass", a.mass_g / b->mass_g}};
      if (a.slicer && b->slicer) {
        j["ratios"]["print_time"] = a.slicer->print_seconds / b->slicer->print_seconds;
        j["ratios"]["material"] =
            sla ? a.slicer->resin_ml / b->slicer->resin_ml : a.slicer->filament_mm / b->slicer->filament_mm;
      }
      if (a.slicer_supported && b->slicer_supported) {
        j["ratios"]["print_time_supported"] = a.slicer_supported->print_seconds / b->slicer_supported->print_seconds;
        j["ratios"]["material_supported"] = sla ? a.slicer_supported->resin_ml / b->slicer_supported->resin_ml
                                                : a.slicer_supported->filament_mm / b->slicer_supported->filament_mm;
      }
    }
    write_report(report, j);
  }

  void print(const PrintEstimate& a, const std::optional<PrintEstimate>& b) const {
    auto row = [&](const char* name, double x, double y, const char* unit) {
      std::printf("  %-26s %12.2f %s", name, x, unit);
      if (b) std::printf("  %12.2f %s  ratio %.3f", y, unit, y != 0 ? x / y : 0.0);
      std::printf("\n");
    };
    std::printf("%s%s%s\n", mesh.string().c_str(), b ? "  vs  " : "", b ? compare.string().c_str() : "");
    for (const auto& [name, e] : {std::pair{&mesh, &a}, std::pair{&compare, b ? &*b : nullptr}})
      if (e && !e->closed)
        std::printf("  warning: %s is not closed: its volume and mass mean little\n", name->string().c_str());
    const PrintEstimate none;
    const PrintEstimate& o = b ? *b : none;
    row("volume", a.volume_mm3, o.volume_mm3, "mm3");
    row("surface", a.area_mm2, o.area_mm2, "mm2");
    row("filament (geometry)", a.filament_mm, o.filament_mm, "mm ");
    row("mass (geometry)", a.mass_g, o.mass_g, "g  ");
    const bool sliced = a.slicer && (!b || b->slicer);
    if (!sliced) {
      std::printf("  no slicer estimate: %s\n", (a.slicer ? b->slicer_note : a.slicer_note).c_str());
      return;
    }
    const bool sla = options.printer == PrinterKind::sla;
    auto slicer_rows = [&](const char* label, const SlicerEstimate* x, const SlicerEstimate* y) {
      const SlicerEstimate empty;
      const SlicerEstimate& other = y ? *y : empty;
      const std::string time = std::string("print time (") + label + ")";
      row(time.c_str(), x->print_seconds / 60, other.print_seconds / 60, "min");
      if (sla) {
        row((std::string("resin (") + label + ")").c_str(), x->resin_ml, other.resin_ml, "ml ");
        row((std::string("resin mass (") + label + ")").c_str(), x->resin_g, other.resin_g, "g  ");
      } else {
        row((std::string("filament (") + label + ")").c_str(), x->filament_mm, other.filament_mm, "mm ");
        row((std::string("mass (") + label + ")").c_str(), x->filament_g, other.filament_g, "g  ");
      }
    };
    slicer_rows("PrusaSlicer", &*a.slicer, b ? &*b->slicer : nullptr);
    if (a.slicer_supported && (!b || b->slicer_supported))
      slicer_rows("with supports", &*a.slicer_supported, b ? &*b->slicer_supported : nullptr);
    else if (options.supports)
      std::printf("  no estimate with supports: %s\n", (a.slicer_supported ? b->slicer_note : a.slicer_note).c_str());
    if (sla)
      std::printf("  (PrusaSlicer SLA: %g x %g mm display, %.3f mm pixels, %s mm layers, resin %g g/ml%s)\n",
                  options.resin.display_width, options.resin.display_height, options.resin.pixel_mm(),
                  slicer_mm(options.slicer_settings, "layer_height", options.resin.layer_height, "%.3f").c_str(),
                  options.resin.resin_density, options.supports ? "; supports and pad as PrusaSlicer makes them" : "");
    else
      std::printf("  (PrusaSlicer: %s, no infill, %s mm layers, %s mm nozzle%s%s%s%s; print time %s)\n",
                  options.supports ? "without and with supports" : "no supports",
                  slicer_mm(options.slicer_settings, "layer_height", options.layer_height, "%.2f").c_str(),
                  slicer_mm(options.slicer_settings, "nozzle_diameter", options.nozzle_diameter, "%.2f").c_str(),
                  machine == "default" ? "" : ", machine limits of ", machine == "default" ? "" : machine.c_str(),
                  thin_struts ? ", thin-strut settings" : "", slicer_settings.empty() ? "" : ", --slicer-set",
                  minutes(a.slicer->print_seconds).c_str());
    if (breakdown && !sla) {
      print_breakdown(mesh.string(), *a.slicer);
      if (b) print_breakdown(compare.string(), *b->slicer);
    }
  }
};

void add_estimate(CLI::App& app) {
  auto command = std::make_shared<EstimateCommand>();
  CLI::App* sub = app.add_subcommand("estimate", "print time and material of a mesh (mm), optionally against another");
  sub->add_option("mesh", command->mesh, "closed mesh in mm (.stl, .obj, .off, .ply)")->required();
  sub->add_option("--compare", command->compare, "a second mesh to compare with (e.g. the original model)");
  sub->add_option("--filament-diameter", command->options.filament_diameter, "mm")->capture_default_str();
  sub->add_option("--density", command->options.density, "g/cm^3 (PLA 1.24)")->capture_default_str();
  sub->add_option("--layer-height", command->options.layer_height, "mm, for the slicer")->capture_default_str();
  sub->add_flag("--no-slicer", command->no_slicer, "geometric estimate only, even if prusa-slicer is installed");
  sub->add_option("--printer", command->printer, "fdm (filament, G-code) or sla (resin: SLA, DLP, MSLA)")
      ->check(CLI::IsMember({"fdm", "sla"}))
      ->capture_default_str();
  sub->add_flag("--supports", command->options.supports,
                "slice a second time with PrusaSlicer's supports (and, for sla, its pad): both are reported");
  ResinPrinter& resin = command->options.resin;
  auto positive = [sub](const char* flag, auto& value, const char* help) {
    sub->add_option(flag, value, help)->check(CLI::PositiveNumber)->capture_default_str();
  };
  positive("--display-width", resin.display_width, "sla: display width, mm");
  positive("--display-height", resin.display_height, "sla: display height, mm");
  positive("--pixels-x", resin.pixels_x, "sla: display pixels along the width");
  positive("--pixels-y", resin.pixels_y, "sla: display pixels along the height");
  positive("--max-height", resin.max_print_height, "sla: highest print, mm");
  sub->add_option("--resin-layer-height", resin.layer_height, "sla: layer height, mm")
      ->check(CLI::Range(1e-3, 1.0))
      ->capture_default_str();
  positive("--resin-density", resin.resin_density, "sla: g/ml");
  sub->add_flag("--thin-struts", command->thin_struts,
                "fdm: PrusaSlicer settings for thin struts, on both meshes (small loops at full speed, seam "
                "nearest, short retraction, none on hops under 10 mm; docs/printing.md)");
  std::vector<std::string> machines;
  for (const FdmMachine& m : fdm_machines()) machines.push_back(m.name);
  sub->add_option("--machine", command->machine,
                  "fdm: the printer's machine limits (accelerations, jerk, feed rates, travel speed) from "
                  "PrusaSlicer's profiles, on both meshes: default, mk3s (Prusa i3 MK3S), mini (Prusa MINI), vcore3 "
                  "(RatRig V-Core 3)")
      ->check(CLI::IsMember(machines))
      ->capture_default_str();
  sub->add_option("--slicer-set", command->slicer_settings,
                  "a PrusaSlicer setting KEY=VALUE over auxmesh's (repeatable), e.g. small_perimeter_speed=100%");
  sub->add_flag("--breakdown", command->breakdown,
                "where the print time goes: extrusion per feature, travel, retractions (from the G-code)");
  sub->add_option("--report", command->report, "write the estimate as JSON to this file (with the G-code breakdown)");
  sub->callback([command] { command->run(); });
}

const Registration registration{50, add_estimate};

}  // namespace
}  // namespace auxmesh::cli
