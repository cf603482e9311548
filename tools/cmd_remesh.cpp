// auxmesh remesh IN -o OUT: any valid surface -> pure-quad mesh at the cell size of the print.
#include "core/mesh/mesh_measures.h"
#include "core/remesh/remesh_to_quads.h"
#include "io/write_mesh.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

#include <cstdio>
#include <iostream>
#include <memory>

namespace auxmesh::cli {
namespace {

struct RemeshCommand {
  std::filesystem::path input, output, report;
  RemeshOptions remesh;
  std::optional<double> size, scale;

  void run() {
    check_output_path(input, output, {".obj", ".ply", ".off"});
    if (!report.empty()) check_output_path(input, report, {".json"});
    check_size_and_scale(size, scale);
    Mesh mesh = load_mesh(input, {.allow_non_quads = true, .require_quads = false});
    // Remeshed at the print size, so that --cell is in mm there; written back in the input's units.
    const double factor = scale_mesh(mesh, size, scale);
    const RemeshResult result = remesh_to_quads(mesh, remesh);
    Mesh quads = result.quads;
    if (factor != 1.0) scale_about_origin(quads, 1.0 / factor);
    print_remesh_table(stderr, input.string(), result, factor);
    write_mesh(quads, output);
    if (wants_report(report)) write_report(report, remesh_report(result, factor));
    std::fprintf(stderr, "wrote %s\n", output.string().c_str());
  }
};

void add_remesh(CLI::App& app) {
  auto command = std::make_shared<RemeshCommand>();
  CLI::App* sub = app.add_subcommand("remesh", "any valid surface (triangles, quads, mixed) -> pure-quad mesh");
  sub->add_option("input", command->input, "surface mesh (.obj, .off, .ply, .stl)")->required();
  sub->add_option("-o,--output", command->output, "quad mesh (.obj, .ply, .off), in the input's units")->required();
  auto* cell = sub->add_option("--cell", command->remesh.cell,
                               "bow tie width in mm at the print size (quads about half of it on a side)");
  auto* quads = sub->add_option("--quads", command->remesh.quads, "about this many quads instead of --cell");
  cell->excludes(quads);
  auto* size = sub->add_option("--size", command->size, "print size: the longest bounding-box side in mm");
  sub->add_option("--scale", command->scale, "print size as a factor (the input is then in mm)")->excludes(size);
  sub->add_option_function<std::string>(
         "--method",
         [command](const std::string& value) {
           command->remesh.method = value == "pairing" ? RemeshMethod::triangle_pairing : RemeshMethod::position_field;
         },
         "field (vertices on a field-aligned lattice, the default; pairing where it cannot hold) or pairing "
         "(isotropic triangles paired along the cross field)")
      ->check(CLI::IsMember({"field", "pairing"}));
  sub->add_flag("--lattice-flow", command->remesh.lattice_flow,
                "with --method field: mend the lattice's tears that have a partner nearby by a minimum-cost flow, "
                "then snap the vertices to the lattice solved again (off by default: not better on every mesh)");
  sub->add_flag(
      "--cancel-singular-pairs,!--no-cancel-singular-pairs", command->remesh.cancel_singular_pairs,
      "cancel valence 3-5 pairs on the final quads by edge rotations and diagonal collapses (on by "
      "default; --no-cancel-singular-pairs leaves them: fewer regular vertices, in a fifth to two fifths of the "
      "time)");
  sub->add_option("--seed", command->remesh.seed, "orders the field's sweeps and breaks ties: same seed, same mesh");
  sub->add_option("--sharp-angle", command->remesh.sharp_angle_deg,
                  "edges with a dihedral angle above this (degrees) are features the quads follow");
  sub->add_option("--relaxation-sweeps", command->remesh.relaxation_sweeps, "tangential smoothing sweeps");
  sub->add_option("--report", command->report, "write the measures as JSON to this file");
  sub->callback([command] { command->run(); });
}

const Registration registration{5, add_remesh};

}  // namespace
}  // namespace auxmesh::cli
