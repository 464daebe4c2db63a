#include "forwarding.h"

#include "command_summaries.h"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

namespace isomesh::cli {

std::string command_name(int argc, char** argv) {
  int command = 1;
  while (command < argc && argv[command][0] == '-') ++command;
  return command < argc ? std::string(argv[command]) : std::string();
}

void run_sibling(const std::string& executable, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  const std::filesystem::path sibling = (ec ? std::filesystem::path(argv[0]) : self).parent_path() / executable;
  ::execv(sibling.c_str(), argv);
  std::cerr << "isomesh: cannot run " << sibling.string() << " (" << std::strerror(errno) << "); isomesh is three executables, "
            << "isomesh, isomesh-full and isomesh-view, installed in one folder\n";
  std::exit(1);
}

void forward_view_command(int argc, char** argv) {
  if (command_name(argc, argv) == "view") run_sibling("isomesh-view", argv);
}

void add_forwarded_command(CLI::App& app, const std::string& name) {
  CLI::App* cmd = app.add_subcommand(name, command_description(name));
  cmd->allow_extras();
  cmd->callback([name] { throw std::logic_error(name + ": the executable that runs it was not run"); });
}

}  // namespace isomesh::cli
