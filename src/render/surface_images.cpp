#include "isomesh/render/surface_images.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <mutex>

namespace isomesh {

std::size_t SurfaceImages::hit_count() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < depth.size(); ++i) n += depth.data()[i] != kNoDepth;
  return n;
}

SurfaceImages render_surface(const Camera& camera, const FirstHit& first_hit, const SurfaceRenderOptions& options) {
  camera.validate();
  const int w = camera.width, h = camera.height;
  SurfaceImages out;
  out.color = ColorImage(w, h, options.background);
  out.depth = FloatImage(w, h, kNoDepth);
  out.normal = Image<glm::vec3>(w, h, glm::vec3(0.0f));

  constexpr int kTile = 16;
  const int tiles_x = (w + kTile - 1) / kTile, tiles_y = (h + kTile - 1) / kTile;
  const std::size_t total = std::size_t(w) * std::size_t(h);
  std::size_t done = 0;
  std::mutex progress_mutex;

  tbb::parallel_for(tbb::blocked_range<int>(0, tiles_x * tiles_y, 1), [&](const tbb::blocked_range<int>& range) {
    for (int tile = range.begin(); tile != range.end(); ++tile) {
      const int x0 = (tile % tiles_x) * kTile, y0 = (tile / tiles_x) * kTile;
      const int x1 = std::min(x0 + kTile, w), y1 = std::min(y0 + kTile, h);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const Ray ray = camera.pixel_ray(x, y);
          const std::optional<SurfaceHit> hit = first_hit(ray);
          if (!hit) continue;
          const Vec3 p = ray.at(hit->t);
          const Vec3 c = shade_surface(p, hit->normal, -ray.direction, options.lights, options.material);
          out.color.at(x, y) = glm::vec4(float(c.x), float(c.y), float(c.z), 1.0f);
          out.depth.at(x, y) = float(hit->t);
          out.normal.at(x, y) = glm::vec3(hit->normal);
        }
      if (options.progress) {
        // Counted under the lock, so the fractions reported only grow.
        std::lock_guard<std::mutex> lock(progress_mutex);
        done += std::size_t(x1 - x0) * std::size_t(y1 - y0);
        options.progress(double(done) / double(total));
      }
    }
  });
  return out;
}

}  // namespace isomesh
