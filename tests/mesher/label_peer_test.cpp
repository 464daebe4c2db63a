// isomesh's label surfaces against VTK's vtkDiscreteFlyingEdges3D on the
// same label volumes: the same triangles, label by label (random labels with
// ties in every cell, and the AAL atlas's 116 labels).
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/mesher/label_surfaces.h"
#include "test_data.h"
#include "vtk_discrete_peer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <numeric>
#include <random>

namespace isomesh {
namespace {

// Triangles as position triples in a canonical rotation, sorted.
std::vector<std::array<float, 9>> triangle_set(const IndexedMesh& m, const std::vector<std::size_t>& which) {
  std::vector<std::array<float, 9>> out;
  for (std::size_t t : which) {
    const Triangle& tri = m.triangles[t];
    std::array<Vec3f, 3> p{m.positions[tri[0]], m.positions[tri[1]], m.positions[tri[2]]};
    auto less = [](const Vec3f& a, const Vec3f& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
    while (!(less(p[0], p[1]) && less(p[0], p[2]))) std::rotate(p.begin(), p.begin() + 1, p.end());
    out.push_back({p[0].x, p[0].y, p[0].z, p[1].x, p[1].y, p[1].z, p[2].x, p[2].y, p[2].z});
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(LabelPeer, RandomLabelsGiveVtksTrianglesLabelByLabel) {
  GridGeometry g;
  g.dims = {14, 12, 11};
  g.spacing = Vec3(0.5, 1.0, 2.0);
  g.origin = Vec3(3.0, -1.0, 0.25);
  SampleVolume v(g, StoredType::uint16);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 5);
  auto* s = static_cast<std::uint16_t*>(v.stored_data());
  for (std::size_t n = 0; n < v.size(); ++n) s[n] = std::uint16_t(300 + pick(rng));
  const LabeledMesh ours = label_surfaces(v, {{}, 300, {}});
  peers::VtkDiscreteSurfaces vtk(v, peers::VtkDiscreteFilter::flying_edges);
  vtk.run({301, 302, 303, 304, 305});
  const IndexedMesh theirs = vtk.mesh();
  const std::vector<std::int32_t>& their_labels = vtk.triangle_labels();
  for (Label l = 301; l <= 305; ++l) {
    std::vector<std::size_t> a, b;
    for (std::size_t t = 0; t < ours.inside.size(); ++t)
      if (ours.inside[t] == l) a.push_back(t);
    for (std::size_t t = 0; t < their_labels.size(); ++t)
      if (their_labels[t] == l) b.push_back(t);
    ASSERT_GT(a.size(), 100u);
    EXPECT_EQ(a.size(), b.size()) << "label " << l;
    EXPECT_TRUE(triangle_set(ours.mesh, a) == triangle_set(theirs, b)) << "label " << l;
  }
}

TEST(LabelPeer, AtlasTriangleCountsAreVtksForEveryLabel) {
  ISOMESH_REQUIRE_DATA(atlas, "aal.nii.gz");
  const SampleVolume v = read_volume_samples(atlas);
  const LabeledMesh ours = label_surfaces(v);
  std::map<Label, std::size_t> mine;
  for (Label l : ours.inside) ++mine[l];
  std::vector<std::int32_t> labels(116);
  std::iota(labels.begin(), labels.end(), 1);
  peers::VtkDiscreteSurfaces vtk(v, peers::VtkDiscreteFilter::flying_edges);
  const peers::DiscreteResult theirs = vtk.run(labels);
  EXPECT_EQ(ours.mesh.triangles.size(), theirs.triangles);
  EXPECT_EQ(ours.mesh.triangles.size(), 1357012u);  // the figure the issue measured with VTK
  for (const auto& [label, n] : theirs.triangles_per_label) EXPECT_EQ(mine[label], n) << "label " << label;
}

}  // namespace
}  // namespace isomesh
