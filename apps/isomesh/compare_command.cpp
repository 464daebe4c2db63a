// isomesh compare INPUT [--iso V] [--method mc|mc33] [--size WxH] [--step S]
//                 -o OUT.png [--stats FILE.json] [the volume and grid options of extract]
//
// The mesh of a volume and the iso surface of the same volume, seen from the
// same camera: the mesh ray-cast, the iso surface ray-marched (VolumeField),
// and a heat map of their depth difference side by side in one PNG, with
// figures of how far apart they are.
#include "compare_command.h"

#include "camera_options.h"
#include "command_summaries.h"
#include "compare_picture.h"

#include "grid_options.h"
#include "image_size_option.h"
#include "non_finite_options.h"
#include "option_checks.h"
#include "patient_frame.h"
#include "report.h"
#include "threshold_choice.h"
#include "volume_options.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/image_writer.h"
#include "isomesh/io/input_source.h"
#include "isomesh/mesher/method.h"
#include "isomesh/render/iso_marcher.h"
#include "isomesh/render/mesh_raycaster.h"
#include "isomesh/render/surface_comparison.h"
#include "isomesh/volume/volume_field.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace isomesh::cli {
namespace {

// The heat map's colour scale: full red or blue at this depth difference.
constexpr double kHeatScaleVoxels = 0.5;
const glm::vec4 kBackground(0.12f, 0.12f, 0.14f, 1.0f);

struct CompareArgs {
  std::string input;
  std::optional<double> iso;
  std::string method = "mc";
  std::string size = "256x256";
  double step = 0.5;
  GridArgs grid;
  VolumeArgs volume;
  NonFiniteArgs non_finite;
  CameraArgs camera;
  std::string output;
  std::string stats;
  bool quiet = false;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_compare(const CompareArgs& args) {
  // Everything that can be checked before the long work.
  note_input_file(args.input);
  if (!written_in_place(args.output) && std::filesystem::path(args.output).extension() != ".png")
    throw InputError(args.output + ": compare writes PNG; give the output a .png extension");
  // Per pixel: the two surface images (colour, depth, normal), the heat map and the three panels of the output.
  const ImageSize size = parse_image_size(args.size, "--size", 160.0);
  if (args.iso && !std::isfinite(*args.iso)) throw InputError("--iso: the threshold must be a finite number");
  const CameraRequest camera_request = parse_camera_args(args.camera);
  check_output(args.output);
  if (!args.stats.empty()) check_output(args.stats);
  check_distinct_outputs({{"-o", args.output}, {"--stats", args.stats}});
  const MeshMethod method = mesh_method_from_name(args.method);
  ThreadLimit limit(args.grid.threads);

  args.grid.check_scene_grid(args.input, args.volume.read_options());
  LoadedInput in = load_input(args.input, args.grid.voxelize(), args.volume.read_options());
  args.volume.reduce(in);
  const GridGeometry& g = in.volume.geometry();
  const ValueRange range = in.volume.range();
  const NonFinitePlan non_finite = plan_non_finite(args.input, in.volume, range, args.non_finite);

  const ChosenThreshold chosen = choose_threshold(args.iso, in);
  const double iso = chosen.iso;
  non_finite.apply(in.volume, iso);

  auto t = std::chrono::steady_clock::now();
  const IndexedMesh mesh = extract_isosurface(in.volume, iso, method, args.grid.mesh_options());
  const double mesh_seconds = seconds_since(t);
  if (mesh.triangle_count() == 0)
    throw InputError(args.input + ": no surface at threshold " + format_number(iso, 9) + " (value range [" +
                     format_number(range.min) + ", " + format_number(range.max) + "]): nothing to compare");

  const double voxel = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
  // The camera frames the mesh (what is visible), upright for a scan in a patient frame.
  Box3 mesh_box;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) mesh_box.expand(Vec3(mesh.positions[v]));
  const std::optional<PatientFrame> frame = in.volume_info ? patient_frame(*in.volume_info) : std::nullopt;
  const CameraDefaults defaults = view_defaults(frame);
  const ChosenCamera chosen_camera = choose_camera(camera_request, defaults, mesh_box, size.width, size.height);
  const Camera& camera = chosen_camera.camera;
  SurfaceRenderOptions render;
  render.lights = defaults.lights;
  render.background = kBackground;

