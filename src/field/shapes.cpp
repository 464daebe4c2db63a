#include "isomesh/field/shapes.h"

#include "isomesh/field/csg.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace isomesh {

namespace {
void require_positive(double v, const char* what) {
  if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be positive");
}
}  // namespace

// ---- sphere ----------------------------------------------------------------

SphereField::SphereField(const Vec3& center, double radius) : center_(center), radius_(radius) {
  require_positive(radius, "sphere radius");
}

double SphereField::value(const Vec3& p) const { return radius_ - glm::length(p - center_); }

Vec3 SphereField::gradient(const Vec3& p) const {
  const Vec3 d = p - center_;
  const double len = glm::length(d);
  return len > 0.0 ? -d / len : Vec3(0.0);
}

Box3 SphereField::bounds() const { return {center_ - radius_, center_ + radius_}; }

std::optional<double> SphereField::exact_distance(const Vec3& p, double iso) const {
  // The level set {value = iso} is the sphere of radius r − iso.
  if (!(iso < radius_)) return std::nullopt;
  return std::abs(value(p) - iso);
}

// ---- torus -----------------------------------------------------------------

TorusField::TorusField(const Vec3& center, double major_radius, double minor_radius)
    : center_(center), major_(major_radius), minor_(minor_radius) {
  require_positive(major_radius, "torus major radius");
  require_positive(minor_radius, "torus minor radius");
}

double TorusField::value(const Vec3& p) const {
  const Vec3 d = p - center_;
  const double rho = std::sqrt(d.x * d.x + d.y * d.y);
  const double a = rho - major_;
  return minor_ - std::sqrt(a * a + d.z * d.z);
}

Vec3 TorusField::gradient(const Vec3& p) const {
  const Vec3 d = p - center_;
  const double rho = std::sqrt(d.x * d.x + d.y * d.y);
  const double a = rho - major_;
  const double len = std::sqrt(a * a + d.z * d.z);
  if (len == 0.0) return Vec3(0.0);
  const double radial = rho > 0.0 ? a / (len * rho) : 0.0;
  return -Vec3(radial * d.x, radial * d.y, d.z / len);
}

Box3 TorusField::bounds() const {
  const Vec3 h(major_ + minor_, major_ + minor_, minor_);
  return {center_ - h, center_ + h};
}

std::optional<double> TorusField::exact_distance(const Vec3& p, double iso) const {
  // The level set is the torus of minor radius r − iso, a torus while that
  // lies in (0, R]; the distance to it is |value − iso|.
  const double r = minor_ - iso;
  if (!(r > 0.0 && r <= major_)) return std::nullopt;
  return std::abs(value(p) - iso);
}

// ---- box -------------------------------------------------------------------

BoxField::BoxField(const Vec3& center, const Vec3& half_extents) : center_(center), half_(half_extents) {
  for (int a = 0; a < 3; ++a) require_positive(half_extents[a], "box half extent");
}

double BoxField::value(const Vec3& p) const {
  const Vec3 q = glm::abs(p - center_) - half_;
  const double outside = glm::length(glm::max(q, Vec3(0.0)));
  const double inside = std::min(std::max({q.x, q.y, q.z}), 0.0);
  return -(outside + inside);
}

Vec3 BoxField::gradient(const Vec3& p) const {
  const Vec3 d = p - center_;
  const Vec3 q = glm::abs(d) - half_;
  const Vec3 s(d.x < 0.0 ? -1.0 : 1.0, d.y < 0.0 ? -1.0 : 1.0, d.z < 0.0 ? -1.0 : 1.0);
  const Vec3 pos = glm::max(q, Vec3(0.0));
  const double len = glm::length(pos);
  if (len > 0.0) return -s * pos / len;  // outside: away from the nearest box point
  // Inside: the normal of the nearest face.
  int axis = 0;
  if (q.y > q[axis]) axis = 1;
  if (q.z > q[axis]) axis = 2;
  Vec3 g(0.0);
  g[axis] = -s[axis];
  return g;
}

Box3 BoxField::bounds() const { return {center_ - half_, center_ + half_}; }

std::optional<double> BoxField::exact_distance(const Vec3& p, double iso) const {
  // For iso <= 0 the level set is the box grown by |iso| (a rounded box), whose
  // signed distance is the box's minus |iso|: exact. Shrunk boxes (iso > 0)
  // have sharp corners the offset does not reproduce.
  if (iso > 0.0) return std::nullopt;
  return std::abs(value(p) - iso);
}

// ---- gyroid ----------------------------------------------------------------

GyroidField::GyroidField(const Vec3& center, double size, double cells)
    : center_(center),
      k_(2.0 * std::numbers::pi * cells / size),
      clip_(center, Vec3(0.5 * size)) {
  require_positive(size, "gyroid size");
  require_positive(cells, "gyroid cells");
}

