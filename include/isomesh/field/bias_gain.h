#pragma once
// Bias and gain (K. Perlin, E. M. Hoffert, "Hypertexture", SIGGRAPH 1989):
//   bias_b(t) = t^(ln b / ln 0.5)                 (bias_b(0.5) = b)
//   gain_g(t) = bias_{1−g}(2t)/2          t < 0.5
//             = 1 − bias_{1−g}(2 − 2t)/2  t ≥ 0.5 (gain_g(0.25) = (1−g)/2)
// for t in [0, 1] and b, g in (0, 1); t outside [0, 1] is clamped.
#include "isomesh/field/field.h"

#include <cmath>

namespace isomesh {

inline double bias_exponent(double b) { return std::log(b) / std::log(0.5); }

inline double bias(double b, double t) {
  if (t <= 0.0) return 0.0;
  if (t >= 1.0) return 1.0;
  return std::pow(t, bias_exponent(b));
}
// d bias_b / dt (0 outside (0, 1)).
inline double bias_derivative(double b, double t) {
  if (t <= 0.0 || t >= 1.0) return 0.0;
  const double e = bias_exponent(b);
  return e * std::pow(t, e - 1.0);
}

inline double gain(double g, double t) {
  if (t < 0.5) return 0.5 * bias(1.0 - g, 2.0 * t);
  return 1.0 - 0.5 * bias(1.0 - g, 2.0 - 2.0 * t);
}
// d gain_g / dt.
inline double gain_derivative(double g, double t) {
  if (t < 0.5) return bias_derivative(1.0 - g, 2.0 * t);
  return bias_derivative(1.0 - g, 2.0 - 2.0 * t);
}

// gain_g(bias_b(clamp(f(p), 0, 1))): reshapes a density in [0, 1]. Keeps the
// child's bounds (0 maps to 0).
class BiasGainField final : public Field {
 public:
  BiasGainField(FieldPtr child, double bias, double gain);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override { return child_->bounds(); }
  // gain(bias(clamp(.))) does not decrease: the child's bound, mapped.
  std::optional<double> outside_bound() const override {
    const std::optional<double> b = child_->outside_bound();
    if (!b) return std::nullopt;
    return gain(gain_, bias(bias_, *b));
  }

 private:
  FieldPtr child_;
  double bias_;
  double gain_;
};

}  // namespace isomesh
