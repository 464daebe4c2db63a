// The accuracy of a rendering's hits against the true surface: the reference
// hit mask equals the analytic ray-sphere answer, and hit points moved off the
// sphere by a known amount, normals turned by a known angle and hits removed
// from known pixels give exactly those figures.
#include "isomesh/render/hit_accuracy.h"

#include "isomesh/core/parallel.h"
#include "isomesh/field/shapes.h"
#include "isomesh/render/iso_marcher.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isomesh {
namespace {

// The sphere without its exact distance, so the measures take the closest-point
// search and the reference the fine-step march.
class HiddenDistanceSphere final : public Field {
 public:
  HiddenDistanceSphere(const Vec3& c, double r) : s_(c, r) {}
  double value(const Vec3& p) const override { return s_.value(p); }
  Vec3 gradient(const Vec3& p) const override { return s_.gradient(p); }
  Box3 bounds() const override { return s_.bounds(); }

 private:
  SphereField s_;
};

const Vec3 kCenter{0.1, -0.05, 0.02};
constexpr double kRadius = 0.6;

// b² − c of the ray-sphere quadratic (the ray meets the sphere where it is >= 0), and the half chord.
double discriminant(const Ray& ray) {
  const Vec3 oc = ray.origin - kCenter;
  const double b = glm::dot(oc, ray.direction);
  return b * b - (glm::dot(oc, oc) - kRadius * kRadius);
}

TEST(HitAccuracy, ReferenceHitsAreTheAnalyticRaySphereAnswer) {
  const SphereField sphere(kCenter, kRadius);
  const HiddenDistanceSphere hidden(kCenter, kRadius);
  const Camera cam = frame_bounds(sphere.bounds(), 80, 64);
  const double fine = 1e-3;
  const HitMask traced = reference_hits(sphere, 0.0, cam, fine);
  const HitMask marched = reference_hits(hidden, 0.0, cam, fine);
  std::size_t hits = 0, misses = 0, grazing = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      const double disc = discriminant(cam.pixel_ray(x, y));
      const bool analytic = disc >= 0.0;
      EXPECT_EQ(traced.at(x, y) != 0, analytic) << x << " " << y << " " << disc;
      // The fine-step march can miss a chord 2·sqrt(disc) shorter than its step.
      if (analytic && 2.0 * std::sqrt(disc) < fine) {
        ++grazing;
        continue;
      }
      EXPECT_EQ(marched.at(x, y) != 0, analytic) << x << " " << y;
      hits += analytic;
      misses += !analytic;
    }
  EXPECT_GT(hits, 800u);
  EXPECT_GT(misses, 1000u);
  EXPECT_LT(grazing, 3u);
}

