#pragma once
// Direct volume rendering of a Field by ray marching: emission, absorption and
// single scattering of the lights (each shadowed by a march towards it).
//
// Along each camera ray, only the part inside the bounds is marched: it is cut
// into n = ceil(length / step) equal segments, each sampled at its midpoint.
// A segment of extinction σ and length Δ passes exp(−σΔ) of what lies behind
// it and adds (1 − exp(−σΔ))·S of its source S (emission + albedo ·
// in-scattered light), accumulated front to back; so a homogeneous medium is
// exact whatever the step and only the variation of σ and S inside a segment
// gives discretisation error. The march stops once the opacity passes
// 1 − epsilon. With an OccupancyGrid, the samples that fall in blocks that
// give no density are skipped; since their contribution is exactly zero the
// image stays the same.
#include "isomesh/field/field.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/image.h"
#include "isomesh/render/light.h"
#include "isomesh/render/occupancy_grid.h"
#include "isomesh/render/phase.h"
#include "isomesh/render/transfer.h"

#include <functional>
#include <numbers>
#include <vector>

namespace isomesh {

struct VolumeRenderOptions {
  double step = 0.01;          // world units along camera rays (> 0)
  double shadow_step = 0.0;    // world units along shadow rays; 0: twice `step`
  double extinction = 10.0;    // σ per world unit at density 1
  Box3 bounds;                 // where to march; empty: the field's bounds (must be finite)
  PhaseFunction phase;
  std::vector<Light> lights = default_lights();
  // Light arriving at a point is the light's arriving() times this: 4π makes an
  // isotropic medium of albedo 1 lit by a unit light scatter a source of 1.
  double light_scale = 4.0 * std::numbers::pi;
  Vec3 ambient{0.0};           // unshadowed light scattered isotropically (albedo · ambient), a stand-in for multiple scattering
  Vec3 background{0.0};        // seen through what the medium lets pass
  double opacity_epsilon = 1e-3;  // stop once opacity > 1 − epsilon (0: never)
  double shadow_epsilon = 1e-3;   // stop a shadow ray once its transmittance < epsilon (0: never)
  const OccupancyGrid* skip = nullptr;  // empty-space skipping (nullptr: off)
  int tile = 16;                        // pixels per side of a parallel task
  // Called with the fraction of the image done (0..1], from worker threads one at a time.
  std::function<void(double)> progress;
};

struct RayResult {
  Vec3 color{0.0};            // what the medium sends along the ray (background not included)
  double transmittance = 1.0; // fraction of the background that passes
  double depth = 0.0;         // opacity-weighted mean distance of what was seen (0 when nothing)
  bool hit = false;           // the ray met the bounds
};

class VolumeMarcher {
 public:
  // Throws InputError when the bounds are empty or not finite, std::invalid_argument
  // for a non-positive step. field and transfer must outlive the marcher.
  VolumeMarcher(const Field& field, const TransferFunction& transfer, VolumeRenderOptions options);

  RayResult march(const Ray& ray) const;
  // Transmittance from p towards a light (shadow ray), light_distance may be infinite.
  double shadow_transmittance(const Vec3& p, const Vec3& towards_light, double light_distance) const;
  // Transmittance along the ray between parameters t0 and t1 at `step` (no skipping).
  double transmittance(const Ray& ray, double t0, double t1, double step) const;

  const VolumeRenderOptions& options() const { return options_; }
  const Box3& bounds() const { return bounds_; }

 private:
  // Calls visit(t, Δ) for the midpoint of each segment of [t0, t1] cut into
  // ceil((t1 − t0)/step) equal parts, skipping empty blocks; visit returns false to stop.
  template <typename Visit>
  void for_each_sample(const Ray& ray, double t0, double t1, double step, Visit&& visit) const;

  const Field& field_;
  const TransferFunction& transfer_;
  VolumeRenderOptions options_;
  Box3 bounds_;
};

struct VolumeImage {
  ColorImage color;   // RGB composited over the background; alpha = 1 − transmittance
  FloatImage depth;   // RayResult::depth per pixel
};

// Renders every pixel of the camera's image, in parallel over tiles; the
// result does not depend on the number of threads.
VolumeImage render_volume(const Field& field, const TransferFunction& transfer, const Camera& camera,
                          const VolumeRenderOptions& options);

}  // namespace isomesh
