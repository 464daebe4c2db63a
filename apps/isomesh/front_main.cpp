// isomesh, the front end (forwarding.h): answers --help, --version and info
// itself, linked without VTK and OpenVDB (isomesh_io_without_libraries), so
// that it starts in a few milliseconds; hands every other command, and info
// on an input that needs either library, to isomesh-full or isomesh-view.
#include "cli_main.h"
#include "command_summaries.h"
#include "forwarding.h"
#include "info_command.h"

#include "isomesh/io/without_libraries.h"

#include <string>

int main(int argc, char** argv) {
  using namespace isomesh::cli;
  const std::string command = command_name(argc, argv);
  if (command == "view") run_sibling("isomesh-view", argv);
  if (command != "info") {
    for (const CommandSummary& c : kCommandSummaries) {
      if (command == c.name) run_sibling("isomesh-full", argv);
    }
  }
  try {
    return run_cli(argc, argv, [](CLI::App& app) {
      for (const CommandSummary& c : kCommandSummaries) {
        if (c.name == std::string("info")) {
          add_info_command(app);
        } else {
          add_forwarded_command(app, c.name);
        }
      }
    });
  } catch (const isomesh::LibraryNeeded&) {
    // Nothing was written yet: the full executable runs the command afresh.
    run_sibling("isomesh-full", argv);
  }
}
