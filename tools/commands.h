// Subcommands of the `auxmesh` command line, one file each (tools/cmd_NAME.cpp).
// Each adds its CLI11 subcommand with a callback; callbacks throw auxmesh::Error on failure,
// which main() turns into one line on stderr and exit code 1.
#pragma once

#include <CLI/CLI.hpp>

namespace auxmesh::cli {

void add_extract_command(CLI::App& app);
void add_info_command(CLI::App& app);
void add_model_command(CLI::App& app);

}  // namespace auxmesh::cli
