// Ties (issue 14): samples, face saddles and interior critical values equal
// to the threshold. The topology at a tie is the limit from below (every
// sample raised by the same infinitesimal), for the mesher and the reference
// alike (trilinear_reference.h); these cases broke mc33 when its face
// decider and its interior took different readings of a face saddle at iso.
#include "topology_support.h"

#include <gtest/gtest.h>

namespace {

using namespace isomesh;
using namespace isomesh::test;

Topology mc33_topology(const DenseVolume& v, double iso) {
  MeshOptions mo;
  mo.compute_normals = false;
  return topology_of(measure_mesh(extract_isosurface(v, iso, MeshMethod::mc33, mo)));
}

// A 4^3 volume: the cell at samples 1..2, the border at `border`.
DenseVolume embedded(const CellValues& cell, float border) {
  DenseVolume v = make_volume(4, 4, 4, border);
  for (int c = 0; c < 8; ++c) v.at(1 + (c & 1), 1 + (c >> 1 & 1), 1 + (c >> 2 & 1)) = cell[std::size_t(c)];
  return v;
}

// The issue's cell: faces y = 1 and z = 1 have saddle value 0 exactly, no
// sample is 0; the interpolant is a sphere at iso 0 and on either side.
TEST(Ties, IssueCellIsASphereUnderEverySymmetry) {
  const CellValues cell{2, 1, -2, 2, -2, 2, 1, -1};
  for (const auto& perm : cube_symmetries()) {
    const DenseVolume v = embedded(apply_symmetry(cell, perm), -1.0f);
    for (double iso : {0.0, -1e-6, 1e-6}) {
      SCOPED_TRACE(testing::Message() << "iso " << iso << " " << describe(v));
      const Topology t = mc33_topology(v, iso);
      EXPECT_EQ(t.components, 1u);
      EXPECT_EQ(t.euler, 2);
      const TrilinearTopology r = trilinear_topology(v, iso);
      ASSERT_TRUE(r.certified);
      EXPECT_EQ(t, topology_of(r));
    }
  }
}

}  // namespace
