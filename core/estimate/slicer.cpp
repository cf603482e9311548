#include "core/estimate/slicer.h"

#include "io/write_mesh.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace auxmesh {
namespace {

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A fresh folder for the slicer's files, removed when this goes out of scope.
struct TemporaryFolder {
  std::filesystem::path path;
  TemporaryFolder() {
    std::random_device seed;
    path =
        std::filesystem::temp_directory_path() / ("auxmesh-slice-" + std::to_string(seed()) + std::to_string(seed()));
    std::filesystem::create_directories(path);
  }
  ~TemporaryFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

// Writes "key = value" lines as a PrusaSlicer config, a later line replacing an earlier one of the
// same key (in its place): PrusaSlicer refuses a config with a key twice ("duplicate key name"), and
// --slicer-set goes over auxmesh's own settings, --thin-struts' and the machine's.
void write_slicer_config(const std::filesystem::path& file, const std::vector<std::string>& lines) {
  auto key_of = [](const std::string& line) {
    std::string key = line.substr(0, line.find('='));
    while (!key.empty() && key.back() == ' ') key.pop_back();
    return key;
  };
  std::vector<std::string> kept;
  for (const std::string& line : lines) {
    const auto same_key = std::find_if(kept.begin(), kept.end(),
                                       [&](const std::string& earlier) { return key_of(earlier) == key_of(line); });
    if (same_key == kept.end())
      kept.push_back(line);
    else
      *same_key = line;
  }
  std::ofstream ini(file);
  for (const std::string& line : kept) ini << line << "\n";
}

std::string config_line(const char* key, double value) {
  std::ostringstream s;
  s << key << " = " << value;
  return s.str();
}

}  // namespace

bool prusa_slicer_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream folders(path);
  for (std::string folder; std::getline(folders, folder, ':');) {
    std::error_code ec;
    if (!folder.empty() && std::filesystem::exists(std::filesystem::path(folder) / "prusa-slicer", ec)) return true;
  }
  return false;
}

std::vector<std::string> thin_strut_slicer_settings() {
  // A lattice pays per hole: a hop to it (2-6 mm), a retraction and a short loop. Hops shorter than
  // retract_before_travel cross one or two holes and are not retracted (a string across a hole
  // rather than 0.07 s per hop), nor is the change of layer (docs/printing.md, section 2).
  return {"small_perimeter_speed = 100%", "external_perimeter_speed = 100%",
          "seam_position = nearest",      "retract_length = 0.8",
          "retract_speed = 60",           "retract_before_travel = 10",
          "retract_layer_change = 0"};
}

namespace {

// PrusaSlicer times the print with the machine limits only for a Marlin-type G-code flavour (its
// default, reprap, ignores them); the planner takes the smaller of the move's and the axes' limit.
FdmMachine machine(const char* name, const char* profile, double axes, double extruding, double travel, double feedrate,
                   double jerk, double travel_speed) {
  const auto set = config_line;
  return {name,
          profile,
          {"gcode_flavor = marlin2", set("machine_max_acceleration_x", axes), set("machine_max_acceleration_y", axes),
           set("machine_max_acceleration_extruding", extruding), set("machine_max_acceleration_retracting", extruding),
           set("machine_max_acceleration_travel", travel), set("machine_max_feedrate_x", feedrate),
           set("machine_max_feedrate_y", feedrate), set("machine_max_jerk_x", jerk), set("machine_max_jerk_y", jerk),
           set("travel_speed", travel_speed)},
          {.acceleration = std::min(axes, extruding),
           .travel_acceleration = std::min(axes, travel),
           .jerk = jerk,
           .max_feedrate = feedrate}};
}

}  // namespace

const std::vector<FdmMachine>& fdm_machines() {
  static const std::vector<FdmMachine> machines = {
      {"default", "PrusaSlicer's default FFF printer", {}, {}},
      machine("mk3s", "PrusaResearch.ini, Original Prusa i3 MK3S (normal mode)", 1000, 1250, 1250, 200, 8, 180),
      machine("mini", "PrusaResearch.ini, Original Prusa MINI", 2500, 1250, 2500, 180, 8, 150),
      machine("vcore3", "RatRig.ini, RatRig V-Core 3 (Klipper)", 4000, 9000, 4000, 250, 5, 250),
  };
  return machines;
}

std::optional<double> parse_slicer_duration(const std::string& text) {
  std::istringstream in(text);
  double seconds = 0;
  bool any = false;
  for (std::string token; in >> token;) {
    const char unit = token.back();
    token.pop_back();
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (token.empty() || *end != '\0') return std::nullopt;
    switch (unit) {
      case 'd': seconds += value * 86400; break;
      case 'h': seconds += value * 3600; break;
      case 'm': seconds += value * 60; break;
      case 's': seconds += value; break;
      default: return std::nullopt;
    }
    any = true;
  }
  return any ? std::optional<double>(seconds) : std::nullopt;
}

