#include "isomesh/render/surface_comparison.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace isomesh {
namespace {

void check_same_size(const SurfaceImages& a, const SurfaceImages& b, double unit) {
  if (a.depth.width() != b.depth.width() || a.depth.height() != b.depth.height())
    throw std::invalid_argument("compare_surfaces: the images differ in size");
  if (!(unit > 0.0)) throw std::invalid_argument("compare_surfaces: the unit must be positive");
}

}  // namespace

SurfaceComparison compare_surfaces(const SurfaceImages& a, const SurfaceImages& b, double unit, double beyond) {
  check_same_size(a, b, unit);
  SurfaceComparison c;
  double sum_sq = 0.0, sum_angle = 0.0;
  for (int y = 0; y < a.depth.height(); ++y)
    for (int x = 0; x < a.depth.width(); ++x) {
      const bool ha = a.hit(x, y), hb = b.hit(x, y);
      if (ha && !hb) ++c.a_only;
      if (hb && !ha) ++c.b_only;
      if (!ha || !hb) continue;
      ++c.both;
      const double d = (double(b.depth.at(x, y)) - double(a.depth.at(x, y))) / unit;
      sum_sq += d * d;
      c.depth_max = std::max(c.depth_max, std::abs(d));
      c.beyond += std::abs(d) > beyond;
      // atan2 of sine and cosine: acos loses all precision near 0 (float normals of
      // length 1 - 1e-8 would read as 0.02 degrees apart).
      const Vec3 na(a.normal.at(x, y)), nb(b.normal.at(x, y));
      const double angle = std::atan2(glm::length(glm::cross(na, nb)), glm::dot(na, nb)) * 180.0 / std::numbers::pi;
      sum_angle += angle;
      c.normal_angle_max_degrees = std::max(c.normal_angle_max_degrees, angle);
    }
  if (c.both > 0) {
    c.depth_rmse = std::sqrt(sum_sq / double(c.both));
    c.normal_angle_mean_degrees = sum_angle / double(c.both);
  }
  return c;
}

glm::vec4 depth_difference_colour(double d, double scale) {
  const float s = float(std::clamp(std::abs(d) / scale, 0.0, 1.0));
  return d >= 0.0 ? glm::vec4(1.0f, 1.0f - s, 1.0f - s, 1.0f) : glm::vec4(1.0f - s, 1.0f - s, 1.0f, 1.0f);
}

ColorImage depth_difference_map(const SurfaceImages& a, const SurfaceImages& b, double unit, double scale,
                                const glm::vec4& background) {
  check_same_size(a, b, unit);
  const int w = a.depth.width(), h = a.depth.height();
  ColorImage map(w, h, glm::vec4(glm::vec3(background), 1.0f));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const bool ha = a.hit(x, y), hb = b.hit(x, y);
      glm::vec4& p = map.at(x, y);
      if (ha && !hb) p = kOnlyFirstColour;
      else if (hb && !ha) p = kOnlySecondColour;
      else if (ha && hb) p = depth_difference_colour((double(b.depth.at(x, y)) - double(a.depth.at(x, y))) / unit, scale);
    }
  return map;
}

}  // namespace isomesh
