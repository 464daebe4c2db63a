#include "isomesh/mesher/inside_mask.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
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

// What the block ranges tell of the rows of one block row (bj, bk): the bits
// `known` from a block wholly outside or inside iso, with their `value`.
// Bits past the row's end are known and 0. Sample i belongs to x-block
// min(i / B, blocks - 1) (a block's samples include its upper face; only
// which side is known matters, and any block holding the sample tells it).
struct RowPattern {
  Index bj = -1, bk = -1;
  std::vector<std::uint64_t> known, value;

  void build(const BlockRange& blocks, Index n, Index words, float threshold, Index new_bj, Index new_bk) {
    bj = new_bj;
    bk = new_bk;
    known.assign(std::size_t(words), 0);
    value.assign(std::size_t(words), 0);
    set_range(known.data(), n, 64 * words, true);
    const Index B = blocks.block_cells(), bx = blocks.blocks()[0];
    for (Index bi = 0; bi < bx; ++bi) {
      const Index b = blocks.linear(bi, bj, bk);
      const bool outside = blocks.max(b) < threshold;  // also when the block holds only NaN
      const bool inside = !blocks.has_nan(b) && blocks.min(b) >= threshold;
      if (!outside && !inside) continue;
      const Index lo = bi * B, hi = bi + 1 == bx ? n : std::min(n, (bi + 1) * B);
      set_range(known.data(), lo, hi, true);
      if (inside) set_range(value.data(), lo, hi, true);
    }
  }
};

// One row of n samples into `words` words (the words past the samples are 0);
// with a pattern, words wholly known from it are not read.
void classify_row(const float* v, Index n, Index words, float threshold, const RowPattern* pattern, std::uint64_t* out) {
  for (Index w = 0; w < words; ++w) {
    if (pattern && pattern->known[std::size_t(w)] == ~std::uint64_t(0)) {
      out[w] = pattern->value[std::size_t(w)];
    } else {
      const Index count = std::clamp<Index>(n - 64 * w, 0, 64);
      out[w] = count > 0 ? classify_partial_word(v + 64 * w, count, threshold) : 0;
    }
  }
}


// Integer samples: the stored codes (s - lowest) that are inside, one
// interval [lo, lo + width] since a value table is monotone (slope * s +
// intercept, rounded), so a word is classified with one unsigned compare per
// sample: (code - lo) mod 2^bits <= width.
struct CodeInterval {
  bool none = true;  // no code is inside
  unsigned lo = 0, width = 0;
};

CodeInterval inside_codes(const std::vector<float>& table, float threshold) {
  CodeInterval c;
  std::size_t first = table.size(), last = 0, inside = 0;
  for (std::size_t s = 0; s < table.size(); ++s) {
    if (!(table[s] >= threshold)) continue;
    first = std::min(first, s);
    last = s;
    ++inside;
  }
  if (inside == 0) return c;
  if (inside != last - first + 1) throw std::logic_error("InsideMask: the value table is not monotone");
  c.none = false;
  c.lo = unsigned(first);
  c.width = unsigned(last - first);
  return c;
}

// Bits of the 64 integer samples v[0..63], inside when (code - lo) mod 2^bits
// <= width; `bias` is lo + lowest, so that code - lo = raw - bias wrapped.
template <typename T>
std::uint64_t classify_codes(const T* v, T bias, T width) {
  std::uint64_t m = 0;
#if defined(__SSE2__)
  if constexpr (sizeof(T) == 1) {
    const __m128i b = _mm_set1_epi8(char(bias)), w = _mm_set1_epi8(char(width));
    for (int i = 0; i < 64; i += 16) {
      const __m128i d = _mm_sub_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(v + i)), b);
      const __m128i in = _mm_cmpeq_epi8(_mm_max_epu8(d, w), w);  // d <= w, unsigned
      m |= std::uint64_t(unsigned(_mm_movemask_epi8(in))) << i;
    }
    return m;
  } else {
    // Unsigned 16-bit d <= w as signed (d ^ 0x8000) <= (w ^ 0x8000).
    const __m128i b = _mm_set1_epi16(short(bias)), flip = _mm_set1_epi16(short(0x8000));
    const __m128i w = _mm_xor_si128(_mm_set1_epi16(short(width)), flip);
    for (int i = 0; i < 64; i += 16) {
      const __m128i d0 = _mm_xor_si128(_mm_sub_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(v + i)), b), flip);
      const __m128i d1 = _mm_xor_si128(_mm_sub_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(v + i + 8)), b), flip);
      const __m128i out = _mm_packs_epi16(_mm_cmpgt_epi16(d0, w), _mm_cmpgt_epi16(d1, w));  // d > w
      m |= std::uint64_t(~unsigned(_mm_movemask_epi8(out)) & 0xffffu) << i;
    }
    return m;
  }
