// isomesh, the front end (forwarding.h): runs --help, --version, info and
// extract itself, linked without VTK and OpenVDB (the stand-ins of
// isomesh_io_without_libraries and front_stand_ins.cpp), so that it starts in
// a few milliseconds and a few megabytes; hands every other command, and
// info or extract where an input, output or option needs either library, to
// isomesh-full or isomesh-view.
#include "cli_main.h"
#include "command_summaries.h"
#include "extract_command.h"
#include "mpi_session.h"
#include "forwarding.h"
#include "info_command.h"
#include "listing_commands.h"

#include "isomesh/io/without_libraries.h"

#include <string>

int main(int argc, char** argv) {
  using namespace isomesh::cli;
  const std::string command = command_name(argc, argv);
  if (command == "view") run_sibling("isomesh-view", argv);
  // Under mpirun the ranks share the work in isomesh-full, which links MPI.
  if (launched_by_mpirun() && command == "extract") run_sibling("isomesh-full", argv);
  const bool runs_here = command == "info" || command == "extract" || command == "scenes" || command == "formats";
  if (!runs_here) {
    for (const CommandSummary& c : kCommandSummaries) {
      if (command == c.name) run_sibling("isomesh-full", argv);
    }
  }
  try {
    return run_cli(argc, argv, [](CLI::App& app) {
      for (const CommandSummary& c : kCommandSummaries) {
        const std::string name = c.name;
        if (name == "info") {
          add_info_command(app);
        } else if (name == "extract") {
          add_extract_command(app);
        } else if (name == "scenes") {
          add_scenes_command(app);
        } else if (name == "formats") {
          add_formats_command(app);
        } else {
          add_forwarded_command(app, c.name);
        }
      }
    });
  } catch (const isomesh::LibraryNeeded&) {
    // Thrown before any work or output: the full executable runs the command afresh.
    run_sibling("isomesh-full", argv);
  }
}
