#include "isomesh/mesh/measures.h"

#include "isomesh/core/parallel.h"
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace isomesh {
namespace {

using test::cube;
using test::flipped;
using test::merge;
using test::octahedron;
using test::square;
using test::tetrahedron;
using test::torus;

void expect_closed_manifold(const MeshMeasures& m) {
  EXPECT_TRUE(m.closed());
  EXPECT_TRUE(m.manifold());
  EXPECT_TRUE(m.oriented());
  EXPECT_EQ(m.boundary_edges, 0u);
  EXPECT_EQ(m.boundary_loops, 0u);
  EXPECT_EQ(m.non_manifold_edges, 0u);
  EXPECT_EQ(m.non_manifold_vertices, 0u);
  EXPECT_EQ(m.inconsistent_edges, 0u);
  EXPECT_EQ(m.degenerate_triangles, 0u);
  EXPECT_EQ(m.invalid_triangles, 0u);
  EXPECT_EQ(m.isolated_vertices, 0u);
  EXPECT_EQ(m.coincident_vertices, 0u);
}

TEST(Measures, Tetrahedron) {
  const MeshMeasures m = measure_mesh(tetrahedron());
  EXPECT_EQ(m.vertices, 4u);
  EXPECT_EQ(m.triangles, 4u);
  EXPECT_EQ(m.edges, 6u);
  EXPECT_EQ(m.euler, 2);
  EXPECT_EQ(m.components, 1u);
  expect_closed_manifold(m);
  EXPECT_NEAR(m.area, 1.5 + std::sqrt(3.0) / 2.0, 1e-14);
  EXPECT_NEAR(m.volume, 1.0 / 6.0, 1e-15);
}

TEST(Measures, Octahedron) {
  const MeshMeasures m = measure_mesh(octahedron());
  EXPECT_EQ(m.vertices, 6u);
  EXPECT_EQ(m.edges, 12u);
  EXPECT_EQ(m.triangles, 8u);
  EXPECT_EQ(m.euler, 2);
  EXPECT_EQ(m.components, 1u);
  expect_closed_manifold(m);
  EXPECT_NEAR(m.area, 4.0 * std::sqrt(3.0), 1e-13);
  EXPECT_NEAR(m.volume, 4.0 / 3.0, 1e-14);
}

TEST(Measures, Cube) {
  const MeshMeasures m = measure_mesh(cube(2.0));
  EXPECT_EQ(m.edges, 18u);
  EXPECT_EQ(m.euler, 2);
  expect_closed_manifold(m);
  EXPECT_DOUBLE_EQ(m.area, 24.0);
  EXPECT_DOUBLE_EQ(m.volume, 8.0);
}

TEST(Measures, CubeFarFromOriginKeepsVolumeExact) {
  // Scanner-like coordinates: the volume is taken about the box centre, so a
  // 1e6 offset costs no precision.
  const MeshMeasures m = measure_mesh(cube(2.0, Vec3(1e6, -2e6, 3e6)));
  EXPECT_DOUBLE_EQ(m.volume, 8.0);
  EXPECT_DOUBLE_EQ(m.area, 24.0);
}

TEST(Measures, FlippedClosedMeshHasNegativeVolume) {
  const MeshMeasures m = measure_mesh(flipped(cube(2.0)));
  EXPECT_DOUBLE_EQ(m.volume, -8.0);
  expect_closed_manifold(m);  // consistently flipped is still consistent
}

TEST(Measures, TorusHasEulerZero) {
  const int u = 24, v = 12;
  const MeshMeasures m = measure_mesh(torus(u, v));
  EXPECT_EQ(m.vertices, std::size_t(u * v));
  EXPECT_EQ(m.edges, std::size_t(3 * u * v));
  EXPECT_EQ(m.triangles, std::size_t(2 * u * v));
  EXPECT_EQ(m.euler, 0);
  EXPECT_EQ(m.components, 1u);
  expect_closed_manifold(m);
  // The polyhedron is inscribed in the torus: a little less than 2 pi^2 R r^2.
  const double exact = 2.0 * std::numbers::pi * std::numbers::pi * 2.0 * 0.25;
  EXPECT_GT(m.volume, 0.9 * exact);
  EXPECT_LT(m.volume, exact);
}

TEST(Measures, LargeTorusSameForAnyThreadCount) {
  // Many chunks and vertex blocks, to exercise the parallel paths.
  const IndexedMesh mesh = torus(600, 150);
  MeshMeasures one, all;
  {
    ThreadLimit limit(1);
    one = measure_mesh(mesh);
  }
  all = measure_mesh(mesh);
  EXPECT_EQ(all.euler, 0);
  EXPECT_EQ(all.edges, 3u * 600 * 150);
  EXPECT_EQ(all.components, 1u);
  expect_closed_manifold(all);
  EXPECT_EQ(one.area, all.area);  // bitwise: sums are per fixed chunk
  EXPECT_EQ(one.volume, all.volume);
  EXPECT_EQ(one.edges, all.edges);
  EXPECT_EQ(one.components, all.components);
}

TEST(Measures, OpenSquare) {
  const int n = 4;
  const MeshMeasures m = measure_mesh(square(n, 2.0));
  EXPECT_EQ(m.vertices, 25u);
  EXPECT_EQ(m.triangles, 32u);
  EXPECT_EQ(m.edges, 56u);  // 2 n (n + 1) axis edges + n^2 diagonals
  EXPECT_EQ(m.boundary_edges, std::size_t(4 * n));
  EXPECT_EQ(m.boundary_loops, 1u);
  EXPECT_EQ(m.euler, 1);  // a disk
  EXPECT_EQ(m.components, 1u);
  EXPECT_FALSE(m.closed());
  EXPECT_TRUE(m.manifold());  // half-disks at the border are manifold
  EXPECT_TRUE(m.oriented());
  EXPECT_EQ(m.non_manifold_vertices, 0u);
  EXPECT_DOUBLE_EQ(m.area, 4.0);
}

TEST(Measures, SquareWithAHoleHasTwoLoops) {
  IndexedMesh m = square(3, 3.0);
  // Remove the two triangles of the centre quad (i = 1, j = 1): quad index 4.
  m.triangles.erase(m.triangles.begin() + 8, m.triangles.begin() + 10);
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.boundary_loops, 2u);
  EXPECT_EQ(r.boundary_edges, 12u + 4u);
  EXPECT_EQ(r.euler, 0);  // annulus
  EXPECT_TRUE(r.manifold());
  EXPECT_DOUBLE_EQ(r.area, 8.0);
}

TEST(Measures, TwoDisjointTetrahedra) {
  const MeshMeasures m = measure_mesh(merge(tetrahedron(), tetrahedron(Vec3(5, 0, 0))));
  EXPECT_EQ(m.components, 2u);
  EXPECT_EQ(m.euler, 4);
  expect_closed_manifold(m);
  EXPECT_NEAR(m.volume, 2.0 / 6.0, 1e-14);
}

TEST(Measures, BowTieVertex) {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_FALSE(r.manifold());
  EXPECT_FALSE(r.closed());
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_EQ(r.boundary_loops, 1u);  // the two holes touch at the vertex
  EXPECT_EQ(r.euler, 1);            // 5 - 6 + 2
}

TEST(Measures, ClosedBowTieOfTwoTetrahedraSharingAVertex) {
  // The unit tetrahedron and its reflection through the origin, sharing the
  // origin (vertex 0). Reflection reverses orientation, so b's triangles are
  // a's with 1, 2, 3 -> 4, 5, 6 and two corners swapped.
  IndexedMesh m = tetrahedron();
  m.positions.push_back({-1, 0, 0});
  m.positions.push_back({0, -1, 0});
  m.positions.push_back({0, 0, -1});
  for (Triangle t : tetrahedron().triangles) {
    for (VertexId& c : t) c = c == 0 ? 0 : c + 3;
    m.triangles.push_back({t[0], t[2], t[1]});
  }
  const MeshMeasures r = measure_mesh(m);
  EXPECT_TRUE(r.closed());
  EXPECT_FALSE(r.manifold());
  EXPECT_EQ(r.non_manifold_vertices, 1u);
  EXPECT_EQ(r.non_manifold_edges, 0u);
  EXPECT_TRUE(r.oriented());
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.euler, 3);  // 7 - 12 + 8
  EXPECT_NEAR(r.volume, 2.0 / 6.0, 1e-15);
}

