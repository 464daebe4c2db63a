#pragma once
// Shading of an opaque surface point, shared by every surface image (the
// ray-marched iso surface and the ray-cast mesh) so that their pixels can be
// compared: a small ambient term plus Lambert's diffuse term per light, and an
// optional Blinn-Phong highlight. Linear RGB. No shadows: lights reach every
// point that faces them.
#include "isomesh/core/vec.h"
#include "isomesh/render/light.h"

#include <vector>

namespace isomesh {

struct SurfaceMaterial {
  Vec3 albedo{0.8, 0.8, 0.8};  // diffuse reflectance
  double ambient = 0.08;       // fraction of albedo shown without any light
  double specular = 0.15;      // Blinn-Phong weight; 0 turns the highlight off
  double shininess = 40.0;     // Blinn-Phong exponent
};

// Colour leaving `position` towards the eye. `normal` is the unit outward
// normal, `to_eye` the unit direction from the point to the eye. Lighting is
// two-sided: a normal facing away from the eye is flipped first, so the back
// of an open surface (or a ray that starts inside) is lit like the front.
Vec3 shade_surface(const Vec3& position, const Vec3& normal, const Vec3& to_eye, const std::vector<Light>& lights,
                   const SurfaceMaterial& material = {});

}  // namespace isomesh
