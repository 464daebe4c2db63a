#pragma once
// Densities with known optics for the render tests, and image comparison.
#include "isomesh/field/field.h"
#include "isomesh/render/image.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace isomesh::test {

// `density` inside `inner`, 0 elsewhere in `outer` (the bounds).
class SlabField final : public Field {
 public:
  SlabField(const Box3& inner, const Box3& outer, double density) : inner_(inner), outer_(outer), density_(density) {}
  double value(const Vec3& p) const override { return inner_.contains(p) ? density_ : 0.0; }
  Box3 bounds() const override { return outer_; }

 private:
  Box3 inner_, outer_;
  double density_;
};

// `density` inside the ball, 0 outside; bounds: the ball's box grown by `pad`.
class BallField final : public Field {
 public:
  BallField(const Vec3& c, double r, double density, double pad = 0.0) : c_(c), r_(r), density_(density), pad_(pad) {}
  double value(const Vec3& p) const override { return glm::length(p - c_) <= r_ ? density_ : 0.0; }
  Box3 bounds() const override { return {c_ - Vec3(r_ + pad_), c_ + Vec3(r_ + pad_)}; }

 private:
  Vec3 c_;
  double r_, density_, pad_;
};

// A smooth (C²) bump (1 − |p − c|²/r²)³ inside the ball, 0 outside; bounds: `box`.
class BumpField final : public Field {
 public:
  BumpField(const Vec3& c, double r, const Box3& box) : c_(c), r_(r), box_(box) {}
  double value(const Vec3& p) const override {
    const Vec3 d = p - c_;
    const double q = 1.0 - glm::dot(d, d) / (r_ * r_);
    return q > 0.0 ? q * q * q : 0.0;
  }
  Box3 bounds() const override { return box_; }

 private:
  Vec3 c_;
  double r_;
  Box3 box_;
};

// Another field seen through other bounds (a small scene in a big box).
class ReboundedField final : public Field {
 public:
  ReboundedField(const Field& f, const Box3& box) : f_(f), box_(box) {}
  double value(const Vec3& p) const override { return f_.value(p); }
  Box3 bounds() const override { return box_; }

 private:
  const Field& f_;
  Box3 box_;
};

// Largest difference of any RGBA channel.
inline float max_channel_difference(const ColorImage& a, const ColorImage& b) {
  float m = 0.0f;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(a.data()[i][c] - b.data()[i][c]));
  return m;
}

}  // namespace isomesh::test
