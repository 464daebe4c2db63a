// isomesh-full: every command but view, which it hands to isomesh-view
// (forwarding.h). Users run the front end isomesh, which runs this.
#include "bench_command.h"
#include "cli_main.h"
#include "compare_command.h"
#include "extract_command.h"
#include "forwarding.h"
#include "info_command.h"
#include "labels_command.h"
#include "listing_commands.h"
#include "mpi_session.h"
#include "render_command.h"
#include "sweep_command.h"

int main(int argc, char** argv) {
  isomesh::cli::forward_view_command(argc, argv);
  isomesh::cli::start_mpi_if_launched(&argc, &argv);
  return isomesh::cli::run_cli(argc, argv, [](CLI::App& app) {
    isomesh::cli::add_extract_command(app);
    isomesh::cli::add_labels_command(app);
    isomesh::cli::add_sweep_command(app);
    isomesh::cli::add_info_command(app);
    isomesh::cli::add_render_command(app);
    isomesh::cli::add_forwarded_command(app, "view");
    isomesh::cli::add_bench_command(app);
    isomesh::cli::add_compare_command(app);
    isomesh::cli::add_scenes_command(app);
    isomesh::cli::add_formats_command(app);
  });
}
