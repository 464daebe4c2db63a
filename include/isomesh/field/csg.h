#pragma once
// Constructive solid geometry on fields (inside is value >= iso):
//   union = max, intersection = min, difference a ∖ b = min(a, 2c − b),
// where c is the threshold b is complemented about (2c − b >= c ⇔ b <= c;
// use the scene's iso). The gradient is the active child's. Bounds: union
// merges, intersection intersects, difference keeps a's. Lipschitz bounds:
// the largest of the children's; outside bounds: the largest of the
// children's (difference: a's), known only when every child's is.
#include "isomesh/field/field.h"

#include <vector>

namespace isomesh {

class UnionField final : public Field {
 public:
  explicit UnionField(std::vector<FieldPtr> children);  // at least one child
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  // Exact outside; inside wherever the nearest child surface point lies on
  // the union's surface (everywhere but near the creases); else nullopt.
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override;
  std::optional<double> outside_bound() const override;

  const std::vector<FieldPtr>& children() const { return children_; }

 private:
  std::vector<FieldPtr> children_;
  Box3 bounds_;
};

class IntersectionField final : public Field {
 public:
  explicit IntersectionField(std::vector<FieldPtr> children);  // at least one child
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override;
  std::optional<double> outside_bound() const override;

  const std::vector<FieldPtr>& children() const { return children_; }

 private:
  std::vector<FieldPtr> children_;
  Box3 bounds_;
};

class DifferenceField final : public Field {
 public:
  DifferenceField(FieldPtr a, FieldPtr b, double threshold = 0.0);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override;
  std::optional<double> outside_bound() const override;

 private:
  FieldPtr a_;
  FieldPtr b_;
  double threshold_;
};

}  // namespace isomesh
