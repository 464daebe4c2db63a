#include "isomesh/render/hit_accuracy.h"

#include "isomesh/field/surface_distance.h"
#include "isomesh/render/iso_marcher.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace isomesh {
namespace {

bool inside(double value, double iso) { return value >= iso; }  // false for NaN

// Sphere tracing on the exact distance: each step is no longer than the way
// to the surface, so no crossing is stepped over. Where the field stops
// knowing its distance the rest of the ray is marched at `fine_step`.
bool traced_hit(const Field& field, double iso, const Ray& ray, double fine_step) {
  double t0 = 0.0, t1 = 0.0;
  if (!clip_ray(ray, field.bounds(), t0, t1)) return false;
  const double eps = 1e-9 * glm::length(field.bounds().size());
  double t = t0;
  // A ray passing within eps of the surface takes about sqrt(size / eps)
  // steps; the cap is far above that, and a ray still near the surface then
  // counts as grazing it.
  for (int it = 0; it < 1000000; ++it) {
    const Vec3 p = ray.at(t);
    if (inside(field.value(p), iso)) return true;
    const auto d = field.exact_distance(p, iso);
    if (!d) {
      IsoMarchOptions o;
      o.iso = iso;
      o.voxel_size = fine_step;
      o.step_voxels = 1.0;
      const Ray rest{p, ray.direction};
      const auto hit = first_iso_crossing(field, rest, o);
      return hit && hit->t <= t1 - t;
    }
    if (*d < eps) return true;
    t += *d;
    if (t > t1) return false;
  }
  return true;
}

struct Sums {
  std::size_t hits = 0, reference_hits = 0, disagreements = 0, normals = 0;
  double distance = 0.0, max_distance = 0.0, degrees = 0.0;
  void add(const Sums& o) {
    hits += o.hits;
    reference_hits += o.reference_hits;
    disagreements += o.disagreements;
    normals += o.normals;
    distance += o.distance;
    max_distance = std::max(max_distance, o.max_distance);
    degrees += o.degrees;
  }
};

}  // namespace

HitMask reference_hits(const Field& field, double iso, const Camera& camera, double fine_step) {
  if (!(fine_step > 0.0)) throw std::invalid_argument("reference_hits: the fine step must be positive");
  camera.validate();
  HitMask mask(camera.width, camera.height, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, camera.height), [&](const tbb::blocked_range<int>& rows) {
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < camera.width; ++x) mask.at(x, y) = traced_hit(field, iso, camera.pixel_ray(x, y), fine_step) ? 1 : 0;
  });
  return mask;
}

double HitAccuracy::disagreement_fraction() const {
  // Pixels either covers: those both cover, plus those only one covers.
  const std::size_t both_twice = hits + reference_hits - disagreements;  // twice the pixels both cover
  const double covered = 0.5 * double(both_twice) + double(disagreements);
  return covered > 0.0 ? double(disagreements) / covered : 0.0;
}

HitAccuracy measure_hit_accuracy(const SurfaceImages& images, const Camera& camera, const Field& truth, double iso, const HitMask* reference) {
  const int w = camera.width, h = camera.height;
  if (images.depth.width() != w || images.depth.height() != h || images.normal.width() != w || images.normal.height() != h)
    throw std::invalid_argument("measure_hit_accuracy: the images are not of the camera's size");
  if (reference && (reference->width() != w || reference->height() != h))
    throw std::invalid_argument("measure_hit_accuracy: the reference mask is not of the camera's size");
  // Deterministic: the same sums in the same order whatever the thread count.
  const Sums total = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<int>(0, h, 4), Sums{},
      [&](const tbb::blocked_range<int>& rows, Sums s) {
        for (int y = rows.begin(); y < rows.end(); ++y)
          for (int x = 0; x < w; ++x) {
            const bool hit = images.hit(x, y);
            if (reference) {
              const bool ref = reference->at(x, y) != 0;
              s.reference_hits += ref;
              s.disagreements += hit != ref;
            }
            if (!hit) continue;
            ++s.hits;
            const Vec3 p = camera.pixel_ray(x, y).at(double(images.depth.at(x, y)));
            // As the mesh rows measure (surface_error.cpp): the exact distance, or the closest point.
            const auto [d, on_surface] = surface_distance(truth, iso, p);
            s.distance += d;
            s.max_distance = std::max(s.max_distance, d);
            const Vec3 n(images.normal.at(x, y));
            const Vec3 g = truth.gradient(on_surface);
            const double nl = glm::length(n), gl = glm::length(g);
            if (nl > 0.0 && gl > 0.0) {
              const double c = std::clamp(glm::dot(n / nl, -g / gl), -1.0, 1.0);
              s.degrees += std::acos(c) * 180.0 / std::numbers::pi;
              ++s.normals;
            }
          }
        return s;
      },
      [](Sums a, const Sums& b) {
        a.add(b);
        return a;
      });
  HitAccuracy a;
  a.pixels = std::size_t(w) * std::size_t(h);
  a.hits = total.hits;
  a.reference_hits = total.reference_hits;
  a.disagreements = total.disagreements;
  a.mean_distance = total.hits ? total.distance / double(total.hits) : 0.0;
  a.max_distance = total.max_distance;
  a.mean_normal_degrees = total.normals ? total.degrees / double(total.normals) : 0.0;
  return a;
}

}  // namespace isomesh
