// The box a camera frames: all of the density with kept = 1, and without the
// faint outliers below it.
#include "isomesh/render/visible_bounds.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace isomesh;

namespace {

// A dense ball of radius 5 samples at (16, 16, 16) in 33^3, and one faint
// sample at the corner (1, 1, 1); spacing 2.
DenseVolume ball_and_speck() {
  GridGeometry g;
  g.dims = {33, 33, 33};
  g.spacing = Vec3(2.0);
  DenseVolume v(g);
  for (Index k = 0; k < 33; ++k)
    for (Index j = 0; j < 33; ++j)
      for (Index i = 0; i < 33; ++i) v.at(i, j, k) = std::hypot(i - 16.0, j - 16.0, k - 16.0) <= 5.0 ? 1.0f : 0.0f;
  v.at(1, 1, 1) = 0.3f;
  return v;
}

}  // namespace

TEST(DensityBox, HoldsAllTheDensityOrAllButItsFaintOutliers) {
  const DenseVolume v = ball_and_speck();
  const TransferFunction tf = ramp_transfer(0.0, 1.0);
  const Box3 all = density_box(v, tf, 1.0);
  // Every sample with density, one sample wider: from (0,0,0) to (22,22,22) in samples.
  EXPECT_EQ(all.lo, Vec3(0.0));
  EXPECT_EQ(all.hi, Vec3(44.0));
  const Box3 most = density_box(v, tf, 0.99);
  // The speck holds 0.3 of ~515: dropped. So are the ball's poles (planes 11
  // and 21 hold one sample each, under 0.5%): planes 12..20, one sample wider.
  EXPECT_EQ(most.lo, Vec3(22.0));
  EXPECT_EQ(most.hi, Vec3(42.0));
  // No density at all: an empty box.
  EXPECT_TRUE(density_box(v, ramp_transfer(2.0, 3.0)).empty());
  EXPECT_THROW(density_box(v, tf, 0.0), std::invalid_argument);
}