double GyroidField::gyroid_value(const Vec3& p) const {
  const Vec3 x = k_ * (p - center_);
  const double sx = std::sin(x.x), cx = std::cos(x.x);
  const double sy = std::sin(x.y), cy = std::cos(x.y);
  const double sz = std::sin(x.z), cz = std::cos(x.z);
  return (sx * cy + sy * cz + sz * cx) / k_;
}

Vec3 GyroidField::gyroid_gradient(const Vec3& p) const {
  const Vec3 x = k_ * (p - center_);
  const double sx = std::sin(x.x), cx = std::cos(x.x);
  const double sy = std::sin(x.y), cy = std::cos(x.y);
  const double sz = std::sin(x.z), cz = std::cos(x.z);
  // d/dx of g/k with g(kx): the k's cancel.
  return {cx * cy - sz * sx, cy * cz - sx * sy, cz * cx - sy * sz};
}

double GyroidField::value(const Vec3& p) const { return std::min(gyroid_value(p), clip_.value(p)); }

Vec3 GyroidField::gradient(const Vec3& p) const {
  return gyroid_value(p) <= clip_.value(p) ? gyroid_gradient(p) : clip_.gradient(p);
}

Box3 GyroidField::bounds() const { return clip_.bounds(); }

std::optional<double> GyroidField::lipschitz_bound() const { return std::sqrt(6.0); }

// ---- Marschner–Lobb --------------------------------------------------------

MarschnerLobbField::MarschnerLobbField(double fm, double alpha, double iso)
    : fm_(fm), alpha_(alpha), iso_(iso) {
  require_positive(fm, "Marschner-Lobb fM");
  if (!(alpha >= 0.0)) throw std::invalid_argument("Marschner-Lobb alpha must be >= 0");
}

double MarschnerLobbField::rho(const Vec3& p) const {
  constexpr double pi = std::numbers::pi;
  const double r = std::sqrt(p.x * p.x + p.y * p.y);
  const double rho_r = std::cos(2.0 * pi * fm_ * std::cos(0.5 * pi * r));
  return (1.0 - std::sin(0.5 * pi * p.z) + alpha_ * (1.0 + rho_r)) / (2.0 * (1.0 + alpha_));
}

Vec3 MarschnerLobbField::rho_gradient(const Vec3& p) const {
  constexpr double pi = std::numbers::pi;
  const double denom = 2.0 * (1.0 + alpha_);
  const double r = std::sqrt(p.x * p.x + p.y * p.y);
  // ρr'(r) = sin(2π fM cos(πr/2)) · 2π fM · sin(πr/2) · π/2; ρr'(r)/r stays
  // finite at r = 0 (sin(πr/2)/r → π/2), so evaluate it as such.
  const double half = 0.5 * pi * r;
  const double sinc = r > 1e-12 ? std::sin(half) / r : 0.5 * pi;
  const double drho_r_over_r = std::sin(2.0 * pi * fm_ * std::cos(half)) * 2.0 * pi * fm_ * sinc * 0.5 * pi;
  const double radial = alpha_ * drho_r_over_r / denom;
  return {radial * p.x, radial * p.y, -0.5 * pi * std::cos(0.5 * pi * p.z) / denom};
}

namespace {
bool in_unit_cube(const Vec3& p) { return std::abs(p.x) <= 1.0 && std::abs(p.y) <= 1.0 && std::abs(p.z) <= 1.0; }
// Distance from a point outside [−1, 1]³ to the cube, and its gradient.
Vec3 unit_cube_excess(const Vec3& p) { return glm::max(glm::abs(p) - 1.0, Vec3(0.0)); }
}  // namespace

double MarschnerLobbField::value(const Vec3& p) const {
  const double v = rho(p);
  if (in_unit_cube(p)) return v;
  return std::min(v, iso_ - glm::length(unit_cube_excess(p)));
}

Vec3 MarschnerLobbField::gradient(const Vec3& p) const {
  if (in_unit_cube(p)) return rho_gradient(p);
  const Vec3 e = unit_cube_excess(p);
  const double d = glm::length(e);
  if (rho(p) <= iso_ - d) return rho_gradient(p);
  // −∇d: towards the cube.
  const Vec3 s(p.x < 0.0 ? -1.0 : 1.0, p.y < 0.0 ? -1.0 : 1.0, p.z < 0.0 ? -1.0 : 1.0);
  return -s * e / d;
}

Box3 MarschnerLobbField::bounds() const { return Box3::cube(1.0); }

// ---- double torus ----------------------------------------------------------

FieldPtr make_double_torus(const Vec3& center, double offset, double major_radius, double minor_radius) {
  const Vec3 dx(offset, 0.0, 0.0);
  return std::make_shared<UnionField>(std::vector<FieldPtr>{
      std::make_shared<TorusField>(center - dx, major_radius, minor_radius),
      std::make_shared<TorusField>(center + dx, major_radius, minor_radius)});
}

}  // namespace isomesh
