// Iso mode on analytic fields: depth equal to the ray-sphere distance within
// the refinement tolerance, normals equal to the sphere's, misses where the
// ray misses, a hit at entry for a ray that starts inside, and the same image
// whatever the thread count.
#include "isomesh/render/iso_marcher.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/field/shapes.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <vector>

namespace isomesh {
namespace {

// The nearest t >= 0 where the ray meets the sphere and the chord length; false if it misses.
bool ray_sphere(const Ray& ray, const Vec3& c, double r, double& t, double& chord) {
  const Vec3 oc = ray.origin - c;
  const double b = glm::dot(oc, ray.direction), disc = b * b - (glm::dot(oc, oc) - r * r);
  if (disc < 0.0) return false;
  t = -b - std::sqrt(disc);
  chord = 2.0 * std::sqrt(disc);
  return true;
}

struct SphereScene {
  Vec3 center{0.1, -0.05, 0.02};
  double radius = 0.6;
  SphereField field{center, radius};
  double voxel = 1.2 / 64.0;
  IsoMarchOptions options() const {
    IsoMarchOptions o;
    o.iso = 0.0;
    o.voxel_size = voxel;
    return o;
  }
};

TEST(IsoMarcher, DepthAndNormalsOfASphereAreTheAnalyticOnes) {
  const SphereScene s;
  const IsoMarchOptions opt = s.options();
  const Camera cam = frame_bounds(s.field.bounds(), 96, 72);
  const SurfaceImages img = march_isosurface(s.field, cam, opt);
  ASSERT_EQ(img.depth.width(), 96);
  ASSERT_EQ(img.depth.height(), 72);
  const double tolerance = opt.tolerance_voxels * s.voxel;
  std::size_t hits = 0, misses = 0, grazing = 0, grazing_hits = 0;
  double worst_depth = 0.0, worst_normal = 0.0;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x) {
      const Ray ray = cam.pixel_ray(x, y);
      double t = 0.0, chord = 0.0;
      const bool analytic = ray_sphere(ray, s.center, s.radius, t, chord);
      if (!analytic) {
        EXPECT_FALSE(img.hit(x, y)) << x << " " << y;
        EXPECT_EQ(img.color.at(x, y), glm::vec4(0.0f));
        EXPECT_EQ(img.normal.at(x, y), glm::vec3(0.0f));
        ++misses;
        continue;
      }
      // A chord shorter than a step can fall between two samples.
      if (chord < 2.0 * opt.step_voxels * s.voxel) {
        ++grazing;
        grazing_hits += img.hit(x, y);
        continue;
      }
      ASSERT_TRUE(img.hit(x, y)) << x << " " << y;
      ++hits;
      worst_depth = std::max(worst_depth, std::abs(double(img.depth.at(x, y)) - t));
      const Vec3 n = glm::normalize(ray.at(t) - s.center);
      worst_normal = std::max(worst_normal, glm::length(n - Vec3(img.normal.at(x, y))));
      EXPECT_EQ(img.color.at(x, y).a, 1.0f);
    }
  // Both kinds of pixel are there, and the framing keeps the sphere whole.
  EXPECT_GT(hits, 1000u);
  EXPECT_GT(misses, 1000u);
  EXPECT_LT(grazing, 40u);
  // The depth is stored as float: its rounding (about 2e-7 here) adds to the bracket's half width.
  EXPECT_LT(worst_depth, 0.5 * tolerance + 4e-7);
  // The point is off by at most half the tolerance along the ray, which turns
  // the normal by at most that over the radius (1.6e-6); plus float rounding.
  EXPECT_LT(worst_normal, 2e-6);
  // Every hit is one of the pixels counted above: none off the sphere.
  EXPECT_EQ(img.hit_count(), hits + grazing_hits);
}

TEST(IsoMarcher, ARayStartingInsideHitsAtEntry) {
  const SphereScene s;
  const IsoMarchOptions opt = s.options();
  // From the centre: the bounds' entry is the origin itself, which is inside.
  const auto from_centre = first_iso_crossing(s.field, Ray{s.center, Vec3(0.0, 0.0, 1.0)}, opt);
  ASSERT_TRUE(from_centre);
  EXPECT_EQ(from_centre->t, 0.0);
  // From outside the bounds, through the sphere: the front surface, not the back.
  const auto through = first_iso_crossing(s.field, Ray{s.center + Vec3(0.0, 0.0, 5.0), Vec3(0.0, 0.0, -1.0)}, opt);
  ASSERT_TRUE(through);
  EXPECT_NEAR(through->t, 5.0 - s.radius, opt.tolerance_voxels * s.voxel);
  EXPECT_NEAR(through->normal.z, 1.0, 1e-12);
  // Away from it: nothing.
  EXPECT_FALSE(first_iso_crossing(s.field, Ray{s.center + Vec3(0.0, 0.0, 5.0), Vec3(0.0, 0.0, 1.0)}, opt));
  // A higher threshold is a smaller sphere: radius 0.6 - 0.25.
  IsoMarchOptions inner = opt;
  inner.iso = 0.25;
  const auto smaller = first_iso_crossing(s.field, Ray{s.center + Vec3(5.0, 0.0, 0.0), Vec3(-1.0, 0.0, 0.0)}, inner);
  ASSERT_TRUE(smaller);
  EXPECT_NEAR(smaller->t, 5.0 - 0.35, opt.tolerance_voxels * s.voxel);
}

TEST(IsoMarcher, SameImageWhateverTheThreadCount) {
  const TorusField torus(Vec3(0.0), 0.5, 0.2);
  IsoMarchOptions opt;
  opt.voxel_size = 1.4 / 64.0;
  const Camera cam = frame_bounds(torus.bounds(), 80, 60);
  SurfaceImages one, all;
  std::vector<double> reported;
  {
    ThreadLimit limit(1);
    one = march_isosurface(torus, cam, opt);
  }
  opt.render.progress = [&](double f) { reported.push_back(f); };
  all = march_isosurface(torus, cam, opt);
  EXPECT_GT(one.hit_count(), 500u);
  EXPECT_EQ(std::memcmp(one.depth.data(), all.depth.data(), one.depth.size() * sizeof(float)), 0);
  EXPECT_EQ(std::memcmp(one.color.data(), all.color.data(), one.color.size() * sizeof(glm::vec4)), 0);
  EXPECT_EQ(std::memcmp(one.normal.data(), all.normal.data(), one.normal.size() * sizeof(glm::vec3)), 0);
  // One report per 16 x 16 tile (5 x 4), growing to 1.
  ASSERT_EQ(reported.size(), 20u);
  for (std::size_t i = 1; i < reported.size(); ++i) EXPECT_GT(reported[i], reported[i - 1]);
  EXPECT_EQ(reported.back(), 1.0);
}

TEST(IsoMarcher, RejectsBadOptions) {
  const SphereScene s;
  const Camera cam = frame_bounds(s.field.bounds(), 8, 8);
  IsoMarchOptions opt = s.options();
  opt.step_voxels = 0.0;
  EXPECT_THROW(march_isosurface(s.field, cam, opt), InputError);
  opt = s.options();
  opt.voxel_size = -1.0;
  EXPECT_THROW(march_isosurface(s.field, cam, opt), InputError);
  opt = s.options();
  opt.iso = std::nan("");
  EXPECT_THROW(march_isosurface(s.field, cam, opt), InputError);
}

}  // namespace
}  // namespace isomesh
