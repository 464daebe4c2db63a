#pragma once
#include <CLI/CLI.hpp>

namespace isomesh::cli {

// Registers `isomesh compare` on the app; the callback runs the command.
void add_compare_command(CLI::App& app);

}  // namespace isomesh::cli
