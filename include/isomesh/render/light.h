#pragma once
// Lights for the ray marcher and the surface shading: directional (parallel
// rays from far away, no fall-off) and point (inverse-square fall-off).
#include "isomesh/core/vec.h"

#include <glm/geometric.hpp>

#include <limits>
#include <vector>

namespace isomesh {

struct Light {
  enum class Kind { directional, point };
  Kind kind = Kind::directional;
  Vec3 direction{-0.4, -1.0, -0.6};  // directional: the way the light travels
  Vec3 position{0.0};                // point
  Vec3 color{1.0};                   // linear RGB radiance (directional) or intensity (point)

  // Unit direction from p towards the light and the distance to it (infinite
  // for a directional light).
  Vec3 towards(const Vec3& p, double& distance) const {
    if (kind == Kind::directional) {
      distance = std::numeric_limits<double>::infinity();
      return -glm::normalize(direction);
    }
    const Vec3 d = position - p;
    distance = glm::length(d);
    return distance > 0.0 ? d / distance : Vec3(0.0, 0.0, 1.0);
  }
  // Light arriving at p before any attenuation by the medium.
  Vec3 arriving(const Vec3& p) const {
    if (kind == Kind::directional) return color;
    const Vec3 d = position - p;
    const double r2 = glm::dot(d, d);
    return r2 > 0.0 ? color / r2 : color;
  }
};

// One key light from the upper left front of the default camera.
inline std::vector<Light> default_lights() { return {Light{}}; }

}  // namespace isomesh