#else
  using U = std::make_unsigned_t<T>;
  for (int i = 0; i < 64; ++i) m |= std::uint64_t(U(U(v[i]) - U(bias)) <= U(width)) << i;
  return m;
#endif
}

template <typename T>
std::uint64_t classify_partial_codes(const T* v, Index count, T bias, T width) {
  using U = std::make_unsigned_t<T>;
  if (count == 64) return classify_codes(v, bias, width);
  std::uint64_t m = 0;
  for (Index i = 0; i < count; ++i) m |= std::uint64_t(U(U(v[i]) - U(bias)) <= U(width)) << i;
  return m;
}


// The value table of T's codes when a sample's value is float(s).
template <typename T>
std::vector<float> identity_table() {
  std::vector<float> table(std::size_t(1) << (8 * sizeof(T)));
  for (std::size_t c = 0; c < table.size(); ++c) table[c] = float(int(c) + int(std::numeric_limits<T>::lowest()));
  return table;
}

}  // namespace

InsideMask::InsideMask(const DenseVolume& volume, double iso, const BlockRange* blocks)
    : nx_(volume.dims()[0]), ny_(volume.dims()[1]), nz_(volume.dims()[2]), words_(nx_ / 64 + 1) {
  if (volume.geometry().empty()) {
    nx_ = ny_ = nz_ = 0;
    return;
  }
  // Every word is written below, so the buffer is not zeroed first; one zero
  // word past the last row: readers look at word w + 1 (see the header).
  bits_.resize(std::size_t(words_ * ny_ * nz_) + 1);
  bits_.back() = 0;
  const float threshold = float_threshold(iso);
  const GridGeometry& g = volume.geometry();
  if (blocks && blocks->geometry().dims != g.dims)
    throw std::invalid_argument("InsideMask: the block ranges are of another volume");
  tbb::parallel_for(tbb::blocked_range<Index>(0, ny_ * nz_, 64), [&](const tbb::blocked_range<Index>& r) {
    RowPattern pattern;
    for (Index row = r.begin(); row < r.end(); ++row) {
      const Index j = row % ny_, k = row / ny_;
      if (blocks) {
        const Index B = blocks->block_cells();
        const Index bj = std::min(j / B, blocks->blocks()[1] - 1), bk = std::min(k / B, blocks->blocks()[2] - 1);
        if (bj != pattern.bj || bk != pattern.bk) pattern.build(*blocks, nx_, words_, threshold, bj, bk);
      }
      classify_row(volume.data() + g.linear(0, j, k), nx_, words_, threshold, blocks ? &pattern : nullptr,
                   bits_.data() + std::size_t(row * words_));
    }
  });
}

InsideMask::InsideMask(const SampleVolume& volume, double iso, const BlockRange* blocks)
    : nx_(volume.dims()[0]), ny_(volume.dims()[1]), nz_(volume.dims()[2]), words_(nx_ / 64 + 1) {
  if (volume.is_float()) {
    *this = InsideMask(volume.floats(), iso, blocks);
    return;
  }
  if (volume.geometry().empty()) {
    nx_ = ny_ = nz_ = 0;
    return;
  }
  switch (volume.type()) {
    case StoredType::uint8: classify_stored<std::uint8_t>(volume, iso);
      break;
    case StoredType::int8: classify_stored<std::int8_t>(volume, iso);
      break;
    case StoredType::uint16: classify_stored<std::uint16_t>(volume, iso);
      break;
    case StoredType::int16: classify_stored<std::int16_t>(volume, iso);
      break;
    case StoredType::float32: break;
  }
}

