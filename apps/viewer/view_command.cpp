// isomesh view INPUT [--iso V] [--method mc|mc33] [--resolution N | --voxel-size H]
//              [--size WxH] [--no-volume] [--screenshot OUT.png]
#include "view_command.h"

#include "command_summaries.h"

#include "camera_options.h"
#include "component_options.h"
#include "patient_frame.h"
#include "grid_options.h"
#include "image_size_option.h"
#include "non_finite_options.h"
#include "option_checks.h"
#include "threshold_choice.h"
#include "volume_options.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/input_source.h"
#include "isomesh/mesher/method.h"
#include "viewer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <optional>

namespace isomesh::cli {
namespace {

struct ViewArgs {
  std::string input;
  std::optional<double> iso;
  std::string method = "mc";
  GridArgs grid;
  VolumeArgs volume;
  NonFiniteArgs non_finite;
  std::string size = "1200x600";
  bool no_volume = false;
  std::string screenshot;
  ComponentArgs components;
  CameraArgs camera;
};

void run_view(const ViewArgs& args) {
  const ImageSize size = parse_image_size(args.size);
  // Smaller windows cannot show the slider and the overlay.
  if (size.width < 16 || size.height < 16) throw InputError("--size: the window must be at least 16x16, got '" + args.size + "'");
  const int width = size.width, height = size.height;
  if (!args.screenshot.empty()) {
    note_input_file(args.input);
    if (!written_in_place(args.screenshot) && std::filesystem::path(args.screenshot).extension() != ".png")
      throw InputError(args.screenshot + ": the screenshot must be a .png file");
    check_output(args.screenshot);
  }
  if (args.iso && !std::isfinite(*args.iso)) throw InputError("--iso: the threshold must be a finite number");
  const MeshMethod method = mesh_method_from_name(args.method);
  const CameraRequest camera_request = parse_camera_args(args.camera);  // its errors before any long work
  // VTK needs an X server even off-screen; without one it would crash.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw InputError("view: no X display (DISPLAY is not set); on a headless machine run it as xvfb-run -a isomesh view ...");
  ThreadLimit limit(args.grid.threads);
  args.grid.check_scene_grid(args.input, args.volume.read_options());

  LoadedInput in = load_input(args.input, args.grid.voxelize(), args.volume.read_options());
  args.volume.reduce(in);
  const ValueRange range = in.volume.range();
  const NonFinitePlan non_finite = plan_non_finite(args.input, in.volume, range, args.non_finite);
  const ChosenThreshold chosen = choose_threshold(args.iso, in);
  // Non-finite samples are replaced once, for the starting threshold.
  non_finite.apply(in.volume, chosen.iso);

  viewer::ViewerOptions opt;
  opt.iso = chosen.iso;
  opt.method = method;
  opt.pieces = args.components.filter();
  // The camera as render and compare choose it, on the volume's box: scans
  // in a patient frame upright from the front, scenes from 1,0.8,1.6.
  const std::optional<PatientFrame> frame = in.volume_info ? patient_frame(*in.volume_info) : std::nullopt;
  const ChosenCamera chosen_camera = choose_camera(camera_request, view_defaults(frame), in.volume.geometry().bounds(), args.no_volume ? width : width / 2, height);
  opt.camera = viewer::ViewerOptions::StartCamera{chosen_camera.camera.eye, chosen_camera.camera.target, chosen_camera.camera.up,
                                          chosen_camera.camera.fov_y_degrees};
  opt.show_volume = !args.no_volume;
  opt.width = width;
  opt.height = height;
  opt.offscreen = !args.screenshot.empty();
  opt.title = "isomesh view " + args.input;
  viewer::Viewer v(in.volume, opt);
  if (!args.screenshot.empty()) {
    v.save_screenshot(args.screenshot);
    std::cout << "wrote " << args.screenshot << " (" << width << "x" << height << "): " << v.overlay_text() << '\n';
    return;
  }
  std::cout << "isomesh view: " << args.input << " at " << chosen.iso << chosen.note << "; press h for the keys\n";
  v.run();
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand("view", command_description("view"));
  cmd->footer(std::string("INPUT is a built-in scene name, a scene file (.json) or a volume file, as for extract.\n") + volume_help +
              "\nThe left viewport shows the mesh made by isomesh's own mesher, the right one the volume\n"
              "(VTK's vtkSmartVolumeMapper, opacity rising above the threshold); both share one camera.\n"
              "The slider sets the threshold: the mesh is re-extracted on a worker thread while the\n"
              "window stays responsive, and the overlay shows vertices, triangles, seconds, components,\n"
              "Euler characteristic and whether the mesh is closed.\n\n" +
              viewer::Viewer::key_help() +
              "\nWith --screenshot the view is rendered once off-screen, written as PNG, and the command\n"
              "exits (for scripts; an X server is still needed: use xvfb-run -a on a headless machine).\n"
              "Exit codes: 0 ok, 2 bad input or option or unwritable output, 1 failed write (disk\n"
              "full) or internal failure, 128 + N when stopped by signal N.");
  cmd->add_option("input", args->input, "Scene name, scene file (.json) or volume file")->required()->check(non_empty());
  cmd->add_option("--iso", args->iso, "Starting threshold (default: the scene's, or a volume's Otsu threshold, as `info` suggests)")
      ->check(finite_real());
  cmd->add_option("--method", args->method, "Starting method: " + join_names(mesh_method_names()))
      ->check(CLI::IsMember(mesh_method_names()))
      ->capture_default_str();
  add_grid_options(*cmd, args->grid);
  add_volume_options(*cmd, args->volume);
  add_non_finite_options(*cmd, args->non_finite);
  add_component_options(*cmd, args->components);
  add_camera_options(*cmd, args->camera);
  cmd->add_option("--size", args->size, "Window (or screenshot) size WxH")->capture_default_str()->check(non_empty());
  cmd->add_flag("--no-volume", args->no_volume, "Start with the volume viewport hidden (key v shows it)");
  cmd->add_option("--screenshot", args->screenshot, "Render once off-screen to this PNG and exit")->check(non_empty());
  cmd->callback([args] { run_view(*args); });
}

}  // namespace isomesh::cli
