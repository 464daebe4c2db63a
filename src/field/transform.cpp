#include "isomesh/field/transform.h"

#include <cmath>
#include <stdexcept>

namespace isomesh {

namespace {
void check_child(const FieldPtr& child, const char* what) {
  if (!child) throw std::invalid_argument(std::string(what) + ": null child");
}
}  // namespace

// ---- translate -------------------------------------------------------------

TranslateField::TranslateField(FieldPtr child, const Vec3& offset) : child_(std::move(child)), offset_(offset) {
  check_child(child_, "translate");
}

double TranslateField::value(const Vec3& p) const { return child_->value(p - offset_); }
Vec3 TranslateField::gradient(const Vec3& p) const { return child_->gradient(p - offset_); }

Box3 TranslateField::bounds() const {
  const Box3 b = child_->bounds();
  if (b.empty()) return b;
  return {b.lo + offset_, b.hi + offset_};
}

std::optional<double> TranslateField::exact_distance(const Vec3& p, double iso) const {
  return child_->exact_distance(p - offset_, iso);
}

// ---- scale -----------------------------------------------------------------

ScaleField::ScaleField(FieldPtr child, double factor, bool scale_values)
    : child_(std::move(child)),
      factor_(factor),
      inverse_(1.0 / factor),
      value_scale_(scale_values ? factor : 1.0) {
  check_child(child_, "scale");
  if (!(factor > 0.0) || !std::isfinite(factor)) throw std::invalid_argument("scale factor must be positive");
}

double ScaleField::value(const Vec3& p) const { return value_scale_ * child_->value(p * inverse_); }

Vec3 ScaleField::gradient(const Vec3& p) const {
  return (value_scale_ * inverse_) * child_->gradient(p * inverse_);
}

Box3 ScaleField::bounds() const {
  const Box3 b = child_->bounds();
  if (b.empty()) return b;
  return {b.lo * factor_, b.hi * factor_};
}

std::optional<double> ScaleField::exact_distance(const Vec3& p, double iso) const {
  // {v·f(p/s) = iso} is s times {f = iso/v}.
  const auto d = child_->exact_distance(p * inverse_, iso / value_scale_);
  if (!d) return std::nullopt;
  return factor_ * *d;
}

// ---- rotate ----------------------------------------------------------------

RotateField::RotateField(FieldPtr child, const Vec3& axis, double radians) : child_(std::move(child)) {
  check_child(child_, "rotate");
  const double len = glm::length(axis);
  if (!(len > 0.0) || !std::isfinite(len)) throw std::invalid_argument("rotation axis must be non-zero");
  const Vec3 u = axis / len;
  // Rodrigues: R = cos θ I + sin θ [u]× + (1 − cos θ) u uᵀ (glm is column-major: m[col][row]).
  const double c = std::cos(radians), s = std::sin(radians), t = 1.0 - c;
  glm::dmat3 r;
  r[0][0] = c + t * u.x * u.x;
  r[0][1] = t * u.x * u.y + s * u.z;
  r[0][2] = t * u.x * u.z - s * u.y;
  r[1][0] = t * u.x * u.y - s * u.z;
  r[1][1] = c + t * u.y * u.y;
  r[1][2] = t * u.y * u.z + s * u.x;
  r[2][0] = t * u.x * u.z + s * u.y;
  r[2][1] = t * u.y * u.z - s * u.x;
  r[2][2] = c + t * u.z * u.z;
  rotation_ = r;
  inverse_ = glm::transpose(r);

  const Box3 b = child_->bounds();
  if (b.empty()) {
    bounds_ = b;
  } else if (!is_finite_box(b)) {
    bounds_ = unbounded_box();  // an infinite extent turns onto every axis
  } else {
    for (int corner = 0; corner < 8; ++corner) {
      const Vec3 q((corner & 1) ? b.hi.x : b.lo.x, (corner & 2) ? b.hi.y : b.lo.y,
                   (corner & 4) ? b.hi.z : b.lo.z);
      bounds_.expand(rotation_ * q);
    }
  }
}

double RotateField::value(const Vec3& p) const { return child_->value(inverse_ * p); }
Vec3 RotateField::gradient(const Vec3& p) const { return rotation_ * child_->gradient(inverse_ * p); }
Box3 RotateField::bounds() const { return bounds_; }

std::optional<double> RotateField::exact_distance(const Vec3& p, double iso) const {
  return child_->exact_distance(inverse_ * p, iso);
}

// Rigid motions keep distances; the transformed bounds hold the child's.
std::optional<double> TranslateField::lipschitz_bound() const { return child_->lipschitz_bound(); }
std::optional<double> TranslateField::outside_bound() const { return child_->outside_bound(); }
std::optional<double> RotateField::lipschitz_bound() const { return child_->lipschitz_bound(); }
std::optional<double> RotateField::outside_bound() const { return child_->outside_bound(); }
// v·f(p/s): the slope scales by v/s, the values by v (> 0).
std::optional<double> ScaleField::lipschitz_bound() const {
  const std::optional<double> l = child_->lipschitz_bound();
  if (!l) return std::nullopt;
  return *l * value_scale_ * inverse_;
}
std::optional<double> ScaleField::outside_bound() const {
  const std::optional<double> b = child_->outside_bound();
  if (!b) return std::nullopt;
  return *b * value_scale_;
}

}  // namespace isomesh
