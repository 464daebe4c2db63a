// Dense volume geometry and the voxelizer.
#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/field/shapes.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/voxelizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <cmath>
#include <limits>

namespace {

using namespace isomesh;

TEST(GridGeometry, IndexesHugeGridsWithoutOverflow) {
  GridGeometry g;
  g.dims = {2048, 2048, 2048};
  EXPECT_EQ(g.sample_count(), Index(1) << 33);
  EXPECT_EQ(g.linear(2047, 2047, 2047), (Index(1) << 33) - 1);
  EXPECT_EQ(g.linear(5, 7, 2000), 5 + 2048 * (7 + 2048 * Index(2000)));
}

TEST(GridGeometry, WorldAndGridCoordinatesAreInverse) {
  GridGeometry g;
  g.dims = {10, 20, 30};
  g.spacing = Vec3(0.3, 1.0, 2.5);
  g.origin = Vec3(1e6, -3.0, 7.0);
  const Vec3 p = g.world(3.25, 4.5, 17.0);
  EXPECT_DOUBLE_EQ(p.x, 1e6 + 0.975);
  const Vec3 c = g.grid_coords(p);
  EXPECT_NEAR(c.x, 3.25, 1e-9);
  EXPECT_NEAR(c.y, 4.5, 1e-12);
  EXPECT_NEAR(c.z, 17.0, 1e-12);
  EXPECT_EQ(g.bounds().hi, g.world(9, 19, 29));
}

TEST(Voxelizer, CoversTheBoundsPlusOneVoxel) {
  const Box3 box{Vec3(-1.0, -0.5, 0.0), Vec3(1.0, 0.5, 0.25)};
  VoxelizeOptions o;
  o.resolution = 40;
  const GridGeometry g = voxel_grid(box, o);
  EXPECT_DOUBLE_EQ(g.spacing.x, 0.05);
  EXPECT_EQ(g.dims[0], 43);  // 40 cells across the longest side + margin
  EXPECT_EQ(g.dims[1], 23);
  EXPECT_EQ(g.dims[2], 8);
  const Box3 b = g.bounds();
  for (int a = 0; a < 3; ++a) {
    EXPECT_LE(b.lo[a], box.lo[a] - 0.05 + 1e-12);
    EXPECT_GE(b.hi[a], box.hi[a] + 0.05 - 1e-12);
    // ... and no more than one extra cell beyond what covers the box.
    EXPECT_LT(b.size()[a], box.size()[a] + 3.0 * 0.05 + 1e-12);
  }
  o.voxel_size = 0.1;
  EXPECT_EQ(voxel_grid(box, o).dims[0], 23);
  o.voxel_size = 0.0;
  o.resolution = 0;
  EXPECT_THROW(voxel_grid(box, o), InputError);
  EXPECT_THROW(voxel_grid(Box3{}, VoxelizeOptions{}), InputError);
}

TEST(Voxelizer, SamplesTheFieldAtEveryNodeWhateverTheThreads) {
  const SphereField f(Vec3(0.1, 0.0, -0.2), 0.5);
  VoxelizeOptions o;
  o.resolution = 37;
  DenseVolume one, two;
  {
    ThreadLimit l(1);
    one = voxelize(f, f.bounds(), o);
  }
  {
    ThreadLimit l(2);
    two = voxelize(f, f.bounds(), o);
  }
  const GridGeometry& g = one.geometry();
  for (Index k = 0; k < g.nz(); k += 3)
    for (Index j = 0; j < g.ny(); j += 2)
      for (Index i = 0; i < g.nx(); ++i)
        ASSERT_EQ(one.at(i, j, k), float(f.value(g.world(double(i), double(j), double(k)))));
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t n = 0; n < one.size(); ++n) ASSERT_EQ(one.data()[n], two.data()[n]);
  // The margin is outside the sphere on every side: the surface closes.
  EXPECT_LT(one.at(0, g.ny() / 2, g.nz() / 2), 0.0f);
  EXPECT_LT(one.at(g.nx() - 1, g.ny() / 2, g.nz() / 2), 0.0f);
}

TEST(DenseVolume, RangeSkipsNanAndInfinity) {
  GridGeometry g;
  g.dims = {4, 1, 1};
  DenseVolume v(g);
  v.data()[0] = 2.0f;
  v.data()[1] = std::numeric_limits<float>::quiet_NaN();
  v.data()[2] = -std::numeric_limits<float>::infinity();
  v.data()[3] = -1.0f;
  const ValueRange r = v.range();
  EXPECT_EQ(r.min, -1.0f);
  EXPECT_EQ(r.max, 2.0f);
  EXPECT_EQ(r.nan_count, 1);
  EXPECT_EQ(r.inf_count, 1);
  EXPECT_TRUE(r.has_finite);
}

// The parallel, vectorised range over many pieces agrees with a plain loop:
// NaN and +-Inf anywhere (a piece's first and last sample too), negative zero,
// the float extremes; a volume of only non-finite samples has no range.
TEST(DenseVolume, RangeOverManyPiecesMatchesAPlainLoop) {
  GridGeometry g;
  g.dims = {1000, 70, 9};
  DenseVolume v(g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> value(-1e6f, 1e6f);
  for (std::size_t n = 0; n < v.size(); ++n) v.data()[n] = value(rng);
  const float specials[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(), -0.0f, std::numeric_limits<float>::max(),
                            -std::numeric_limits<float>::max(), std::numeric_limits<float>::denorm_min()};
  for (std::size_t n : {std::size_t(0), std::size_t(65535), std::size_t(65536), v.size() - 1, std::size_t(123457), std::size_t(400000)})
    v.data()[n] = specials[n % 7];
  ValueRange expected;
  float lo = INFINITY, hi = -INFINITY;
  for (std::size_t n = 0; n < v.size(); ++n) {
    const float x = v.data()[n];
    if (std::isnan(x)) ++expected.nan_count;
    else if (std::isinf(x)) ++expected.inf_count;
    else lo = std::min(lo, x), hi = std::max(hi, x);
  }
  const ValueRange r = v.range();
  EXPECT_EQ(r.min, lo);
  EXPECT_EQ(r.max, hi);
  EXPECT_EQ(r.nan_count, expected.nan_count);
  EXPECT_EQ(r.inf_count, expected.inf_count);
  EXPECT_TRUE(r.has_finite);

  for (std::size_t n = 0; n < v.size(); ++n) v.data()[n] = specials[n % 3];
  const ValueRange none = v.range();
  EXPECT_FALSE(none.has_finite);
  EXPECT_EQ(none.nan_count + none.inf_count, Index(v.size()));
}

}  // namespace
