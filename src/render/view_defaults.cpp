#include "isomesh/render/view_defaults.h"

#include "isomesh/render/visible_bounds.h"
#include "isomesh/volume/voxelizer.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace isomesh {
ViewDefaults scene_view_defaults() { return {}; }

ViewDefaults patient_view_defaults(const PatientFrame& frame) {
  ViewDefaults d;
  d.from = frame.anterior;
  d.up = frame.superior;
  d.up_along_view = frame.anterior;  // seen from above or below: the face at the top
  d.from_name = "anterior";
  d.up_name = "superior";
  d.frame = frame.name;
  // Scene axes to the patient's: y to superior, z to anterior, x to their cross product.
  const Vec3 x = glm::cross(frame.superior, frame.anterior);
  for (Light& l : d.lights) {
    const Vec3 s = l.direction;
    l.direction = s.x * x + s.y * frame.superior + s.z * frame.anterior + Vec3(0.0);
  }
  return d;
}

ViewDefaults view_defaults(const std::optional<PatientFrame>& frame) {
  return frame ? patient_view_defaults(*frame) : scene_view_defaults();
}

Box3 visible_box(const DenseVolume* samples, const Field& field, const Box3& bounds, const TransferFunction& transfer,
                 double kept) {
  const Box3 box = samples ? density_box(*samples, transfer, kept)
                           : density_box(voxelize(field, voxel_grid(bounds, {kSceneSampling, 0.0})), transfer, kept);
  return Box3::intersect(box, bounds);
}

bool nearly_parallel(const Vec3& a, const Vec3& b) {
  return std::abs(glm::dot(glm::normalize(a), glm::normalize(b))) > 0.99;
}

Camera default_camera(const ViewDefaults& defaults, const Box3& framed, int width, int height, double fov_degrees) {
  Camera cam = frame_bounds(framed, width, height, defaults.from, fov_degrees);
  cam.up = nearly_parallel(cam.target - cam.eye, defaults.up) ? defaults.up_along_view : defaults.up;
  return cam;
}

}  // namespace isomesh
