// auxmesh extract IN -o OUT: quad mesh -> bow tie mesh.
#include "io/write_mesh.h"
#include "tools/cli_common.h"
#include "tools/commands.h"

#include <iostream>
#include <memory>

namespace auxmesh::cli {
namespace {

struct ExtractCommand {
  std::filesystem::path input, output, report;
  ExtractOptions extract;
  MeshCheckOptions check;

  void run() const {
    check_output_path(input, output, {".obj", ".ply", ".off"});
    // Before any work: a report that cannot be written would fail the command after the mesh was.
    if (!report.empty()) check_output_path(input, report, {".json"});
    const Mesh quads = load_mesh(input, check);
    const ExtractResult result = extract_bow_ties(quads, extract);
    print_extraction_table(std::cerr, input.string(), result);
    write_mesh(result.bow_tie_mesh, output);
    if (!report.empty()) write_report(report, extraction_report(result));
  }
};

void add_extract(CLI::App& app) {
  auto command = std::make_shared<ExtractCommand>();
  CLI::App* sub = app.add_subcommand("extract", "quad mesh -> bow tie (re-entrant honeycomb) mesh");
  sub->add_option("input", command->input, "quad mesh (.obj, .off, .ply, .stl)")->required();
  sub->add_option("-o,--output", command->output, "bow tie mesh (.obj, .ply with face colours, .off)")->required();
  sub->add_option("--report", command->report, "write the counts as JSON to this file");
  sub->add_flag("--allow-non-quads", command->check.allow_non_quads,
                "accept triangles and other polygons; they become gap faces");
  add_extract_options(*sub, command->extract);
  sub->callback([command] { command->run(); });
}

const Registration registration{10, add_extract};

}  // namespace
}  // namespace auxmesh::cli
