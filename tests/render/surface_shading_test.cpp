// The surface shading term by term: ambient, Lambert's cosine, the
// Blinn-Phong highlight, point-light fall-off, two-sided lighting.
#include "isomesh/render/surface_shading.h"

#include <gtest/gtest.h>

#include <cmath>

namespace isomesh {
namespace {

Light directional(const Vec3& travels) {
  Light l;
  l.direction = travels;
  return l;
}

TEST(SurfaceShading, AmbientLambertAndHighlight) {
  SurfaceMaterial m;
  m.albedo = Vec3(0.5, 0.25, 1.0);
  m.ambient = 0.1;
  m.specular = 0.0;
  const Vec3 p(0.0), n(0.0, 0.0, 1.0), eye(0.0, 0.0, 1.0);
  // Light straight onto the surface: ambient + albedo.
  Vec3 c = shade_surface(p, n, eye, {directional(Vec3(0.0, 0.0, -1.0))}, m);
  EXPECT_NEAR(c.x, 0.5 * 1.1, 1e-12);
  EXPECT_NEAR(c.y, 0.25 * 1.1, 1e-12);
  EXPECT_NEAR(c.z, 1.1, 1e-12);
  // 60 degrees off the normal: cos = 1/2.
  c = shade_surface(p, n, eye, {directional(Vec3(std::sqrt(3.0), 0.0, -1.0))}, m);
  EXPECT_NEAR(c.x, 0.5 * (0.1 + 0.5), 1e-12);
  // From behind: ambient only.
  c = shade_surface(p, n, eye, {directional(Vec3(0.0, 0.0, 1.0))}, m);
  EXPECT_NEAR(c.x, 0.05, 1e-12);
  // Two lights add up.
  c = shade_surface(p, n, eye, {directional(Vec3(0.0, 0.0, -1.0)), directional(Vec3(std::sqrt(3.0), 0.0, -1.0))}, m);
  EXPECT_NEAR(c.x, 0.5 * (0.1 + 1.0 + 0.5), 1e-12);
  // Highlight: the half vector along the normal gives the full weight.
  m.specular = 0.2;
  c = shade_surface(p, n, eye, {directional(Vec3(0.0, 0.0, -1.0))}, m);
  EXPECT_NEAR(c.x, 0.55 + 0.2, 1e-12);
  // Seen from 60 degrees with the light at -60: the half vector is the normal again.
  c = shade_surface(p, n, glm::normalize(Vec3(-std::sqrt(3.0), 0.0, 1.0)), {directional(Vec3(-std::sqrt(3.0), 0.0, -1.0))}, m);
  EXPECT_NEAR(c.x, 0.5 * (0.1 + 0.5) + 0.2, 1e-12);
}

TEST(SurfaceShading, PointLightFallsOffWithTheSquareOfTheDistanceAndBothSidesAreLit) {
  SurfaceMaterial m;
  m.albedo = Vec3(1.0);
  m.ambient = 0.0;
  m.specular = 0.0;
  Light point;
  point.kind = Light::Kind::point;
  point.position = Vec3(0.0, 0.0, 2.0);
  point.color = Vec3(4.0);
  const Vec3 n(0.0, 0.0, 1.0), eye(0.0, 0.0, 1.0);
  EXPECT_NEAR(shade_surface(Vec3(0.0), n, eye, {point}, m).x, 1.0, 1e-12);
  point.position = Vec3(0.0, 0.0, 4.0);
  EXPECT_NEAR(shade_surface(Vec3(0.0), n, eye, {point}, m).x, 0.25, 1e-12);
  // The normal points away from the eye: flipped, so lit as the front.
  EXPECT_NEAR(shade_surface(Vec3(0.0), -n, eye, {point}, m).x, 0.25, 1e-12);
}

}  // namespace
}  // namespace isomesh
