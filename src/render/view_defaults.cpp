#include "isomesh/render/view_defaults.h"

#include "isomesh/render/visible_bounds.h"
#include "isomesh/volume/voxelizer.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace isomesh {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return out;
}

// "right-anterior-superior(-time)" to "ras"; three letters stay as they are.
std::string letters_of(std::string_view code) {
  std::string s = lower(code);
  if (s.ends_with("-time")) s.resize(s.size() - 5);
  if (s.size() == 4 && s.back() == 't') s.pop_back();  // "rast", "lpst"
  if (s.find('-') == std::string::npos) return s;
  std::string letters;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t dash = std::min(s.find('-', start), s.size());
    if (dash > start) letters += s[start];
    start = dash + 1;
  }
  return letters;
}

}  // namespace

std::optional<PatientFrame> patient_frame_from_code(std::string_view code) {
  const std::string l = letters_of(code);
  if (l.size() != 3) return std::nullopt;
  PatientFrame f;
  for (int axis = 0; axis < 3; ++axis) {
    Vec3 e(0.0);
    e[axis] = 1.0;
    switch (l[std::size_t(axis)]) {
      case 'r': case 'l': break;
      case 'a': f.anterior = e; break;
      case 'p': f.anterior = Vec3(0.0) - e; break;  // not -e: no -0 components
      case 's': f.superior = e; break;
      case 'i': f.superior = Vec3(0.0) - e; break;
      default: return std::nullopt;
    }
  }
  // Each of the three anatomical axes exactly once.
  int ap = 0, si = 0, rl = 0;
  for (char c : l) {
    rl += c == 'r' || c == 'l';
    ap += c == 'a' || c == 'p';
    si += c == 's' || c == 'i';
  }
  if (rl != 1 || ap != 1 || si != 1) return std::nullopt;
  for (char& c : f.name = l) c = char(std::toupper(static_cast<unsigned char>(c)));
  return f;
}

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