InsideMask::InsideMask(const ArrayView& view, double iso)
    : nx_(view.dims()[0]), ny_(view.dims()[1]), nz_(view.dims()[2]), words_(nx_ / 64 + 1) {
  if (view.geometry.empty()) {
    nx_ = ny_ = nz_ = 0;
    return;
  }
  bits_.resize(std::size_t(words_ * ny_ * nz_) + 1);
  bits_.back() = 0;
  visit(view, [&](auto reader) { classify_view(reader, iso); });
}

template <typename Reader>
void InsideMask::classify_view(const Reader& reader, double iso) {
  using T = std::remove_cvref_t<decltype(*reader.samples)>;
  const float threshold = float_threshold(iso);
  const Index sx = reader.strides[0], sy = reader.strides[1], sz = reader.strides[2];
  // Rows with x contiguous take the word-at-a-time classifiers of float
  // volumes and of stored integers; others are read one sample at a time.
  constexpr bool small_integer = std::is_integral_v<T> && sizeof(T) <= 2;
  CodeInterval codes;
  if constexpr (small_integer) codes = inside_codes(identity_table<T>(), threshold);
  tbb::parallel_for(tbb::blocked_range<Index>(0, ny_ * nz_, 64), [&](const tbb::blocked_range<Index>& r) {
    for (Index row = r.begin(); row < r.end(); ++row) {
      const Index j = row % ny_, k = row / ny_;
      const T* v = reader.samples + j * sy + k * sz;
      std::uint64_t* out = bits_.data() + std::size_t(row * words_);
      if constexpr (std::is_same_v<T, float>) {
        if (sx == 1) {
          classify_row(v, nx_, words_, threshold, nullptr, out);
          continue;
        }
      } else if constexpr (small_integer) {
        if (sx == 1) {
          const T bias = T(int(codes.lo) + int(std::numeric_limits<T>::lowest())), width = T(codes.width);
          for (Index w = 0; w < words_; ++w) {
            const Index count = std::clamp<Index>(nx_ - 64 * w, 0, 64);
            out[w] = count == 0 || codes.none ? 0 : classify_partial_codes(v + 64 * w, count, bias, width);
          }
          continue;
        }
      }
      for (Index w = 0; w < words_; ++w) {
        std::uint64_t m = 0;
        const Index end = std::min(nx_, 64 * (w + 1));
        for (Index i = 64 * w; i < end; ++i) m |= std::uint64_t(float(v[i * sx]) >= threshold) << (i & 63);
        out[w] = m;
      }
    }
  });
}

template <typename T>
void InsideMask::classify_stored(const SampleVolume& volume, double iso) {
  bits_.resize(std::size_t(words_ * ny_ * nz_) + 1);
  bits_.back() = 0;
  const float threshold = float_threshold(iso);
  const CodeInterval codes = inside_codes(volume.value_table(), threshold);
  const T bias = T(int(codes.lo) + int(std::numeric_limits<T>::lowest()));
  const T width = T(codes.width);
  const T* samples = static_cast<const T*>(volume.stored_data());
  const GridGeometry& g = volume.geometry();
  tbb::parallel_for(tbb::blocked_range<Index>(0, ny_ * nz_, 64), [&](const tbb::blocked_range<Index>& r) {
    for (Index row = r.begin(); row < r.end(); ++row) {
      const Index j = row % ny_, k = row / ny_;
      const T* v = samples + g.linear(0, j, k);
      std::uint64_t* out = bits_.data() + std::size_t(row * words_);
      for (Index w = 0; w < words_; ++w) {
        const Index count = std::clamp<Index>(nx_ - 64 * w, 0, 64);
        out[w] = count == 0 || codes.none ? 0 : classify_partial_codes(v + 64 * w, count, bias, width);
      }
    }
  });
}

}  // namespace isomesh
