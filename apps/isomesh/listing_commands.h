#pragma once
// isomesh scenes and isomesh formats: what INPUT and -o may name, printed
// once instead of in every command's help.
#include <CLI/CLI.hpp>

namespace isomesh::cli {

void add_scenes_command(CLI::App& app);
void add_formats_command(CLI::App& app);

}  // namespace isomesh::cli
