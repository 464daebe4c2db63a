#include "isomesh/field/csg.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace isomesh {

namespace {

// One operand of a union or intersection as seen by exact_distance: the set
// {value >= level}, or its complement {value <= level}.
struct Operand {
  const Field* field;
  double level;
  bool complement;

  bool inside(const Vec3& p) const {
    const double v = field->value(p);
    return complement ? v <= level : v >= level;
  }
  bool strictly_inside(const Vec3& p) const {
    const double v = field->value(p);
    return complement ? v < level : v > level;
  }
  // The nearest point of the operand's boundary, for an exact distance field.
  Vec3 foot(const Vec3& p) const {
    const Vec3 g = field->gradient(p);
    const double len = glm::length(g);
    if (len == 0.0) return p;
    return p - (field->value(p) - level) * g / len;
  }
};

constexpr std::size_t max_operands = 16;

// Distance to the boundary of the union (or intersection) of the operands.
// Every boundary point lies on some operand's boundary, so the distance is at
// least min_k d_k, and at least d_k for an operand the point lies inside
// (union) or outside (intersection) of, whose boundary must be crossed. A foot
// point that lies on the combined boundary bounds it from above. When the
// bounds meet, that is the exact distance.
std::optional<double> combined_exact_distance(const Operand* ops, std::size_t n, const Vec3& p,
                                              bool is_union) {
  if (n == 0 || n > max_operands) return std::nullopt;
  double d[max_operands];
  bool in[max_operands];
  bool any_in = false, all_in = true;
  double lower = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    const auto dk = ops[k].field->exact_distance(p, ops[k].level);
    if (!dk) return std::nullopt;
    d[k] = *dk;
    in[k] = ops[k].inside(p);
    any_in = any_in || in[k];
    all_in = all_in && in[k];
    lower = std::min(lower, d[k]);
  }
  // Outside a union / inside an intersection: the nearest operand decides.
  if (is_union ? !any_in : all_in) return lower;
  double lower_bound = lower;
  for (std::size_t k = 0; k < n; ++k)
    if (in[k] == is_union) lower_bound = std::max(lower_bound, d[k]);
  double upper = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < n; ++k) {
    if (d[k] >= upper) continue;
    const Vec3 q = ops[k].foot(p);
    bool on_boundary = true;
    for (std::size_t j = 0; j < n && on_boundary; ++j) {
      if (j == k) continue;
      on_boundary = is_union ? !ops[j].strictly_inside(q) : ops[j].inside(q);
    }
    if (on_boundary) upper = d[k];
  }
  if (upper <= lower_bound * (1.0 + 1e-12) + 1e-15) return upper;
  return std::nullopt;
}

Box3 merged_bounds(const std::vector<FieldPtr>& children) {
  Box3 b;
  for (const auto& c : children) b = Box3::merge(b, c->bounds());
  return b;
}

Box3 intersected_bounds(const std::vector<FieldPtr>& children) {
  Box3 b = unbounded_box();
  for (const auto& c : children) b = Box3::intersect(b, c->bounds());
  return b;
}

void check_children(const std::vector<FieldPtr>& children, const char* what) {
  if (children.empty()) throw std::invalid_argument(std::string(what) + " needs at least one child");
  for (const auto& c : children)
    if (!c) throw std::invalid_argument(std::string(what) + ": null child");
}

}  // namespace

// ---- union -----------------------------------------------------------------

UnionField::UnionField(std::vector<FieldPtr> children) : children_(std::move(children)) {
  check_children(children_, "union");
  bounds_ = merged_bounds(children_);
}

double UnionField::value(const Vec3& p) const {
  double v = children_[0]->value(p);
  for (std::size_t i = 1; i < children_.size(); ++i) v = std::max(v, children_[i]->value(p));
  return v;
}

Vec3 UnionField::gradient(const Vec3& p) const {
  std::size_t best = 0;
  double v = children_[0]->value(p);
  for (std::size_t i = 1; i < children_.size(); ++i) {
    const double vi = children_[i]->value(p);
    if (vi > v) v = vi, best = i;
  }
  return children_[best]->gradient(p);
}

