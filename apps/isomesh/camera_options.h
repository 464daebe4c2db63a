#pragma once
// The camera options that render and compare share, and how they combine
// (the viewer has its own interaction and is not covered here):
//
//   --camera-from D   direction from the target to the eye; the eye backs off
//                     until the framed box's bounding sphere fits the view
//   --eye P           the eye's position instead (not with --camera-from)
//   --target T        the point looked at (default: the framed box's centre)
//   --up U            the image's up direction, with either placement
//   --fov DEG         vertical field of view
//
// Defaults depend on the input: a scene (and a volume file with no patient
// frame) is seen from 1,0.8,1.6 with y up (z when the view runs along y); a
// scan in a patient frame (patient_frame.h) upright, superior up, from
// anterior (from superior or inferior: anterior up).
#include "patient_frame.h"

#include "isomesh/render/camera.h"
#include "isomesh/render/light.h"
#include "isomesh/render/view_defaults.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace isomesh::cli {

class Report;

struct CameraArgs {
  std::string from, eye, target, up;  // empty: not given
  double fov = 35.0;
};

void add_camera_options(CLI::App& cmd, CameraArgs& args);

// The options parsed and checked (before any long work): one-line InputErrors.
struct CameraRequest {
  std::optional<Vec3> from, eye, target, up;
  double fov = 35.0;
};
CameraRequest parse_camera_args(const CameraArgs& args);

// What the camera does when an option is not given (render/view_defaults.h).
using CameraDefaults = ViewDefaults;

struct ChosenCamera {
  Camera camera;
  std::string description;  // one line for the summary
};
// Throws InputError (naming the options) if the result is no camera: eye on
// the target, up along the view.
ChosenCamera choose_camera(const CameraRequest& request, const CameraDefaults& defaults, const Box3& framed, int width,
                           int height);

// "camera": eye, target, up, fov, and how they were chosen.
void report_camera(Report& report, const ChosenCamera& camera);

}  // namespace isomesh::cli
