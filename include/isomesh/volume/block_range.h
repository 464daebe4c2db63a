#pragma once
// The range of sample values over coarse blocks of a volume: block (bi, bj, bk)
// holds the cells [b·B, (b + 1)·B) on each axis, so the samples b·B ..
// min((b + 1)·B, n − 1), both ends included (neighbouring blocks share their
// face samples). The trilinear interpolant inside a block never leaves the
// block's [min, max], so a block whose range cannot hold what a caller looks
// for (a threshold for the mesher, any density for the ray marcher) can be
// skipped whole.
#include "isomesh/volume/dense_volume.h"

#include <cstdint>
#include <vector>

namespace isomesh {

class BlockRange {
 public:
  BlockRange() = default;
  // block_cells >= 1 (std::invalid_argument otherwise). Parallel over blocks.
  BlockRange(const DenseVolume& volume, Index block_cells);

  const GridGeometry& geometry() const { return geometry_; }  // of the samples
  Index block_cells() const { return block_cells_; }
  const Index3& blocks() const { return blocks_; }  // blocks per axis (>= 1 unless the volume is empty)
  Index block_count() const { return blocks_[0] * blocks_[1] * blocks_[2]; }
  Index linear(Index bi, Index bj, Index bk) const { return bi + blocks_[0] * (bj + blocks_[1] * bk); }

  // Over the block's finite samples; min > max when it has none. ±Inf count.
  float min(Index block) const { return min_[std::size_t(block)]; }
  float max(Index block) const { return max_[std::size_t(block)]; }
  bool has_nan(Index block) const { return nan_[std::size_t(block)] != 0; }

 private:
  GridGeometry geometry_;
  Index block_cells_ = 1;
  Index3 blocks_{0, 0, 0};
  std::vector<float> min_, max_;
  std::vector<std::uint8_t> nan_;
};

}  // namespace isomesh
