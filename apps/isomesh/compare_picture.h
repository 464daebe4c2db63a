#pragma once
// compare's picture, made to be read without the console: its three panels
// (mesh, ray-marched, depth difference) side by side, each titled in a strip
// above, and below them a legend: the colours of pixels one image covers
// alone, and a colour bar of the depth difference from -scale to +scale with
// its ticks in voxels and the same scale in world units.
#include "isomesh/render/image.h"

#include <glm/vec4.hpp>

#include <string>

namespace isomesh::cli {

struct ComparePicture {
  std::string titles[3];            // above each panel
  double scale_voxels = 0.5;        // the heat map's full colour
  double voxel = 1.0;               // world length of a voxel
  std::string unit = "WORLD UNITS";  // of the world length: "MM" on scans
  glm::vec4 background{0.12f, 0.12f, 0.14f, 1.0f};
};

// Heights of the strips above and below the panels for a panel width.
int title_strip_height(int panel_width);
int legend_strip_height(int panel_width);

// The panels must share one size. The result is 3 w wide and
// title_strip_height(w) + h + legend_strip_height(w) high.
ColorImage compose_compare_picture(const ColorImage& mesh, const ColorImage& marched, const ColorImage& difference,
                                   const ComparePicture& labels);

}  // namespace isomesh::cli
