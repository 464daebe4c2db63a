#include "isomesh/mesher/inside_mask.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <limits>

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

void classify_row(const float* v, Index n, float threshold, std::uint64_t* out) {
  Index i = 0;
  Index w = 0;
  for (; i + 64 <= n; i += 64, ++w) {
    std::uint64_t m = 0;
#if defined(__SSE2__)
    const __m128 t = _mm_set1_ps(threshold);
    for (int b = 0; b < 64; b += 4) {
      // cmpge is false for NaN: NaN samples are outside.
      const unsigned bits = unsigned(_mm_movemask_ps(_mm_cmpge_ps(_mm_loadu_ps(v + i + b), t)));
      m |= std::uint64_t(bits) << b;
    }
#else
    for (int b = 0; b < 64; ++b) m |= std::uint64_t(v[i + b] >= threshold) << b;
#endif
    out[w] = m;
  }
  std::uint64_t m = 0;
  for (Index b = 0; i + b < n; ++b) m |= std::uint64_t(v[i + b] >= threshold) << b;
  if (i < n) out[w++] = m;
}

}  // namespace

InsideMask::InsideMask(const DenseVolume& volume, double iso)
    : nx_(volume.dims()[0]), ny_(volume.dims()[1]), nz_(volume.dims()[2]), words_(nx_ / 64 + 1) {
  if (volume.geometry().empty()) {
    nx_ = ny_ = nz_ = 0;
    return;
  }
  // One zero word past the last row: readers look at word w + 1 (see the header).
  bits_.assign(std::size_t(words_ * ny_ * nz_) + 1, 0);
  const float threshold = float_threshold(iso);
  const GridGeometry& g = volume.geometry();
  tbb::parallel_for(tbb::blocked_range<Index>(0, ny_ * nz_, 64), [&](const tbb::blocked_range<Index>& r) {
    for (Index row = r.begin(); row < r.end(); ++row) {
      const Index j = row % ny_, k = row / ny_;
      classify_row(volume.data() + g.linear(0, j, k), nx_, threshold, bits_.data() + std::size_t(row * words_));
    }
  });
}

}  // namespace isomesh
