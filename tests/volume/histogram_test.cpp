// Histogram, percentiles and Otsu's threshold against direct computations
// on the samples.
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/threshold_suggestions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace {

using namespace isomesh;

DenseVolume volume_of(const std::vector<float>& values) {
  GridGeometry g;
  g.dims = {Index(values.size()), 1, 1};
  DenseVolume v(g);
  std::copy(values.begin(), values.end(), v.data());
  return v;
}

TEST(Histogram, CountsFiniteSamplesOnly) {
  std::vector<float> values;
  for (int i = 0; i < 1000; ++i) values.push_back(float(i));
  values.push_back(std::numeric_limits<float>::quiet_NaN());
  values.push_back(std::numeric_limits<float>::infinity());
  const ValueHistogram h = value_histogram(volume_of(values), 10);
  EXPECT_EQ(h.total, 1000u);
  EXPECT_EQ(h.min, 0.0);
  EXPECT_EQ(h.max, 999.0);
  // Bin b holds [b * 99.9, (b + 1) * 99.9): 100 values each.
  for (std::uint64_t c : h.counts) EXPECT_EQ(c, 100u);
  EXPECT_NEAR(h.percentile(0.5), 499.5, h.bin_width());
  EXPECT_NEAR(h.percentile(0.01), 9.5, h.bin_width());
  EXPECT_EQ(h.percentile(1.0), 999.0);
}

TEST(Histogram, ConstantVolumeAndNoFiniteSample) {
  const ValueHistogram c = value_histogram(volume_of({3.f, 3.f, 3.f}), 8);
  EXPECT_EQ(c.counts[0], 3u);
  EXPECT_EQ(otsu_threshold(c), 3.0);
  const ValueHistogram n = value_histogram(volume_of({std::numeric_limits<float>::quiet_NaN()}), 8);
  EXPECT_EQ(n.total, 0u);
  EXPECT_THROW(value_histogram(volume_of({1.f}), 0), std::invalid_argument);
}

// Otsu on two noisy classes: the threshold maximises the between-class
// variance computed directly from the samples, to within a bin.
TEST(Histogram, OtsuMatchesBruteForceOnTheSamples) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    std::normal_distribution<float> dark(20.f + 5.f * float(trial), 6.f), bright(140.f, 15.f + 3.f * float(trial));
    std::vector<float> values;
    for (int i = 0; i < 3000; ++i) values.push_back(dark(rng));
    for (int i = 0; i < 1000 + 500 * trial; ++i) values.push_back(bright(rng));
    const ValueHistogram h = value_histogram(volume_of(values), 256);
    const double t = otsu_threshold(h);
    auto between = [&](double thr) {
      double n0 = 0, n1 = 0, s0 = 0, s1 = 0;
      for (float v : values) (v < thr ? (n0 += 1, s0 += v) : (n1 += 1, s1 += v));
      if (n0 == 0 || n1 == 0) return 0.0;
      const double d = s0 / n0 - s1 / n1;
      return n0 * n1 * d * d;
    };
    double best = -1, best_t = 0;
    for (double thr = h.min; thr <= h.max; thr += h.bin_width() / 4) {
      const double b = between(thr);
      if (b > best) best = b, best_t = thr;
    }
    EXPECT_GT(t, 40.0);
    EXPECT_LT(t, 120.0);
    EXPECT_GE(between(t), best * 0.999) << "trial " << trial << ": otsu " << t << ", brute force " << best_t;
  }
}

