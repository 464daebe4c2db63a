#pragma once
// Hypertextures after K. Perlin and E. M. Hoffert, "Hypertexture",
// SIGGRAPH 1989: densities in [0, 1], 0 outside a sphere, so bounds() is the
// box of that sphere and the threshold lies in (0, 1).
#include "isomesh/field/field.h"
#include "isomesh/field/noise_field.h"

namespace isomesh {

// A fuzzy sphere: D = 1 for |p − c| <= inner, 0 for |p − c| >= outer, and in
// between D = gain_g(bias_b(clamp(t + amplitude·w(t)·n(p), 0, 1))) with
// t = (outer − |p − c|)/(outer − inner) the radial falloff, n the noise and
// w(t) = 4t(1 − t) a window that fades the noise out at both radii so that
// D is continuous.
class HypertextureField final : public Field {
 public:
  HypertextureField(const Vec3& center, double inner_radius, double outer_radius,
                    const NoiseField& noise, double amplitude, double bias = 0.5,
                    double gain = 0.5);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> outside_bound() const override { return 0.0; }  // D = 0 there

 private:
  Vec3 center_;
  double inner_;
  double outer_;
  NoiseField noise_;
  double amplitude_;
  double bias_;
  double gain_;
};

// Perlin's fire: D(x) = sphere_density(x·(1 + amplitude·turbulence(f·x)))
// with x = p − c and sphere_density(q) = clamp(1 − |q|/radius, 0, 1).
// Turbulence >= 0, so |q| >= |x| and D = 0 outside the radius. amplitude >= 0.
class FireField final : public Field {
 public:
  FireField(const Vec3& center, double radius, std::uint64_t seed = 0, double frequency = 2.0,
            int octaves = 5, double amplitude = 1.0);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> outside_bound() const override { return 0.0; }  // D = 0 there

 private:
  Vec3 center_;
  double radius_;
  NoiseField turbulence_;
  double amplitude_;
};

}  // namespace isomesh
