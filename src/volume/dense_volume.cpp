#include "isomesh/volume/dense_volume.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace isomesh {

void DenseVolume::place(const GridGeometry& geometry) {
  if (geometry.dims != geometry_.dims) throw std::invalid_argument("DenseVolume::place: other dims");
  geometry_ = geometry;
}

DenseVolume::DenseVolume(const GridGeometry& geometry, float fill)
    : geometry_(geometry), values_(std::size_t(geometry.empty() ? 0 : geometry.sample_count()), fill) {}

DenseVolume::DenseVolume(const GridGeometry& geometry, Uninitialized) : geometry_(geometry) {
  values_.resize(std::size_t(geometry.empty() ? 0 : geometry.sample_count()));
}

namespace {

struct Span {
  float lo = std::numeric_limits<float>::infinity(), hi = -std::numeric_limits<float>::infinity();
  Index nan = 0, inf = 0;
};

// Min and max of the finite samples of [p, end), branch-free so that it
// vectorises; NaN and Inf (all exponent bits set) are counted apart, by a
// second look at the rare pieces that hold them.
Span span_of(const float* p, const float* end) {
  Span s;
  unsigned non_finite = 0;
  for (const float* q = p; q < end; ++q) {
    const float v = *q;
    const bool finite = (std::bit_cast<std::uint32_t>(v) & 0x7f800000u) != 0x7f800000u;
    s.lo = finite ? std::min(s.lo, v) : s.lo;
    s.hi = finite ? std::max(s.hi, v) : s.hi;
    non_finite += unsigned(!finite);
  }
  if (non_finite) {
    for (const float* q = p; q < end; ++q) {
      if (std::isnan(*q))
        ++s.nan;
      else if (std::isinf(*q))
        ++s.inf;
    }
  }
  return s;
}

}  // namespace

ValueRange DenseVolume::range() const {
  const Span s = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, values_.size(), std::size_t(1) << 16), Span{},
      [&](const tbb::blocked_range<std::size_t>& r, Span acc) {
        const Span part = span_of(values_.data() + r.begin(), values_.data() + r.end());
        acc.lo = std::min(acc.lo, part.lo);
        acc.hi = std::max(acc.hi, part.hi);
        acc.nan += part.nan;
        acc.inf += part.inf;
        return acc;
      },
      [](Span a, const Span& b) {
        a.lo = std::min(a.lo, b.lo);
        a.hi = std::max(a.hi, b.hi);
        a.nan += b.nan;
        a.inf += b.inf;
        return a;
      });
  ValueRange r;
  r.nan_count = s.nan;
  r.inf_count = s.inf;
  r.has_finite = s.lo <= s.hi;
  if (r.has_finite) {
    r.min = s.lo;
    r.max = s.hi;
  }
  return r;
}

}  // namespace isomesh
