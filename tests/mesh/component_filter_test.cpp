// filter_components: which pieces it keeps and what it reports, on meshes
// with known pieces and areas, on ties, and on the many pieces of a random
// field's isosurface (checked against measure_mesh before and after).
#include "isomesh/mesh/component_filter.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace isomesh {
namespace {

using test::cube;
using test::merge;
using test::octahedron;
using test::tetrahedron;

const double kTetArea = 1.5 + 0.5 * std::sqrt(3.0);
const double kOctArea = 4.0 * std::sqrt(3.0);

// A cube (side 2: area 24, 12 triangles), an octahedron (8) and a tetrahedron (4), apart.
IndexedMesh three_pieces() {
  IndexedMesh oct = octahedron();
  for (Vec3f& p : oct.positions) p += Vec3f(10.0f, 0.0f, 0.0f);
  return merge(merge(tetrahedron(Vec3(-10.0, 0.0, 0.0)), cube()), oct);
}

TEST(ComponentFilter, KeepsTheLargestByArea) {
  IndexedMesh m = three_pieces();
  const ComponentFilterReport r = filter_components(m, {1, 0, 0.0});
  EXPECT_EQ(r.components, 3u);
  EXPECT_EQ(r.dropped, 2u);
  EXPECT_EQ(r.dropped_triangles, 12u);
  EXPECT_NEAR(r.dropped_area, kTetArea + kOctArea, 1e-9);
  EXPECT_NEAR(r.area, 24.0 + kTetArea + kOctArea, 1e-9);
  ASSERT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.vertex_count(), 8u);
  const MeshMeasures after = measure_mesh(m);
  EXPECT_EQ(after.components, 1u);
  EXPECT_TRUE(after.closed());
  EXPECT_NEAR(after.area, 24.0, 1e-9);
  EXPECT_NEAR(after.volume, 8.0, 1e-9);
}

TEST(ComponentFilter, KeepingTwoDropsTheSmallest) {
  IndexedMesh m = three_pieces();
  const ComponentFilterReport r = filter_components(m, {2, 0, 0.0});
  EXPECT_EQ(r.dropped, 1u);
  EXPECT_EQ(r.dropped_triangles, 4u);
  EXPECT_EQ(m.triangle_count(), 20u);
  EXPECT_EQ(m.vertex_count(), 14u);
  EXPECT_NEAR(measure_mesh(m).area, 24.0 + kOctArea, 1e-9);
}

TEST(ComponentFilter, SizeLimitsInTrianglesAndArea) {
  {
    IndexedMesh m = three_pieces();
    const ComponentFilterReport r = filter_components(m, {0, 8, 0.0});  // the octahedron has exactly 8: kept
    EXPECT_EQ(r.dropped, 1u);
    EXPECT_EQ(m.triangle_count(), 20u);
  }
  {
    IndexedMesh m = three_pieces();
    const ComponentFilterReport r = filter_components(m, {0, 9, 0.0});
    EXPECT_EQ(r.dropped, 2u);
    EXPECT_EQ(m.triangle_count(), 12u);
  }
  {
    IndexedMesh m = three_pieces();
    const ComponentFilterReport r = filter_components(m, {0, 0, kTetArea + 1e-6});
    EXPECT_EQ(r.dropped, 1u);
    EXPECT_NEAR(r.dropped_area, kTetArea, 1e-9);
  }
  {
    // Limits first, then the largest of what is left.
    IndexedMesh m = three_pieces();
    const ComponentFilterReport r = filter_components(m, {5, 0, 30.0});
    EXPECT_EQ(r.dropped, 3u);
    EXPECT_EQ(m.triangle_count(), 0u);
    EXPECT_EQ(m.vertex_count(), 0u);
  }
}

TEST(ComponentFilter, NothingToDropLeavesTheMeshAsItIs) {
  const IndexedMesh before = three_pieces();
  IndexedMesh m = before;
  const ComponentFilterReport r = filter_components(m, {3, 4, 0.0});
  EXPECT_EQ(r.components, 3u);
  EXPECT_EQ(r.dropped, 0u);
  EXPECT_EQ(m.triangles, before.triangles);
  EXPECT_EQ(m.positions, before.positions);
}

