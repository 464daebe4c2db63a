#include "isomesh/render/volume_marcher.h"

#include "isomesh/core/error.h"

#include <tbb/blocked_range2d.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <cmath>
#include <mutex>
#include <stdexcept>

namespace isomesh {

VolumeMarcher::VolumeMarcher(const Field& field, const TransferFunction& transfer, VolumeRenderOptions options)
    : field_(field), transfer_(transfer), options_(std::move(options)) {
  if (!(options_.step > 0.0) || !std::isfinite(options_.step)) throw std::invalid_argument("VolumeMarcher: step must be positive");
  if (options_.shadow_step <= 0.0) options_.shadow_step = 2.0 * options_.step;
  bounds_ = options_.bounds.empty() ? field.bounds() : options_.bounds;
  if (!is_finite_box(bounds_)) throw InputError("render: the field's bounds are empty or infinite: give the scene finite bounds");
}

template <typename Visit>
void VolumeMarcher::for_each_sample(const Ray& ray, double t0, double t1, double step, Visit&& visit) const {
  const double length = t1 - t0;
  if (!(length > 0.0)) return;
  const double nd = std::ceil(length / step);
  const long n = std::max(1L, long(nd));
  const double dt = length / double(n);
  if (!options_.skip) {
    for (long i = 0; i < n; ++i)
      if (!visit(t0 + (double(i) + 0.5) * dt, dt)) return;
    return;
  }
  // Local, not shared: a camera ray's visit marches shadow rays through here too.
  std::vector<RayInterval> intervals;
  options_.skip->occupied_intervals(ray, t0, t1, intervals);
  long next = 0;  // samples before it are done
  for (const RayInterval& iv : intervals) {
    // Sample i sits at t0 + (i + 0.5)·dt: the ones inside [iv.t0, iv.t1].
    const long first = std::max(next, long(std::ceil((iv.t0 - t0) / dt - 0.5)));
    const long last = std::min(n - 1, long(std::floor((iv.t1 - t0) / dt - 0.5)));
    for (long i = std::max(first, 0L); i <= last; ++i)
      if (!visit(t0 + (double(i) + 0.5) * dt, dt)) return;
    next = std::max(next, last + 1);
  }
}

double VolumeMarcher::transmittance(const Ray& ray, double t0, double t1, double step) const {
  double tau = 0.0;
  const long n = std::max(1L, long(std::ceil((t1 - t0) / step)));
  const double dt = (t1 - t0) / double(n);
  for (long i = 0; i < n && t1 > t0; ++i) tau += options_.extinction * transfer_.density(field_.value(ray.at(t0 + (double(i) + 0.5) * dt))) * dt;
  return std::exp(-tau);
}

double VolumeMarcher::shadow_transmittance(const Vec3& p, const Vec3& towards_light, double light_distance) const {
  const Ray ray{p, towards_light};
  double t0 = 0.0, t1 = 0.0;
  if (!clip_ray(ray, bounds_, t0, t1)) return 1.0;
  t1 = std::min(t1, light_distance);
  const double tau_stop = options_.shadow_epsilon > 0.0 ? -std::log(options_.shadow_epsilon) : std::numeric_limits<double>::infinity();
  double tau = 0.0;
  for_each_sample(ray, t0, t1, options_.shadow_step, [&](double t, double dt) {
    tau += options_.extinction * transfer_.density(field_.value(ray.at(t))) * dt;
    return tau < tau_stop;
  });
  return std::exp(-tau);
}

RayResult VolumeMarcher::march(const Ray& ray) const {
  RayResult r;
  double t0 = 0.0, t1 = 0.0;
  if (!clip_ray(ray, bounds_, t0, t1)) return r;
  r.hit = true;
  const double stop_opacity = 1.0 - options_.opacity_epsilon;
  double T = 1.0, weight = 0.0, depth_sum = 0.0;
  for_each_sample(ray, t0, t1, options_.step, [&](double t, double dt) {
    const Vec3 p = ray.at(t);
    const TransferSample s = transfer_(field_.value(p));
    const double sigma = options_.extinction * s.density;
    if (!(sigma > 0.0)) return true;
    const double pass = std::exp(-sigma * dt);
    Vec3 source = s.emission;
    if (s.albedo != Vec3(0.0)) {
      Vec3 scattered = options_.ambient;
      for (const Light& light : options_.lights) {
        double distance = 0.0;
        const Vec3 to_light = light.towards(p, distance);
        const double phase = options_.phase(glm::dot(to_light, ray.direction));
        scattered += (options_.light_scale * phase * shadow_transmittance(p, to_light, distance)) * light.arriving(p);
      }
      source += s.albedo * scattered;
    }
    const double w = T * (1.0 - pass);
    r.color += w * source;
    weight += w;
    depth_sum += w * t;
    T *= pass;
    return 1.0 - T <= stop_opacity;
  });
  r.transmittance = T;
  r.depth = weight > 0.0 ? depth_sum / weight : 0.0;
  return r;
}

VolumeImage render_volume(const Field& field, const TransferFunction& transfer, const Camera& camera,
                          const VolumeRenderOptions& options) {
  camera.validate();
  const VolumeMarcher marcher(field, transfer, options);
  VolumeImage out{ColorImage(camera.width, camera.height), FloatImage(camera.width, camera.height)};
  const int tile = std::max(1, options.tile);
  const double total = double(camera.width) * double(camera.height);
  long done = 0;
  std::mutex progress_mutex;
  tbb::parallel_for(tbb::blocked_range2d<int>(0, camera.height, tile, 0, camera.width, tile),
                    [&](const tbb::blocked_range2d<int>& r) {
                      for (int y = r.rows().begin(); y != r.rows().end(); ++y)
                        for (int x = r.cols().begin(); x != r.cols().end(); ++x) {
                          const RayResult s = marcher.march(camera.pixel_ray(x, y));
                          const Vec3 c = s.color + s.transmittance * options.background;
                          out.color.at(x, y) = glm::vec4(float(c.r), float(c.g), float(c.b), float(1.0 - s.transmittance));
                          out.depth.at(x, y) = float(s.depth);
                        }
                      std::lock_guard<std::mutex> lock(progress_mutex);
                      done += long(r.rows().size()) * long(r.cols().size());
                      if (options.progress) options.progress(double(done) / total);
                    },
                    tbb::simple_partitioner());  // tiles of at most tile x tile pixels: even progress
  return out;
}

}  // namespace isomesh
