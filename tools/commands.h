// Subcommands of the `auxmesh` command line, one file each (tools/cmd_NAME.cpp).
// Each file registers itself:  static const auxmesh::cli::Registration reg{20, add_info};
// (order = position in --help). Callbacks throw auxmesh::Error on failure, which main()
// turns into one line on stderr and exit code 1.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace auxmesh::cli {

using AddCommand = std::function<void(CLI::App&)>;

struct Registration {
  Registration(int order, AddCommand add);
};

// Adds every registered subcommand to app, in order.
void add_registered_commands(CLI::App& app);

}  // namespace auxmesh::cli