TEST(Measures, NonManifoldEdge) {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.non_manifold_edges, 1u);
  EXPECT_EQ(r.non_manifold_vertices, 2u);  // both ends of the edge
  EXPECT_EQ(r.edges, 7u);
  EXPECT_EQ(r.boundary_edges, 6u);
  EXPECT_FALSE(r.closed());
  EXPECT_FALSE(r.manifold());
  EXPECT_EQ(r.components, 1u);
  EXPECT_EQ(r.euler, 1);  // 5 - 7 + 3
}

TEST(Measures, FlippedTriangleGivesInconsistentEdges) {
  IndexedMesh m = tetrahedron();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.inconsistent_edges, 3u);
  EXPECT_FALSE(r.oriented());
  EXPECT_TRUE(r.closed());
  EXPECT_TRUE(r.manifold());
  EXPECT_EQ(r.euler, 2);
  // Taken about the box centre c = (1/2, 1/2, 1/2), face (1, 2, 3) adds
  // det(p1 - c, p2 - c, p3 - c) / 6 = -1/12; flipped it adds +1/12.
  EXPECT_NEAR(r.volume, 1.0 / 6.0 + 2.0 / 12.0, 1e-15);
}

TEST(Measures, DegenerateTriangles) {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1e-14, 0}, {0.5, 1e-6, 0}};
  m.triangles = {
      {0, 0, 3},  // repeated index
      {0, 1, 2},  // collinear: zero area
      {0, 2, 4},  // cross 2e-14 <= 1e-12 * 4: zero up to rounding
      {0, 2, 5},  // thin but real: cross 2e-6
      {0, 1, 3},  // fine
  };
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.degenerate_triangles, 3u);
  EXPECT_EQ(r.triangles, 5u);
  EXPECT_EQ(r.invalid_triangles, 0u);
  // The repeated-index triangle is not a face: 4 faces, on 6 vertices.
  EXPECT_EQ(r.isolated_vertices, 0u);
  // The positions are float: 1e-14 and 1e-6 as their nearest floats.
  EXPECT_NEAR(r.area, 0.5 * (2.0 * double(1e-14f) + 2.0 * double(1e-6f) + 1.0), 1e-15);
}

