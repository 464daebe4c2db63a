#pragma once
// isomesh is three executables in one folder, so that each command loads only
// the shared libraries it calls:
//   isomesh       the front end (front_main.cpp): --help, --version, and info
//                 on every input it reads without VTK or OpenVDB; it hands
//                 every other command on to
//   isomesh-full  every command but view (main.cpp), and
//   isomesh-view  the viewer, with VTK's rendering (apps/viewer).
// A command is handed on by exec, with the same arguments, in place of the
// process, so exit codes, signals and outputs are the sibling's own.
#include <CLI/CLI.hpp>

#include <string>

namespace isomesh::cli {

// The command the arguments name: the first that is not a flag (the global
// flags take no values); empty if there is none.
std::string command_name(int argc, char** argv);

// Runs `executable`, from this executable's folder, with these arguments in
// place of this process. Exits 1 with one line if it cannot be run.
[[noreturn]] void run_sibling(const std::string& executable, char** argv);

// If the command is `view`, runs isomesh-view; returns for any other.
void forward_view_command(int argc, char** argv);

// Lists a command that a sibling runs in this executable's --help; it is
// handed on before parsing, so its definition here has no options.
void add_forwarded_command(CLI::App& app, const std::string& name);

}  // namespace isomesh::cli