  t = std::chrono::steady_clock::now();
  const SurfaceImages cast = raycast_mesh(mesh, camera, render);
  const double cast_seconds = seconds_since(t);

  const VolumeField field(in.volume);
  IsoMarchOptions march;
  march.iso = iso;
  march.voxel_size = voxel;
  march.step_voxels = args.step;
  march.render = render;
  t = std::chrono::steady_clock::now();
  const SurfaceImages marched = march_isosurface(field, camera, march);
  const double march_seconds = seconds_since(t);

  const SurfaceComparison c = compare_surfaces(cast, marched, voxel, kHeatScaleVoxels);
  if (c.both + c.a_only + c.b_only == 0)
    throw InputError(args.input + ": neither the mesh nor the ray-marched surface is in view from this camera (" +
                     chosen_camera.description + "): nothing to compare");
  const ColorImage heat = depth_difference_map(cast, marched, voxel, kHeatScaleVoxels, kBackground);
  ComparePicture labels;
  labels.titles[0] = "MESH (" + args.method + ")";
  labels.titles[1] = "RAY-MARCHED ISO SURFACE";
  labels.titles[2] = "DEPTH: MARCHED - MESH";
  labels.scale_voxels = kHeatScaleVoxels;
  labels.voxel = voxel;
  if (length_unit(in) == "mm") labels.unit = "MM";
  labels.background = kBackground;
  const ColorImage picture = compose_compare_picture(cast.color, marched.color, heat, labels);
  write_png(args.output, picture);

  Report r;
  add_input(r, in);
  r.add("value_range", {range.min, range.max}, "[" + format_number(range.min) + ", " + format_number(range.max) + "]");
  non_finite.report(r);
  r.add("method", args.method);
  r.add("iso", iso, format_number(iso, 9) + chosen.note);
  r.add("triangles", mesh.triangle_count());
  r.add("image", {{"width", size.width}, {"height", size.height}},
        std::to_string(size.width) + " x " + std::to_string(size.height) + " per panel (mesh, ray-marched, depth difference)");
  r.add("picture", {{"width", picture.width()}, {"height", picture.height()}, {"panels_top", title_strip_height(size.width)}},
        std::to_string(picture.width()) + " x " + std::to_string(picture.height()) +
            " (the panels side by side, titled, over a legend and the difference's colour bar)");
  report_camera(r, chosen_camera);
  r.add("voxel", voxel, format_number(voxel) + " (the smallest spacing: the unit of the figures below)");
  r.add("step_voxels", args.step);
  r.add("pixels", {{"mesh", c.both + c.a_only}, {"marched", c.both + c.b_only}, {"both", c.both}},
        "mesh " + std::to_string(c.both + c.a_only) + ", ray-marched " + std::to_string(c.both + c.b_only) + ", both " +
            std::to_string(c.both));
  r.add("mesh_only_pixels", c.a_only);
  r.add("marched_only_pixels", c.b_only);
  r.add("depth_rmse_voxels", c.depth_rmse, format_number(c.depth_rmse, 4) + " voxel");
  r.add("depth_max_voxels", c.depth_max, format_number(c.depth_max, 4) + " voxel");
  r.add("depth_beyond_scale_pixels", c.beyond,
        std::to_string(c.beyond) + " (pixels both cover whose depths differ by more than " + format_number(kHeatScaleVoxels) +
            " voxel: full red or blue)");
  r.add("normal_angle_mean_degrees", c.normal_angle_mean_degrees, format_number(c.normal_angle_mean_degrees, 4) + " deg");
  r.add("normal_angle_max_degrees", c.normal_angle_max_degrees, format_number(c.normal_angle_max_degrees, 4) + " deg");
  r.add("heat_scale_voxels", kHeatScaleVoxels,
        "+-" + format_number(kHeatScaleVoxels) + " (red: ray-marched farther, blue: nearer; yellow: mesh only, green: ray-marched only)");
  r.add("seconds", {{in.kind == InputKind::volume_file ? "read" : "voxelize", in.seconds}, {"mesh", mesh_seconds},
                    {"raycast", cast_seconds}, {"march", march_seconds}},
        std::string(in.kind == InputKind::volume_file ? "read " : "voxelize ") + format_number(in.seconds, 3) + ", mesh " +
            format_number(mesh_seconds, 3) + ", raycast " + format_number(cast_seconds, 3) + ", march " +
            format_number(march_seconds, 3));
  r.add("output", args.output);
  if (!args.quiet) r.print(summary_stream({args.output, args.stats}));
  if (!args.stats.empty()) r.save(args.stats);
}

}  // namespace