TEST(ComponentFilter, EqualPiecesKeepTheFirst) {
  IndexedMesh m = merge(cube(2.0, Vec3(5.0, 0.0, 0.0)), cube(2.0, Vec3(-5.0, 0.0, 0.0)));
  filter_components(m, {1, 0, 0.0});
  ASSERT_EQ(m.vertex_count(), 8u);
  for (const Vec3f& p : m.positions) EXPECT_GE(p.x, 5.0f);
}

TEST(ComponentFilter, PiecesTouchingAtOneVertexAreOne) {
  // Two tetrahedra sharing corner 0 (a non-manifold vertex): one piece, as measure_mesh counts it.
  IndexedMesh m = tetrahedron();
  IndexedMesh other = tetrahedron();
  for (Vec3f& p : other.positions) p = -p;
  const VertexId base = VertexId(m.positions.size());
  m.positions.insert(m.positions.end(), other.positions.begin() + 1, other.positions.end());
  for (Triangle t : other.triangles) {
    for (VertexId& v : t) v = v == 0 ? 0 : base + v - 1;
    m.triangles.push_back(t);
  }
  EXPECT_EQ(measure_mesh(m).components, 1u);
  const ComponentFilterReport r = filter_components(m, {1, 0, 0.0});
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.dropped, 0u);
  EXPECT_EQ(m.triangle_count(), 8u);
}

TEST(ComponentFilter, KeepsNormalsWithTheirVertices) {
  IndexedMesh torus = test::torus(24, 12);
  IndexedMesh m = merge(tetrahedron(Vec3(10.0, 0.0, 0.0)), torus);  // merge drops normals
  m.normals.assign(4, Vec3f(0.0f));
  m.normals.insert(m.normals.end(), torus.normals.begin(), torus.normals.end());
  ASSERT_EQ(m.normals.size(), m.positions.size());
  filter_components(m, {1, 0, 0.0});
  EXPECT_EQ(m.positions, torus.positions);
  EXPECT_EQ(m.normals, torus.normals);
  EXPECT_EQ(m.triangles, torus.triangles);
}

// A random field's isosurface has many pieces of every size.
TEST(ComponentFilter, AgreesWithTheMeasuresOnARandomField) {
  GridGeometry g;
  g.dims = {28, 25, 22};
  DenseVolume v(g);
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (std::size_t n = 0; n < v.size(); ++n) v.data()[n] = u(rng);
  for (MeshMethod method : {MeshMethod::mc, MeshMethod::mc33}) {
    const IndexedMesh full = extract_isosurface(v, 0.8, method);
    const MeshMeasures whole = measure_mesh(full);
    ASSERT_GT(whole.components, 100u);
    for (std::size_t n : {std::size_t(1), std::size_t(7), whole.components - 1, whole.components, whole.components + 5}) {
      SCOPED_TRACE(n);
      IndexedMesh m = full;
      const ComponentFilterReport r = filter_components(m, {n, 0, 0.0});
      EXPECT_EQ(r.components, whole.components);
      EXPECT_EQ(r.dropped, whole.components - std::min(n, whole.components));
      const MeshMeasures kept = measure_mesh(m);
      EXPECT_EQ(kept.components, std::min(n, whole.components));
      EXPECT_EQ(kept.triangles + r.dropped_triangles, whole.triangles);
      EXPECT_NEAR(kept.area + r.dropped_area, whole.area, 1e-9 * whole.area);
      EXPECT_NEAR(r.area, whole.area, 1e-9 * whole.area);
    }
    for (std::size_t t : {2, 10, 50}) {
      SCOPED_TRACE(t);
      IndexedMesh m = full;
      const ComponentFilterReport r = filter_components(m, {0, t, 0.0});
      // Every kept piece has at least t triangles: filtering again drops nothing.
      EXPECT_EQ(filter_components(m, {0, t, 0.0}).dropped, 0u);
      EXPECT_EQ(measure_mesh(m).components, r.components - r.dropped);
    }
  }
}

}  // namespace
}  // namespace isomesh
