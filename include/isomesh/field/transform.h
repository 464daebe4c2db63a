#pragma once
// Rigid and uniform-scale transforms of a field, with chain-rule gradients and
// transformed bounds.
#include "isomesh/field/field.h"

#include <glm/mat3x3.hpp>

namespace isomesh {

// f(p − offset).
class TranslateField final : public Field {
 public:
  TranslateField(FieldPtr child, const Vec3& offset);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override;
  std::optional<double> outside_bound() const override;

 private:
  FieldPtr child_;
  Vec3 offset_;
};

// s·f(p/s) when scale_values (distances stay distances; the default), or
// f(p/s) for densities, whose threshold must not move. factor > 0.
class ScaleField final : public Field {
 public:
  ScaleField(FieldPtr child, double factor, bool scale_values = true);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override;
  std::optional<double> outside_bound() const override;

 private:
  FieldPtr child_;
  double factor_;
  double inverse_;
  double value_scale_;
};

// f(R⁻¹ p) with R the rotation by `radians` about `axis` (right-handed,
// through the origin). Bounds: the box around the rotated child box.
class RotateField final : public Field {
 public:
  RotateField(FieldPtr child, const Vec3& axis, double radians);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override;
  std::optional<double> outside_bound() const override;

  const glm::dmat3& rotation() const { return rotation_; }

 private:
  FieldPtr child_;
  glm::dmat3 rotation_;  // R
  glm::dmat3 inverse_;   // R⁻¹ = Rᵀ
  Box3 bounds_;
};

}  // namespace isomesh
