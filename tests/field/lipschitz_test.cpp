// Field::lipschitz_bound() and Field::outside_bound(): the sparse voxelizer
// discards boxes on their word, so a bound that is too small loses surface.
// Checked on random pairs of points (slopes) and random points outside the
// bounds (values), and that the fields without a cheap exact bound say so.
#include "field_test_support.h"

#include "isomesh/field/bias_gain.h"
#include "isomesh/field/csg.h"
#include "isomesh/field/hypertexture.h"
#include "isomesh/field/noise_field.h"
#include "isomesh/field/scene.h"
#include "isomesh/field/shapes.h"
#include "isomesh/field/transform.h"

#include <glm/geometric.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace isomesh {
namespace {

struct Named {
  std::string name;
  FieldPtr field;
};

std::vector<Named> bounded_fields() {
  auto sphere = std::make_shared<SphereField>(Vec3(0.1, -0.2, 0.05), 0.5);
  auto box = std::make_shared<BoxField>(Vec3(0.3, 0.0, 0.0), Vec3(0.2, 0.3, 0.1));
  auto torus = std::make_shared<TorusField>(Vec3(0.0), 0.5, 0.15);
  return {
      {"sphere", sphere},
      {"torus", torus},
      {"box", box},
      {"gyroid", std::make_shared<GyroidField>(Vec3(0.0), 2.0, 2.0)},
      {"union", std::make_shared<UnionField>(std::vector<FieldPtr>{sphere, box})},
      {"intersection", std::make_shared<IntersectionField>(std::vector<FieldPtr>{sphere, torus})},
      {"difference", std::make_shared<DifferenceField>(sphere, box, 0.0)},
      {"translate", std::make_shared<TranslateField>(torus, Vec3(0.4, -0.3, 0.2))},
      {"rotate", std::make_shared<RotateField>(box, Vec3(1.0, 2.0, -0.5), 0.7)},
      {"scale values", std::make_shared<ScaleField>(torus, 2.5, true)},
      {"scale positions only", std::make_shared<ScaleField>(sphere, 0.4, false)},
      {"scene csg", builtin_scene("csg").field},
      {"scene double-torus", builtin_scene("double-torus").field},
  };
}

TEST(LipschitzBound, HoldsOnRandomPairs) {
  for (const Named& f : bounded_fields()) {
    SCOPED_TRACE(f.name);
    const std::optional<double> l = f.field->lipschitz_bound();
    ASSERT_TRUE(l.has_value());
    test::PointSampler points(17);
    const Box3 region = test::grown(f.field->bounds(), 0.5);
    double largest_slope = 0.0;
    for (int n = 0; n < 20000; ++n) {
      const Vec3 p = points.in(region);
      // Near pairs find the steepest slope, far ones check the global claim.
      const double reach = n % 2 ? 1e-3 : 0.5;
      const Vec3 q = p + reach * (points.in(Box3::cube(1.0)));
      const double d = glm::length(p - q);
      if (d == 0.0) continue;
      const double slope = std::abs(f.field->value(p) - f.field->value(q)) / d;
      largest_slope = std::max(largest_slope, slope);
      ASSERT_LE(slope, *l * (1.0 + 1e-9)) << "at p = " << p.x << " " << p.y << " " << p.z;
    }
    // The bound is not wildly loose: some pair comes within 60% of it.
    EXPECT_GE(largest_slope, 0.6 * *l);
  }
}

TEST(LipschitzBound, ScalesWithTheTransform) {
  auto sphere = std::make_shared<SphereField>(Vec3(0.0), 0.5);
  EXPECT_DOUBLE_EQ(*ScaleField(sphere, 4.0, true).lipschitz_bound(), 1.0);
  EXPECT_DOUBLE_EQ(*ScaleField(sphere, 4.0, false).lipschitz_bound(), 0.25);
  EXPECT_DOUBLE_EQ(*GyroidField(Vec3(0.0), 2.0, 2.0).lipschitz_bound(), std::sqrt(6.0));
}

TEST(LipschitzBound, UnknownWhereNotCheapAndExact) {
  const NoiseField noise(NoiseKind::fbm, 1, 3.0, 4);
  EXPECT_FALSE(noise.lipschitz_bound());
  EXPECT_FALSE(builtin_scene("cloud").field->lipschitz_bound());
  EXPECT_FALSE(builtin_scene("fire").field->lipschitz_bound());
  EXPECT_FALSE(builtin_scene("noisy-sphere").field->lipschitz_bound());
  EXPECT_FALSE(builtin_scene("marschner-lobb").field->lipschitz_bound());  // a step at the cube's faces
  // A union with one unknown child is unknown.
  auto sphere = std::make_shared<SphereField>(Vec3(0.0), 0.5);
  EXPECT_FALSE(UnionField({sphere, builtin_scene("cloud").field}).lipschitz_bound());
}

TEST(OutsideBound, HoldsOutsideTheBounds) {
  std::vector<Named> fields = bounded_fields();
  fields.push_back({"cloud", builtin_scene("cloud").field});
  fields.push_back({"fire", builtin_scene("fire").field});
  auto noise = std::make_shared<NoiseField>(NoiseKind::fbm, 2, 2.0, 3);
  fields.push_back({"sphere and noise", std::make_shared<IntersectionField>(std::vector<FieldPtr>{
                                             std::make_shared<SphereField>(Vec3(0.0), 0.5), noise})});
  fields.push_back({"bias-gain of cloud", std::make_shared<BiasGainField>(builtin_scene("cloud").field, 0.3, 0.7)});
  for (const Named& f : fields) {
    SCOPED_TRACE(f.name);
    const std::optional<double> b = f.field->outside_bound();
    ASSERT_TRUE(b.has_value());
    const Box3 bounds = f.field->bounds();
    test::PointSampler points(5);
    const Box3 region = test::grown(bounds, 1.0);
    int checked = 0;
    for (int n = 0; n < 20000; ++n) {
      const Vec3 p = points.in(region);
      bool outside = false;
      for (int a = 0; a < 3; ++a) outside = outside || p[a] < bounds.lo[a] || p[a] > bounds.hi[a];
      if (!outside) continue;
      ++checked;
      ASSERT_LE(f.field->value(p), *b) << "at p = " << p.x << " " << p.y << " " << p.z;
    }
    EXPECT_GT(checked, 10000);
  }
  EXPECT_EQ(*NoiseField(NoiseKind::perlin).outside_bound(), -std::numeric_limits<double>::infinity());
  EXPECT_FALSE(builtin_scene("noisy-sphere").field->outside_bound());
}

}  // namespace
}  // namespace isomesh
