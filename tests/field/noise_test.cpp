#include "isomesh/field/noise_field.h"
#include "isomesh/field/perlin_noise.h"

#include "field_test_support.h"

#include <cmath>
#include <limits>

using namespace isomesh;
using isomesh::test::PointSampler;

TEST(Splitmix64, MatchesTheReferenceSequence) {
  // First outputs of Vigna's splitmix64 from state 0.
  std::uint64_t state = 0;
  EXPECT_EQ(detail::splitmix64(state), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(detail::splitmix64(state), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(detail::splitmix64(state), 0x06C45D188009454Full);
}

TEST(PerlinNoise, IsExactlyZeroAtLatticePoints) {
  for (std::uint64_t seed : {0ull, 1ull, 99ull}) {
    const PerlinNoise n(seed);
    for (int x = -5; x <= 5; ++x)
      for (int y = -5; y <= 5; ++y)
        for (int z = -300; z <= 300; z += 37) {
          const Vec3 p(x, y, z);
          EXPECT_EQ(n.value(p), 0.0) << p.x << " " << p.y << " " << p.z;
          Vec3 g;
          EXPECT_EQ(n.value(p, g), 0.0);
        }
  }
}

TEST(PerlinNoise, StaysWithinMinusOneToOne) {
  const PerlinNoise n(7);
  PointSampler rng(8);
  double lo = 0.0, hi = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double v = n.value(rng.in(Box3::cube(100.0)));
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_GE(lo, -1.0);
  EXPECT_LE(hi, 1.0);
  // And it uses the range: not accidentally scaled down.
  EXPECT_LT(lo, -0.7);
  EXPECT_GT(hi, 0.7);
}

TEST(PerlinNoise, HugeAndNonFiniteCoordinatesGiveBoundedValues) {
  // Beyond 2^52 every coordinate is whole: the fraction is 0 and the lattice
  // wraps modulo 256 exactly (a fuzzed scene with bounds of 1e27 overflowed
  // the integer conversion before).
  const isomesh::PerlinNoise n(3);
  const double big = 4503599627370496.0;  // 2^52
  for (const double x : {1.5e27, -1.5e27, big, -big, 1e300})
    for (const Vec3 p : {Vec3(x, 0.3, 0.7), Vec3(0.2, x, 0.9), Vec3(0.6, 0.4, x)}) {
      Vec3 g;
      const double v = n.value(p, g);
      EXPECT_TRUE(std::isfinite(v)) << x;
      EXPECT_LE(std::abs(v), 1.0);
      EXPECT_EQ(v, n.value(p));
      EXPECT_TRUE(std::isfinite(g.x) && std::isfinite(g.y) && std::isfinite(g.z));
    }
  // Period 256 of the lattice, on both sides of 2^52.
  EXPECT_EQ(n.value(Vec3(big + 256.0 * 7, 0.3, 0.7)), n.value(Vec3(big, 0.3, 0.7)));
  EXPECT_EQ(n.value(Vec3(big - 256.0, 0.3, 0.7)), n.value(Vec3(0.0, 0.3, 0.7)));
  EXPECT_TRUE(std::isfinite(n.value(Vec3(std::numeric_limits<double>::infinity(), 0.5, 0.5))));
  EXPECT_TRUE(std::isfinite(n.value(Vec3(std::numeric_limits<double>::quiet_NaN(), 0.5, 0.5))));
}

TEST(PerlinNoise, IsDeterministicAndSeedDependent) {
  const PerlinNoise a(1), a2(1), b(2);
  PointSampler rng(9);
  int differing = 0;
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p = rng.in(Box3::cube(10.0));
    EXPECT_EQ(a.value(p), a2.value(p));
    if (std::abs(a.value(p) - b.value(p)) > 1e-3) ++differing;
  }
  EXPECT_GT(differing, 900);
  // Regression value: the noise of seed 1 must not change between builds
  // (scenes and benchmark figures depend on it).
  EXPECT_NEAR(a.value(Vec3(0.3, 1.7, -2.2)), -0.0015759830115200371, 1e-15);
  EXPECT_NEAR(PerlinNoise(0).value(Vec3(10.5, -3.25, 7.75)), -0.13394826905969393, 1e-15);
}

TEST(PerlinNoise, ValueWithGradientMatchesValue) {
  const PerlinNoise n(3);
  PointSampler rng(10);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 p = rng.in(Box3::cube(20.0));
    Vec3 g;
    EXPECT_EQ(n.value(p, g), n.value(p));
  }
}

TEST(Fbm, IsTheOctaveSum) {
  const PerlinNoise n(4);
  PointSampler rng(11);
  for (int i = 0; i < 200; ++i) {
    const Vec3 p = rng.in(Box3::cube(3.0));
    const double expected = n.value(p) + n.value(2.0 * p) / 2.0 + n.value(4.0 * p) / 4.0;
    EXPECT_NEAR(fbm(n, p, 3), expected, 1e-15);
    const double turb = std::abs(n.value(p)) + std::abs(n.value(2.0 * p)) / 2.0 + std::abs(n.value(4.0 * p)) / 4.0;
    EXPECT_NEAR(turbulence(n, p, 3), turb, 1e-15);
  }
  EXPECT_DOUBLE_EQ(octave_sum_bound(1), 1.0);
  EXPECT_DOUBLE_EQ(octave_sum_bound(3), 1.75);
}

TEST(Turbulence, IsNonNegativeAndFbmIsBounded) {
  const NoiseField turb(NoiseKind::turbulence, 5, 2.0, 6);
  const NoiseField fb(NoiseKind::fbm, 5, 2.0, 6);
  PointSampler rng(12);
  for (int i = 0; i < 100000; ++i) {
    const Vec3 p = rng.in(Box3::cube(5.0));
    const double t = turb.value(p);
    ASSERT_GE(t, 0.0);
    ASSERT_LE(t, turb.max_value());
    const double f = fb.value(p);
    ASSERT_LE(std::abs(f), fb.max_value());
  }
  EXPECT_EQ(turb.min_value(), 0.0);
  EXPECT_DOUBLE_EQ(fb.max_value(), 2.0 * (1.0 - 1.0 / 64.0));
}

TEST(NoiseField, AppliesTheFrequency) {
  const NoiseField f(NoiseKind::perlin, 6, 4.0);
  const PerlinNoise n(6);
  EXPECT_EQ(f.value(Vec3(0.0625, 0.375, -0.3125)), n.value(Vec3(0.25, 1.5, -1.25)));
  EXPECT_FALSE(is_finite_box(f.bounds()));
}