// CT-like values get the air | soft tissue | bone boundaries; others only Otsu's.
TEST(ThresholdSuggestions, HounsfieldBoundariesOnlyForCtValues) {
  std::vector<float> ct;
  for (int i = 0; i < 500; ++i) ct.push_back(-1000.f + float(i % 7));  // air
  for (int i = 0; i < 500; ++i) ct.push_back(40.f + float(i % 11));    // soft tissue
  for (int i = 0; i < 200; ++i) ct.push_back(900.f + float(i % 13));   // bone
  const ValueHistogram h = value_histogram(volume_of(ct), 256);
  const auto s = suggest_thresholds(h, false);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].name, "otsu");
  EXPECT_EQ(s[1].name, "skin");
  EXPECT_EQ(s[1].value, -500.0);
  EXPECT_EQ(s[2].name, "bone");
  EXPECT_EQ(s[2].value, 300.0);

  std::vector<float> mri;
  for (int i = 0; i < 1000; ++i) mri.push_back(float(i % 256));
  const ValueHistogram m = value_histogram(volume_of(mri), 256);
  ASSERT_EQ(suggest_thresholds(m, false).size(), 1u);
  // Said to be HU by the scanner, but the range holds neither boundary.
  EXPECT_EQ(suggest_thresholds(m, true).size(), 1u);
}

// Stored integers give their float copy's histogram, bin for bin: every kept
// type, with and without scaling (a negative slope and infinities too), runs
// of one value and scattered ones, several bin counts.
TEST(Histogram, StoredSamplesGiveTheirFloatCopysHistogram) {
  GridGeometry g;
  g.dims = {301, 17, 5};
  std::mt19937 rng(11);
  int compared = 0;
  for (StoredType type : {StoredType::uint8, StoredType::int8, StoredType::uint16, StoredType::int16})
    for (const auto& [slope, intercept] : std::vector<std::pair<double, double>>{{1.0, 0.0}, {0.5, -1024.0}, {-3.0, 7.0}, {1e37, 0.0}}) {
      SampleVolume v(g, type, slope, intercept);
      auto* bytes = static_cast<unsigned char*>(v.stored_data());
      std::uniform_int_distribution<int> byte(0, 255);
      for (std::size_t n = 0; n < v.bytes(); ++n) bytes[n] = (n / 97) % 3 == 0 ? 0 : (unsigned char)byte(rng);  // runs of zeros
      const DenseVolume floats = SampleVolume(v).to_dense();
      for (int bins : {1, 7, 256, 1024}) {
        const ValueHistogram a = value_histogram(v, bins), b = value_histogram(floats, bins);
        EXPECT_EQ(a.min, b.min);
        EXPECT_EQ(a.max, b.max);
        EXPECT_EQ(a.total, b.total);
        EXPECT_EQ(a.counts, b.counts) << to_string(type) << " slope " << slope << " bins " << bins;
        ++compared;
      }
      // The counts add up to every sample.
      std::uint64_t all = 0;
      for (std::uint64_t c : v.stored_counts()) all += c;
      EXPECT_EQ(all, v.size());
    }
  EXPECT_EQ(compared, 64);
}

}  // namespace

namespace {

// Stored integer samples: percentiles are stored values (nearest rank), also
// with a negative slope, which reverses the order of the codes.
TEST(StoredPercentiles, NearestRankOfTheStoredValues) {
  isomesh::GridGeometry g;
  g.dims = {10, 1, 1};
  for (double slope : {1.0, -2.0}) {
    isomesh::SampleVolume v(g, isomesh::StoredType::uint8, slope, 0.0);
    auto* s = static_cast<std::uint8_t*>(v.stored_data());
    // Codes 0 (x4), 3 (x3), 7 (x2), 200 (x1).
    const std::uint8_t codes[10] = {0, 3, 0, 7, 3, 0, 200, 3, 7, 0};
    std::copy(codes, codes + 10, s);
    const std::vector<double> p = isomesh::stored_percentiles(v, {0.0, 0.1, 0.4, 0.41, 0.7, 0.71, 0.9, 0.91, 1.0});
    if (slope > 0)
      EXPECT_EQ(p, (std::vector<double>{0, 0, 0, 3, 3, 7, 7, 200, 200}));
    else  // values 0, -6, -14, -400: sorted -400 (x1), -14 (x2), -6 (x3), 0 (x4); cumulative 1, 3, 6, 10
      EXPECT_EQ(p, (std::vector<double>{-400, -400, -6, -6, 0, 0, 0, 0, 0}));
  }
  EXPECT_TRUE(isomesh::stored_percentiles(isomesh::SampleVolume(isomesh::DenseVolume(g)), {0.5}).empty());
}

}  // namespace
