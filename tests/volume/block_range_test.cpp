#include "isomesh/volume/block_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace isomesh;

namespace {

// v(i, j, k) = i + 10 j + 100 k on 7 x 5 x 3 samples: with blocks of 4 cells
// there are 2 x 1 x 1 blocks, the second shorter (cells 4..5, samples 4..6).
TEST(BlockRange, EachBlockHoldsTheRangeOfItsSamplesFacesIncluded) {
  GridGeometry g;
  g.dims = {7, 5, 3};
  DenseVolume v(g);
  for (Index k = 0; k < 3; ++k)
    for (Index j = 0; j < 5; ++j)
      for (Index i = 0; i < 7; ++i) v.at(i, j, k) = float(i + 10 * j + 100 * k);
  const BlockRange r(v, 4);
  ASSERT_EQ(r.blocks(), (Index3{2, 1, 1}));
  EXPECT_EQ(r.min(0), 0.0f);
  EXPECT_EQ(r.max(0), 4.0f + 40.0f + 200.0f);  // sample 4 on the shared face belongs to both blocks
  EXPECT_EQ(r.min(1), 4.0f);
  EXPECT_EQ(r.max(1), 6.0f + 40.0f + 200.0f);
  EXPECT_FALSE(r.has_nan(0));

  const BlockRange unit(v, 1);  // one block per cell
  ASSERT_EQ(unit.blocks(), (Index3{6, 4, 2}));
  EXPECT_EQ(unit.min(unit.linear(5, 3, 1)), 5.0f + 30.0f + 100.0f);
  EXPECT_EQ(unit.max(unit.linear(5, 3, 1)), 6.0f + 40.0f + 200.0f);
}

TEST(BlockRange, NanIsFlaggedAndLeftOutOfTheRange) {
  GridGeometry g;
  g.dims = {5, 5, 5};
  DenseVolume v(g, 1.0f);
  v.at(1, 1, 1) = std::numeric_limits<float>::quiet_NaN();
  v.at(2, 2, 2) = 7.0f;
  const BlockRange r(v, 2);
  ASSERT_EQ(r.blocks(), (Index3{2, 2, 2}));
  EXPECT_TRUE(r.has_nan(r.linear(0, 0, 0)));
  EXPECT_FALSE(r.has_nan(r.linear(1, 0, 0)));
  EXPECT_EQ(r.max(r.linear(0, 0, 0)), 7.0f);  // (2, 2, 2) is a corner of all eight blocks
  EXPECT_EQ(r.max(r.linear(1, 1, 1)), 7.0f);
  EXPECT_EQ(r.min(r.linear(0, 0, 0)), 1.0f);

  DenseVolume all_nan(g, std::numeric_limits<float>::quiet_NaN());
  const BlockRange n(all_nan, 8);
  ASSERT_EQ(n.block_count(), 1);
  EXPECT_GT(n.min(0), n.max(0));
  EXPECT_TRUE(n.has_nan(0));
  EXPECT_THROW(BlockRange(v, 0), std::invalid_argument);
}

}  // namespace
