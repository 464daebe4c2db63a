#pragma once
// Analytic shapes. Sphere, torus and box are exact signed distances, stored
// negated (positive inside, surface at 0), so |value| is the distance to the
// surface at iso 0. The gyroid and the Marschner–Lobb function are not
// distances; distance_to_surface() projects onto them by Newton's method.
#include "isomesh/field/field.h"

namespace isomesh {

// r - |p - c|.
class SphereField final : public Field {
 public:
  SphereField(const Vec3& center, double radius);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override { return 1.0; }
  std::optional<double> outside_bound() const override { return 0.0; }

  const Vec3& center() const { return center_; }
  double radius() const { return radius_; }

 private:
  Vec3 center_;
  double radius_;
};

// Torus around the z axis through `center`: r - |(sqrt(x²+y²) - R, z)|.
class TorusField final : public Field {
 public:
  TorusField(const Vec3& center, double major_radius, double minor_radius);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override { return 1.0; }
  std::optional<double> outside_bound() const override { return 0.0; }

 private:
  Vec3 center_;
  double major_;
  double minor_;
};

// Axis-aligned box: the negated exact signed distance
// -( |max(q, 0)| + min(max(qx, qy, qz), 0) ), q = |p - c| - h.
class BoxField final : public Field {
 public:
  BoxField(const Vec3& center, const Vec3& half_extents);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  std::optional<double> exact_distance(const Vec3& p, double iso) const override;
  std::optional<double> lipschitz_bound() const override { return 1.0; }
  std::optional<double> outside_bound() const override { return 0.0; }

 private:
  Vec3 center_;
  Vec3 half_;
};

// Gyroid sin(kx)cos(ky) + sin(ky)cos(kz) + sin(kz)cos(kx) (x relative to the
// centre), divided by k so that it is roughly a distance near its surface,
// intersected (min) with the cube of edge `size` around `center` so that the
// surface closes. k = 2π·cells/size: `cells` periods across the cube.
class GyroidField final : public Field {
 public:
  GyroidField(const Vec3& center, double size, double cells);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;
  // |∇(g/k)| <= √6 (each component is a dot product of two vectors of
  // lengths 1 and at most √2), and the clip box is a distance: √6.
  std::optional<double> lipschitz_bound() const override;
  std::optional<double> outside_bound() const override { return 0.0; }

  // The unclipped gyroid term g(x)/k and its gradient.
  double gyroid_value(const Vec3& p) const;
  Vec3 gyroid_gradient(const Vec3& p) const;

 private:
  Vec3 center_;
  double k_;
  BoxField clip_;
};

// The Marschner–Lobb test signal (S. R. Marschner, R. J. Lobb, "An evaluation
// of reconstruction filters for volume rendering", IEEE Visualization 1994):
//   ρ(x,y,z) = (1 − sin(πz/2) + α(1 + ρr(√(x²+y²)))) / (2(1+α)),
//   ρr(r) = cos(2π fM cos(πr/2)),
// defined on [−1,1]³ and meshed at iso 0.5. Inside the cube the value is ρ
// exactly. Outside it the value is min(ρ, iso − d) with d the distance to the
// cube, so the field stays below `iso` outside its bounds and the surface
// closes at the cube faces.
class MarschnerLobbField final : public Field {
 public:
  explicit MarschnerLobbField(double fm = 6.0, double alpha = 0.25, double iso = 0.5);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;

  // ρ itself, unclipped, and its gradient.
  double rho(const Vec3& p) const;
  Vec3 rho_gradient(const Vec3& p) const;

 private:
  double fm_;
  double alpha_;
  double iso_;
};

// The union (max) of two tori around z, of major radius R and minor radius r,
// centred at center ± (offset, 0, 0). With the defaults (offset 0.25, R 0.3,
// r 0.1) the centre circles cross twice and the tubes overlap along the whole
// lens between them (lens half-width R − offset = 0.05 < r), so the solid tori
// meet in one contractible blob: χ(solid) = 0 + 0 − 1, the surface has χ = −2,
// genus 2. The result is a UnionField of two TorusFields.
FieldPtr make_double_torus(const Vec3& center = Vec3(0.0), double offset = 0.25,
                           double major_radius = 0.3, double minor_radius = 0.1);

}  // namespace isomesh
