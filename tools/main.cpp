// auxmesh: quad mesh -> auxetic bow tie mesh -> printable lattice.
#include "core/errors.h"
#include "tools/commands.h"

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"auxmesh: turn quad meshes into auxetic re-entrant honeycomb (bow tie) lattices"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "auxmesh 0.1.0");
  auxmesh::cli::add_extract_command(app);
  auxmesh::cli::add_info_command(app);
  auxmesh::cli::add_model_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const auxmesh::Error& e) {
    std::cerr << "auxmesh: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "auxmesh: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
