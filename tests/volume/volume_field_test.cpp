#include "isomesh/volume/volume_field.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <random>

using namespace isomesh;

namespace {

// A volume holding f(x) = c + b·x at its sample positions.
DenseVolume linear_volume(const GridGeometry& g, double c, const Vec3& b) {
  DenseVolume v(g);
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) v.at(i, j, k) = float(c + glm::dot(b, g.world(double(i), double(j), double(k))));
  return v;
}

GridGeometry rotated_grid() {
  GridGeometry g;
  g.dims = {7, 5, 4};
  g.spacing = {0.3, 1.0, 2.5};
  g.origin = {10.0, -4.0, 2.0};
  g.axes = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(Vec3(1.0, 2.0, 3.0))));
  g.axes[2] = -g.axes[2];  // mirrored too
  return g;
}

}  // namespace

TEST(VolumeField, ReproducesALinearFieldAndItsGradientOnARotatedAnisotropicGrid) {
  const GridGeometry g = rotated_grid();
  const Vec3 b{0.5, -1.25, 2.0};
  const DenseVolume vol = linear_volume(g, 3.0, b);
  const VolumeField f(vol);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.0, 6.0), uy(0.0, 4.0), uz(0.0, 3.0);
  for (int n = 0; n < 200; ++n) {
    const Vec3 p = g.world(ux(rng), uy(rng), uz(rng));
    EXPECT_NEAR(f.value(p), 3.0 + glm::dot(b, p), 1e-4);  // float samples of values near 20
    const Vec3 grad = f.gradient(p);
    EXPECT_NEAR(glm::length(grad - b), 0.0, 1e-4);
  }
  // At the sample positions, the samples themselves.
  EXPECT_EQ(f.value(g.world(2, 3, 1)), double(vol.at(2, 3, 1)));
  // Bounds: the box of the sample positions.
  const Box3 box = f.bounds();
  EXPECT_EQ(box.lo, g.bounds().lo);
  EXPECT_EQ(box.hi, g.bounds().hi);
}

TEST(VolumeField, ClampsToTheBorderOutsideAndHandlesFlatGrids) {
  GridGeometry g;
  g.dims = {3, 1, 2};
  DenseVolume v(g);
  v.at(0, 0, 0) = 1.0f;
  v.at(1, 0, 0) = 2.0f;
  v.at(2, 0, 0) = 4.0f;
  v.at(0, 0, 1) = 5.0f;
  v.at(1, 0, 1) = 6.0f;
  v.at(2, 0, 1) = 8.0f;
  const VolumeField f(v);
  EXPECT_DOUBLE_EQ(f.value({1.5, 0.0, 0.0}), 3.0);
  EXPECT_DOUBLE_EQ(f.value({1.5, 7.0, 0.5}), 5.0);    // y has one sample: constant along it
  EXPECT_DOUBLE_EQ(f.value({-3.0, 0.0, 0.0}), 1.0);   // clamped
  EXPECT_DOUBLE_EQ(f.value({9.0, 0.0, 9.0}), 8.0);
  const Vec3 grad = f.gradient({0.5, 0.0, 0.0});
  // Central differences: at i = 0 one-sided (1), at i = 1 (4 - 1) / 2; blended half-half. z: 4 everywhere.
  EXPECT_DOUBLE_EQ(grad.x, 0.5 * 1.0 + 0.5 * 1.5);
  EXPECT_DOUBLE_EQ(grad.y, 0.0);
  EXPECT_DOUBLE_EQ(grad.z, 4.0);
}
