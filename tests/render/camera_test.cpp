#include "isomesh/render/camera.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <cmath>

using namespace isomesh;

namespace {

// The pixel coordinates where world point p appears (inverse of Camera::ray).
glm::dvec2 project(const Camera& cam, const Vec3& p) {
  const Vec3 f = cam.forward();
  const Vec3 r = glm::normalize(glm::cross(f, cam.up));
  const Vec3 u = glm::cross(r, f);
  const Vec3 d = p - cam.eye;
  const double z = glm::dot(d, f);
  const double half_h = std::tan(0.5 * cam.fov_y_degrees * M_PI / 180.0);
  const double half_w = half_h * cam.width / cam.height;
  const double sx = glm::dot(d, r) / z / half_w, sy = glm::dot(d, u) / z / half_h;
  return {(sx + 1.0) * 0.5 * cam.width, (1.0 - sy) * 0.5 * cam.height};
}

}  // namespace

TEST(Camera, CentreRayLooksAtTheTargetAndCornersSpanTheFieldOfView) {
  Camera cam;
  cam.eye = {1.0, 2.0, 5.0};
  cam.target = {1.0, 2.0, 0.0};
  cam.width = 200;
  cam.height = 100;
  cam.fov_y_degrees = 60.0;
  const Ray c = cam.ray(100.0, 50.0);
  EXPECT_NEAR(glm::length(c.direction - Vec3(0, 0, -1)), 0.0, 1e-12);
  // The top edge's middle is 30 degrees up, the right edge's middle
  // atan(2 tan 30°) to the right; y grows downwards.
  const Ray top = cam.ray(100.0, 0.0);
  EXPECT_NEAR(std::acos(glm::dot(top.direction, Vec3(0, 0, -1))), M_PI / 6.0, 1e-12);
  EXPECT_GT(top.direction.y, 0.0);
  const Ray right = cam.ray(200.0, 50.0);
  EXPECT_NEAR(std::atan2(right.direction.x, -right.direction.z), std::atan(2.0 * std::tan(M_PI / 6.0)), 1e-12);
  // project() inverts ray().
  const glm::dvec2 back = project(cam, cam.ray(37.25, 81.5).at(3.0));
  EXPECT_NEAR(back.x, 37.25, 1e-9);
  EXPECT_NEAR(back.y, 81.5, 1e-9);
}

TEST(Camera, FramingSeesEveryCornerOfTheBox) {
  const Box3 boxes[] = {Box3::cube(1.0), {Vec3(1e6, 1e6, 0.0), Vec3(1e6 + 180.0, 1e6 + 217.0, 181.0)}, {Vec3(0.0), Vec3(10.0, 0.5, 0.1)}};
  const Vec3 froms[] = {Vec3(1.0, 0.8, 1.6), Vec3(0.0, 1.0, 0.0), Vec3(0.0, 0.0, -1.0)};
  for (const Box3& b : boxes)
    for (const Vec3& from : froms)
      for (auto [w, h] : {std::pair{64, 64}, std::pair{300, 100}, std::pair{100, 300}}) {
        const Camera cam = frame_bounds(b, w, h, from);
        EXPECT_NO_THROW(cam.validate());
        for (int c = 0; c < 8; ++c) {
          const Vec3 p{(c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z};
          const glm::dvec2 px = project(cam, p);
          EXPECT_GE(px.x, 0.0);
          EXPECT_LE(px.x, double(w));
          EXPECT_GE(px.y, 0.0);
          EXPECT_LE(px.y, double(h));
        }
      }
}

TEST(Camera, ValidateRejectsDegenerateCameras) {
  Camera cam;
  cam.width = 0;
  EXPECT_THROW(cam.validate(), InputError);
  cam = Camera{};
  cam.fov_y_degrees = 180.0;
  EXPECT_THROW(cam.validate(), InputError);
  cam = Camera{};
  cam.target = cam.eye;
  EXPECT_THROW(cam.validate(), InputError);
  cam = Camera{};
  cam.up = cam.target - cam.eye;
  EXPECT_THROW(cam.validate(), InputError);
}

TEST(ClipRay, SlabsGiveTheEntryAndExitDistances) {
  const Box3 box = Box3::cube(1.0);
  double t0 = 0, t1 = 0;
  ASSERT_TRUE(clip_ray({Vec3(0, 0, 5), Vec3(0, 0, -1)}, box, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 4.0);
  EXPECT_DOUBLE_EQ(t1, 6.0);
  ASSERT_TRUE(clip_ray({Vec3(0.5, 0, 0), Vec3(1, 0, 0)}, box, t0, t1));  // starts inside
  EXPECT_DOUBLE_EQ(t0, 0.0);
  EXPECT_DOUBLE_EQ(t1, 0.5);
  EXPECT_FALSE(clip_ray({Vec3(0, 2, 5), Vec3(0, 0, -1)}, box, t0, t1));   // parallel, outside
  EXPECT_FALSE(clip_ray({Vec3(0, 0, 5), Vec3(0, 0, 1)}, box, t0, t1));    // behind
  const Vec3 d = glm::normalize(Vec3(1, 1, 1));
  ASSERT_TRUE(clip_ray({Vec3(-3), d}, box, t0, t1));
  EXPECT_NEAR(t0, 2.0 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(t1, 4.0 * std::sqrt(3.0), 1e-12);
}
