#pragma once
// Uniform fog in closed form: through fog of density h (the fraction of light
// it takes away over one unit of distance) an object at distance z keeps the
// fraction f = 2^(d·z), d = log2(1 − h), of its colour, and the fog adds its own:
//   C_eye = f·C_object + (1 − f)·C_fog.
// It is the emission–absorption integral for a constant extinction
// σ = −ln(1 − h) whose source is C_fog: f = exp(−σz) (see fog_extinction).
#include "isomesh/core/vec.h"
#include "isomesh/render/volume_marcher.h"

#include <cmath>

namespace isomesh {

// The fraction of the object's light left after distance z; h in [0, 1).
inline double fog_fraction(double h, double z) { return std::exp2(std::log2(1.0 - h) * z); }

inline Vec3 fog_blend(const Vec3& object, const Vec3& fog, double h, double z) {
  const double f = fog_fraction(h, z);
  return f * object + (1.0 - f) * fog;
}

// The density per unit of distance of a fog that takes away the fraction
// `lost` (in [0, 1)) over `length`: 1 − (1 − lost)^(1/length). The command
// line gives fog across the bounds' diagonal, so that one value suits a unit
// cube and a 200 mm scan alike.
inline double fog_density_per_unit(double lost, double length) { return -std::expm1(std::log1p(-lost) / length); }

// The extinction coefficient of that fog, for the ray marcher.
inline double fog_extinction(double h) { return -std::log1p(-h); }

// The fog mode: uniform fog of density h between the eye and what was
// rendered (`objects`, marched over a black background), each pixel's medium
// taken at its depth and the background at `background_distance`:
//   C = f(z)·C_medium + (1 − f(z))·α·C_fog + (1 − α)·(f(z_bg)·C_bg + (1 − f(z_bg))·C_fog).
// Alpha becomes 1 (the fog covers everything).
ColorImage fog_image(const VolumeImage& objects, double h, const Vec3& fog_color, const Vec3& background,
                     double background_distance);

}  // namespace isomesh
