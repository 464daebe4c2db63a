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

TEST(BackgroundMesher, ARequestMadeWhileWorkingSupersedesAndStoppingJoins) {
  const Scene s = builtin_scene("gyroid");
  const DenseVolume vol = voxelize(*s.field, s.bounds, {96, 0.0});
  BackgroundMesher m(vol);
  m.request({0.0, MeshMethod::mc33});   // the worker takes this one
  m.request({0.4, MeshMethod::mc});     // replaces nothing yet taken, or waits behind the first
  m.wait_idle();
  const auto r = m.take();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->request, (MeshRequest{0.4, MeshMethod::mc}));  // the newest is what is shown
  EXPECT_EQ(r->mesh.triangles.size(), mesh_now(vol, {0.4, MeshMethod::mc}).mesh.triangles.size());
  // Destroyed with a request running: the destructor joins the worker (ASan and
  // LSan in the sanitizer configuration check that nothing is left behind).
  m.request({-0.2, MeshMethod::mc33});
}

TEST(BackgroundMesher, EveryMeshShownHasTheRequestsPiecesOnly) {
  // Near its largest value the gyroid falls into many pieces (81 at 48 samples).
  const Scene s = builtin_scene("gyroid");
  const DenseVolume vol = voxelize(*s.field, s.bounds, {48, 0.0});
  const MeshResult all = mesh_now(vol, {0.225, MeshMethod::mc});
  ASSERT_GT(all.measures.components, 2u);
  BackgroundMesher m(vol);
  m.request({0.225, MeshMethod::mc, ComponentFilter{2, 0, 0.0}});
  m.wait_idle();
  const auto r = m.take();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->measures.components, 2u);
  EXPECT_EQ(r->pieces.components, all.measures.components);
  EXPECT_EQ(r->pieces.dropped, all.measures.components - 2);
  EXPECT_EQ(r->measures.triangles + r->pieces.dropped_triangles, all.measures.triangles);
}
