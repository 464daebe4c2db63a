// isomesh render INPUT -o OUT.png [--mode volume|fog|iso] [--iso V] [--size WxH] [--step S] [--phase NAME[:g]]
//                [--transfer PRESET] [--fog H] [--light dir:X,Y,Z|point:X,Y,Z ...]
//                [--camera-from X,Y,Z | --eye X,Y,Z] [--target X,Y,Z] [--up X,Y,Z] [--fov DEG]
//                [--exposure STOPS] [--tone-map none|reinhard|filmic] [--background R,G,B]
//                [--pfm OUT.pfm] [--depth OUT.pfm] [--normals OUT.pfm] [--no-skip] [--threads N]
#include "render_command.h"

#include "camera_options.h"
#include "command_summaries.h"

#include "grid_options.h"
#include "image_size_option.h"
#include "option_checks.h"
#include "progress.h"
#include "report.h"
#include "patient_frame.h"
#include "threshold_choice.h"
#include "vector_options.h"
#include "volume_options.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/image_writer.h"
#include "isomesh/io/input_source.h"
#include "isomesh/render/default_transfer.h"
#include "isomesh/render/fog.h"
#include "isomesh/render/iso_marcher.h"
#include "isomesh/render/occupancy_grid.h"
#include "isomesh/render/tone_map.h"
#include "isomesh/render/visible_bounds.h"
#include "isomesh/render/volume_marcher.h"
#include "isomesh/volume/block_range.h"
#include "isomesh/volume/volume_field.h"
#include "isomesh/volume/voxelizer.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

