#include "isomesh/io/image_writer.h"

#include "isomesh/core/error.h"
#include "scratch_folder.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <sstream>

using namespace isomesh;

TEST(ImageWriter, SrgbCurveAtKnownPoints) {
  EXPECT_EQ(srgb_byte(0.0f), 0);
  EXPECT_EQ(srgb_byte(1.0f), 255);
  EXPECT_EQ(srgb_byte(-1.0f), 0);
  EXPECT_EQ(srgb_byte(2.0f), 255);
  EXPECT_EQ(srgb_byte(0.5f), 188);            // 1.055·0.5^(1/2.4) − 0.055 = 0.7354
  EXPECT_EQ(srgb_byte(0.002f), 7);            // linear part: 12.92·0.002·255 = 6.6
  EXPECT_EQ(srgb_byte(0.21586f), 128);        // the curve gives 128/255 there
}

TEST(ImageWriter, PngRoundTripKeepsEveryPixelAndTheRowOrder) {
  test::ScratchFolder dir("png");
  ColorImage img(7, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 7; ++x) img.at(x, y) = {float(x) / 6.0f, float(y) / 2.0f, 1.0f, (x + y) % 2 ? 1.0f : 0.5f};
  const auto path = dir.dir() / "a.png";
  write_png(path, img);
  const Rgba8Image back = read_png(path);
  ASSERT_EQ(back.width, 7);
  ASSERT_EQ(back.height, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 7; ++x) {
      const std::uint8_t* p = back.rgba.data() + 4 * (y * 7 + x);
      EXPECT_EQ(p[0], srgb_byte(float(x) / 6.0f));
      EXPECT_EQ(p[1], srgb_byte(float(y) / 2.0f));
      EXPECT_EQ(p[2], 255);
      EXPECT_EQ(p[3], (x + y) % 2 ? 255 : 128);
    }
  // A float image maps [lo, hi] to black..white.
  FloatImage depth(2, 2, 1.0f);
  depth.at(1, 0) = 3.0f;
  depth.at(0, 1) = 2.0f;
  depth.at(1, 1) = -5.0f;
  write_png(dir.dir() / "d.png", depth, 1.0f, 3.0f);
  const Rgba8Image d = read_png(dir.dir() / "d.png");
  EXPECT_EQ(d.rgba[0], 0);
  EXPECT_EQ(d.rgba[4], 255);
  EXPECT_EQ(d.rgba[8], 128);
  EXPECT_EQ(d.rgba[12], 0);
}

TEST(ImageWriter, PfmHeaderAndBottomUpRows) {
  test::ScratchFolder dir("pfm");
  FloatImage img(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) img.at(x, y) = float(10 * y + x);
  const auto path = dir.dir() / "a.pfm";
  write_pfm(path, img);
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string bytes = ss.str();
  const std::string header = "Pf\n3 2\n-1.0\n";
  ASSERT_EQ(bytes.size(), header.size() + 6 * sizeof(float));
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  float v[6];
  std::memcpy(v, bytes.data() + header.size(), sizeof v);
  const float expected[6] = {10, 11, 12, 0, 1, 2};  // bottom row first
  for (int n = 0; n < 6; ++n) EXPECT_EQ(v[n], expected[n]);

  ColorImage c(1, 1, glm::vec4(0.25f, 0.5f, 2.0f, 1.0f));
  write_pfm(dir.dir() / "c.pfm", c);
  EXPECT_EQ(std::filesystem::file_size(dir.dir() / "c.pfm"), std::string("PF\n1 1\n-1.0\n").size() + 3 * sizeof(float));
}

TEST(ImageWriter, BadTargetsFailAndLeaveNothing) {
  test::ScratchFolder dir("pngbad");
  ColorImage img(2, 2);
  EXPECT_THROW(write_png(dir.dir() / "missing" / "a.png", img), OutputError);
  EXPECT_THROW(write_png(dir.dir() / "empty.png", ColorImage{}), InputError);
  EXPECT_THROW(write_pfm(dir.dir() / "empty.pfm", FloatImage{}), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.dir()));
  EXPECT_THROW(read_png(dir.dir() / "none.png"), InputError);
  std::ofstream(dir.dir() / "text.png") << "not a png";
  EXPECT_THROW(read_png(dir.dir() / "text.png"), InputError);
}
