#pragma once
// Two surface images of the same scene from the same camera (e.g. a mesh
// ray-cast and the iso surface ray-marched) compared pixel by pixel: how far
// apart their depths are, how their normals differ, and where one covers a
// pixel that the other does not.
#include "isomesh/render/surface_images.h"

#include <cstddef>

namespace isomesh {

struct SurfaceComparison {
  std::size_t both = 0;    // pixels hit in both images
  std::size_t a_only = 0;  // hit in a, missed in b
  std::size_t b_only = 0;  // hit in b, missed in a
  // Over the pixels hit in both, depth differences in units of `unit`
  // (compare() below): root mean square and largest absolute value.
  double depth_rmse = 0.0;
  double depth_max = 0.0;
  double normal_angle_mean_degrees = 0.0;  // mean angle between the unit normals
  double normal_angle_max_degrees = 0.0;
  std::size_t beyond = 0;  // pixels hit in both whose depths differ by more than `beyond` units
};

// Throws std::invalid_argument if the images differ in size or unit <= 0.
SurfaceComparison compare_surfaces(const SurfaceImages& a, const SurfaceImages& b, double unit, double beyond = 0.5);

// The heat map's colour of a signed difference d (in the same units as
// scale): white at 0, to full red at +scale and beyond, full blue at -scale
// and beyond. Colour bars use it, so they match the map by construction.
glm::vec4 depth_difference_colour(double d, double scale);
// The colours of pixels only one image covers.
inline constexpr glm::vec4 kOnlyFirstColour{1.0f, 0.85f, 0.0f, 1.0f};   // yellow
inline constexpr glm::vec4 kOnlySecondColour{0.0f, 0.8f, 0.0f, 1.0f};   // green

// A heat map of the signed depth difference (b - a) / unit: white at 0, to
// full red at +scale and beyond (b farther than a), to full blue at -scale
// and beyond (b nearer); pixels that only a covers yellow, only b green,
// neither the background colour. Opaque.
ColorImage depth_difference_map(const SurfaceImages& a, const SurfaceImages& b, double unit, double scale,
                                const glm::vec4& background);

}  // namespace isomesh
