// Surface images compared by hand-made pixels: counts both ways, depth RMSE
// and maximum in the given unit, normal angles, and the heat map's colours.
#include "isomesh/render/surface_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace isomesh {
namespace {

SurfaceImages images(int w, int h) {
  SurfaceImages s;
  s.color = ColorImage(w, h);
  s.depth = FloatImage(w, h, kNoDepth);
  s.normal = Image<glm::vec3>(w, h, glm::vec3(0.0f));
  return s;
}

TEST(SurfaceComparison, FiguresOfHandMadeImages) {
  SurfaceImages a = images(4, 1), b = images(4, 1);
  // Pixel 0: both, b 0.5 farther; pixel 1: both, b 0.25 nearer, normals 90 degrees apart;
  // pixel 2: a only; pixel 3: b only.
  a.depth.at(0, 0) = 1.0f;
  b.depth.at(0, 0) = 1.5f;
  a.depth.at(1, 0) = 2.0f;
  b.depth.at(1, 0) = 1.75f;
  a.depth.at(2, 0) = 3.0f;
  b.depth.at(3, 0) = 3.0f;
  a.normal.at(0, 0) = b.normal.at(0, 0) = glm::vec3(0, 0, 1);
  a.normal.at(1, 0) = glm::vec3(1, 0, 0);
  b.normal.at(1, 0) = glm::vec3(0, 1, 0);
  const SurfaceComparison c = compare_surfaces(a, b, 0.25);  // unit: depths in quarters
  EXPECT_EQ(c.both, 2u);
  EXPECT_EQ(c.a_only, 1u);
  EXPECT_EQ(c.b_only, 1u);
  EXPECT_NEAR(c.depth_rmse, std::sqrt((4.0 + 1.0) / 2.0), 1e-12);
  EXPECT_NEAR(c.depth_max, 2.0, 1e-12);
  EXPECT_NEAR(c.normal_angle_mean_degrees, 45.0, 1e-9);
  EXPECT_NEAR(c.normal_angle_max_degrees, 90.0, 1e-9);
  EXPECT_EQ(c.beyond, 2u);  // both differ by more than 0.5 unit
  EXPECT_EQ(compare_surfaces(a, b, 0.25, 1.5).beyond, 1u);

  const glm::vec4 grey(0.2f, 0.2f, 0.2f, 0.0f);
  const ColorImage map = depth_difference_map(a, b, 0.25, 4.0, grey);
  EXPECT_EQ(map.at(0, 0), glm::vec4(1.0f, 0.5f, 0.5f, 1.0f));    // +2 of 4: half red
  EXPECT_EQ(map.at(1, 0), glm::vec4(0.75f, 0.75f, 1.0f, 1.0f));  // -1 of 4: a quarter blue
  EXPECT_EQ(map.at(2, 0), glm::vec4(1.0f, 0.85f, 0.0f, 1.0f));   // a only: yellow
  EXPECT_EQ(map.at(3, 0), glm::vec4(0.0f, 0.8f, 0.0f, 1.0f));    // b only: green
  const ColorImage empty = depth_difference_map(images(1, 1), images(1, 1), 1.0, 1.0, grey);
  EXPECT_EQ(empty.at(0, 0), glm::vec4(0.2f, 0.2f, 0.2f, 1.0f));  // neither: the background, opaque

  EXPECT_THROW(compare_surfaces(a, images(3, 1), 1.0), std::invalid_argument);
  EXPECT_THROW(compare_surfaces(a, b, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace isomesh
