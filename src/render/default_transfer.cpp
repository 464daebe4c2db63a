#include "isomesh/render/default_transfer.h"

#include "isomesh/core/error.h"
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/threshold_suggestions.h"
#include "isomesh/volume/voxelizer.h"

#include <algorithm>

namespace isomesh {

TransferFunction default_scene_transfer(const Scene& scene, const Field& field, const Box3& bounds) {
  if (scene.name == "fire") return fire_transfer();
  if (scene.name == "cloud") return cloud_transfer();
  const ValueRange r = voxelize(field, bounds, {32, 0.0}).range();
  const double top = r.has_finite ? double(r.max) : scene.iso + 1.0;
  return ramp_transfer(scene.iso, scene.iso + std::max(1e-6, 0.1 * (top - scene.iso)));
}

TransferFunction default_volume_transfer(const DenseVolume& volume, bool said_hounsfield, const std::string& name) {
  const ValueHistogram h = value_histogram(volume, 1024);
  if (looks_like_hounsfield(h, said_hounsfield)) return bone_transfer();
  const ValueRange r = volume.range();
  if (!r.has_finite || r.min == r.max) throw InputError(name + ": the volume is constant or has no finite sample: nothing to render");
  const double otsu = suggest_thresholds(h, false).front().value;
  return ramp_transfer(otsu, otsu + 0.1 * (double(r.max) - otsu));
}

}  // namespace isomesh
