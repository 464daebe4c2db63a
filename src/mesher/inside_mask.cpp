#include "isomesh/mesher/inside_mask.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace isomesh {
namespace {

// The float threshold that classifies float samples exactly as `v >= iso` in
// double precision: iso itself if representable, else the next float above.
float float_threshold(double iso) {
  if (std::isnan(iso)) return std::nanf("");
  const float f = float(iso);
  return double(f) >= iso ? f : std::nextafter(f, std::numeric_limits<float>::infinity());
}

// Bits of the 64 samples v[0..63].
std::uint64_t classify_word(const float* v, float threshold) {
  std::uint64_t m = 0;
#if defined(__SSE2__)
  const __m128 t = _mm_set1_ps(threshold);
  for (int b = 0; b < 64; b += 4) {
    // cmpge is false for NaN: NaN samples are outside.
    const unsigned bits = unsigned(_mm_movemask_ps(_mm_cmpge_ps(_mm_loadu_ps(v + b), t)));
    m |= std::uint64_t(bits) << b;
  }
#else
  for (int b = 0; b < 64; ++b) m |= std::uint64_t(v[b] >= threshold) << b;
#endif
  return m;
}

// Bits of the samples v[0..count-1], count <= 64.
std::uint64_t classify_partial_word(const float* v, Index count, float threshold) {
  if (count == 64) return classify_word(v, threshold);
  std::uint64_t m = 0;
  for (Index b = 0; b < count; ++b) m |= std::uint64_t(v[b] >= threshold) << b;
  return m;
}

void classify_row(const float* v, Index n, float threshold, std::uint64_t* out) {
  for (Index w = 0; 64 * w < n; ++w) out[w] = classify_partial_word(v + 64 * w, std::min<Index>(64, n - 64 * w), threshold);
}

// Bits [lo, hi) of a row's words set to `value`.
void set_range(std::uint64_t* words, Index lo, Index hi, bool value) {
  for (Index i = lo; i < hi;) {
    const Index w = i >> 6, b = i & 63, end = std::min(hi, (w + 1) * 64);
    const Index len = end - i;
    const std::uint64_t m = (len == 64 ? ~std::uint64_t(0) : ((std::uint64_t(1) << len) - 1)) << b;
    words[w] = value ? words[w] | m : words[w] & ~m;
    i = end;
  }
}

// One row with block ranges: samples of blocks wholly outside or inside are
// set from the range; a word is read only if one of its samples lies in a
// block that may hold the threshold. Sample i of the row belongs to x-block
// min(i / B, blocks - 1) (a block's samples include its upper face; only
// which side is known matters, and any block holding the sample tells it).
void classify_row_with_blocks(const float* v, Index n, float threshold, const BlockRange& blocks, Index j, Index k,
                              std::uint64_t* out, std::vector<std::uint64_t>& known) {
  const Index B = blocks.block_cells(), bx = blocks.blocks()[0];
  const Index bj = std::min(j / B, blocks.blocks()[1] - 1), bk = std::min(k / B, blocks.blocks()[2] - 1);
  const Index words = (n + 63) / 64;
  known.assign(std::size_t(words), 0);
  for (Index bi = 0; bi < bx; ++bi) {
    const Index b = blocks.linear(bi, bj, bk);
    const bool outside = blocks.max(b) < threshold;  // also when the block holds only NaN
    const bool inside = !blocks.has_nan(b) && blocks.min(b) >= threshold;
    if (!outside && !inside) continue;
    const Index lo = bi * B, hi = bi + 1 == bx ? n : std::min(n, (bi + 1) * B);
    set_range(known.data(), lo, hi, true);
    set_range(out, lo, hi, inside);
  }
  for (Index w = 0; w < words; ++w) {
    const Index count = std::min<Index>(64, n - 64 * w);
    const std::uint64_t all = count == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << count) - 1;
    if (known[std::size_t(w)] != all) out[w] = classify_partial_word(v + 64 * w, count, threshold);
  }
}

}  // namespace

InsideMask::InsideMask(const DenseVolume& volume, double iso, const BlockRange* blocks)
    : nx_(volume.dims()[0]), ny_(volume.dims()[1]), nz_(volume.dims()[2]), words_(nx_ / 64 + 1) {
  if (volume.geometry().empty()) {
    nx_ = ny_ = nz_ = 0;
    return;
  }
  // One zero word past the last row: readers look at word w + 1 (see the header).
  bits_.assign(std::size_t(words_ * ny_ * nz_) + 1, 0);
  const float threshold = float_threshold(iso);
  const GridGeometry& g = volume.geometry();
  if (blocks && blocks->geometry().dims != g.dims)
    throw std::invalid_argument("InsideMask: the block ranges are of another volume");
  tbb::parallel_for(tbb::blocked_range<Index>(0, ny_ * nz_, 64), [&](const tbb::blocked_range<Index>& r) {
    std::vector<std::uint64_t> known;
    for (Index row = r.begin(); row < r.end(); ++row) {
      const Index j = row % ny_, k = row / ny_;
      const float* v = volume.data() + g.linear(0, j, k);
      std::uint64_t* out = bits_.data() + std::size_t(row * words_);
      if (blocks)
        classify_row_with_blocks(v, nx_, threshold, *blocks, j, k, out, known);
      else
        classify_row(v, nx_, threshold, out);
    }
  });
}

}  // namespace isomesh
