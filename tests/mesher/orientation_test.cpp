// Rotated and mirrored grids (scans in LPS or RAS frames): the mesh lies where
// the samples are in the world, and still winds outward.
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace {

using namespace isomesh;

// A ball of radius r around world point c, sampled on grid g (positive inside).
DenseVolume ball(const GridGeometry& g, const Vec3& c, double r) {
  DenseVolume v(g);
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) v.at(i, j, k) = float(r - glm::length(g.world(double(i), double(j), double(k)) - c));
  return v;
}

glm::dmat3 rotation(double angle, const Vec3& axis) { return glm::dmat3(glm::rotate(glm::dmat4(1.0), angle, glm::normalize(axis))); }

TEST(GridOrientation, WorldAndGridCoordsAreInverse) {
  GridGeometry g;
  g.dims = {5, 6, 7};
  g.spacing = Vec3(0.5, 1.0, 2.0);
  g.origin = Vec3(10.0, -3.0, 7.0);
  g.axes = rotation(0.7, Vec3(1, 2, 3)) * glm::dmat3(Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  const Vec3 p = g.world(1.5, 2.25, 3.0);
  const Vec3 back = g.grid_coords(p);
  EXPECT_NEAR(back.x, 1.5, 1e-12);
  EXPECT_NEAR(back.y, 2.25, 1e-12);
  EXPECT_NEAR(back.z, 3.0, 1e-12);
  // Every sample lies in bounds().
  const Box3 b = g.bounds();
  for (int c = 0; c < 8; ++c) {
    const Vec3 q = g.world((c & 1) ? 4.0 : 0.0, (c & 2) ? 5.0 : 0.0, (c & 4) ? 6.0 : 0.0);
    EXPECT_TRUE((Box3{b.lo - 1e-9, b.hi + 1e-9}.contains(q)));
  }
}

// The same ball meshed on an axis-aligned grid and on rotated and mirrored
// ones: every vertex lies on the ball as closely, the volume is positive
// (outward winding), normals point away from the centre.
TEST(GridOrientation, RotatedAndMirroredGridsMeshInWorldFrame) {
  const Vec3 centre(3.0, -2.0, 5.0);
  const double r = 6.0;
  const glm::dmat3 mirror_x(Vec3(-1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));
  const glm::dmat3 lps(Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1));
  for (const glm::dmat3& axes : {glm::dmat3(1.0), rotation(0.6, Vec3(1, 1, 0)), mirror_x, lps, rotation(1.1, Vec3(0, 2, 1)) * mirror_x}) {
    GridGeometry g;
    g.dims = {24, 22, 20};
    g.spacing = Vec3(0.8, 0.9, 1.0);
    g.axes = axes;
    // Put the grid's centre on the ball's centre.
    g.origin = Vec3(0.0);
    g.origin = centre - g.world(11.5, 10.5, 9.5);
    const DenseVolume v = ball(g, centre, r);
    for (MeshMethod method : all_mesh_methods()) {
      const IndexedMesh mesh = extract_isosurface(v, 0.0, method);
      ASSERT_GT(mesh.triangle_count(), 100u);
      double worst = 0.0, worst_normal = 1.0;
      for (std::size_t i = 0; i < mesh.vertex_count(); ++i) {
        const Vec3 d = Vec3(mesh.positions[i]) - centre;
        worst = std::max(worst, std::abs(glm::length(d) - r));
        worst_normal = std::min(worst_normal, glm::dot(glm::normalize(d), Vec3(mesh.normals[i])));
      }
      EXPECT_LT(worst, 0.05) << to_string(method);
      EXPECT_GT(worst_normal, 0.99) << to_string(method);
      const MeshMeasures m = measure_mesh(mesh);
      EXPECT_TRUE(m.closed()) << to_string(method);
      EXPECT_NEAR(m.volume, 4.0 / 3.0 * M_PI * r * r * r, 0.02 * 4.0 / 3.0 * M_PI * r * r * r) << to_string(method);
    }
  }
}

}  // namespace
