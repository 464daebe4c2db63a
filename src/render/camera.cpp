#include "isomesh/render/camera.h"

#include "isomesh/core/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace isomesh {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace

Vec3 Camera::forward() const { return glm::normalize(target - eye); }

Ray Camera::ray(double x, double y) const {
  const Vec3 f = forward();
  const Vec3 r = glm::normalize(glm::cross(f, up));
  const Vec3 u = glm::cross(r, f);
  const double half_h = std::tan(0.5 * radians(fov_y_degrees));
  const double half_w = half_h * double(width) / double(height);
  const double sx = (2.0 * x / double(width) - 1.0) * half_w;
  const double sy = (1.0 - 2.0 * y / double(height)) * half_h;
  return {eye, glm::normalize(f + sx * r + sy * u)};
}

void Camera::validate() const {
  if (width <= 0 || height <= 0)
    throw InputError("camera: image size " + std::to_string(width) + "x" + std::to_string(height) + " must be positive");
  if (!(fov_y_degrees > 0.0 && fov_y_degrees < 180.0))
    throw InputError("camera: field of view " + std::to_string(fov_y_degrees) + " must lie in (0, 180) degrees");
  const Vec3 d = target - eye;
  if (!(glm::length(d) > 0.0) || !std::isfinite(glm::length(d))) throw InputError("camera: eye and target must differ and be finite");
  if (!(glm::length(glm::cross(glm::normalize(d), up)) > 1e-9)) throw InputError("camera: up must not be parallel to the view direction");
}

Camera frame_bounds(const Box3& bounds, int width, int height, const Vec3& from, double fov_y_degrees) {
  Camera cam;
  cam.width = width;
  cam.height = height;
  cam.fov_y_degrees = fov_y_degrees;
  cam.target = bounds.center();
  const double radius = std::max(0.5 * glm::length(bounds.size()), 1e-12);
  const double half_y = 0.5 * radians(fov_y_degrees);
  const double half_x = std::atan(std::tan(half_y) * double(width) / double(std::max(height, 1)));
  const double distance = 1.05 * radius / std::sin(std::min(half_x, half_y));
  cam.eye = cam.target + distance * glm::normalize(from);
  // The world's y is up unless the view runs along it.
  const Vec3 f = -glm::normalize(from);
  cam.up = std::abs(f.y) > 0.99 ? Vec3(0.0, 0.0, 1.0) : Vec3(0.0, 1.0, 0.0);
  return cam;
}

bool clip_ray(const Ray& ray, const Box3& box, double& t0, double& t1) {
  if (box.empty()) return false;
  t0 = 0.0;
  t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double o = ray.origin[a], d = ray.direction[a];
    if (d == 0.0) {
      if (o < box.lo[a] || o > box.hi[a]) return false;
      continue;
    }
    double n = (box.lo[a] - o) / d, f = (box.hi[a] - o) / d;
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace isomesh
