#pragma once
// Which cells a mesher visits (scikit-image's `mask`): one bit per cell,
// packed in rows along x as InsideMask packs samples, so that a mesher ANDs
// it with its cells that hold surface 64 at a time. A cell left out gives no
// triangles, and no vertex is kept on an edge that only such cells hold:
// where the selection ends, the surface ends in an open boundary.
#include "isomesh/core/bulk_allocator.h"
#include "isomesh/volume/array_view.h"

#include <cstdint>
#include <vector>

namespace isomesh {

class CellSelection {
 public:
  // Cell (i, j, k) is selected where flags(i, j, k) is nonzero; the flags'
  // dims are the volume's cell counts (its dims minus 1 on each axis).
  explicit CellSelection(const ArrayView& flags);

  const Index3& cells() const { return cells_; }
  // Words of cell row (j, k); bit b of word w is cell i = 64 w + b. As many
  // words as InsideMask has for a volume of these cells; bits past the last
  // cell are zero.
  const std::uint64_t* row(Index j, Index k) const { return bits_.data() + std::size_t((j + cells_[1] * k) * words_); }
  Index words_per_row() const { return words_; }

 private:
  Index3 cells_{0, 0, 0};
  Index words_ = 0;
  std::vector<std::uint64_t, BulkAllocator<std::uint64_t>> bits_;
};

}  // namespace isomesh
