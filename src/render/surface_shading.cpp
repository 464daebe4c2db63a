#include "isomesh/render/surface_shading.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace isomesh {

Vec3 shade_surface(const Vec3& position, const Vec3& normal, const Vec3& to_eye, const std::vector<Light>& lights,
                   const SurfaceMaterial& material) {
  const Vec3 n = glm::dot(normal, to_eye) < 0.0 ? -normal : normal;
  Vec3 color = material.ambient * material.albedo;
  for (const Light& light : lights) {
    double distance = 0.0;
    const Vec3 l = light.towards(position, distance);
    const double n_dot_l = glm::dot(n, l);
    if (n_dot_l <= 0.0) continue;
    const Vec3 arriving = light.arriving(position);
    color += material.albedo * arriving * n_dot_l;
    if (material.specular > 0.0) {
      const Vec3 h = l + to_eye;
      const double len = glm::length(h);
      if (len > 0.0) color += material.specular * arriving * std::pow(std::max(0.0, glm::dot(n, h / len)), material.shininess);
    }
  }
  return color;
}

}  // namespace isomesh
