#pragma once
#include <CLI/CLI.hpp>

namespace isomesh::cli {

// Registers `isomesh info` on the app; the callback runs the command.
void add_info_command(CLI::App& app);

}  // namespace isomesh::cli
