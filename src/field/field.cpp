#include "isomesh/field/field.h"

namespace isomesh {

Vec3 finite_difference_gradient(const Field& f, const Vec3& p, double h) {
  Vec3 g;
  for (int a = 0; a < 3; ++a) {
    Vec3 d(0.0);
    d[a] = h;
    g[a] = (f.value(p + d) - f.value(p - d)) / (2.0 * h);
  }
  return g;
}

Vec3 Field::gradient(const Vec3& p) const {
  const Box3 b = bounds();
  const double scale =
      is_finite_box(b) ? std::max({b.size().x, b.size().y, b.size().z, 1e-12}) : 1.0;
  return finite_difference_gradient(*this, p, 1e-6 * scale);
}

std::optional<double> Field::exact_distance(const Vec3&, double) const { return std::nullopt; }
std::optional<double> Field::lipschitz_bound() const { return std::nullopt; }
std::optional<double> Field::outside_bound() const { return std::nullopt; }

}  // namespace isomesh