TEST(HitAccuracy, FiguresOfKnownOffsetsTurnsAndMissingHits) {
  const SphereField sphere(kCenter, kRadius);
  const HiddenDistanceSphere hidden(kCenter, kRadius);
  const Camera cam = frame_bounds(sphere.bounds(), 72, 60);
  IsoMarchOptions opt;
  opt.voxel_size = 1.2 / 64.0;
  SurfaceImages img = march_isosurface(sphere, cam, opt);
  const HitMask ref = reference_hits(sphere, 0.0, cam, 1e-3);

  // Unchanged: the marcher on the field itself is within its tolerance plus float rounding.
  const HitAccuracy exact = measure_hit_accuracy(img, cam, sphere, 0.0, &ref);
  ASSERT_GT(exact.hits, 700u);
  EXPECT_EQ(exact.pixels, 72u * 60u);
  EXPECT_EQ(exact.reference_hits, exact.hits + exact.disagreements);  // only grazing rays can be missed
  EXPECT_LT(exact.disagreements, 10u);
  EXPECT_LT(exact.max_distance, 2e-6);
  EXPECT_LT(exact.mean_normal_degrees, 1e-3);

  // Every hit pushed 0.01 further along its ray, its normal turned by 10°, and
  // the hits of the first 7 hit pixels removed; the expected figures computed
  // here from the sphere's closed form.
  const double push = 0.01, turn = 10.0 * std::numbers::pi / 180.0;
  double sum = 0.0, worst = 0.0;
  std::size_t kept = 0, removed = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      if (!img.hit(x, y)) continue;
      if (removed < 7) {
        img.depth.at(x, y) = kNoDepth;
        img.normal.at(x, y) = glm::vec3(0.0f);
        ++removed;
        continue;
      }
      const Ray ray = cam.pixel_ray(x, y);
      img.depth.at(x, y) = float(double(img.depth.at(x, y)) + push);
      const Vec3 p = ray.at(double(img.depth.at(x, y)));
      const double d = std::abs(glm::length(p - kCenter) - kRadius);
      sum += d;
      worst = std::max(worst, d);
      ++kept;
      const Vec3 n = glm::normalize(p - kCenter);
      const Vec3 u = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? Vec3(1.0, 0.0, 0.0) : Vec3(0.0, 1.0, 0.0)));
      img.normal.at(x, y) = glm::vec3(std::cos(turn) * n + std::sin(turn) * u);
    }
  std::size_t covered = 0;  // by the rendering or the reference
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) covered += img.hit(x, y) || ref.at(x, y);
  for (const Field* truth : {static_cast<const Field*>(&sphere), static_cast<const Field*>(&hidden)}) {
    const HitAccuracy a = measure_hit_accuracy(img, cam, *truth, 0.0, &ref);
    EXPECT_EQ(a.hits, kept);
    EXPECT_EQ(a.disagreements, exact.disagreements + 7u);
    // The closest-point search finds the sphere's nearest point to 1e-9.
    EXPECT_NEAR(a.mean_distance, sum / double(kept), 1e-9);
    EXPECT_NEAR(a.max_distance, worst, 1e-9);
    EXPECT_GT(a.mean_distance, 0.5 * push);  // pushes along grazing rays count less
    // Normals turned by 10° (the point's own normal; float normals).
    EXPECT_NEAR(a.mean_normal_degrees, 10.0, 1e-4);
    EXPECT_NEAR(a.disagreement_fraction(), double(a.disagreements) / double(covered), 1e-15);
  }
  // Without a reference: no disagreements, the same distances.
  const HitAccuracy alone = measure_hit_accuracy(img, cam, sphere, 0.0);
  EXPECT_EQ(alone.disagreements, 0u);
  EXPECT_EQ(alone.reference_hits, 0u);
  EXPECT_NEAR(alone.mean_distance, sum / double(kept), 1e-12);
}

TEST(HitAccuracy, SameFiguresWhateverTheThreadCount) {
  const TorusField torus(Vec3(0.0), 0.5, 0.2);
  const Camera cam = frame_bounds(torus.bounds(), 64, 48);
  IsoMarchOptions opt;
  opt.voxel_size = 1.4 / 32.0;
  opt.step_voxels = 2.0;
  const SurfaceImages img = march_isosurface(torus, cam, opt);
  HitMask one_mask;
  HitAccuracy one;
  {
    ThreadLimit limit(1);
    one_mask = reference_hits(torus, 0.0, cam, 1e-3);
    one = measure_hit_accuracy(img, cam, torus, 0.0, &one_mask);
  }
  const HitMask all_mask = reference_hits(torus, 0.0, cam, 1e-3);
  const HitAccuracy all = measure_hit_accuracy(img, cam, torus, 0.0, &all_mask);
  EXPECT_GT(one.hits, 300u);
  EXPECT_TRUE(std::equal(one_mask.data(), one_mask.data() + one_mask.size(), all_mask.data()));
  EXPECT_EQ(one.mean_distance, all.mean_distance);
  EXPECT_EQ(one.mean_normal_degrees, all.mean_normal_degrees);
  EXPECT_EQ(one.disagreements, all.disagreements);
}

}  // namespace
}  // namespace isomesh
