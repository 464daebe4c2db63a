#pragma once
// What a surface renderer gives per pixel (colour, depth, normal), and the one
// loop both surface renderers share: one primary ray per pixel centre, the
// renderer's first hit, shade_surface() at it. Parallel over 16 x 16 pixel
// tiles (TBB); every pixel depends on its own ray only, so the images are the
// same whatever the thread count.
#include "isomesh/render/camera.h"
#include "isomesh/render/image.h"
#include "isomesh/render/light.h"
#include "isomesh/render/surface_shading.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace isomesh {

// Depth where a ray hits nothing.
inline constexpr float kNoDepth = std::numeric_limits<float>::infinity();

struct SurfaceImages {
  ColorImage color;            // shaded linear RGB, alpha 1 where hit; the background elsewhere
  FloatImage depth;            // distance along the unit ray to the hit, in world units; +inf (kNoDepth) where missed
  Image<glm::vec3> normal;     // unit outward normal at the hit (world frame); (0, 0, 0) where missed

  bool hit(int x, int y) const { return depth.at(x, y) != kNoDepth; }
  std::size_t hit_count() const;
};

// Options shared by both surface renderers.
struct SurfaceRenderOptions {
  std::vector<Light> lights = default_lights();
  SurfaceMaterial material;
  glm::vec4 background{0.0f, 0.0f, 0.0f, 0.0f};  // transparent black
  // Called with the fraction of pixels done, from worker threads one at a
  // time (serialised), about every tile; may be empty.
  std::function<void(double fraction)> progress;
};

// A ray's first hit: its parameter (distance along the unit direction) and
// the unit outward normal there.
struct SurfaceHit {
  double t = 0.0;
  Vec3 normal{0.0};
};
// Must be safe to call from several threads at once.
using FirstHit = std::function<std::optional<SurfaceHit>(const Ray& ray)>;

// Throws InputError if the camera is invalid.
SurfaceImages render_surface(const Camera& camera, const FirstHit& first_hit, const SurfaceRenderOptions& options = {});

}  // namespace isomesh
