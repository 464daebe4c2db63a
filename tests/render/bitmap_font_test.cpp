// The label font: sizes, the glyphs compare's labels use, clipping.
#include "isomesh/render/bitmap_font.h"

#include <gtest/gtest.h>

#include <string>

using namespace isomesh;

namespace {

int lit(const ColorImage& im) {
  int n = 0;
  for (std::size_t i = 0; i < im.size(); ++i) n += im.data()[i].r > 0.5f;
  return n;
}

}  // namespace

TEST(BitmapFont, WidthAndHeightFollowTheCell) {
  EXPECT_EQ(text_width(""), 0);
  EXPECT_EQ(text_width("A"), 5);
  EXPECT_EQ(text_width("AB"), 11);
  EXPECT_EQ(text_width("AB", 3), 33);
  EXPECT_EQ(text_height(2), 14);
}

TEST(BitmapFont, HasEveryCharacterTheLabelsUse) {
  for (char c : std::string("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789 .,:;-+=()/%'_<>*#?!"))
    EXPECT_TRUE(has_glyph(c)) << c;
  EXPECT_FALSE(has_glyph('~'));
}

TEST(BitmapFont, DrawsTheGlyphsPixelsScaledAndClipped) {
  ColorImage im(20, 10, glm::vec4(0.0f));
  draw_text(im, 1, 1, "I", glm::vec4(1.0f));
  // 'I': a bar of three at the top and bottom, five in the middle column.
  EXPECT_EQ(lit(im), 3 + 3 + 5);
  EXPECT_GT(im.at(3, 1).r, 0.5f);  // the top bar's middle
  EXPECT_EQ(im.at(1, 3).r, 0.0f);
  ColorImage big(40, 20, glm::vec4(0.0f));
  draw_text(big, 0, 0, "I", glm::vec4(1.0f), 2);
  EXPECT_EQ(lit(big), 4 * 11);
  ColorImage clipped(4, 4, glm::vec4(0.0f));
  draw_text(clipped, -2, -3, "IIII", glm::vec4(1.0f));  // partly outside: no crash, some pixels
  EXPECT_GT(lit(clipped), 0);
  // Different characters differ; unknown ones are boxes, not blanks.
  ColorImage a(6, 7, glm::vec4(0.0f)), b(6, 7, glm::vec4(0.0f)), box(6, 7, glm::vec4(0.0f));
  draw_text(a, 0, 0, "0", glm::vec4(1.0f));
  draw_text(b, 0, 0, "8", glm::vec4(1.0f));
  draw_text(box, 0, 0, "~", glm::vec4(1.0f));
  EXPECT_NE(lit(a), 0);
  bool differ = false;
  for (std::size_t i = 0; i < a.size(); ++i) differ |= a.data()[i].r != b.data()[i].r;
  EXPECT_TRUE(differ);
  EXPECT_EQ(lit(box), 5 + 5 + 2 * 5);
}
