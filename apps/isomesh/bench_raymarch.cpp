#include "bench_raymarch.h"

#include "isomesh/render/iso_marcher.h"
#include "isomesh/volume/volume_field.h"

#include <algorithm>

namespace isomesh::cli {

namespace {
double longest_side(const Box3& b) {
  const Vec3 s = b.size();
  return std::max({s.x, s.y, s.z});
}
}  // namespace

RaymarchBench::RaymarchBench(const Scene& scene, int width, int height)
    : scene_(scene), camera_(frame_bounds(scene.bounds, width, height)),
      reference_(reference_hits(*scene.field, scene.iso, camera_, longest_side(scene.bounds) / 4096.0)) {}

SurfaceImages RaymarchBench::render(const DenseVolume& volume, double voxel, double step_voxels) const {
  const VolumeField field(volume);
  IsoMarchOptions options;
  options.iso = scene_.iso;
  options.voxel_size = voxel;
  options.step_voxels = step_voxels;
  return march_isosurface(field, camera_, options);
}

HitAccuracy RaymarchBench::measure(const SurfaceImages& images) const {
  return measure_hit_accuracy(images, camera_, *scene_.field, scene_.iso, &reference_);
}

}  // namespace isomesh::cli
