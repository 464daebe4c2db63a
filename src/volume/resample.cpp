#include "isomesh/volume/resample.h"

#include "isomesh/core/error.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <string>

namespace isomesh {
namespace {

std::string dims_text(const Index3& d) { return std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]); }

}  // namespace

DenseVolume crop(const DenseVolume& volume, const SampleBox& box) {
  const GridGeometry& g = volume.geometry();
  for (int a = 0; a < 3; ++a) {
    if (box.lo[a] < 0 || box.hi[a] >= g.dims[a] || box.lo[a] > box.hi[a])
      throw InputError("region of interest " + std::to_string(box.lo[0]) + "," + std::to_string(box.lo[1]) + "," + std::to_string(box.lo[2]) +
                       "," + std::to_string(box.hi[0]) + "," + std::to_string(box.hi[1]) + "," + std::to_string(box.hi[2]) +
                       " is not inside the volume's samples 0..n-1 (dims " + dims_text(g.dims) + ")");
  }
  GridGeometry out = g;
  for (int a = 0; a < 3; ++a) out.dims[a] = box.hi[a] - box.lo[a] + 1;
  out.origin = g.world(double(box.lo[0]), double(box.lo[1]), double(box.lo[2]));
  DenseVolume result(out);
  for (Index k = 0; k < out.nz(); ++k)
    for (Index j = 0; j < out.ny(); ++j) {
      const float* src = volume.data() + g.linear(box.lo[0], box.lo[1] + j, box.lo[2] + k);
      std::copy(src, src + out.nx(), result.data() + out.linear(0, j, k));
    }
  return result;
}

DenseVolume downsample(const DenseVolume& volume, int k) {
  if (k < 1) throw InputError("downsample factor " + std::to_string(k) + " must be at least 1");
  const GridGeometry& g = volume.geometry();
  if (k == 1 || g.empty()) return volume;
  GridGeometry out = g;
  Index3 block{k, k, k};
  Vec3 centre_offset(0.0);
  for (int a = 0; a < 3; ++a) {
    if (g.dims[a] < k) block[a] = g.dims[a];
    out.dims[a] = g.dims[a] / block[a];
    out.spacing[a] = g.spacing[a] * double(block[a]);
    centre_offset[a] = 0.5 * double(block[a] - 1);
  }
  out.origin = g.world(centre_offset.x, centre_offset.y, centre_offset.z);
  DenseVolume result(out);
  const double inv = 1.0 / double(block[0] * block[1] * block[2]);
  tbb::parallel_for(tbb::blocked_range<Index>(0, out.nz()), [&](const tbb::blocked_range<Index>& r) {
    for (Index z = r.begin(); z < r.end(); ++z)
      for (Index y = 0; y < out.ny(); ++y)
        for (Index x = 0; x < out.nx(); ++x) {
          double sum = 0.0;
          for (Index dz = 0; dz < block[2]; ++dz)
            for (Index dy = 0; dy < block[1]; ++dy) {
              const float* row = volume.data() + g.linear(x * block[0], y * block[1] + dy, z * block[2] + dz);
              for (Index dx = 0; dx < block[0]; ++dx) sum += double(row[dx]);
            }
          result.at(x, y, z) = float(sum * inv);
        }
  });
  return result;
}

}  // namespace isomesh
