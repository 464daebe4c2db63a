#pragma once
// One bit per sample: set where the sample is inside (value >= iso; NaN is
// outside). Rows along x are packed into 64-bit words, so a mesher can find the
// crossed edges and the cells that hold surface 64 at a time with bit
// operations, and touch samples only where the surface is.
#include "isomesh/core/bulk_allocator.h"
#include "isomesh/volume/array_view.h"
#include "isomesh/volume/block_range.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

#include <bit>
#include <cstdint>
#include <vector>

namespace isomesh {

class InsideMask {
 public:
  // Classifies every sample, in parallel over rows. With `blocks` (the
  // volume's own BlockRange, of any block size), samples in a block whose
  // range lies wholly on one side of iso are set without being read; the
  // mask is the same bit for bit.
  InsideMask(const DenseVolume& volume, double iso, const BlockRange* blocks = nullptr);
  // Samples at their stored type: the same bits as for their float copy.
  // Block ranges serve float samples only (they are built from floats).
  InsideMask(const SampleVolume& volume, double iso, const BlockRange* blocks = nullptr);
  // Samples read in place (volume/array_view.h): the same bits as for their
  // float copy.
  InsideMask(const ArrayView& view, double iso);

  // Words of row (j, k); bit b of word w is sample i = 64 w + b. Bits at and
  // past nx are zero. Word w + 1 may be read for any w < words_per_row(): it
  // is the row's next word, the next row's first word (whose bits a caller
  // masks off with valid_below), or, after the last row, a zero word.
  const std::uint64_t* row(Index j, Index k) const { return bits_.data() + std::size_t((j + ny_ * k) * words_); }
  Index words_per_row() const { return words_; }

  bool inside(Index i, Index j, Index k) const { return (row(j, k)[i >> 6] >> (i & 63)) & 1u; }

 private:
  template <typename Reader>
  void classify_view(const Reader& reader, double iso);
  template <typename T>
  void classify_stored(const SampleVolume& volume, double iso);

  Index nx_, ny_, nz_, words_;
  std::vector<std::uint64_t, BulkAllocator<std::uint64_t>> bits_;  // not zeroed: every word is written
};

namespace mask_ops {

// Word w of `row` shifted down by one sample: bit b holds sample 64 w + b + 1.
inline std::uint64_t next_sample(const std::uint64_t* row, Index w) { return (row[w] >> 1) | (row[w + 1] << 63); }

// Number of set bits below position i.
inline std::uint64_t rank(const std::uint64_t* words, const std::uint32_t* prefix, Index i) {
  const Index w = i >> 6;
  const std::uint64_t below = (std::uint64_t(1) << (i & 63)) - 1;
  return prefix[w] + std::uint64_t(std::popcount(words[w] & below));
}

// Mask of valid positions 0 .. n-1 within word w.
inline std::uint64_t valid_below(Index n, Index w) {
  const Index lo = w * 64;
  if (n <= lo) return 0;
  if (n >= lo + 64) return ~std::uint64_t(0);
  return (std::uint64_t(1) << (n - lo)) - 1;
}

}  // namespace mask_ops
}  // namespace isomesh
