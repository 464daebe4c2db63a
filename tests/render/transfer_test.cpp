#include "isomesh/render/transfer.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace isomesh;

namespace {

TEST(Transfer, PiecewiseLinearAndClampedAtTheEnds) {
  const TransferFunction tf("t", {{0.0, 0.0, Vec3(1.0, 0.0, 0.0)}, {2.0, 1.0, Vec3(0.0, 0.0, 1.0)}, {4.0, 0.5, Vec3(0.0, 1.0, 0.0)}},
                            0.5, 2.0, 10.0);
  EXPECT_DOUBLE_EQ(tf.density(-5.0), 0.0);
  EXPECT_DOUBLE_EQ(tf.density(1.0), 0.5);
  EXPECT_DOUBLE_EQ(tf.density(3.0), 0.75);
  EXPECT_DOUBLE_EQ(tf.density(9.0), 0.5);
  EXPECT_DOUBLE_EQ(tf.density(std::numeric_limits<double>::quiet_NaN()), 0.0);
  const TransferSample s = tf(1.0);
  EXPECT_DOUBLE_EQ(s.albedo.r, 0.25);  // albedo 0.5 times the colour (0.5, 0, 0.5)
  EXPECT_DOUBLE_EQ(s.albedo.b, 0.25);
  EXPECT_DOUBLE_EQ(s.emission.r, 1.0);  // emission 2 times the colour
  // The largest density over a value range, the peak inside included.
  EXPECT_DOUBLE_EQ(tf.max_density(1.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(tf.max_density(-3.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(tf.max_density(3.0, 3.5), tf.density(3.0));
  EXPECT_THROW(TransferFunction("bad", {{1.0, 0.0, Vec3(1.0)}, {0.0, 1.0, Vec3(1.0)}}, 1, 0, 1), std::invalid_argument);
  EXPECT_THROW(TransferFunction("bad", {{0.0, -1.0, Vec3(1.0)}}, 1, 0, 1), std::invalid_argument);
}

TEST(Transfer, PresetsHaveTheirRangesAndColours) {
  const TransferFunction bone = bone_transfer();
  EXPECT_EQ(bone.density(0.0), 0.0);     // soft tissue: nothing
  EXPECT_EQ(bone.density(150.0), 0.0);
  EXPECT_GT(bone.density(400.0), 0.0);
  EXPECT_EQ(bone.density(1500.0), 1.0);
  const TransferFunction skin = skin_transfer();
  EXPECT_EQ(skin.density(-1000.0), 0.0);  // air
  EXPECT_GT(skin.density(0.0), 0.0);      // soft tissue, faint
  EXPECT_GT(skin.density(800.0), 5.0 * skin.density(0.0));  // bone, dense
  const TransferFunction fire = fire_transfer();
  const TransferSample lo = fire(0.2), hi = fire(0.9);
  EXPECT_EQ(lo.albedo, Vec3(0.0));  // fire glows, it does not scatter
  EXPECT_GT(lo.emission.r, 4.0 * lo.emission.g);  // red at low density
  EXPECT_GT(hi.emission.g, 0.8 * hi.emission.r);  // yellow at high
  EXPECT_GT(hi.density, lo.density);
  const TransferSample cloud = cloud_transfer()(0.9);
  EXPECT_EQ(cloud.emission, Vec3(0.0));
  EXPECT_EQ(cloud.albedo.r, cloud.albedo.b);  // white
  EXPECT_GT(cloud.albedo.r, 0.9);
  EXPECT_EQ(cloud_transfer().density(0.3), 0.0);
}

TEST(Transfer, ParsesPresetsAndRamps) {
  for (const char* name : {"bone", "skin", "fire", "cloud"}) EXPECT_EQ(parse_transfer(name).name(), name);
  const TransferFunction r = parse_transfer("ramp:-2:6");
  EXPECT_DOUBLE_EQ(r.density(2.0), 0.5);
  EXPECT_DOUBLE_EQ(r.density(-2.0), 0.0);
  for (const char* bad : {"smoke", "ramp:1", "ramp:3:1", "ramp:a:b", "ramp:1:2:3"}) {
    try {
      parse_transfer(bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("bone, skin, fire, cloud"), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
}

}  // namespace