void add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare", command_description("compare"));
  cmd->footer(std::string(
      "Meshes INPUT at the threshold, ray-casts the mesh (CGAL's AABB tree), and ray-marches\n"
      "the iso surface of the same voxels (trilinear values, the meshers' smooth gradient)\n"
      "from the same camera, which frames the mesh (scenes from 1,0.8,1.6 with y up, scans in\n"
      "a patient frame upright from anterior; --camera-from, --eye, --target, --up and --fov\n"
      "as in render). OUT.png holds three titled panels\n"
      "side by side: the mesh, the ray-marched surface, and a heat map of the depth\n"
      "difference (ray-marched minus mesh): white at 0, red at +0.5 voxel and beyond\n"
      "(ray-marched farther), blue at -0.5 voxel and beyond (nearer); yellow where only the\n"
      "mesh covers the pixel, green where only the ray-marched surface does; below them a\n"
      "legend and the heat map's colour bar, in voxels and world units. Figures\n"
      "(printed, and with --stats as JSON) in voxels of the smallest spacing, over the\n"
      "pixels both cover: depth RMSE and maximum, how many differ by more than 0.5 voxel,\n"
      "mean and largest angle between the normals; and the pixels each covers alone.\n"
      "INPUT is a built-in scene name, a scene file (.json) or a volume file, read as\n"
      "extract reads it.\n") + volume_help + non_finite_help +
      "\nExit codes: 0 ok, 2 bad input or option, no surface at the threshold or none in view,\n"
      "or unwritable output (nothing is written then), 1 failed write (disk full) or\n"
      "internal failure,\n"
      "128 + N when stopped by signal N.");
  cmd->add_option("input", args->input, "Scene name, scene file (.json) or volume file")->required()->check(non_empty());
  cmd->add_option("--iso", args->iso, "Threshold (default: the scene's, or a volume's Otsu threshold, as `info` suggests)")->check(finite_real());
  cmd->add_option("--method", args->method, "Meshing method: " + join_names(mesh_method_names()))
      ->check(CLI::IsMember(mesh_method_names()))
      ->capture_default_str();
  cmd->add_option("--size", args->size, "Size of each panel in pixels, WIDTHxHEIGHT")->capture_default_str()->check(non_empty());
  cmd->add_option("--step", args->step, "Ray-marching step in voxels (the smallest spacing); the crossing is then refined "
                                        "to 1e-4 voxel (0.01..100)")
      ->capture_default_str()
      ->check(real_in(0.01, 100.0));
  add_grid_options(*cmd, args->grid);
  add_volume_options(*cmd, args->volume);
  add_non_finite_options(*cmd, args->non_finite);
  add_camera_options(*cmd, args->camera);
  cmd->add_option("-o,--output", args->output, "Output image (.png): mesh, ray-marched and difference panels")->required()->check(non_empty());
  cmd->add_option("--stats", args->stats, "Also write the printed figures as JSON to this file")->check(non_empty());
  cmd->add_flag("--quiet,-q", args->quiet, "Do not print the summary");
  cmd->callback([args] { run_compare(*args); });
}

}  // namespace isomesh::cli
