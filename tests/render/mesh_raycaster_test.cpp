// The mesh ray caster on an octahedron |x| + |y| + |z| <= 1, whose first hit
// along any ray is known in closed form (the latest entry through its eight
// face planes): depth, face normal, the interpolated normal (on the face
// x + y + z = 1 the barycentric coordinates of a point are its coordinates),
// and misses.
#include "isomesh/render/mesh_raycaster.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>

namespace isomesh {
namespace {

// Vertices ±x, ±y, ±z with unit vertex normals along them; faces wound
// counter-clockwise seen from outside.
IndexedMesh octahedron() {
  IndexedMesh m;
  const Vec3 v[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& p : v) {
    m.positions.push_back(p);
    m.normals.push_back(Vec3f(p));
  }
  for (VertexId x : {0u, 1u})
    for (VertexId y : {2u, 3u})
      for (VertexId z : {4u, 5u}) {
        Triangle t{x, y, z};
        const Vec3 n = glm::cross(v[y] - v[x], v[z] - v[x]);
        if (glm::dot(n, v[x] + v[y] + v[z]) < 0.0) std::swap(t[1], t[2]);
        m.triangles.push_back(t);
      }
  return m;
}

// First entry of the ray into the octahedron (t >= 0 is not required of the
// entry here: rays start outside) and the plane it enters through.
bool enter_octahedron(const Ray& r, double& t_enter, Vec3& plane) {
  double t0 = -1e300, t1 = 1e300;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) {
        const Vec3 n(sx, sy, sz);
        const double nd = glm::dot(n, r.direction), t = (1.0 - glm::dot(n, r.origin)) / nd;
        if (nd < 0.0 && t > t0) {
          t0 = t;
          plane = n;
        } else if (nd > 0.0) {
          t1 = std::min(t1, t);
        }
      }
  t_enter = t0;
  return t0 <= t1;
}

TEST(MeshRaycaster, OctahedronDepthAndFaceNormalsAreTheAnalyticOnes) {
  const IndexedMesh m = octahedron();
  const MeshRaycaster caster(m, MeshNormals::face);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0, misses = 0;
  for (int i = 0; i < 2000; ++i) {
    // From a sphere of radius 3 towards a point in the cube [-1.2, 1.2]^3.
    Vec3 from(u(rng), u(rng), u(rng));
    if (glm::length(from) < 1e-3) continue;
    from = 3.0 * glm::normalize(from);
    const Vec3 to = 1.2 * Vec3(u(rng), u(rng), u(rng));
    const Ray ray{from, glm::normalize(to - from)};
    double t = 0.0;
    Vec3 plane(0.0);
    const bool expected = enter_octahedron(ray, t, plane);
    const auto hit = caster.first_hit(ray);
    if (expected && hit) {
      ++hits;
      EXPECT_NEAR(hit->t, t, 1e-12);
      EXPECT_NEAR(glm::length(hit->normal - plane / std::sqrt(3.0)), 0.0, 1e-12);
    } else if (!expected) {
      ++misses;
      EXPECT_FALSE(hit) << i;
    } else {
      ADD_FAILURE() << "ray " << i << " should hit at t = " << t;
    }
  }
  EXPECT_GT(hits, 500);
  EXPECT_GT(misses, 200);
}

TEST(MeshRaycaster, InterpolatedNormalIsTheBarycentricBlend) {
  const IndexedMesh m = octahedron();
  const MeshRaycaster caster(m);
  // Points on the face x + y + z = 1; their barycentric coordinates are (x, y, z).
  for (const Vec3& p : {Vec3(0.7, 0.2, 0.1), Vec3(0.05, 0.05, 0.9), Vec3(1.0 / 3.0)}) {
    const Ray ray{p + 2.0 * Vec3(1.0, 0.5, 0.8), -glm::normalize(Vec3(1.0, 0.5, 0.8))};
    const auto hit = caster.first_hit(ray);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->t, 2.0 * glm::length(Vec3(1.0, 0.5, 0.8)), 1e-12);
    EXPECT_NEAR(glm::length(hit->normal - glm::normalize(p)), 0.0, 1e-7);  // float vertex normals
    const auto tri = caster.first_triangle(ray);
    ASSERT_TRUE(tri);
    for (VertexId v : m.triangles[*tri]) EXPECT_GE(glm::dot(Vec3(m.positions[v]), Vec3(1.0)), 1.0 - 1e-6);  // float positions
  }
}

TEST(MeshRaycaster, MissesAndTheInsideOfTheMesh) {
  const IndexedMesh m = octahedron();
  const MeshRaycaster caster(m);
  EXPECT_FALSE(caster.first_hit(Ray{Vec3(0.0, 0.0, 3.0), Vec3(0.0, 0.0, 1.0)}));  // away
  EXPECT_FALSE(caster.first_hit(Ray{Vec3(0.6, 0.6, 3.0), Vec3(0.0, 0.0, -1.0)}));  // beside
  // From inside: the face behind which the ray leaves, seen from its back.
  const auto out = caster.first_hit(Ray{Vec3(0.0), Vec3(0.0, 0.0, 1.0)});
  ASSERT_TRUE(out);
  EXPECT_NEAR(out->t, 1.0, 1e-12);
  // An empty mesh hits nothing. A degenerate triangle (a segment along the
  // ray, in front of the octahedron) is left out: the hit is the face
  // x + y + z = 1 at z = 0.85.
  const Ray down{Vec3(0.1, 0.05, 3.0), Vec3(0.0, 0.0, -1.0)};
  EXPECT_FALSE(MeshRaycaster(IndexedMesh{}).first_hit(down));
  IndexedMesh flat = m;
  for (double z : {2.0, 2.5, 1.5}) flat.positions.push_back(Vec3(0.1, 0.05, z));
  flat.triangles.push_back({6, 7, 8});
  const auto hit = MeshRaycaster(flat, MeshNormals::face).first_hit(down);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 2.15, 1e-12);
}

TEST(MeshRaycaster, RenderedOctahedronCoversItsProjection) {
  // Seen straight down the z axis from far away with a narrow field of view,
  // the octahedron covers the square |x| + |y| <= 1: half of the 2 x 2 box.
  const IndexedMesh m = octahedron();
  Camera cam;
  cam.eye = {0.0, 0.0, 200.0};
  cam.target = {0.0, 0.0, 0.0};
  cam.fov_y_degrees = 2.0 * std::atan(1.0 / 200.0) * 180.0 / M_PI;  // the box [-1, 1]^2 at distance 200
  cam.width = cam.height = 200;
  const SurfaceImages img = raycast_mesh(m, cam);
  EXPECT_NEAR(double(img.hit_count()) / (200.0 * 200.0), 0.5, 0.01);
  for (auto [x, y] : {std::pair{100, 100}, std::pair{40, 120}, std::pair{150, 90}}) {
    double t = 0.0;
    Vec3 plane(0.0);
    ASSERT_TRUE(enter_octahedron(cam.pixel_ray(x, y), t, plane));
    EXPECT_NEAR(img.depth.at(x, y), t, 1e-4);  // float depth of about 199
    EXPECT_NEAR(glm::length(Vec3(img.normal.at(x, y)) - glm::normalize(cam.pixel_ray(x, y).at(t))), 0.0, 1e-6);
  }
  EXPECT_FALSE(img.hit(2, 2));
  EXPECT_EQ(img.color.at(2, 2), glm::vec4(0.0f));
}

}  // namespace
}  // namespace isomesh
