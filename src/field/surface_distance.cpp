#include "isomesh/field/surface_distance.h"

#include <cmath>

namespace isomesh {

Vec3 project_to_surface(const Field& field, double iso, const Vec3& p, int iterations) {
  const Box3 b = field.bounds();
  const double extent = is_finite_box(b) ? std::max({b.size().x, b.size().y, b.size().z}) : 1.0;
  const double max_step = 0.1 * extent;
  Vec3 q = p;
  double r = field.value(q) - iso;
  for (int i = 0; i < iterations && r != 0.0; ++i) {
    const Vec3 g = field.gradient(q);
    const double gg = glm::dot(g, g);
    if (!(gg > 0.0)) break;
    Vec3 step = (r / gg) * g;
    const double len = glm::length(step);
    if (len > max_step) step *= max_step / len;
    // Backtrack until the residual shrinks: the Newton direction descends
    // |f − iso|, so a short enough step always does unless at a critical point.
    bool improved = false;
    for (int halving = 0; halving < 30; ++halving, step *= 0.5) {
      const Vec3 next = q - step;
      const double r_next = field.value(next) - iso;
      if (std::abs(r_next) < std::abs(r)) {
        q = next;
        r = r_next;
        improved = true;
        break;
      }
    }
    if (!improved || glm::length(step) <= 1e-15 * (extent + glm::length(q))) break;
  }
  return q;
}

Vec3 closest_surface_point(const Field& field, double iso, const Vec3& p, int iterations) {
  Vec3 q = project_to_surface(field, iso, p);
  double best = glm::length(p - q);
  for (int i = 0; i < iterations && best > 0.0; ++i) {
    const Vec3 g = field.gradient(q);
    const double len = glm::length(g);
    if (!(len > 0.0)) break;
    const Vec3 n = g / len;
    const Vec3 d = p - q;
    const Vec3 tangent = d - glm::dot(d, n) * n;
    if (glm::length(tangent) <= 1e-12 * best) break;  // p − q is normal: a nearest point
    const Vec3 next = project_to_surface(field, iso, q + tangent);
    const double dist = glm::length(p - next);
    if (!(dist < best)) break;
    q = next;
    best = dist;
  }
  return q;
}

double distance_to_surface(const Field& field, double iso, const Vec3& p) { return surface_distance(field, iso, p).distance; }

SurfaceDistance surface_distance(const Field& field, double iso, const Vec3& p) {
  if (const auto d = field.exact_distance(p, iso)) return {*d, p};
  const Vec3 q = closest_surface_point(field, iso, p);
  return {glm::length(p - q), q};
}

}  // namespace isomesh
