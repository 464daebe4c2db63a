#include "isomesh/mesh/surface_refinement.h"

#include "isomesh/field/scene.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesh/surface_error.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/voxelizer.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

using namespace isomesh;

namespace {

struct Refined {
  SurfaceError before, after;
  double vertex_residual = 0.0;  // largest |f - iso| over moved vertices
  MeshMeasures mb, ma;
  RefineReport report;
};

Refined refine_scene(const std::string& name, Index res, MeshMethod method) {
  const Scene s = builtin_scene(name);
  const DenseVolume v = voxelize(*s.field, s.bounds, {res, 0.0});
  IndexedMesh m = extract_isosurface(v, s.iso, method);
  Refined r;
  r.before = measure_surface_error(m, *s.field, s.iso);
  r.mb = measure_mesh(m);
  const Vec3 h = v.geometry().spacing;
  r.report = refine_to_surface(m, *s.field, s.iso, {4, std::max({h.x, h.y, h.z})});
  r.after = measure_surface_error(m, *s.field, s.iso);
  r.ma = measure_mesh(m);
  for (const Vec3& p : m.positions) r.vertex_residual = std::max(r.vertex_residual, std::abs(s.field->value(p) - s.iso));
  return r;
}

}  // namespace

TEST(SurfaceRefinement, PutsSphereVerticesOnTheSphereAndKeepsTheTopology) {
  const Scene s = builtin_scene("sphere");
  const DenseVolume v = voxelize(*s.field, s.bounds, {20, 0.0});
  IndexedMesh m = extract_isosurface(v, s.iso, MeshMethod::mc);
  const auto triangles = m.triangles;
  const RefineReport rep = refine_to_surface(m, *s.field, s.iso, {4, 0.2});
  EXPECT_EQ(rep.moved, m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(Vec3(m.positions[i])), 0.6, 1e-7);  // to the float rounding of the positions
    EXPECT_NEAR(glm::dot(Vec3(m.normals[i]), glm::normalize(Vec3(m.positions[i]))), 1.0, 1e-6);  // the field's normal
  }
  ASSERT_EQ(m.triangles.size(), triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) EXPECT_EQ(m.triangles[t], triangles[t]);
}

TEST(SurfaceRefinement, CutsTheErrorOnEveryAnalyticScene) {
  for (const std::string name : {"sphere", "torus", "gyroid", "double-torus", "noisy-sphere"})
    for (const MeshMethod method : {MeshMethod::mc, MeshMethod::mc33}) {
      const Refined r = refine_scene(name, 32, method);
      // Vertices on the surface: what is left is the chords' sag, which is of
      // the same order as mc's own error (both O(h^2)), so the gain is a factor.
      // Where the field is smooth the mean drops; on the gyroid and the double
      // torus (clipped by a box, a union: creases) it must at least not grow.
      const bool smooth = name == "sphere" || name == "torus" || name == "noisy-sphere";
      EXPECT_LT(r.after.mean_distance, (smooth ? 0.9 : 1.05) * r.before.mean_distance) << name;
      // Every vertex lands on the sphere and the torus; on the noisy sphere's
      // bumps and the creases a few stay where a move would turn a triangle.
      const bool exact = name == "sphere" || name == "torus";
      EXPECT_LT(r.vertex_residual, exact ? 1e-6 : 1e-3) << name;
      EXPECT_LT(r.after.mean_normal_degrees, r.before.mean_normal_degrees * 1.05) << name;
      EXPECT_EQ(r.ma.euler, r.mb.euler) << name;
      EXPECT_EQ(r.ma.components, r.mb.components) << name;
      EXPECT_EQ(r.ma.closed(), r.mb.closed()) << name;
      EXPECT_EQ(r.ma.oriented(), r.mb.oriented()) << name;
      EXPECT_GT(r.report.moved, 0.95 * double(r.ma.vertices)) << name;
      // Outward still: the enclosed volume keeps its sign and nearly its size.
      EXPECT_GT(r.ma.volume * r.mb.volume, 0.0) << name;
    }
}
