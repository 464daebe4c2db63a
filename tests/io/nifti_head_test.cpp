// The Colin27 T1 head (ch2.nii.gz, from the data cache) read by read_volume:
// the geometry and values its header states; meshes from mc and mc33 that
// agree with vtkFlyingEdges3D, lie inside the scan's extent, and are closed
// and manifold except where the surface leaves the volume.
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"
#include "test_data.h"
#include "vtk_peer.h"

#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <utility>

namespace {

using namespace isomesh;

class ColinHead : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto path = test::data_file("ch2.nii.gz");
    if (!test::data_present(path)) return;
    volume_ = std::make_unique<DenseVolume>(read_volume(path, {}, &info_));
  }
  void SetUp() override { ASSERT_TRUE(volume_) << test::data_present(test::data_file("ch2.nii.gz")).message(); }
  static std::unique_ptr<DenseVolume> volume_;
  static VolumeInfo info_;
};
std::unique_ptr<DenseVolume> ColinHead::volume_;
VolumeInfo ColinHead::info_;

// The header: 181 x 217 x 181 uint8, 1 mm, MNI sform with origin (-90, -125, -71).
TEST_F(ColinHead, GeometryAndValuesAsTheHeaderStates) {
  const GridGeometry& g = volume_->geometry();
  EXPECT_EQ(g.dims, (Index3{181, 217, 181}));
  EXPECT_EQ(g.spacing, Vec3(1.0));
  EXPECT_EQ(g.origin, Vec3(-90.0, -125.0, -71.0));
  EXPECT_TRUE(g.axis_aligned());
  EXPECT_EQ(info_.format, "NIfTI-1");
  EXPECT_EQ(info_.sample_type, "uint8");
  const ValueRange r = volume_->range();
  EXPECT_EQ(r.min, 0.0f);
  EXPECT_EQ(r.max, 254.0f);
  EXPECT_EQ(r.nan_count, 0);
  for (std::size_t n = 0; n < volume_->size(); n += 997) EXPECT_EQ(volume_->data()[n], std::round(volume_->data()[n]));
}

// Boundary edges whose two ends do not lie on one face of the volume's box:
// holes inside the volume.
std::size_t interior_boundary_edges(const IndexedMesh& mesh, const Box3& box) {
  std::map<std::pair<VertexId, VertexId>, int> uses;
  for (const Triangle& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      const VertexId a = t[std::size_t(e)], b = t[std::size_t((e + 1) % 3)];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  auto on_face = [&](const Vec3& p, int axis, bool hi) { return std::abs(p[axis] - (hi ? box.hi[axis] : box.lo[axis])) < 1e-9; };
  std::size_t n = 0;
  for (const auto& [edge, count] : uses) {
    if (count != 1) continue;
    const Vec3 &p = mesh.positions[edge.first], &q = mesh.positions[edge.second];
    bool shared_face = false;
    for (int axis = 0; axis < 3; ++axis)
      for (bool hi : {false, true}) shared_face |= on_face(p, axis, hi) && on_face(q, axis, hi);
    n += !shared_face;
  }
  return n;
}

TEST_F(ColinHead, MeshesAgreeWithFlyingEdgesAndCloseInsideTheVolume) {
  const Box3 extent = volume_->geometry().bounds();
  for (double iso : {49.0, 100.0}) {  // 49: info's Otsu threshold (skin); 100: inside the head
    for (MeshMethod method : all_mesh_methods()) {
      SCOPED_TRACE(to_string(method) + " at " + std::to_string(iso));
      const IndexedMesh mesh = extract_isosurface(*volume_, iso, method);
      ASSERT_GT(mesh.triangle_count(), 1000000u);
      Box3 box;
      for (const Vec3& p : mesh.positions) box.expand(p);
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(box.lo[c], extent.lo[c]);
        EXPECT_LE(box.hi[c], extent.hi[c]);
      }
      const MeshMeasures m = measure_mesh(mesh);
      EXPECT_EQ(m.non_manifold_edges, 0u);
      EXPECT_EQ(m.degenerate_triangles, 0u);
      EXPECT_EQ(m.coincident_vertices, 0u);
      EXPECT_EQ(interior_boundary_edges(mesh, extent), 0u);
      if (method == MeshMethod::mc) {
        peers::VtkIsosurface vtk(*volume_, peers::VtkFilter::flying_edges);
        EXPECT_EQ(vtk.run(iso, false), mesh.triangle_count());
      }
    }
  }
}

}  // namespace
