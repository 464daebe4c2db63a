#pragma once
// The volumes the mesher benchmarks share: the gyroid scene and 5-octave
// turbulence on n^3 samples over their cubes, and the Colin27 MRI head of
// the data cache (needs ISOMESH_DATA_DIR and isomesh_io), with their
// thresholds.
#include "isomesh/field/noise_field.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/volume_field.h"
#include "isomesh/volume/voxelizer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <filesystem>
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

#ifdef ISOMESH_DATA_DIR
// The MRI head resampled (trilinear) onto n^3 samples over its extent, meshed
// at its Otsu threshold; empty if the data cache lacks it.
inline BenchVolume mri_head(Index n) {
  const std::filesystem::path file = std::filesystem::path(ISOMESH_DATA_DIR) / "ch2.nii.gz";
  if (!std::filesystem::exists(file)) return {"mri (missing)", {}, 0.0};
  const DenseVolume head = read_volume(file);
  const VolumeField f(head);
  const GridGeometry g = cube_grid(f.bounds(), n);
  DenseVolume v(g);
  tbb::parallel_for(tbb::blocked_range<Index>(0, n), [&](const tbb::blocked_range<Index>& r) {
    for (Index k = r.begin(); k < r.end(); ++k)
      for (Index j = 0; j < n; ++j)
        for (Index i = 0; i < n; ++i) v.at(i, j, k) = float(f.value(g.world(double(i), double(j), double(k))));
  });
  return {"mri head", std::move(v), otsu_threshold(value_histogram(head, 1024))};
}
#endif

}  // namespace isomesh::bench
