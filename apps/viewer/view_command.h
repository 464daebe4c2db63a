#pragma once
#include <CLI/CLI.hpp>

namespace isomesh::cli {

// Registers `isomesh view` on the app; the callback runs the command.
void add_view_command(CLI::App& app);

}  // namespace isomesh::cli
