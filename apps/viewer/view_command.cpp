// isomesh view INPUT [--iso V] [--method mc|mc33] [--resolution N | --voxel-size H]
//              [--size WxH] [--no-volume] [--screenshot OUT.png]
// isomesh view LABELMAP --labels [all|L,A-B] [--background V] [--smooth N] [--names FILE] ...
//   (label mode; also without --labels when names lie beside LABELMAP)
#include "view_command.h"

#include "command_summaries.h"

#include "camera_options.h"
#include "component_options.h"
#include "patient_frame.h"
#include "grid_options.h"
#include "image_size_option.h"
#include "label_selection.h"
#include "non_finite_options.h"
#include "option_checks.h"
#include "threshold_choice.h"
#include "volume_options.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/input_source.h"
#include "isomesh/io/label_names.h"
#include "isomesh/mesher/method.h"
#include "viewer.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <limits>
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
  // Label mode.
  std::string labels;  // "" when --labels comes without a value: all
  Label background = 0;
  int smooth = 0;
  std::string names;
  // Which options were given (set when the command is registered).
  CLI::Option *method_option = nullptr, *labels_option = nullptr, *background_option = nullptr,
              *smooth_option = nullptr, *names_option = nullptr, *nan_option = nullptr, *inf_option = nullptr;
};

// --labels' value as parse_label_selection takes it. --labels may come
// without a value, so CLI11 takes the word after it for one: a file named
// there is the INPUT written after --labels.
CLI::Validator label_selection() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty()) return "";
        try {
          parse_label_selection(s);
        } catch (const InputError& e) {
          std::string why = e.what();
          if (why.rfind("--labels: ", 0) == 0) why = why.substr(10);
          std::error_code ec;
          if (std::filesystem::exists(s, ec)) why += "; its value is optional: write INPUT before --labels, or --labels=all";
          return why;
        }
        return "";
      },
      "all|L,A-B");
}

// The label mode's options given, or "" (for messages).
std::string label_option_given(const ViewArgs& args) {
  for (const CLI::Option* o : {args.labels_option, args.background_option, args.smooth_option, args.names_option})
    if (o && o->count() > 0) return o->get_name();
  return "";
}

// An option given that only the threshold view takes (it keeps a label map
// with names beside it in the threshold view), or "".
std::string threshold_option_given(const ViewArgs& args) {
  if (args.iso) return "--iso";
  if (args.components.filter().active()) return args.components.keep_largest > 0 ? "--keep-largest" : "--min-component";
  if (args.volume.downsample != 1) return "--downsample";
  for (const CLI::Option* o : {args.method_option, args.nan_option, args.inf_option})
    if (o && o->count() > 0) return o->get_name();
  return "";
}

