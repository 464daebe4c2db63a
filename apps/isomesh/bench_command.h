#pragma once
#include <CLI/CLI.hpp>

namespace isomesh::cli {

// Registers `isomesh bench` on the app; the callback runs the command.
void add_bench_command(CLI::App& app);

}  // namespace isomesh::cli
