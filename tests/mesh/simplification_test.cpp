#include "isomesh/mesh/simplification.h"

#include "isomesh/field/scene.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesh/surface_error.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/voxelizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace isomesh;

namespace {

struct SceneMesh {
  Scene scene;
  IndexedMesh mesh;
  double voxel = 0.0;
};

SceneMesh scene_mesh(const std::string& name, Index res) {
  SceneMesh s{builtin_scene(name), {}, 0.0};
  const DenseVolume v = voxelize(*s.scene.field, s.scene.bounds, {res, 0.0});
  s.mesh = extract_isosurface(v, s.scene.iso, MeshMethod::mc33);
  s.voxel = std::max({v.geometry().spacing.x, v.geometry().spacing.y, v.geometry().spacing.z});
  return s;
}

}  // namespace

TEST(Decimate, FewerTrianglesWithinTheBoundClosedAndManifold) {
  for (const std::string name : {"sphere", "torus", "gyroid", "double-torus"}) {
    const SceneMesh s = scene_mesh(name, 48);
    const MeshMeasures before = measure_mesh(s.mesh);
    const SurfaceError e0 = measure_surface_error(s.mesh, *s.scene.field, s.scene.iso);
    TriMesh tm = to_trimesh(s.mesh);
    const double bound = 0.5 * s.voxel;
    const std::size_t collapses = decimate(tm, {bound, 0});
    const IndexedMesh out = to_indexed(tm);
    const MeshMeasures after = measure_mesh(out);
    EXPECT_GT(collapses, 0u) << name;
    EXPECT_LT(after.triangles * 3, before.triangles) << name;  // at least 3x fewer
    EXPECT_TRUE(after.closed()) << name;
    EXPECT_TRUE(after.manifold()) << name;
    EXPECT_TRUE(after.oriented()) << name;
    EXPECT_EQ(after.euler, before.euler) << name;
    EXPECT_EQ(after.components, before.components) << name;
    const SurfaceError e1 = measure_surface_error(out, *s.scene.field, s.scene.iso);
    // The Hausdorff bound holds from the original vertices to the new mesh;
    // against the true surface, checked where the field's distance is exact
    // (the gyroid is clipped by its cube, where the search is unreliable).
    if (name != "gyroid") {
      EXPECT_LT(e1.max_distance, e0.max_distance + 1.5 * bound) << name;
    }
    EXPECT_LT(e1.mean_distance, e0.mean_distance + bound) << name;
    EXPECT_LT(e1.mean_normal_degrees, 30.0) << name;  // still wound outwards
  }
}

TEST(Decimate, StopsAtTheTriangleFloorAndRejectsAZeroBound) {
  const SceneMesh s = scene_mesh("sphere", 32);
  TriMesh tm = to_trimesh(s.mesh);
  decimate(tm, {1.0, 2000});
  EXPECT_LE(tm.n_faces(), 2002u);
  EXPECT_GE(tm.n_faces(), 1990u);
  EXPECT_THROW(decimate(tm, {0.0, 0}), std::invalid_argument);
}

TEST(TaubinSmooth, SmoothsNoiseAndKeepsTheVolumeExactly) {
  const SceneMesh s = scene_mesh("sphere", 40);
  TriMesh tm = to_trimesh(s.mesh);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3 * s.voxel, 0.3 * s.voxel);
  for (const auto v : tm.vertices()) {
    const auto p = tm.point(v);
    tm.point(v) = p * (1.0 + jitter(rng) / p.norm());
  }
  auto roughness = [&] {
    double sum = 0.0, sum2 = 0.0;
    for (const auto v : tm.vertices()) {
      const double r = tm.point(v).norm();
      sum += r;
      sum2 += r * r;
    }
    const double n = double(tm.n_vertices());
    return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
  };
  const double rough0 = roughness();
  // Measured on OpenMesh's double points: the indexed mesh would round them to float.
  const MeshMeasures m0 = measure_mesh(tm);
  taubin_smooth(tm, 10);
  const MeshMeasures m1 = measure_mesh(tm);
  EXPECT_NEAR(m1.volume, m0.volume, 1e-9 * std::abs(m0.volume));
  EXPECT_LT(roughness(), 0.5 * rough0);
  EXPECT_EQ(m1.euler, m0.euler);
  EXPECT_TRUE(m1.closed());
}
