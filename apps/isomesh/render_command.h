#pragma once
#include <CLI/CLI.hpp>

namespace isomesh::cli {

// Registers `isomesh render` on the app; the callback runs the command.
void add_render_command(CLI::App& app);

}  // namespace isomesh::cli
