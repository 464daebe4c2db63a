// Cropping keeps every sample where it was; averaging blocks of a linear
// field gives the field at the block centres.
#include "isomesh/volume/resample.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

namespace {

using namespace isomesh;

GridGeometry rotated_grid(Index3 dims) {
  GridGeometry g;
  g.dims = dims;
  g.spacing = Vec3(0.5, 1.25, 2.0);
  g.origin = Vec3(100.0, -20.0, 3.0);
  g.axes = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(Vec3(1, -2, 0.5)))) *
           glm::dmat3(Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  return g;
}

double linear_field(const Vec3& p) { return 0.3 * p.x - 0.7 * p.y + 0.2 * p.z + 5.0; }

DenseVolume sample_linear(const GridGeometry& g) {
  DenseVolume v(g);
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) v.at(i, j, k) = float(linear_field(g.world(double(i), double(j), double(k))));
  return v;
}

TEST(Crop, KeepsValuesAndWorldPositions) {
  const DenseVolume v = sample_linear(rotated_grid({9, 8, 7}));
  const SampleBox box{{2, 1, 3}, {6, 7, 3}};
  const DenseVolume c = crop(v, box);
  ASSERT_EQ(c.dims(), (Index3{5, 7, 1}));
  for (Index k = 0; k < c.dims()[2]; ++k)
    for (Index j = 0; j < c.dims()[1]; ++j)
      for (Index i = 0; i < c.dims()[0]; ++i) {
        EXPECT_EQ(c.at(i, j, k), v.at(i + 2, j + 1, k + 3));
        const Vec3 d = c.geometry().world(double(i), double(j), double(k)) - v.geometry().world(double(i + 2), double(j + 1), double(k + 3));
        EXPECT_LT(glm::length(d), 1e-12);
      }
}

TEST(Crop, RejectsBoxesOutsideTheVolume) {
  const DenseVolume v = sample_linear(rotated_grid({4, 4, 4}));
  EXPECT_THROW(crop(v, {{0, 0, 0}, {4, 3, 3}}), InputError);
  EXPECT_THROW(crop(v, {{-1, 0, 0}, {3, 3, 3}}), InputError);
  EXPECT_THROW(crop(v, {{2, 0, 0}, {1, 3, 3}}), InputError);
  EXPECT_EQ(crop(v, {{0, 0, 0}, {3, 3, 3}}).size(), v.size());
}

TEST(Downsample, AveragesALinearFieldToItsBlockCentres) {
  for (int k : {2, 3, 4}) {
    const DenseVolume v = sample_linear(rotated_grid({13, 10, 9}));
    const DenseVolume d = downsample(v, k);
    const Index3 dims = d.dims();
    EXPECT_EQ(dims, (Index3{13 / k, 10 / k, 9 / k}));
    EXPECT_DOUBLE_EQ(d.geometry().spacing.x, 0.5 * k);
    for (Index z = 0; z < dims[2]; ++z)
      for (Index y = 0; y < dims[1]; ++y)
        for (Index x = 0; x < dims[0]; ++x)
          EXPECT_NEAR(d.at(x, y, z), linear_field(d.geometry().world(double(x), double(y), double(z))), 1e-4) << "k " << k;
  }
}

TEST(Downsample, ShortAxesAndNaN) {
  GridGeometry g;
  g.dims = {6, 2, 1};
  DenseVolume v(g);
  for (Index i = 0; i < 6; ++i) {
    v.at(i, 0, 0) = float(i);
    v.at(i, 1, 0) = float(10 + i);
  }
  v.at(5, 1, 0) = std::numeric_limits<float>::quiet_NaN();
  const DenseVolume d = downsample(v, 3);
  ASSERT_EQ(d.dims(), (Index3{2, 1, 1}));
  // Block 0: samples 0..2 of both rows, y averaged whole (2 < 3).
  EXPECT_FLOAT_EQ(d.at(0, 0, 0), (0 + 1 + 2 + 10 + 11 + 12) / 6.0f);
  EXPECT_TRUE(std::isnan(d.at(1, 0, 0)));
  EXPECT_DOUBLE_EQ(d.geometry().origin.x, 1.0);
  EXPECT_DOUBLE_EQ(d.geometry().origin.y, 0.5);
  EXPECT_THROW(downsample(v, 0), InputError);
  EXPECT_EQ(downsample(v, 1).size(), v.size());
}

}  // namespace
