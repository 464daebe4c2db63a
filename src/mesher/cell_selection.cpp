#include "isomesh/mesher/cell_selection.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace isomesh {

CellSelection::CellSelection(const ArrayView& flags) : cells_(flags.dims()), words_((flags.dims()[0] + 1) / 64 + 1) {
  if (flags.geometry.empty()) {
    cells_ = {0, 0, 0};
    return;
  }
  bits_.resize(std::size_t(words_ * cells_[1] * cells_[2]));
  visit(flags, [&](auto reader) {
    const Index3 s = reader.strides;
    tbb::parallel_for(tbb::blocked_range<Index>(0, cells_[1] * cells_[2], 64), [&](const tbb::blocked_range<Index>& r) {
      for (Index row = r.begin(); row < r.end(); ++row) {
        const Index j = row % cells_[1], k = row / cells_[1];
        const Index base = j * s[1] + k * s[2];
        std::uint64_t* out = bits_.data() + std::size_t(row * words_);
        for (Index w = 0; w < words_; ++w) {
          std::uint64_t m = 0;
          const Index end = std::min(cells_[0], 64 * (w + 1));
          for (Index i = 64 * w; i < end; ++i) m |= std::uint64_t(reader.value(base + i * s[0]) != 0.0f) << (i & 63);
          out[w] = m;
        }
      }
    });
  });
}

}  // namespace isomesh
