// isomesh: isosurface meshes from density fields. One program with
// subcommands; `view` runs the separate isomesh-view executable (view_forward.h),
// so that VTK's rendering libraries load only for it.
#include "bench_command.h"
#include "cli_main.h"
#include "compare_command.h"
#include "extract_command.h"
#include "info_command.h"
#include "render_command.h"
#include "sweep_command.h"
#include "view_forward.h"

int main(int argc, char** argv) {
  isomesh::cli::forward_view_command(argc, argv);
  return isomesh::cli::run_cli(argc, argv, [](CLI::App& app) {
    isomesh::cli::add_extract_command(app);
    isomesh::cli::add_sweep_command(app);
    isomesh::cli::add_info_command(app);
    isomesh::cli::add_render_command(app);
    isomesh::cli::add_view_forward(app);
    isomesh::cli::add_bench_command(app);
    isomesh::cli::add_compare_command(app);
  });
}