Box3 UnionField::bounds() const { return bounds_; }

std::optional<double> UnionField::exact_distance(const Vec3& p, double iso) const {
  if (children_.size() > max_operands) return std::nullopt;
  Operand ops[max_operands];
  for (std::size_t i = 0; i < children_.size(); ++i) ops[i] = {children_[i].get(), iso, false};
  return combined_exact_distance(ops, children_.size(), p, true);
}

// ---- intersection ----------------------------------------------------------

IntersectionField::IntersectionField(std::vector<FieldPtr> children) : children_(std::move(children)) {
  check_children(children_, "intersection");
  bounds_ = intersected_bounds(children_);
}

double IntersectionField::value(const Vec3& p) const {
  double v = children_[0]->value(p);
  for (std::size_t i = 1; i < children_.size(); ++i) v = std::min(v, children_[i]->value(p));
  return v;
}

Vec3 IntersectionField::gradient(const Vec3& p) const {
  std::size_t best = 0;
  double v = children_[0]->value(p);
  for (std::size_t i = 1; i < children_.size(); ++i) {
    const double vi = children_[i]->value(p);
    if (vi < v) v = vi, best = i;
  }
  return children_[best]->gradient(p);
}

Box3 IntersectionField::bounds() const { return bounds_; }

std::optional<double> IntersectionField::exact_distance(const Vec3& p, double iso) const {
  if (children_.size() > max_operands) return std::nullopt;
  Operand ops[max_operands];
  for (std::size_t i = 0; i < children_.size(); ++i) ops[i] = {children_[i].get(), iso, false};
  return combined_exact_distance(ops, children_.size(), p, false);
}

// ---- difference ------------------------------------------------------------

DifferenceField::DifferenceField(FieldPtr a, FieldPtr b, double threshold)
    : a_(std::move(a)), b_(std::move(b)), threshold_(threshold) {
  if (!a_ || !b_) throw std::invalid_argument("difference: null child");
}

double DifferenceField::value(const Vec3& p) const {
  return std::min(a_->value(p), 2.0 * threshold_ - b_->value(p));
}

Vec3 DifferenceField::gradient(const Vec3& p) const {
  return a_->value(p) <= 2.0 * threshold_ - b_->value(p) ? a_->gradient(p) : -b_->gradient(p);
}

Box3 DifferenceField::bounds() const { return a_->bounds(); }

std::optional<double> DifferenceField::exact_distance(const Vec3& p, double iso) const {
  // a ∖ b at iso is {a >= iso} ∩ {b <= 2c − iso}.
  const Operand ops[2] = {{a_.get(), iso, false}, {b_.get(), 2.0 * threshold_ - iso, true}};
  return combined_exact_distance(ops, 2, p, false);
}

namespace {
// The largest of the children's bounds, or nullopt if one is unknown.
template <typename Get>
std::optional<double> largest(const std::vector<FieldPtr>& children, Get get) {
  std::optional<double> out;
  for (const auto& c : children) {
    const std::optional<double> v = get(*c);
    if (!v) return std::nullopt;
    out = out ? std::max(*out, *v) : *v;
  }
  return out;
}
std::optional<double> lipschitz_of(const Field& f) { return f.lipschitz_bound(); }
std::optional<double> outside_of(const Field& f) { return f.outside_bound(); }
}  // namespace

std::optional<double> UnionField::lipschitz_bound() const { return largest(children_, lipschitz_of); }
// Outside the merged box, p is outside every child's box.
std::optional<double> UnionField::outside_bound() const { return largest(children_, outside_of); }
std::optional<double> IntersectionField::lipschitz_bound() const { return largest(children_, lipschitz_of); }
// Outside the intersected box, p is outside some child's box, and the min is
// at most that child's value there.
std::optional<double> IntersectionField::outside_bound() const { return largest(children_, outside_of); }
std::optional<double> DifferenceField::lipschitz_bound() const { return largest({a_, b_}, lipschitz_of); }
// min(a, 2c - b) <= a, and the bounds are a's.
std::optional<double> DifferenceField::outside_bound() const { return a_->outside_bound(); }

}  // namespace isomesh
