#pragma once
// How a picture is framed when nothing is said: a scene (and a volume with
// no patient frame) is seen from 1,0.8,1.6 with y up; a scan in a patient
// frame upright, superior up, from anterior, lit on its face. Shared by the
// command's render and compare and by Python's render.
#include "isomesh/core/patient_frame.h"
#include "isomesh/core/vec.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/light.h"
#include "isomesh/render/transfer.h"
#include "isomesh/volume/dense_volume.h"

#include <optional>
#include <string>
#include <vector>

namespace isomesh {

class Field;

struct ViewDefaults {
  Vec3 from{1.0, 0.8, 1.6};           // direction from the target to the eye
  Vec3 up{0.0, 1.0, 0.0};
  Vec3 up_along_view{0.0, 0.0, 1.0};  // up when the view runs along `up`
  std::string from_name, up_name;     // e.g. "anterior", "superior" ("" for scenes)
  std::string frame;                  // "RAS", "LPS", ... or "" for scenes
  // The default key light, turned with the camera: scenes' dir:-0.4,-1,-0.6
  // (from above, in front of the default view); in a patient frame the same
  // with y as superior and z as anterior, so a face is lit, not its back.
  std::vector<Light> lights = default_lights();
};
ViewDefaults scene_view_defaults();
ViewDefaults patient_view_defaults(const PatientFrame& frame);
// The patient frame's when there is one, else the scenes'.
ViewDefaults view_defaults(const std::optional<PatientFrame>& frame);

// The share of the density a volume-mode picture frames (visible_bounds.h).
constexpr double kFramedDensity = 0.99;
// Scenes are sampled this finely to find what is visible.
constexpr Index kSceneSampling = 64;

// What a camera frames: the box of the samples (a scene's, sampled at
// kSceneSampling, when `samples` is null) holding `kept` of the density
// `transfer` gives them, within `bounds`; empty when none gives any.
Box3 visible_box(const DenseVolume* samples, const Field& field, const Box3& bounds, const TransferFunction& transfer,
                 double kept);

// The default camera on `framed`: from defaults.from, far enough for the
// box's bounding sphere to fit, up as the defaults say.
Camera default_camera(const ViewDefaults& defaults, const Box3& framed, int width, int height, double fov_degrees = 35.0);

// Whether two directions are (anti)parallel within 8 degrees: no up in the image.
bool nearly_parallel(const Vec3& a, const Vec3& b);

}  // namespace isomesh
