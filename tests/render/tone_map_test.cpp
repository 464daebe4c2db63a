// Exposure and tone maps: the curves' fixed points and shape, and that they
// compress instead of clipping (what keeps fire's core yellow).
#include "isomesh/render/tone_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace isomesh;

TEST(ToneMap, CurvesStartAtBlackStayInRangeAndRise) {
  for (ToneMap m : {ToneMap::none, ToneMap::reinhard, ToneMap::filmic}) {
    EXPECT_EQ(tone_map(0.0f, m), 0.0f) << to_string(m);
    EXPECT_EQ(tone_map(-1.0f, m), 0.0f) << to_string(m);
    EXPECT_EQ(tone_map(std::numeric_limits<float>::quiet_NaN(), m), 0.0f) << to_string(m);
    float last = 0.0f;
    for (float x = 0.001f; x < 100.0f; x *= 1.1f) {
      const float y = tone_map(x, m);
      EXPECT_GE(y, last) << to_string(m) << " at " << x;
      EXPECT_LE(y, 1.0f);
      last = y;
    }
    EXPECT_LE(tone_map(std::numeric_limits<float>::infinity(), m), 1.0f);
  }
}

TEST(ToneMap, KnownValues) {
  EXPECT_FLOAT_EQ(tone_map(0.5f, ToneMap::none), 0.5f);
  EXPECT_FLOAT_EQ(tone_map(3.0f, ToneMap::none), 1.0f);  // clipped
  EXPECT_FLOAT_EQ(tone_map(1.0f, ToneMap::reinhard), 0.5f);
  EXPECT_FLOAT_EQ(tone_map(3.0f, ToneMap::reinhard), 0.75f);
  // Narkowicz's ACES fit: 1 -> 2.54 / 3.16, 0.18 -> 0.267.
  EXPECT_NEAR(tone_map(1.0f, ToneMap::filmic), 2.54 / 3.16, 1e-6);
  EXPECT_NEAR(tone_map(0.18f, ToneMap::filmic), 0.2669, 1e-3);
  EXPECT_EQ(tone_map(20.0f, ToneMap::filmic), 1.0f);
  EXPECT_EQ(tone_map_from_name("filmic"), ToneMap::filmic);
  EXPECT_THROW(tone_map_from_name("aces"), std::invalid_argument);
}

// Two channels above 1 that clipping makes equal stay apart: the ratio of
// red to green of an orange at 4 x white survives.
TEST(ToneMap, CompressesWhatClippingLoses) {
  const glm::vec3 hot(4.0f, 2.0f, 0.3f);
  const glm::vec3 clipped = tone_map(hot, ToneMap::none);
  EXPECT_EQ(clipped.r, clipped.g);
  for (ToneMap m : {ToneMap::reinhard, ToneMap::filmic}) {
    const glm::vec3 t = tone_map(hot, m);
    EXPECT_GT(t.r, t.g + 0.02f) << to_string(m);
    EXPECT_GT(t.g, t.b) << to_string(m);
  }
}

TEST(ToneMap, ExposureScalesBeforeTheCurve) {
  ColorImage im(2, 1, glm::vec4(0.25f, 0.5f, 0.125f, 0.3f));
  expose_and_tone_map(im, 1.0, ToneMap::none);
  EXPECT_FLOAT_EQ(im.at(0, 0).r, 0.5f);
  EXPECT_FLOAT_EQ(im.at(1, 0).g, 1.0f);
  EXPECT_FLOAT_EQ(im.at(1, 0).b, 0.25f);
  EXPECT_FLOAT_EQ(im.at(1, 0).a, 0.3f);  // alpha kept
  ColorImage r(1, 1, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  expose_and_tone_map(r, 1.0, ToneMap::reinhard);
  EXPECT_FLOAT_EQ(r.at(0, 0).r, 0.5f);  // 2^1 * 0.5 = 1 -> 1 / 2
}
