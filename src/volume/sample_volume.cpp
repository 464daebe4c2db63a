#include "isomesh/volume/sample_volume.h"

#include "isomesh/volume/float_sample.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace isomesh {
namespace {

template <typename T>
constexpr int lowest() {
  return int(std::numeric_limits<T>::lowest());
}

// The value a reader's float conversion gives a stored integer.
float stored_value(int s, double slope, double intercept) {
  return slope == 1.0 && intercept == 0.0 ? float(s) : to_float_sample(slope * double(s) + intercept);
}

std::size_t codes(StoredType type) {
  switch (type) {
    case StoredType::uint8:
    case StoredType::int8: return 256;
    case StoredType::uint16:
    case StoredType::int16: return 65536;
    case StoredType::float32: break;
  }
  return 0;
}

int lowest_code(StoredType type) {
  switch (type) {
    case StoredType::uint8: return lowest<std::uint8_t>();
    case StoredType::int8: return lowest<std::int8_t>();
    case StoredType::uint16: return lowest<std::uint16_t>();
    case StoredType::int16: return lowest<std::int16_t>();
    case StoredType::float32: break;
  }
  return 0;
}

// Four interleaved counters per code, so that runs of one value (most of a
// scan is air) do not wait on one counter's increments.
template <typename T>
std::vector<std::uint64_t> count_codes(const T* samples, std::size_t n) {
  static constexpr std::size_t kCodes = std::size_t(1) << (8 * sizeof(T));
  tbb::combinable<std::vector<std::uint64_t>> local([] { return std::vector<std::uint64_t>(4 * kCodes, 0); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::size_t(1) << 18), [&](const tbb::blocked_range<std::size_t>& r) {
    std::uint64_t* c = local.local().data();
    auto code = [&](std::size_t i) { return std::size_t(int(samples[i]) - lowest<T>()); };
    std::size_t i = r.begin();
    for (; i + 4 <= r.end(); i += 4) {
      ++c[code(i)];
      ++c[kCodes + code(i + 1)];
      ++c[2 * kCodes + code(i + 2)];
      ++c[3 * kCodes + code(i + 3)];
    }
    for (; i < r.end(); ++i) ++c[code(i)];
  });
  std::vector<std::uint64_t> total(kCodes, 0);
  local.combine_each([&](const std::vector<std::uint64_t>& c) {
    for (std::size_t s = 0; s < 4 * kCodes; ++s) total[s % kCodes] += c[s];
  });
  return total;
}

// The lowest and highest stored code (s - lowest), in parallel; the loop
// vectorises (min/max of 8- and 16-bit integers).
template <typename T>
std::pair<int, int> code_span(const T* samples, std::size_t n) {
  using Span = std::pair<T, T>;
  const Span init{std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest()};
  const Span s = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, std::size_t(1) << 18), init,
      [&](const tbb::blocked_range<std::size_t>& r, Span span) {
        T lo = span.first, hi = span.second;
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          lo = std::min(lo, samples[i]);
          hi = std::max(hi, samples[i]);
        }
        return Span{lo, hi};
      },
      [](const Span& a, const Span& b) { return Span{std::min(a.first, b.first), std::max(a.second, b.second)}; });
  return {int(s.first) - lowest<T>(), int(s.second) - lowest<T>()};
}

}  // namespace

const char* to_string(StoredType type) {
  switch (type) {
    case StoredType::float32: return "float32";
    case StoredType::uint8: return "uint8";
    case StoredType::int8: return "int8";
    case StoredType::uint16: return "uint16";
    case StoredType::int16: return "int16";
  }
  return "?";
}

std::size_t stored_bytes(StoredType type) {
  switch (type) {
    case StoredType::uint8:
    case StoredType::int8: return 1;
    case StoredType::uint16:
    case StoredType::int16: return 2;
    case StoredType::float32: break;
  }
  return 4;
}

SampleVolume::SampleVolume(DenseVolume floats) : floats_(std::move(floats)) {}

void SampleVolume::place(const GridGeometry& geometry) {
  if (is_float()) floats_.place(geometry);
  else if (geometry.dims != geometry_.dims) throw std::invalid_argument("SampleVolume::place: other dims");
  else geometry_ = geometry;
}

SampleVolume::SampleVolume(const GridGeometry& geometry, StoredType type, double slope, double intercept)
    : type_(type), geometry_(geometry) {
  if (type == StoredType::float32) throw std::invalid_argument("SampleVolume: float samples are held as a DenseVolume");
  stored_.resize(size() * stored_bytes(type));
  table_.resize(codes(type));
  for (std::size_t s = 0; s < table_.size(); ++s) table_[s] = stored_value(int(s) + lowest_code(type), slope, intercept);
}

float SampleVolume::value(Index i, Index j, Index k) const {
  const Index n = geometry().linear(i, j, k);
  return visit([n](const auto& reader) { return reader.value(n); });
}

const std::vector<std::uint64_t>& SampleVolume::stored_counts() const {
  if (is_float()) throw std::logic_error("SampleVolume::stored_counts: float samples have no stored codes");
  if (counts_.empty()) {
    visit([&](const auto& reader) {
      if constexpr (!std::is_same_v<std::remove_cvref_t<decltype(*reader.samples)>, float>) counts_ = count_codes(reader.samples, size());
    });
  }
  return counts_;
}

ValueRange SampleVolume::range() const {
  if (is_float()) return floats_.range();
  ValueRange r;
  if (size() == 0) return r;
  // The table is monotone, so the values span table[lowest code] to
  // table[highest code]; only infinities (a huge slope) need the counts.
  std::pair<int, int> span;
  visit([&](const auto& reader) {
    if constexpr (!std::is_same_v<std::remove_cvref_t<decltype(*reader.samples)>, float>) span = code_span(reader.samples, size());
  });
  const float a = table_[std::size_t(span.first)], b = table_[std::size_t(span.second)];
  if (std::isfinite(a) && std::isfinite(b)) {
    r.min = std::min(a, b);
    r.max = std::max(a, b);
    r.has_finite = true;
    return r;
  }
  const std::vector<std::uint64_t>& c = stored_counts();
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (std::size_t s = 0; s < c.size(); ++s) {
    if (c[s] == 0) continue;
    const float v = table_[s];
    if (std::isnan(v)) {
      r.nan_count += Index(c[s]);
    } else if (std::isinf(v)) {
      r.inf_count += Index(c[s]);
    } else {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  r.has_finite = lo <= hi;
  if (r.has_finite) {
    r.min = lo;
    r.max = hi;
  }
  return r;
}

DenseVolume SampleVolume::to_dense() && {
  if (is_float()) return std::move(floats_);
  DenseVolume out(geometry_, DenseVolume::Uninitialized{});
  float* dst = out.data();
  visit([&](const auto& reader) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, size(), std::size_t(1) << 18), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t n = r.begin(); n < r.end(); ++n) dst[n] = reader.value(Index(n));
    });
  });
  *this = SampleVolume();
  return out;
}

}  // namespace isomesh