namespace isomesh::cli {
namespace {


// --mode fog: the fraction of light the fog takes away across the bounds' diagonal.
constexpr double kDefaultFog = 0.3;

// Samples along one ray across the bounds: a million keeps a 512x512 render
// within hours on one core at worst (render --step 1e-9 never ended).
constexpr double kMostSamplesPerRay = 1e6;

struct RenderArgs {
  std::string input;
  std::string mode = "volume";
  std::optional<double> iso;  // --mode iso
  std::string depth, normals;  // --mode iso: extra PFM outputs
  std::string size = "512x512";
  double step = 0.5;
  double shadow_step = 1.0;
  std::string phase = "isotropic";
  std::string transfer;  // empty: chosen by the input
  std::optional<double> optical_depth;
  std::optional<double> fog;  // the fraction lost across the bounds' diagonal
  std::string fog_color = "0.75,0.78,0.82";
  std::vector<std::string> lights;
  CameraArgs camera;
  double exposure = 0.0;  // stops
  std::string tone_map;   // empty: filmic, none in iso mode
  std::string background = "0,0,0";
  double ambient = 0.1;
  std::string output;
  std::string pfm;
  bool no_skip = false;
  bool quiet = false;
  GridArgs grid;
  VolumeArgs volume;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Light parse_light(const std::string& text) {
  Light l;
  const std::size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if (colon == std::string::npos || (kind != "dir" && kind != "point"))
    throw InputError("--light " + text + ": expected dir:X,Y,Z (direction the light travels) or point:X,Y,Z (position)");
  auto p = parse_vec3(std::string_view(text).substr(colon + 1));
  if (!p) throw InputError("--light " + text + ": expected three numbers X,Y,Z after '" + kind + ":'");
  for (int a = 0; a < 3; ++a)
    if (std::abs((*p)[a]) > kLargestCoordinate) throw InputError("--light " + text + ": each number must lie within +-1e30");
  if (kind == "dir") {
    const double largest = std::max({std::abs(p->x), std::abs(p->y), std::abs(p->z)});
    if (largest == 0.0) throw InputError("--light " + text + ": the direction must not be zero");
    l.kind = Light::Kind::directional;
    l.direction = *p / largest;
  } else {
    l.kind = Light::Kind::point;
    l.position = *p;
  }
  return l;
}

std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

// What a mode renders from: the field, where it lives, how to look at it.
struct RenderScene {
  const Field* field = nullptr;
  Box3 bounds;
  Camera camera;
  TransferFunction transfer;
  VolumeRenderOptions options;
  double iso = 0.0;     // --mode iso
  double voxel = 0.0;   // world length of a voxel
  double fog = 0.0;     // --mode fog: density per world unit
  SurfaceImages* surface = nullptr;  // --mode iso fills it (depth and normals for --depth, --normals)
  float* opacity = nullptr;          // volume and fog modes: the medium's largest opacity over the image
};

float largest_alpha(const ColorImage& image) {
  float a = 0.0f;
  for (std::size_t i = 0; i < image.size(); ++i) a = std::max(a, image.data()[i].a);
  return a;
}

// One function per --mode; adding a mode is adding an entry.
using ModeRenderer = std::function<ColorImage(const RenderScene&, const RenderArgs&)>;

ColorImage render_volume_mode(const RenderScene& s, const RenderArgs&) {
  ColorImage image = render_volume(*s.field, s.transfer, s.camera, s.options).color;
  *s.opacity = largest_alpha(image);
  return image;
}

ColorImage render_fog_mode(const RenderScene& s, const RenderArgs& args) {
  VolumeRenderOptions o = s.options;
  const Vec3 background = o.background;
  o.background = Vec3(0.0);
  const VolumeImage objects = render_volume(*s.field, s.transfer, s.camera, o);
  *s.opacity = largest_alpha(objects.color);
  // The background stands at the far side of the bounds' sphere.
  const double far = glm::length(s.camera.eye - s.bounds.center()) + 0.5 * glm::length(s.bounds.size());
  return fog_image(objects, s.fog, color_option("--fog-color", args.fog_color), background, far);
}

// The first crossing of the threshold along each ray, refined below a
// voxel, shaded by the field's normal (the same shading as isomesh compare).
ColorImage render_iso_mode(const RenderScene& s, const RenderArgs& args) {
  IsoMarchOptions o;
  o.iso = s.iso;
  o.voxel_size = s.voxel;
  o.step_voxels = args.step;
  o.render.lights = s.options.lights;
  o.render.background = glm::vec4(glm::vec3(s.options.background), 1.0f);
  o.render.progress = s.options.progress;
  *s.surface = march_isosurface(*s.field, s.camera, o);
  return s.surface->color;
}

const std::map<std::string, ModeRenderer>& modes() {
  static const std::map<std::string, ModeRenderer> m = {
      {"volume", render_volume_mode}, {"fog", render_fog_mode}, {"iso", render_iso_mode}};
  return m;
}

std::string mode_names() {
  std::string s;
  for (const auto& [name, fn] : modes()) s += (s.empty() ? "" : ", ") + name;
  return s;
}

// The transfer function for an input when --transfer is not given.
TransferFunction default_transfer(const LoadedInput* loaded, const Scene* scene, const Field& field, const Box3& bounds) {
  if (scene) return default_scene_transfer(*scene, field, bounds);
  return default_volume_transfer(loaded->volume, loaded->volume_info && loaded->volume_info->hounsfield, loaded->input);
}

// A transfer function that is dense exactly where the field is at or above
// `iso`: its occupancy grid holds the blocks where an iso march can hit.
TransferFunction at_or_above(double iso) {
  return TransferFunction("iso", {{std::nextafter(iso, -std::numeric_limits<double>::infinity()), 0.0, Vec3(1.0)}, {iso, 1.0, Vec3(1.0)}},
                          1.0, 0.0, 1.0);
}

// A pixel as the PNG stores it.
std::array<int, 3> png_bytes(const glm::vec4& c) { return {srgb_byte(c.r), srgb_byte(c.g), srgb_byte(c.b)}; }

bool within_one_level(const std::array<int, 3>& a, const std::array<int, 3>& b) {
  return std::abs(a[0] - b[0]) <= 1 && std::abs(a[1] - b[1]) <= 1 && std::abs(a[2] - b[2]) <= 1;
}

// The fraction of pixels whose PNG bytes lie within one level (1/255) of `colour`'s.
double fraction_near(const ColorImage& image, const Vec3& colour) {
  const std::array<int, 3> ref = png_bytes(glm::vec4(glm::vec3(colour), 1.0f));
  std::size_t near = 0;
  for (std::size_t i = 0; i < image.size(); ++i) near += within_one_level(png_bytes(image.data()[i]), ref);
  return image.size() ? double(near) / double(image.size()) : 1.0;
}

// A medium less opaque than this in every pixel (half a level of 8 bits) shows nothing.
constexpr float kLeastOpacity = 1.0f / 510.0f;

// Fog hides everything when this share of the pixels is the fog's colour.
constexpr double kHiddenByFog = 0.99;

void run_render(const RenderArgs& args) {
  // Everything that can be checked is checked before the long work starts.
  const auto mode = modes().find(args.mode);
  if (mode == modes().end()) throw InputError("--mode " + args.mode + ": unknown mode (valid: " + mode_names() + ")");
  if (!written_in_place(args.output) && lower_extension(args.output) != ".png") throw InputError(args.output + ": the output must be a .png file");
  if (!args.pfm.empty() && !written_in_place(args.pfm) && lower_extension(args.pfm) != ".pfm") throw InputError(args.pfm + ": --pfm must name a .pfm file");
  const ImageSize size = parse_image_size(args.size);
  const int width = size.width, height = size.height;
  const PhaseFunction phase = parse_phase(args.phase);
  std::optional<TransferFunction> chosen;
  if (!args.transfer.empty()) chosen = parse_transfer(args.transfer);
  if (args.optical_depth && !(*args.optical_depth >= 0.0 && std::isfinite(*args.optical_depth)))
    throw InputError("--optical-depth " + format_number(*args.optical_depth) + ": must be a number >= 0");
  if (args.fog && args.mode != "fog") throw InputError("--fog applies to --mode fog only");
  if (args.mode != "iso" && (args.iso || !args.depth.empty() || !args.normals.empty()))
    throw InputError(std::string(args.iso ? "--iso" : !args.depth.empty() ? "--depth" : "--normals") + " applies to --mode iso only");
  if (args.iso && !std::isfinite(*args.iso)) throw InputError("--iso: the threshold must be a finite number");
  for (const std::string* p : {&args.depth, &args.normals})
    if (!p->empty() && lower_extension(*p) != ".pfm") throw InputError(*p + ": --depth and --normals write .pfm files");
  if (args.fog && !(*args.fog >= 0.0 && *args.fog < 1.0)) throw InputError("--fog " + format_number(*args.fog) + ": the fraction must lie in [0, 1)");
  const Vec3 fog_color = color_option("--fog-color", args.fog_color);
  std::vector<Light> lights;
  for (const std::string& l : args.lights) lights.push_back(parse_light(l));
  const CameraRequest camera_request = parse_camera_args(args.camera);
  const Vec3 background = color_option("--background", args.background);
  if (!(args.ambient >= 0.0 && std::isfinite(args.ambient))) throw InputError("--ambient: must be a number >= 0");
  if (!(std::abs(args.exposure) <= 64.0)) throw InputError("--exposure " + format_number(args.exposure) + ": must lie in -64..64 stops");
  // Shaded surfaces stay within [0, 1]: iso mode needs no tone map by default.
  const std::string tone_name = !args.tone_map.empty() ? args.tone_map : args.mode == "iso" ? "none" : "filmic";
  ToneMap tone = ToneMap::none;
  try {
    tone = tone_map_from_name(tone_name);
  } catch (const std::invalid_argument&) {
    throw InputError("--tone-map " + tone_name + ": unknown tone map (valid: " + join_names(tone_map_names()) + ")");
  }
  note_input_file(args.input);
  check_output(args.output);
  if (!args.pfm.empty()) check_output(args.pfm);
  if (!args.depth.empty()) check_output(args.depth);
  if (!args.normals.empty()) check_output(args.normals);
  check_distinct_outputs({{"-o", args.output}, {"--pfm", args.pfm}, {"--depth", args.depth}, {"--normals", args.normals}});
  ThreadLimit limit(args.grid.threads);

  // Procedural inputs are marched directly; volume files (and scenes cropped or
  // downsampled as a volume) through their trilinear interpolant.
  const auto load_start = std::chrono::steady_clock::now();
  const ReadOptions read = args.volume.read_options();
  const InputKind kind = classify_input(args.input, read);
  const bool as_volume = kind == InputKind::volume_file || !args.volume.roi.empty() || args.volume.downsample > 1;
  std::optional<Scene> scene;
  std::optional<LoadedInput> loaded;
  std::unique_ptr<VolumeField> volume_field;
  const Field* field = nullptr;
  Box3 bounds;
  double voxel = 0.0;
  std::string description;
  if (as_volume) {
    args.grid.check_scene_grid(args.input, read);
    loaded = load_input(args.input, args.grid.voxelize(), read);
    args.volume.reduce(*loaded);
    if (loaded->volume.geometry().empty()) throw InputError(args.input + ": the volume is empty");
    volume_field = std::make_unique<VolumeField>(loaded->volume);
    field = volume_field.get();
    bounds = field->bounds();
    const Vec3 sp = loaded->volume.geometry().spacing;
    voxel = std::min({sp.x, sp.y, sp.z});
    description = loaded->description;
  } else {
    if (!read.grid_name.empty()) throw InputError("--grid " + read.grid_name + ": " + args.input + " is not an OpenVDB file (.vdb)");
    scene = kind == InputKind::builtin_scene ? builtin_scene(args.input) : load_scene_file(args.input);
    field = scene->field.get();
    bounds = scene->bounds.empty() ? field->bounds() : scene->bounds;
    if (!is_finite_box(bounds)) throw InputError(args.input + ": the scene's bounds are not finite: give it \"bounds\"");
    const Vec3 s = bounds.size();
    voxel = args.grid.voxel_size > 0.0 ? args.grid.voxel_size : std::max({s.x, s.y, s.z}) / double(args.grid.resolution);
    description = scene->description;
  }
  // The work of a ray: its samples across the bounds, bounded before marching.
  const double diagonal = glm::length(bounds.size());
  for (const auto& [option, step] : {std::pair{"--step", args.step}, std::pair{"--shadow-step", args.shadow_step}}) {
    const double samples = diagonal / (step * voxel);
    if (!(samples <= kMostSamplesPerRay))
      throw InputError(std::string(option) + " " + format_number(step) + " with " + args.grid.option_text() + ": " +
                       format_number(samples, 3) + " samples along a ray across the bounds, more than " +
                       format_number(kMostSamplesPerRay) + " (take a larger step or a coarser grid)");
  }
  // --mode iso: the threshold given, else the scene's, else Otsu's of the volume's samples.
  double iso = 0.0;
  std::string iso_note;
  if (args.mode == "iso") {
    if (loaded) {
      const ChosenThreshold chosen = choose_threshold(args.iso, *loaded);
      iso = chosen.iso;
      iso_note = chosen.note;
    } else {
      iso = args.iso.value_or(scene->iso);
      if (!args.iso) iso_note = " (the scene's default)";
    }
  }
  const TransferFunction transfer =
      args.mode == "iso" ? TransferFunction{}  // iso mode shades a surface: no transfer function
      : chosen ? *chosen
             : default_transfer(loaded ? &*loaded : nullptr,
                                scene ? &*scene : (loaded && loaded->scene ? &*loaded->scene : nullptr), *field, bounds);

  // Whether anything can be seen: the blocks that give density (in iso mode,
  // hold values at or above the threshold); exact for volumes, a safe-side
  // estimate from a 64^3 sampling for scenes. The camera frames the box that
  // holds 99% of the density (all of it in iso mode) of the volume's samples
  // or of a scene's 64^3 sampling (visible_bounds.h).
  const TransferFunction& seen_by = args.mode == "iso" ? at_or_above(iso) : transfer;
  const OccupancyGrid occupancy =
      loaded ? OccupancyGrid(BlockRange(loaded->volume, 8), seen_by) : OccupancyGrid::from_field(*field, bounds, seen_by);
  const Box3 occupied = Box3::intersect(occupancy.occupied_box(), bounds);
  const double kept = args.mode == "iso" ? 1.0 : kFramedDensity;
  Box3 visible = visible_box(loaded ? &loaded->volume : nullptr, *field, bounds, seen_by, kept);
  if (visible.empty()) visible = occupied;  // density between the samples only
  if (occupied.empty()) {
    const ValueRange range = loaded ? loaded->volume.range() : ValueRange{};
    const std::string values = loaded && range.has_finite
                                   ? " (values in [" + format_number(range.min) + ", " + format_number(range.max) + "])"
                                   : loaded ? "" : " (sampled on a 64^3 grid)";
    if (args.mode == "iso")
      throw InputError(args.input + ": no surface at threshold " + format_number(iso, 9) + values + ": the image would be empty");
    throw InputError(args.input + ": the transfer function " + transfer.name() + " maps every value to density 0" + values +
                     ": the image would be empty (try another --transfer)");
  }
  const std::optional<PatientFrame> frame = loaded && loaded->volume_info ? patient_frame(*loaded->volume_info) : std::nullopt;
  const CameraDefaults defaults = view_defaults(frame);
  const ChosenCamera camera = choose_camera(camera_request, defaults, visible, width, height);
  if (lights.empty()) lights = defaults.lights;

  SurfaceImages surface;
  RenderScene rs;
  rs.iso = iso;
  rs.voxel = voxel;
  rs.surface = &surface;
  rs.field = field;
  rs.bounds = bounds;
  rs.transfer = transfer;
  rs.camera = camera.camera;
  float opacity = 1.0f;
  rs.opacity = &opacity;
  const double fog_lost = args.fog.value_or(kDefaultFog);
  rs.fog = fog_density_per_unit(fog_lost, diagonal);
  VolumeRenderOptions& o = rs.options;
  o.step = args.step * voxel;
  o.shadow_step = args.shadow_step * voxel;
  o.bounds = bounds;
  o.extinction = args.optical_depth.value_or(transfer.optical_depth()) / diagonal;
  o.phase = phase;
  o.lights = lights;
  o.ambient = Vec3(args.ambient);
  o.background = background;
  if (!args.no_skip && args.mode != "iso") o.skip = &occupancy;
  const double load_seconds = seconds_since(load_start);

  const auto start = std::chrono::steady_clock::now();
  ProgressLine progress("render", args.quiet);
  o.progress = progress.phase("rendering " + std::to_string(width) + "x" + std::to_string(height), double(width) * double(height),
                              "pixels");
  ColorImage image = mode->second(rs, args);
  const double render_seconds = seconds_since(start);
  progress.done();

  for (std::size_t i = 0; i < image.size(); ++i) image.data()[i].a = 1.0f;  // the background is part of the picture
  // --pfm keeps the linear radiance (times 2^exposure, not tone mapped): the
  // range a tone map compresses is what a float image is for.
  const float exposure_scale = float(std::exp2(args.exposure));
  ColorImage exposed;
  if (!args.pfm.empty()) {
    exposed = image;
    for (std::size_t i = 0; i < exposed.size(); ++i) exposed.data()[i] = glm::vec4(glm::vec3(exposed.data()[i]) * exposure_scale, 1.0f);
  }
  expose_and_tone_map(image, args.exposure, tone);

  // Nothing to see: a picture of the background (or the fog) alone says
  // nothing, so none is written: no ray met the surface, or the medium's
  // opacity stays below half a level of 8 bits everywhere.
  if (args.mode == "iso" ? surface.hit_count() == 0 : opacity < kLeastOpacity) {
    throw InputError(args.input + (args.mode == "iso" ? ": no ray meets the surface at threshold " + format_number(iso, 9)
                                                     : ": nothing visible: the medium's opacity stays below 1/510 in every pixel") +
                     " from this camera (" + camera.description + "): the image would be empty");
  }
  double fog_share = 0.0;
  if (args.mode == "fog") {
    fog_share = fraction_near(image, Vec3(tone_map(glm::vec3(fog_color) * exposure_scale, tone)));
    if (fog_share >= kHiddenByFog)
      std::cerr << "isomesh render: warning: the fog hides everything (" << format_number(100.0 * fog_share, 4)
                << "% of the pixels within 1/255 of the fog colour): try a smaller --fog than " << format_number(fog_lost) << "\n";
  }

  write_png(args.output, image);
  if (!args.pfm.empty()) write_pfm(args.pfm, exposed);
  if (!args.depth.empty()) write_pfm(args.depth, surface.depth);
  if (!args.normals.empty()) {
    ColorImage n(surface.normal.width(), surface.normal.height());
    for (std::size_t i = 0; i < n.size(); ++i) n.data()[i] = glm::vec4(surface.normal.data()[i], 1.0f);
    write_pfm(args.normals, n);
  }

  Report r;
  r.add("input", args.input, args.input + " (" + to_string(kind) + (description.empty() ? "" : ": " + description) + ")");
  r.add("mode", args.mode);
  if (args.mode == "iso") {
    r.add("iso", iso, format_number(iso, 9) + iso_note);
    r.add("hit_pixels", surface.hit_count());
  }
  r.add("size", {width, height}, std::to_string(width) + " x " + std::to_string(height));
  r.add("step", {{"voxels", args.step}, {"world", o.step}, {"shadow_voxels", args.shadow_step}},
        format_number(args.step) + " voxel = " + format_number(o.step) + " world units (shadow rays " + format_number(args.shadow_step) +
            " voxel)");
  if (args.mode != "iso") {
    r.add("transfer", transfer.name());
    r.add("extinction", o.extinction, format_number(o.extinction) + " per world unit at density 1");
    r.add("phase", phase.name());
  }
  if (args.mode == "fog")
    r.add("fog", {{"lost_across_diagonal", fog_lost}, {"diagonal", diagonal}, {"per_world_unit", rs.fog}, {"fog_colour_pixels", fog_share}},
          format_number(fog_lost) + " of the light lost across the bounds' diagonal (" + format_number(diagonal) + ") = " +
              format_number(rs.fog) + " per world unit" + (args.fog ? "" : " (default)") + "; " +
              format_number(100.0 * fog_share, 3) + "% of pixels the fog's colour");
  r.add("visible",
        {{"lo", {visible.lo.x, visible.lo.y, visible.lo.z}}, {"hi", {visible.hi.x, visible.hi.y, visible.hi.z}},
         {"occupied_fraction", occupancy.occupied_fraction()}},
        "[" + vec3_text(visible.lo) + "] to [" + vec3_text(visible.hi) + "] (" +
            (args.mode == "iso" ? "samples at or above the threshold" : "99% of the density") + ", framed by the camera)");
  report_camera(r, camera);
  r.add("tone", {{"map", to_string(tone)}, {"exposure_stops", args.exposure}},
        to_string(tone) + ", exposure " + format_number(args.exposure) + " stops" + (args.tone_map.empty() ? " (default)" : ""));
  if (args.mode != "iso") r.add("skipping", {{"on", !args.no_skip}, {"occupied_fraction", args.no_skip ? 1.0 : occupancy.occupied_fraction()}},
        args.no_skip ? std::string("off") : "on, " + format_number(100.0 * occupancy.occupied_fraction(), 3) + "% of blocks marched");
  r.add("seconds", {{"load", load_seconds}, {"render", render_seconds}},
        "load " + format_number(load_seconds, 3) + ", render " + format_number(render_seconds, 3));
  std::string outputs = args.output;
  for (const std::string* p : {&args.pfm, &args.depth, &args.normals})
    if (!p->empty()) outputs += ", " + *p;
  r.add("output", outputs);
  if (!args.quiet) r.print(summary_stream({args.output, args.pfm, args.depth, args.normals}));
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", command_description("render"));
  cmd->footer(std::string(
      "INPUT is a built-in scene name, a scene file (.json) or a volume file. Scenes are marched\n"
      "directly (no voxels); volumes through their trilinear interpolant.\n"
      "Modes: volume (emission, absorption and single scattering of the lights, each shadowed\n"
      "by a march towards it) and fog (the same seen through uniform fog, in closed form:\n"
      "C = f C_object + (1 - f) C_fog, f = (1 - H)^(z / D) at distance z, D the bounds'\n"
      "diagonal, so --fog H means the same on a unit cube and a 200 mm scan; the summary\n"
      "gives the density per world unit too), and iso (the first\n"
      "crossing of --iso along each ray, refined by regula falsi below 1e-4 voxel and shaded by\n"
      "the field's normal; --depth and --normals write the distance along each ray (+inf where\n"
      "missed) and the unit normal as PFM; --iso defaults as in extract).\n"
      "A voxel is the smallest spacing of a volume, or the longest side of a scene's bounds over\n"
      "--resolution (or --voxel-size); --resolution does not voxelize a scene for rendering,\n"
      "but --roi or --downsample on a scene voxelize it first and render that volume.\n"
      "Transfer functions map a value to a density and a colour: bone and skin (CT numbers in\n"
      "HU), fire (glowing, red to yellow), cloud (white, scattering), ramp:LO:HI (density 0 at\n"
      "LO to 1 at HI). Default: fire and cloud for those scenes, ramp from the threshold for\n"
      "other scenes, bone for CT volumes, ramp from Otsu's threshold for other volumes.\n"
      "Empty-space skipping steps over blocks whose values give no density (exact for volumes;\n"
      "for scenes from a 64^3 sampling with a safety margin); --no-skip marches everything.\n"
      "Camera: it frames what is visible (the blocks that give density; in iso mode those at\n"
      "or above the threshold), not the whole box. Scenes are seen from 1,0.8,1.6 with y up;\n"
      "scans in a patient frame (NIfTI: RAS; DICOM: LPS; NRRD with an anatomical space;\n"
      "MetaImage with an anatomical orientation) upright, superior up, from anterior.\n"
      "--camera-from or --eye place it, --target and --up go with either.\n"
      "Pictures: the linear image times 2^--exposure, tone mapped (--tone-map, default filmic;\n"
      "none in iso mode), then sRGB; --pfm keeps the exposed linear values, not tone mapped.\n"
      "No empty pictures: a transfer function that gives no density anywhere, a threshold with\n"
      "no surface, or a camera that sees nothing exit 2 and write nothing; a fog that leaves\n"
      "99% of the pixels within 1/255 of its colour is warned about on stderr.\n"
      "The image does not depend on --threads. Progress goes to stderr once a render lasts a\n"
      "second, when stderr is a terminal.\n"
      "Exit codes: 0 ok, 2 bad input or option, unwritable output or an empty picture, 1 failed\n"
      "write (disk full)\n"
      "or internal failure, 128 + N when stopped by signal N.\n") +
      volume_help);
  cmd->add_option("input", args->input, "Scene name, scene file (.json) or volume file")->required()->check(non_empty());
  cmd->add_option("-o,--output", args->output, "Output image (.png, 8-bit sRGB)")->required()->check(non_empty());
  cmd->add_option("--mode", args->mode, "What to render: volume, fog or iso")->capture_default_str()->check(non_empty());
  cmd->add_option("--iso", args->iso, "--mode iso: the threshold (default: the scene's, or a volume's Otsu threshold)")
      ->check(finite_real());
  cmd->add_option("--depth", args->depth, "--mode iso: also write the depth along each ray (world units) as PFM")->check(non_empty());
  cmd->add_option("--normals", args->normals, "--mode iso: also write the unit normals (RGB = XYZ) as PFM")->check(non_empty());
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT in pixels")->capture_default_str()->check(non_empty());
  cmd->add_option("--step", args->step, "Step along camera rays in voxels (0.01..100)")->capture_default_str()->check(real_in(0.01, 100.0));
  cmd->add_option("--shadow-step", args->shadow_step, "Step along shadow rays (towards the lights) in voxels (0.01..100)")
      ->capture_default_str()
      ->check(real_in(0.01, 100.0));
  cmd->add_option("--phase", args->phase,
                  "Phase function: isotropic, rayleigh, mie-hazy, mie-murky, hg:G (Henyey-Greenstein), "
                  "cornette-shanks:G, G in (-1, 1)")
      ->capture_default_str()
      ->check(non_empty());
  cmd->add_option("--transfer", args->transfer, "Transfer function: bone, skin, fire, cloud or ramp:LO:HI (default: by input)")
      ->check(non_empty());
  cmd->add_option("--optical-depth", args->optical_depth,
                  "Optical depth of density 1 across the bounds' diagonal (default: the transfer function's)")
      ->check(real_in(0.0, 1e12));
  cmd->add_option("--fog", args->fog, "--mode fog: the fraction H in [0, 1) of light the fog takes away across the bounds' diagonal, whatever the units (default 0.3)")
      ->check(real_in(0.0, 1.0));
  cmd->add_option("--fog-color", args->fog_color, "--mode fog: linear colour of the fog R,G,B")->capture_default_str()->check(non_empty());
  cmd->add_option("--light", args->lights,
                  "A light (repeatable): dir:X,Y,Z (directional, the way it travels) or point:X,Y,Z (position, "
                  "world coordinates); default one directional light from above, dir:-0.4,-1,-0.6 (for scans in a patient frame the "
                  "same from above and in front, y read as superior, z as anterior: dir:0.4,-0.6,-1 in RAS)")
      ->check(non_empty());
  add_camera_options(*cmd, args->camera);
  cmd->add_option("--exposure", args->exposure, "Exposure in stops: the linear image times 2^E before the tone map (-64..64)")
      ->capture_default_str()
      ->check(real_in(-64.0, 64.0));
  cmd->add_option("--tone-map", args->tone_map,
                  "Tone map from linear light to [0, 1] before sRGB: none (clamp), reinhard (x/(1+x)) or filmic (ACES fit) "
                  "(default: filmic; none in iso mode)")
      ->check(CLI::IsMember(tone_map_names()));
  cmd->add_option("--background", args->background, "Linear background colour R,G,B")->capture_default_str()->check(non_empty());
  cmd->add_option("--ambient", args->ambient, "Unshadowed grey light scattered by the medium (stands in for multiple scattering)")
      ->capture_default_str()
      ->check(real_in(0.0, 1e6));
  cmd->add_option("--pfm", args->pfm, "Also write the linear float image (RGB PFM)")->check(non_empty());
  cmd->add_flag("--no-skip", args->no_skip, "March empty space too (no empty-space skipping; the same image, slower)");
  cmd->add_flag("--quiet,-q", args->quiet, "Print no summary and no progress");
  add_grid_options(*cmd, args->grid, false);  // rendering makes no mesh
  add_volume_options(*cmd, args->volume);
  cmd->callback([args] { run_render(*args); });
}

}  // namespace isomesh::cli
