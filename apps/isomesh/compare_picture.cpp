#include "compare_picture.h"

#include "report.h"

#include "isomesh/render/bitmap_font.h"
#include "isomesh/render/surface_comparison.h"

#include <algorithm>
#include <stdexcept>

namespace isomesh::cli {
namespace {

const glm::vec4 kText(0.9f, 0.9f, 0.9f, 1.0f);

// Larger text on wide panels, so that it reads at the size a user views them.
int text_scale(int panel_width) { return panel_width >= 480 ? 2 : 1; }
int pad(int panel_width) { return 3 * text_scale(panel_width); }

// Draws text centred on x_mid, shortened from the end until it fits `room` pixels.
void centred(ColorImage& image, int x_mid, int y, std::string text, int room, int scale) {
  while (!text.empty() && text_width(text, scale) > room) text.pop_back();
  draw_text(image, x_mid - text_width(text, scale) / 2, y, text, kText, scale);
}

void fill(ColorImage& image, int x0, int y0, int w, int h, const glm::vec4& c) {
  for (int y = std::max(y0, 0); y < std::min(y0 + h, image.height()); ++y)
    for (int x = std::max(x0, 0); x < std::min(x0 + w, image.width()); ++x) image.at(x, y) = c;
}

// A colour swatch and its label, centred under a panel.
void swatch(ColorImage& image, int x0, int w, int y, const glm::vec4& colour, const std::string& label, int scale) {
  const int side = text_height(scale);
  const int total = side + 2 * scale + text_width(label, scale);
  const int x = x0 + std::max(0, (w - total) / 2);
  fill(image, x, y, side, side, colour);
  std::string text = label;
  while (!text.empty() && side + 2 * scale + text_width(text, scale) > w) text.pop_back();
  draw_text(image, x + side + 2 * scale, y, text, kText, scale);
}

}  // namespace

int title_strip_height(int panel_width) { return text_height(text_scale(panel_width)) + 2 * pad(panel_width); }

int legend_strip_height(int panel_width) {
  const int s = text_scale(panel_width);
  // The colour bar, its ticks, and the line in world units.
  return pad(panel_width) + 8 * s + 2 * s + 2 * (text_height(s) + 3 * s) + pad(panel_width);
}

ColorImage compose_compare_picture(const ColorImage& mesh, const ColorImage& marched, const ColorImage& difference,
                                   const ComparePicture& labels) {
  const int w = mesh.width(), h = mesh.height();
  if (marched.width() != w || difference.width() != w || marched.height() != h || difference.height() != h)
    throw std::invalid_argument("compose_compare_picture: the panels differ in size");
  const int s = text_scale(w), p = pad(w);
  const int top = title_strip_height(w);
  ColorImage out(3 * w, top + h + legend_strip_height(w), labels.background);
  const ColorImage* panels[3] = {&mesh, &marched, &difference};
  for (int n = 0; n < 3; ++n) {
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) out.at(n * w + x, top + y) = panels[n]->at(x, y);
    centred(out, n * w + w / 2, p, labels.titles[n], w - 2 * s, s);
  }
  // Legend: under the two renders, what only one of them covers (shown so in the heat map).
  const int y0 = top + h + p;
  swatch(out, 0, w, y0, kOnlyFirstColour, "MESH ONLY", s);
  swatch(out, w, w, y0, kOnlySecondColour, "RAY-MARCHED ONLY", s);
  // Under the heat map: its colour bar, -scale .. +scale voxels.
  const int x0 = 2 * w + 2 * p, bar = std::max(w - 4 * p, 1), bar_h = 8 * s;
  for (int x = 0; x < bar; ++x) {
    const double d = labels.scale_voxels * (2.0 * (x + 0.5) / bar - 1.0);
    fill(out, x0 + x, y0, 1, bar_h, depth_difference_colour(d, labels.scale_voxels));
  }
  for (const double at : {0.0, 0.5, 1.0}) fill(out, x0 + int(at * (bar - 1)), y0 + bar_h, 1, 2 * s, kText);  // ticks
  const int ty = y0 + bar_h + 3 * s;
  const std::string sv = format_number(labels.scale_voxels);
  const std::string lo = "-" + sv, hi = "+" + sv;
  draw_text(out, x0, ty, lo, kText, s);
  centred(out, x0 + bar / 2, ty, "0 VOXEL", bar - 2 * (text_width(hi, s) + 2 * s), s);
  draw_text(out, x0 + bar - text_width(hi, s), ty, hi, kText, s);
  centred(out, 2 * w + w / 2, ty + text_height(s) + 3 * s,
          sv + " VOXEL = " + format_number(labels.scale_voxels * labels.voxel, 4) + " " + labels.unit, w - 2 * s, s);
  return out;
}

}  // namespace isomesh::cli
