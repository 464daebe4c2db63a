#include "isomesh/volume/histogram.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace isomesh {

namespace {

// The histogram's bins over a range, and the bin of a finite value.
ValueHistogram empty_histogram(const ValueRange& r, int bins) {
  if (bins < 1) throw std::invalid_argument("value_histogram: bins must be at least 1");
  ValueHistogram h;
  h.counts.assign(std::size_t(bins), 0);
  if (r.has_finite) {
    h.min = r.min;
    h.max = r.max;
  }
  return h;
}

std::size_t bin_of(const ValueHistogram& h, double v) {
  const double span = h.max - h.min;
  if (!(span > 0.0)) return 0;
  return std::min(h.counts.size() - 1, std::size_t((v - h.min) / span * double(h.counts.size())));
}

}  // namespace

ValueHistogram value_histogram(const DenseVolume& volume, int bins) {
  const ValueRange r = volume.range();
  ValueHistogram h = empty_histogram(r, bins);
  if (!r.has_finite) return h;
  const float* v = volume.data();
  for (std::size_t i = 0; i < volume.size(); ++i) {
    if (!std::isfinite(v[i])) continue;
    ++h.counts[bin_of(h, double(v[i]))];
    ++h.total;
  }
  return h;
}

ValueHistogram value_histogram(const SampleVolume& volume, int bins) {
  if (volume.is_float()) return value_histogram(volume.floats(), bins);
  const ValueRange r = volume.range();
  ValueHistogram h = empty_histogram(r, bins);
  if (!r.has_finite) return h;
  const std::vector<std::uint64_t>& counts = volume.stored_counts();
  const std::vector<float>& table = volume.value_table();
  for (std::size_t s = 0; s < counts.size(); ++s) {
    if (counts[s] == 0 || !std::isfinite(table[s])) continue;
    h.counts[bin_of(h, double(table[s]))] += counts[s];
    h.total += counts[s];
  }
  return h;
}

double ValueHistogram::percentile(double q) const {
  if (total == 0) return min;
  const double target = std::clamp(q, 0.0, 1.0) * double(total);
  double below = 0.0;
  for (std::size_t b = 0; b < counts.size(); ++b) {
    const double c = double(counts[b]);
    if (c > 0.0 && below + c >= target) return min + (double(b) + (target - below) / c) * bin_width();
    below += c;
  }
  return max;
}

std::vector<double> stored_percentiles(const SampleVolume& volume, const std::vector<double>& qs) {
  if (volume.is_float()) return {};
  const std::vector<std::uint64_t>& counts = volume.stored_counts();
  const std::vector<float>& table = volume.value_table();
  std::vector<std::pair<float, std::uint64_t>> values;  // (value, samples) of the finite codes present
  std::uint64_t total = 0;
  for (std::size_t s = 0; s < counts.size(); ++s)
    if (counts[s] > 0 && std::isfinite(table[s])) {
      values.emplace_back(table[s], counts[s]);
      total += counts[s];
    }
  std::sort(values.begin(), values.end());  // a negative slope reverses the codes' order
  std::vector<double> out;
  for (double q : qs) {
    if (values.empty()) {
      out.push_back(0.0);
      continue;
    }
    // The smallest value whose cumulative count reaches ceil(q * total) (at least one sample).
    const auto rank = std::max<std::uint64_t>(1, std::uint64_t(std::ceil(q * double(total))));
    std::uint64_t seen = 0;
    double v = values.back().first;
    for (const auto& [value, n] : values) {
      seen += n;
      if (seen >= rank) {
        v = value;
        break;
      }
    }
    out.push_back(v);
  }
  return out;
}

double otsu_threshold(const ValueHistogram& h) {
  // Class sums over bins 0..t-1 (below) and t..n-1 (above); maximise
  // w0 w1 (mu0 - mu1)^2 over the boundary t.
  double sum_all = 0.0, n = 0.0;
  for (std::size_t b = 0; b < h.counts.size(); ++b) {
    sum_all += double(h.counts[b]) * h.bin_centre(b);
    n += double(h.counts[b]);
  }
  double best = -1.0, best_t = h.min, w0 = 0.0, sum0 = 0.0;
  for (std::size_t t = 1; t < h.counts.size(); ++t) {
    w0 += double(h.counts[t - 1]);
    sum0 += double(h.counts[t - 1]) * h.bin_centre(t - 1);
    const double w1 = n - w0;
    if (w0 == 0.0 || w1 == 0.0) continue;
    const double mu0 = sum0 / w0, mu1 = (sum_all - sum0) / w1;
    const double between = w0 * w1 * (mu0 - mu1) * (mu0 - mu1);
    if (between > best) {
      best = between;
      best_t = h.min + double(t) * h.bin_width();
    }
  }
  return best_t;
}

}  // namespace isomesh
