// The shared main of the isomesh executables (cli_main.h).
#include "cli_main.h"

#include "forwarding.h"

#include "isomesh/core/error.h"
#include "isomesh/core/interrupt_cleanup.h"
#include "isomesh/version.h"
#include "isomesh/io/library_messages.h"
#include "isomesh/io/output_file.h"

#include <iostream>
#include <new>
#include <string>

namespace isomesh::cli {

int run_cli(int argc, char** argv, const std::function<void(CLI::App&)>& add_commands) {
  // First: an interrupt from here on removes the outputs in progress.
  install_interrupt_cleanup();
  CLI::App app{"isomesh: turns density fields (procedural scenes, scans) into meshes, and measures them."};
  app.require_subcommand(1);
#ifdef ISOMESH_BUILT_WITH_MPI
  app.set_version_flag("--version", "isomesh " ISOMESH_VERSION_STRING " (with MPI: extract under mpirun)");
#else
  app.set_version_flag("--version", "isomesh " ISOMESH_VERSION_STRING);
#endif
  // Options of every command, given before or after the command's name.
  app.fallthrough();
  // Flag callbacks run while parsing, before any command runs.
  route_library_messages(false);
  app.add_flag_callback("--no-sync", [] { set_output_sync(false); },
                        "Do not flush outputs to disk before renaming them into place (faster on slow disks; a crash "
                        "right after may then leave an empty or partial file)");
  app.add_flag_callback("--verbose", [] { route_library_messages(true); },
                        "Also print the libraries' own warnings and errors (VTK's), each prefixed, to stderr");
  add_commands(app);
  std::string names;
  bool known = false;
  // The command named (forwarding.h): its help is the one a bad option points to.
  const std::string named = command_name(argc, argv);
  std::string command;
  for (const CLI::App* sub : app.get_subcommands({})) {
    names += (names.empty() ? "" : ", ") + sub->get_name();
    known |= argc > 1 && sub->get_name() == argv[1];
    if (sub->get_name() == named) command = named;
  }
  if (argc > 1 && argv[1][0] != '-' && !known) {
    std::cerr << "isomesh: unknown command '" << argv[1] << "' (commands: " << names << "; see isomesh --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "isomesh: " << e.what() << " (see isomesh " << (command.empty() ? "" : command + " ") << "--help)\n";
    return 2;
  } catch (const ParameterError& e) {
    // The library names its parameter; the command line names the flag.
    std::cerr << "isomesh: --" << e.parameter() << (e.value().empty() ? "" : " " + e.value()) << ": " << e.problem() << '\n';
    return 2;
  } catch (const InputError& e) {
    std::cerr << "isomesh: " << e.what() << '\n';
    return 2;
  } catch (const WriteError& e) {
    std::cerr << "isomesh: " << e.what() << '\n';
    return 1;
  } catch (const OutputError& e) {
    std::cerr << "isomesh: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "isomesh: out of memory (try a lower --resolution)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "isomesh: internal error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}

}  // namespace isomesh::cli
