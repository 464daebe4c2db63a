#pragma once
// A scalar field f(x) over space: its value, gradient and bounds.
//
// Convention: "inside" is where f >= iso (densities, CT values). Signed distance
// fields are stored negated (positive inside) so that iso 0 is their surface.
// bounds() is the box outside which the field stays on the outside of its
// surface (constant for densities; for negated distances, below the value on
// the box). Voxelizers sample only inside bounds() plus one voxel of margin.
#include "isomesh/core/vec.h"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>

namespace isomesh {

class Field {
 public:
  virtual ~Field() = default;
  virtual double value(const Vec3& p) const = 0;
  // Analytic where the field can give it; the default is central differences.
  virtual Vec3 gradient(const Vec3& p) const;
  virtual Box3 bounds() const = 0;

  // The exact Euclidean distance from p to the surface {value = iso}, for the
  // fields that know it (negated signed distances: sphere, torus, box, their
  // rigid and uniformly scaled copies, and CSG of them where it is provably
  // exact); std::nullopt otherwise. Not for hot loops: see
  // surface_distance.h for the function that accuracy checks should call.
  virtual std::optional<double> exact_distance(const Vec3& p, double iso) const;

  // For proving that a box holds no surface (the sparse voxelizer): a
  // Lipschitz constant of value() over all space, |f(p) - f(q)| <= L |p - q|,
  // where a cheap exact one is known (negated distances: 1; CSG, rigid and
  // uniformly scaled copies of such; the gyroid); std::nullopt otherwise
  // (noise, densities shaped by bias and gain).
  virtual std::optional<double> lipschitz_bound() const;
  // An upper bound of value() at every point outside bounds() (-infinity when
  // bounds() is all space); std::nullopt when not known.
  virtual std::optional<double> outside_bound() const;
};

using FieldPtr = std::shared_ptr<const Field>;

// Central-difference gradient of any field with step h (used by the default).
Vec3 finite_difference_gradient(const Field& f, const Vec3& p, double h);

// The box of all space, for fields that are not confined (noise); a scene
// made of such a field must give its own bounds.
inline Box3 unbounded_box() {
  return {Vec3(-std::numeric_limits<double>::infinity()), Vec3(std::numeric_limits<double>::infinity())};
}
// True if the box is non-empty and finite on every axis.
inline bool is_finite_box(const Box3& b) {
  if (b.empty()) return false;
  for (int a = 0; a < 3; ++a)
    if (!(std::abs(b.lo[a]) < std::numeric_limits<double>::infinity()) ||
        !(std::abs(b.hi[a]) < std::numeric_limits<double>::infinity()))
      return false;
  return true;
}

}  // namespace isomesh
