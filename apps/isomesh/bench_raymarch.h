#pragma once
// `isomesh bench`'s raymarch-iso rows: the iso marcher (render/iso_marcher.h)
// over the same voxels the meshers get (their trilinear interpolant,
// VolumeField), rendering one fixed image framed on the scene's bounds, and
// its hits measured against the scene's true surface (render/hit_accuracy.h).
#include "isomesh/field/scene.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/hit_accuracy.h"
#include "isomesh/render/surface_images.h"
#include "isomesh/volume/dense_volume.h"

namespace isomesh::cli {

inline const char* const kRaymarchMethod = "raymarch-iso";

class RaymarchBench {
 public:
  // Once per scene: the camera (frame_bounds' default view of the scene's
  // bounds) and the true surface's hit mask, marched where the field has no
  // exact distance in steps of its longest side / 4096.
  RaymarchBench(const Scene& scene, int width, int height);

  const Camera& camera() const { return camera_; }
  // The timed part: march `volume` (voxel: its largest spacing) in steps of `step_voxels`.
  SurfaceImages render(const DenseVolume& volume, double voxel, double step_voxels) const;
  HitAccuracy measure(const SurfaceImages& images) const;

 private:
  const Scene& scene_;
  Camera camera_;
  HitMask reference_;
};

}  // namespace isomesh::cli
