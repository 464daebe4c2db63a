#include "isomesh/render/iso_marcher.h"

#include "isomesh/core/error.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <string>

namespace isomesh {
namespace {

bool inside(double value, double iso) { return value >= iso; }  // false for NaN

// The crossing inside [ta, tb], where ta is outside (value - iso = fa < 0) and
// tb inside (fb >= 0): regula falsi with Illinois' halving of the end that
// stays twice, which keeps the bracket shrinking from both sides.
double refine(const Field& field, const Ray& ray, double iso, double ta, double fa, double tb, double fb, double tolerance) {
  int kept = 0;  // -1: ta was kept last time, +1: tb
  for (int it = 0; it < 100 && tb - ta > tolerance; ++it) {
    double t = ta + (tb - ta) * (-fa) / (fb - fa);
    if (!(t > ta && t < tb)) t = 0.5 * (ta + tb);  // NaN values, or no progress
    const double v = field.value(ray.at(t));
    if (inside(v, iso)) {
      tb = t;
      fb = v - iso;
      if (kept == -1) fa *= 0.5;
      kept = -1;
    } else {
      ta = t;
      fa = std::isnan(v) ? -0.0 : v - iso;
      if (kept == +1) fb *= 0.5;
      kept = +1;
    }
  }
  return 0.5 * (ta + tb);
}

Vec3 outward_normal(const Field& field, const Vec3& p, const Vec3& direction) {
  const Vec3 g = field.gradient(p);
  const double len = glm::length(g);
  if (!(len > 0.0) || !std::isfinite(len)) return -direction;  // flat or broken gradient: face the eye
  return -g / len;
}

}  // namespace

std::optional<SurfaceHit> first_iso_crossing(const Field& field, const Ray& ray, const IsoMarchOptions& options) {
  double t0 = 0.0, t1 = 0.0;
  if (!clip_ray(ray, field.bounds(), t0, t1)) return std::nullopt;
  const double step = options.step_voxels * options.voxel_size;
  const double tolerance = options.tolerance_voxels * options.voxel_size;
  const double iso = options.iso;

  double ta = t0, va = field.value(ray.at(t0));
  if (inside(va, iso)) return SurfaceHit{t0, outward_normal(field, ray.at(t0), ray.direction)};
  // Steps are counted, not summed, so that their positions do not drift.
  const double n_steps = std::ceil((t1 - t0) / step);
  for (double s = 1.0; s <= n_steps; s += 1.0) {
    const double tb = std::min(t0 + s * step, t1);
    const double vb = field.value(ray.at(tb));
    if (inside(vb, iso)) {
      const double fa = std::isnan(va) ? -0.0 : va - iso;
      const double t = refine(field, ray, iso, ta, fa, tb, vb - iso, tolerance);
      return SurfaceHit{t, outward_normal(field, ray.at(t), ray.direction)};
    }
    ta = tb;
    va = vb;
  }
  return std::nullopt;
}

SurfaceImages march_isosurface(const Field& field, const Camera& camera, const IsoMarchOptions& options) {
  if (!std::isfinite(options.iso)) throw InputError("iso mode: the threshold must be a finite number");
  if (!(options.voxel_size > 0.0) || !std::isfinite(options.voxel_size))
    throw InputError("iso mode: the voxel size must be a positive number");
  if (!(options.step_voxels > 0.0) || !std::isfinite(options.step_voxels))
    throw ParameterError("step", "", "the step must be a positive number of voxels, got " + std::to_string(options.step_voxels));
  if (!(options.tolerance_voxels > 0.0)) throw InputError("iso mode: the refinement tolerance must be positive");
  if (!is_finite_box(field.bounds())) throw InputError("iso mode: the field has no finite bounds to march over");
  camera.validate();
  return render_surface(
      camera, [&](const Ray& ray) { return first_iso_crossing(field, ray, options); }, options.render);
}

}  // namespace isomesh
