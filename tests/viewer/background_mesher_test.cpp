// The viewer's worker thread, without a window.
#include "background_mesher.h"

#include "isomesh/field/scene.h"
#include "isomesh/volume/voxelizer.h"

#include <gtest/gtest.h>

using namespace isomesh;
using namespace isomesh::viewer;

TEST(BackgroundMesher, GivesTheNewestRequestAndNothingTwice) {
  const Scene s = builtin_scene("gyroid");
  const DenseVolume vol = voxelize(*s.field, s.bounds, {48, 0.0});
  BackgroundMesher m(vol);
  EXPECT_FALSE(m.take());
  for (int n = 0; n < 30; ++n) m.request({-0.3 + 0.02 * n, n % 2 ? MeshMethod::mc33 : MeshMethod::mc});
  m.wait_idle();
  const auto r = m.take();
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->error.empty());
  EXPECT_NEAR(r->request.iso, -0.3 + 0.02 * 29, 1e-12);
  EXPECT_EQ(r->request.method, MeshMethod::mc33);
  const MeshResult direct = mesh_now(vol, r->request);
  EXPECT_EQ(r->mesh.triangles.size(), direct.mesh.triangles.size());
  EXPECT_EQ(r->measures.euler, direct.measures.euler);
  EXPECT_EQ(r->measures.components, direct.measures.components);
  EXPECT_FALSE(m.take());  // taken once
}

TEST(BackgroundMesher, StopsCleanlyWhileWorking) {
  const Scene s = builtin_scene("gyroid");
  const DenseVolume vol = voxelize(*s.field, s.bounds, {96, 0.0});
  for (int n = 0; n < 3; ++n) {
    BackgroundMesher m(vol);
    m.request({0.0, MeshMethod::mc33});
  }  // destroyed with the request pending or running: joins, no crash
  SUCCEED();
}
