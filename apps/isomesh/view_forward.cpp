#include "view_forward.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

namespace isomesh::cli {

void forward_view_command(int argc, char** argv) {
  int command = 1;
  while (command < argc && argv[command][0] == '-') ++command;  // the global flags take no values
  if (command >= argc || std::string(argv[command]) != "view") return;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path viewer = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / "isomesh-view";
  ::execv(viewer.c_str(), argv);
  std::cerr << "isomesh: view: cannot run " << viewer.string() << " (" << std::strerror(errno)
            << "); the viewer is the executable isomesh-view, installed beside isomesh\n";
  std::exit(1);
}

void add_view_forward(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("view", "Open a VTK window on the mesh of a scene or a volume, beside the volume itself");
  cmd->allow_extras();
  cmd->footer("Run by isomesh-view: see isomesh view --help.");
  cmd->callback([] { throw std::logic_error("view: isomesh-view was not run"); });
}

}  // namespace isomesh::cli
