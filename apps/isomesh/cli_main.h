#pragma once
// What every isomesh executable's main does (isomesh, and isomesh-view for
// `isomesh view`): interrupt cleanup, the global flags, the commands the
// caller registers, and one line and an exit code for every failure.
#include <CLI/CLI.hpp>

#include <functional>

namespace isomesh::cli {

int run_cli(int argc, char** argv, const std::function<void(CLI::App&)>& add_commands);

}  // namespace isomesh::cli
