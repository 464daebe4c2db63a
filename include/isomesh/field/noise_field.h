#pragma once
// Noise as a field: Perlin noise, fBm or turbulence of (frequency · p).
// Noise fills all of space, so bounds() is unbounded: use it inside a
// hypertexture, a displacement, an intersection, or give a scene "bounds".
#include "isomesh/field/field.h"
#include "isomesh/field/perlin_noise.h"

namespace isomesh {

enum class NoiseKind { perlin, fbm, turbulence };

class NoiseField final : public Field {
 public:
  // octaves is used by fbm and turbulence (1..30); frequency > 0.
  NoiseField(NoiseKind kind, std::uint64_t seed = 0, double frequency = 1.0, int octaves = 4);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override { return unbounded_box(); }
  // Nothing lies outside all space.
  std::optional<double> outside_bound() const override { return -std::numeric_limits<double>::infinity(); }

  // Value and gradient at once.
  double value(const Vec3& p, Vec3& gradient) const;
  // The smallest and largest value the field can take.
  double min_value() const;
  double max_value() const;

  NoiseKind kind() const { return kind_; }
  double frequency() const { return frequency_; }
  int octaves() const { return octaves_; }

 private:
  NoiseKind kind_;
  PerlinNoise noise_;
  double frequency_;
  int octaves_;
};

}  // namespace isomesh