// Label mode: the label map's surfaces, one actor per label.
void run_label_view(const ViewArgs& args, const ImageSize& size, const CameraRequest& camera_request, const LabelNames& names,
                    const std::vector<std::filesystem::path>& name_files) {
  const std::string other = threshold_option_given(args);
  if (other == "--downsample") throw InputError("--downsample: labels cannot be averaged (use --roi to take a part)");
  if (!other.empty())
    throw InputError(other + ": only for a threshold; " + label_option_given(args) + " views the input by label (leave out one of them)");
  const std::optional<std::vector<Label>> chosen = parse_label_selection(args.labels.empty() ? "all" : args.labels);

  const ReadOptions read = args.volume.read_options();
  const auto t0 = std::chrono::steady_clock::now();
  LoadedInput in = load_input(args.input, {}, read, /*keep_stored_type=*/args.volume.roi.empty());
  args.volume.reduce(in);
  const SampleVolume samples(in.stored ? std::move(*in.stored) : SampleVolume(std::move(in.volume)));
  in.stored.reset();
  viewer::LabelRequest request;
  request.labels = chosen;
  request.background = args.background;
  request.smooth = args.smooth;
  viewer::LabelMeshes surfaces = viewer::mesh_labels(samples, request);
  if (surfaces.surfaces.empty())
    throw InputError(args.input + ": no label to show " +
                     (chosen ? "among --labels " + args.labels : "besides the background " + std::to_string(args.background)));
  const std::size_t label_count = surfaces.surfaces.size(), triangles = surfaces.triangles;

  viewer::ViewerOptions opt;
  const std::optional<PatientFrame> frame = in.volume_info ? patient_frame(*in.volume_info) : std::nullopt;
  const ChosenCamera chosen_camera =
      choose_camera(camera_request, view_defaults(frame), samples.geometry().bounds(), args.no_volume ? size.width : size.width / 2, size.height);
  opt.camera = viewer::ViewerOptions::StartCamera{chosen_camera.camera.eye, chosen_camera.camera.target, chosen_camera.camera.up,
                                                  chosen_camera.camera.fov_y_degrees};
  opt.show_volume = !args.no_volume;
  opt.width = size.width;
  opt.height = size.height;
  opt.offscreen = !args.screenshot.empty();
  opt.title = "isomesh view " + args.input + " (labels)";
  viewer::Viewer v(samples, std::move(surfaces), names, opt);
  const double open_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::string named;
  for (const auto& f : name_files) named += (named.empty() ? "" : ", ") + f.string();
  std::cout << "isomesh view: " << args.input << ": " << label_count << (label_count == 1 ? " label, " : " labels, ") << triangles
            << " triangles" << (named.empty() ? "" : ", names from " + named) << " (opened in "
            << std::fixed << std::setprecision(2) << open_seconds << std::defaultfloat << " s)\n";
  if (!args.screenshot.empty()) {
    v.save_screenshot(args.screenshot);
    std::cout << "wrote " << args.screenshot << " (" << size.width << "x" << size.height << "): " << v.overlay_text() << '\n';
    return;
  }
  std::cout << "isomesh view: label mode; click a surface to pick its label, press h for the keys\n" << std::flush;
  v.run();
}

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
  // Label mode: asked for by its options, or when the input comes with label
  // names (a table beside it, a .seg.nrrd's segments) and no threshold.
  const std::string label_option = label_option_given(args);
  const bool volume_file = classify_input(args.input, args.volume.read_options()) == InputKind::volume_file;
  if (!label_option.empty()) {
    if (!volume_file)
      throw InputError(label_option + ": label mode views a label map (a volume file of integer labels), not a procedural scene");
    std::vector<std::filesystem::path> files;
    LabelNames names;
    if (!args.names.empty()) {
      names = read_label_names(args.names);
      files.push_back(args.names);
    } else {
      names = names_beside(args.input, &files);
    }
    return run_label_view(args, size, camera_request, names, files);
  }
  if (volume_file && threshold_option_given(args).empty()) {
    std::vector<std::filesystem::path> files;
    LabelNames names = names_beside(args.input, &files);
    if (!names.empty()) {
      std::string listed;
      for (const auto& f : files) listed += (listed.empty() ? "" : ", ") + f.filename().string();
      std::cout << "isomesh view: " << args.input << " has label names beside it (" << listed
                << "): opening it in label mode (--iso V views a threshold instead)\n";
      return run_label_view(args, size, camera_request, names, files);
    }
  }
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
              "\nLabel mode (a label map, a segmentation of integer labels): --labels [all|3,7,10-20], or\n"
              "any of --background, --smooth, --names; also without them when the input has names beside\n"
              "it (aal.nii.gz: aal.nii.txt, aal.nii.lut; a .seg.nrrd's segments) and no --iso is given.\n"
              "Each label's surface (as isomesh labels makes it: discrete marching cubes, or with --smooth N\n"
              "taken from the interfaces smoothed N iterations) is drawn in its colour from the names table\n"
              "(else a categorical palette); the right viewport shows the label map in the same colours.\n"
              "A list of the labels (value, name, triangles, hidden) replaces the threshold slider:\n"
              "the keys walk it, hide and show labels (in both viewports), and a click picks a label.\n\n" +
              viewer::Viewer::label_key_help() +
              "\nWith --screenshot the view is rendered once off-screen, written as PNG, and the command\n"
              "exits (for scripts; an X server is still needed: use xvfb-run -a on a headless machine).\n"
              "Exit codes: 0 ok, 2 bad input or option or unwritable output, 1 failed write (disk\n"
              "full) or internal failure, 128 + N when stopped by signal N.");
  cmd->add_option("input", args->input, "Scene name, scene file (.json) or volume file")->required()->check(non_empty());
  cmd->add_option("--iso", args->iso, "Starting threshold (default: the scene's, or a volume's Otsu threshold, as `info` suggests)")
      ->check(finite_real());
  args->method_option = cmd->add_option("--method", args->method, "Starting method: " + join_names(mesh_method_names()))
      ->check(CLI::IsMember(mesh_method_names()))
      ->capture_default_str();
  args->labels_option = cmd->add_option("--labels", args->labels, "Label mode: the labels to show, all (the default) or a list and ranges: 3,7,10-20")
      ->expected(0, 1)
      ->check(label_selection());
  args->background_option = cmd->add_option("--background", args->background, "Label mode: the label that is not shown (empty space)")
      ->check(whole_in(std::numeric_limits<Label>::min(), std::numeric_limits<Label>::max()))
      ->capture_default_str();
  args->smooth_option = cmd->add_option("--smooth", args->smooth, "Label mode: surfaces from the interfaces smoothed N iterations (0: discrete marching cubes)")
      ->check(whole_in(0, 10000))
      ->capture_default_str();
  args->names_option = cmd->add_option("--names", args->names, "Label mode: names and colours, lines 'VALUE NAME [R G B]' (default: a table beside the input)")
      ->check(non_empty());
  add_grid_options(*cmd, args->grid);
  add_volume_options(*cmd, args->volume);
  add_non_finite_options(*cmd, args->non_finite);
  args->nan_option = cmd->get_option_no_throw("--nan-as");
  args->inf_option = cmd->get_option_no_throw("--inf-as");
  add_component_options(*cmd, args->components);
  add_camera_options(*cmd, args->camera);
  cmd->add_option("--size", args->size, "Window (or screenshot) size WxH")->capture_default_str()->check(non_empty());
  cmd->add_flag("--no-volume", args->no_volume, "Start with the volume viewport hidden (key v shows it)");
  cmd->add_option("--screenshot", args->screenshot, "Render once off-screen to this PNG and exit")->check(non_empty());
  cmd->callback([args] { run_view(*args); });
}

}  // namespace isomesh::cli
