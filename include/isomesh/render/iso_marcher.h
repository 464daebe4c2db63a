#pragma once
// Iso mode: the first crossing of a threshold along each camera ray, over any
// Field (a procedural one, or a volume through VolumeField).
//
// Each ray is marched over the part of it inside field.bounds() in steps of
// step_voxels * voxel_size. The first step where the value goes from < iso to
// >= iso (inside is f >= iso; NaN counts as outside) brackets the surface,
// which is then refined by regula falsi (Illinois variant) until the bracket
// is narrower than tolerance_voxels. A ray whose entry point is already
// inside hits at the entry. The normal is -gradient / |gradient| (outward,
// since the value falls outwards). A crossing pair closer together than one
// step can be missed, as with any fixed-step marcher.
#include "isomesh/field/field.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/surface_images.h"

#include <optional>

namespace isomesh {

struct IsoMarchOptions {
  double iso = 0.0;
  // World length of one voxel: a volume's smallest spacing; for a procedural
  // field whatever resolution it is meant at. Must be positive.
  double voxel_size = 0.0;
  double step_voxels = 0.5;         // march step, in voxels
  double tolerance_voxels = 1e-4;   // bisection stops below this bracket width, in voxels
  SurfaceRenderOptions render;
};

// Throws InputError for a non-finite iso, a non-positive voxel size, step or
// tolerance, a field without finite bounds, or an invalid camera.
SurfaceImages march_isosurface(const Field& field, const Camera& camera, const IsoMarchOptions& options);

// The first hit of one ray (what march_isosurface does per pixel), for tests
// and for callers that cast their own rays. Options as above, unchecked.
std::optional<SurfaceHit> first_iso_crossing(const Field& field, const Ray& ray, const IsoMarchOptions& options);

}  // namespace isomesh
