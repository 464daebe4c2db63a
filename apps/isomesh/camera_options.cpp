#include "camera_options.h"

#include "option_checks.h"
#include "report.h"
#include "vector_options.h"

#include "isomesh/core/error.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace isomesh::cli {
void add_camera_options(CLI::App& cmd, CameraArgs& args) {
  cmd.add_option("--camera-from", args.from,
                 "Direction X,Y,Z from the target to the camera; the view frames what is visible (default: 1,0.8,1.6 for "
                 "scenes, anterior for scans in a patient frame: 0,1,0 in RAS, 0,-1,0 in LPS)")
      ->check(non_empty());
  cmd.add_option("--eye", args.eye, "The camera's position X,Y,Z instead of --camera-from")->check(non_empty());
  cmd.add_option("--target", args.target, "The point X,Y,Z the camera looks at (default: the centre of what is visible)")
      ->check(non_empty());
  cmd.add_option("--up", args.up,
                 "The image's up direction X,Y,Z, with --camera-from or --eye (default: 0,1,0 for scenes, superior for "
                 "scans: 0,0,1 in RAS and LPS)")
      ->check(non_empty());
  cmd.add_option("--fov", args.fov, "Vertical field of view in degrees, in (0, 180)")->capture_default_str()->check(finite_real());
}

CameraRequest parse_camera_args(const CameraArgs& args) {
  CameraRequest r;
  if (!args.from.empty() && !args.eye.empty())
    throw InputError("--camera-from and --eye both place the camera: give one (--target and --up go with either)");
  if (!args.from.empty()) r.from = direction_option("--camera-from", args.from);
  if (!args.eye.empty()) r.eye = vec3_option("--eye", args.eye, "a point");
  if (!args.target.empty()) r.target = vec3_option("--target", args.target, "a point");
  if (!args.up.empty()) r.up = direction_option("--up", args.up);
  if (!(args.fov > 0.0 && args.fov < 180.0)) throw InputError("--fov " + format_number(args.fov) + ": must lie in (0, 180) degrees");
  r.fov = args.fov;
  if (r.eye && r.target && *r.eye == *r.target) throw InputError("--eye " + args.eye + " and --target " + args.target + ": the eye must not be on the target");
  if (r.from && r.up && nearly_parallel(*r.from, *r.up))
    throw InputError("--up " + args.up + ": parallel to the view from --camera-from " + args.from + " (no up in the image)");
  if (r.eye && r.target && r.up && nearly_parallel(*r.target - *r.eye, *r.up))
    throw InputError("--up " + args.up + ": parallel to the view from --eye to --target (no up in the image)");
  return r;
}

ChosenCamera choose_camera(const CameraRequest& request, const CameraDefaults& defaults, const Box3& framed, int width,
                           int height) {
  ChosenCamera out;
  const Vec3 from = request.from.value_or(defaults.from);
  Camera& cam = out.camera;
  CameraDefaults placed = defaults;
  placed.from = from;
  cam = default_camera(placed, framed, width, height, request.fov);  // the distance that fits the box's sphere
  if (request.target) {
    // Backed off by the target's distance from the centre, so the box stays in view.
    const double distance = glm::length(cam.eye - cam.target) + glm::length(*request.target - framed.center());
    cam.target = *request.target;
    cam.eye = cam.target + distance * glm::normalize(from);
  }
  if (request.eye) cam.eye = *request.eye;
  const Vec3 view = cam.target - cam.eye;
  if (!(glm::length(view) > 0.0))
    throw InputError("--eye: the eye lies on the target (the centre of what is visible unless --target is given)");
  if (request.up) {
    if (nearly_parallel(view, *request.up)) throw InputError("--up " + vec3_text(*request.up) + ": parallel to the view direction (no up in the image)");
    cam.up = *request.up;
  } else {
    cam.up = nearly_parallel(view, defaults.up) ? defaults.up_along_view : defaults.up;
  }
  try {
    cam.validate();
  } catch (const InputError& e) {
    throw InputError(std::string("--eye/--target/--up: ") + e.what());
  }
  std::string how = request.eye ? "eye given" : "from " + vec3_text(from) + (request.from ? "" : defaults.from_name.empty() ? " (default)" : " (" + defaults.from_name + ")");
  how += ", up " + vec3_text(cam.up);
  if (!request.up) how += cam.up == defaults.up && !defaults.up_name.empty() ? " (" + defaults.up_name + ")" : " (default)";
  if (!defaults.frame.empty()) how += ", patient frame " + defaults.frame;
  out.description = how + "; eye " + vec3_text(cam.eye) + ", target " + vec3_text(cam.target) + ", fov " + format_number(cam.fov_y_degrees);
  return out;
}

void report_camera(Report& report, const ChosenCamera& c) {
  const Camera& cam = c.camera;
  report.add("camera",
             {{"eye", {cam.eye.x, cam.eye.y, cam.eye.z}},
              {"target", {cam.target.x, cam.target.y, cam.target.z}},
              {"up", {cam.up.x, cam.up.y, cam.up.z}},
              {"fov_degrees", cam.fov_y_degrees}},
             c.description);
}

}  // namespace isomesh::cli