TEST(Measures, RepeatedIndexTriangleIsNotAFace) {
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 1}};
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.degenerate_triangles, 1u);
  EXPECT_EQ(r.edges, 0u);
  EXPECT_EQ(r.isolated_vertices, 3u);
  EXPECT_EQ(r.components, 0u);
  EXPECT_EQ(r.euler, 0);
  EXPECT_EQ(r.area, 0.0);
}

TEST(Measures, InvalidIndicesAreCountedAndIgnored) {
  IndexedMesh m = tetrahedron();
  m.triangles.push_back({0, 1, 99});
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.invalid_triangles, 1u);
  EXPECT_EQ(r.triangles, 5u);
  EXPECT_EQ(r.euler, 2);
  EXPECT_TRUE(r.closed());
  EXPECT_NEAR(r.volume, 1.0 / 6.0, 1e-15);
}

TEST(Measures, CoincidentVertices) {
  IndexedMesh m;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  m.positions = {
      {1, 2, 3}, {1, 2, 3}, {4, 5, 6}, {1, 2, 3},  // three copies: 2
      {0.0, 0, 0}, {-0.0, 0, 0},                     // -0 == 0: 1
      {nan, 0, 0}, {nan, 0, 0},                      // NaN equals nothing: 0
      {1, 2, std::nextafter(3.0f, 4.0f)},            // one float step off: 0
  };
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.coincident_vertices, 3u);
  EXPECT_EQ(r.isolated_vertices, m.positions.size());
  EXPECT_EQ(r.components, 0u);
}

TEST(Measures, CoincidentVerticesDoNotConnect) {
  // Two triangles touching at a point held by two distinct vertices.
  IndexedMesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {-1, 0, 0}, {0, -1, 0}};
  m.triangles = {{0, 1, 2}, {3, 4, 5}};
  const MeshMeasures r = measure_mesh(m);
  EXPECT_EQ(r.coincident_vertices, 1u);
  EXPECT_EQ(r.components, 2u);
  EXPECT_EQ(r.non_manifold_vertices, 0u);
  EXPECT_EQ(r.boundary_loops, 2u);
}

TEST(Measures, EmptyMesh) {
  const MeshMeasures r = measure_mesh(IndexedMesh{});
  EXPECT_EQ(r.vertices, 0u);
  EXPECT_EQ(r.euler, 0);
  EXPECT_EQ(r.components, 0u);
  EXPECT_TRUE(r.closed());
  EXPECT_EQ(r.area, 0.0);
}

}  // namespace
}  // namespace isomesh