namespace {

// Runs `prusa-slicer ARGUMENTS -o OUTPUT MODEL` with its log in the folder; true when OUTPUT was written.
bool run_prusa_slicer(const TemporaryFolder& folder, const std::string& arguments, const std::filesystem::path& output,
                      const std::filesystem::path& stl) {
  const std::string command = "prusa-slicer " + arguments + " -o " + shell_quote(output.string()) + " " +
                              shell_quote(stl.string()) + " > " + shell_quote((folder.path / "log.txt").string()) +
                              " 2>&1";
  return std::system(command.c_str()) == 0 && std::filesystem::exists(output);
}

std::optional<SlicerEstimate> slice_fdm(const TemporaryFolder& folder, const std::filesystem::path& stl,
                                        const PrintEstimateOptions& options, std::string& note) {
  const auto config = folder.path / "auxmesh.ini", gcode = folder.path / "out.gcode";
  // The paper's comparison: no supports, no infill; no skirt or brim so only the part counts.
  std::vector<std::string> lines = {"fill_density = 0%",
                                    config_line("support_material", options.supports ? 1 : 0),
                                    "skirts = 0",
                                    "brim_width = 0",
                                    config_line("layer_height", options.layer_height),
                                    config_line("first_layer_height", options.layer_height),
                                    config_line("nozzle_diameter", options.nozzle_diameter),
                                    config_line("filament_diameter", options.filament_diameter),
                                    config_line("filament_density", options.density),
                                    "bed_shape = 0x0,1000x0,1000x1000,0x1000",
                                    "max_print_height = 1000"};
  lines.insert(lines.end(), options.slicer_settings.begin(), options.slicer_settings.end());
  write_slicer_config(config, lines);
  if (!run_prusa_slicer(folder, "--export-gcode --load " + shell_quote(config.string()) + " --center 500,500", gcode,
                        stl)) {
    note = "prusa-slicer failed to slice the mesh: geometric estimate only";
    return std::nullopt;
  }
  SlicerEstimate estimate;
  bool have_time = false, have_length = false;
  std::ifstream in(gcode);
  const std::string time_key = "; estimated printing time (normal mode) = ", length_key = "; filament used [mm] = ",
                    mass_key = "; filament used [g] = ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(time_key, 0) == 0) {
      if (auto s = parse_slicer_duration(line.substr(time_key.size()))) {
        estimate.print_seconds = *s;
        have_time = true;
      }
    } else if (line.rfind(length_key, 0) == 0) {
      estimate.filament_mm = std::strtod(line.c_str() + length_key.size(), nullptr);
      have_length = true;
    } else if (line.rfind(mass_key, 0) == 0) {
      estimate.filament_g = std::strtod(line.c_str() + mass_key.size(), nullptr);
    }
  }
  if (!have_time || !have_length) {
    note = "prusa-slicer wrote no estimate for " + stl.filename().string() + ": geometric estimate only";
    return std::nullopt;
  }
  estimate.breakdown = analyse_gcode_file(gcode, options.planner);
  estimate.layers = estimate.breakdown.layers;
  return estimate;
}

std::optional<SlicerEstimate> slice_sla(const TemporaryFolder& folder, const std::filesystem::path& stl,
                                        const PrintEstimateOptions& options, bool rotate, std::string& note) {
  const ResinPrinter& r = options.resin;
  const auto config = folder.path / "sla.ini", archive = folder.path / "out.sl1", summary = folder.path / "config.ini";
  std::ostringstream bed;
  bed << "bed_shape = 0x0," << r.display_width << "x0," << r.display_width << "x" << r.display_height << ",0x"
      << r.display_height;
  std::vector<std::string> lines = {config_line("display_width", r.display_width),
                                    config_line("display_height", r.display_height),
                                    config_line("display_pixels_x", r.pixels_x),
                                    config_line("display_pixels_y", r.pixels_y),
                                    bed.str(),
                                    config_line("max_print_height", r.max_print_height),
                                    config_line("layer_height", r.layer_height),
                                    config_line("initial_layer_height", r.layer_height),
                                    config_line("material_density", r.resin_density),
                                    config_line("supports_enable", options.supports ? 1 : 0),
                                    config_line("pad_enable", options.supports ? 1 : 0)};
  lines.insert(lines.end(), options.slicer_settings.begin(), options.slicer_settings.end());
  write_slicer_config(config, lines);
  char center[64];
  std::snprintf(center, sizeof center, " --center %g,%g", r.display_width / 2, r.display_height / 2);
  if (!run_prusa_slicer(folder,
                        "--export-sla --printer-technology SLA --load " + shell_quote(config.string()) +
                            (rotate ? " --rotate 90" : "") + center,
                        archive, stl)) {
    note = "prusa-slicer failed to slice the mesh for SLA: geometric estimate only";
    return std::nullopt;
  }
  const std::string unzip =
      "unzip -p " + shell_quote(archive.string()) + " config.ini > " + shell_quote(summary.string()) + " 2> /dev/null";
  SlicerEstimate estimate;
  bool have_time = false, have_volume = false;
  if (std::system(unzip.c_str()) == 0) {
    std::ifstream in(summary);
    for (std::string line; std::getline(in, line);) {
      const auto equals = line.find('=');
      if (equals == std::string::npos) continue;
      std::string key = line.substr(0, equals);
      while (!key.empty() && key.back() == ' ') key.pop_back();
      const double value = std::strtod(line.c_str() + equals + 1, nullptr);
      if (key == "printTime") estimate.print_seconds = value, have_time = true;
      if (key == "usedMaterial") estimate.resin_ml = value, have_volume = true;
      if (key == "numFast" || key == "numSlow") estimate.layers += std::size_t(value);
    }
  }
  if (!have_time || !have_volume) {
    note = "prusa-slicer's SLA archive has no printTime or usedMaterial (is unzip installed?): geometric estimate only";
    return std::nullopt;
  }
  estimate.resin_g = estimate.resin_ml * r.resin_density;
  return estimate;
}

}  // namespace

std::optional<SlicerEstimate> slice_with_prusa_slicer(const Mesh& triangles, const PrintEstimateOptions& options,
                                                      std::string& note, bool rotate) {
  if (!prusa_slicer_available()) {
    note = "prusa-slicer is not installed: geometric estimate only";
    return std::nullopt;
  }
  TemporaryFolder folder;
  const auto stl = folder.path / "model.stl";
  write_mesh(triangles, stl);
  return options.printer == PrinterKind::sla ? slice_sla(folder, stl, options, rotate, note)
                                             : slice_fdm(folder, stl, options, note);
}

}  // namespace auxmesh
