#include "isomesh/volume/block_range.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace isomesh {

BlockRange::BlockRange(const DenseVolume& volume, Index block_cells)
    : geometry_(volume.geometry()), block_cells_(block_cells) {
  if (block_cells < 1) throw std::invalid_argument("BlockRange: block_cells must be >= 1");
  if (geometry_.empty()) return;
  for (int a = 0; a < 3; ++a) blocks_[a] = std::max<Index>(1, (geometry_.dims[a] - 1 + block_cells - 1) / block_cells);
  const std::size_t n = std::size_t(block_count());
  min_.assign(n, std::numeric_limits<float>::infinity());
  max_.assign(n, -std::numeric_limits<float>::infinity());
  nan_.assign(n, 0);
  const Index3 d = geometry_.dims;
  tbb::parallel_for(tbb::blocked_range<Index>(0, blocks_[2]), [&](const tbb::blocked_range<Index>& r) {
    for (Index bk = r.begin(); bk != r.end(); ++bk)
      for (Index bj = 0; bj < blocks_[1]; ++bj)
        for (Index bi = 0; bi < blocks_[0]; ++bi) {
          float lo = std::numeric_limits<float>::infinity(), hi = -lo;
          bool nan = false;
          const Index k1 = std::min(d[2] - 1, (bk + 1) * block_cells), j1 = std::min(d[1] - 1, (bj + 1) * block_cells),
                      i1 = std::min(d[0] - 1, (bi + 1) * block_cells);
          for (Index k = bk * block_cells; k <= k1; ++k)
            for (Index j = bj * block_cells; j <= j1; ++j)
              for (Index i = bi * block_cells; i <= i1; ++i) {
                const float v = volume.at(i, j, k);
                if (std::isnan(v)) {
                  nan = true;
                  continue;
                }
                lo = std::min(lo, v);
                hi = std::max(hi, v);
              }
          const std::size_t b = std::size_t(linear(bi, bj, bk));
          min_[b] = lo;
          max_[b] = hi;
          nan_[b] = nan;
        }
  });
}

}  // namespace isomesh
