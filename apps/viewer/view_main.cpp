// isomesh-view: the `isomesh view` command (isomesh runs it; forwarding.h),
// an executable of its own so that only it loads VTK's rendering libraries.
#include "cli_main.h"
#include "view_command.h"

int main(int argc, char** argv) {
  return isomesh::cli::run_cli(argc, argv, [](CLI::App& app) { isomesh::cli::add_view_command(app); });
}
