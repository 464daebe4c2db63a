#pragma once
// The distribution of a volume's values: a histogram of the finite samples,
// percentiles, and Otsu's two-class threshold (for `isomesh info` and for
// picking a threshold when none is given).
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

#include <cstdint>
#include <vector>

namespace isomesh {

struct ValueHistogram {
  double min = 0.0, max = 0.0;        // of the finite samples
  std::vector<std::uint64_t> counts;  // equal-width bins over [min, max]; the last bin includes max
  std::uint64_t total = 0;            // finite samples counted

  double bin_width() const { return counts.empty() ? 0.0 : (max - min) / double(counts.size()); }
  double bin_centre(std::size_t b) const { return min + (double(b) + 0.5) * bin_width(); }
  // The value below which a fraction q of the samples lie, interpolated
  // within a bin (q in [0, 1]). min for an empty histogram.
  double percentile(double q) const;
};

// Histogram of the finite samples in `bins` bins (bins >= 1); NaN and Inf
// are left out. A volume with one distinct value puts every sample in bin 0.
ValueHistogram value_histogram(const DenseVolume& volume, int bins = 256);
// The same histogram as of the samples' float copy; for stored integers from
// the count of each stored value (one pass over the samples, none per bin).
ValueHistogram value_histogram(const SampleVolume& volume, int bins = 256);

// Percentiles of stored integer samples, exactly: for each q in [0, 1] the
// smallest value at or below which a fraction q of the finite samples lie
// (nearest rank), so 8-bit data gives stored values, not fractions of a bin.
// Empty for float samples (use the histogram's percentile).
std::vector<double> stored_percentiles(const SampleVolume& volume, const std::vector<double>& qs);

// Otsu's threshold (Otsu 1979): the bin boundary that maximises the
// between-class variance of the two classes it separates. Returns the
// boundary's value; min for a histogram with fewer than two occupied bins.
double otsu_threshold(const ValueHistogram& histogram);

}  // namespace isomesh
