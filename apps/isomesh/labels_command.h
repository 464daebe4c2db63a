#pragma once
#include <CLI/CLI.hpp>

namespace isomesh::cli {

// Registers `isomesh labels` on the app: the surfaces of a label map's labels.
void add_labels_command(CLI::App& app);

}  // namespace isomesh::cli
