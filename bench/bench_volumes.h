#pragma once
// The volumes the mesher benchmarks share: the gyroid scene and 5-octave
// turbulence on n^3 samples over their cubes, with their thresholds.
#include "isomesh/field/noise_field.h"
#include "isomesh/field/scene.h"
#include "isomesh/volume/voxelizer.h"

#include <string>

namespace isomesh::bench {

struct BenchVolume {
  std::string name;
  DenseVolume volume;
  double iso = 0.0;
};

inline GridGeometry cube_grid(const Box3& b, Index samples) {
  GridGeometry g;
  g.dims = {samples, samples, samples};
  g.spacing = b.size() / double(samples - 1);
  g.origin = b.lo;
  return g;
}

inline BenchVolume gyroid_volume(Index n) {
  const Scene s = builtin_scene("gyroid");
  return {"gyroid", voxelize(*s.field, cube_grid(s.field->bounds(), n)), s.iso};
}

inline BenchVolume turbulence_volume(Index n) {
  const NoiseField f(NoiseKind::turbulence, 7, 4.0, 5);
  return {"turbulence", voxelize(f, cube_grid(Box3::cube(1.0), n)), 0.25};
}

}  // namespace isomesh::bench
