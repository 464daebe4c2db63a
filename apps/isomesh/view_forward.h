#pragma once
// `isomesh view` is the separate executable isomesh-view beside isomesh
// (apps/viewer), so that VTK's rendering and OpenGL libraries load for the
// viewer only and every other command starts without them.
#include <CLI/CLI.hpp>

namespace isomesh::cli {

// If the command is `view` (the first argument that is not a flag), runs
// isomesh-view with the same arguments in place of this process; returns
// only if the command is another one. Exits 1 with one line if isomesh-view
// cannot be run.
void forward_view_command(int argc, char** argv);

// Lists `view` among the commands of `isomesh --help`.
void add_view_forward(CLI::App& app);

}  // namespace isomesh::cli
