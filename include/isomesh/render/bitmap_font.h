#pragma once
// A tiny bitmap font for labels on images (compare's panel titles and colour
// bar), so that a picture explains itself without a text-rendering library:
// 5 x 7 pixel glyphs in a 6 x 9 cell (one column and two rows of spacing),
// scaled by a whole factor. Upper case letters, digits and the punctuation
// labels need (space . , : ; - + = ( ) / % ' _ < > * # ? !); lower case is
// drawn as upper case and any other character as a hollow box.
#include "isomesh/render/image.h"

#include <glm/vec4.hpp>

#include <string_view>

namespace isomesh {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 7;
inline constexpr int kCellWidth = 6, kCellHeight = 9;

// Width and height in pixels of `text` on one line at `scale` (no trailing spacing column).
int text_width(std::string_view text, int scale = 1);
inline int text_height(int scale = 1) { return kGlyphHeight * scale; }

// True if the font has a glyph of its own for c (after upper-casing).
bool has_glyph(char c);

// Draws `text` with its top-left corner at (x, y), in `color` (opaque over
// what is there); pixels outside the image are skipped.
void draw_text(ColorImage& image, int x, int y, std::string_view text, const glm::vec4& color, int scale = 1);

}  // namespace isomesh
