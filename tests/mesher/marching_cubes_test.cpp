// Marching cubes on volumes made in code: agreement with VTK's
// vtkFlyingEdges3D, no cracks between cells, orientation, determinism.
#include "isomesh/mesher/marching_cubes.h"

#include "isomesh/core/parallel.h"
#include "vtk_agreement.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <limits>

namespace {

using namespace isomesh;

// A smooth random field: a sum of sines with fixed random frequencies and phases.
DenseVolume random_smooth_volume(Index3 dims, unsigned seed, Vec3 spacing = Vec3(1.0), Vec3 origin = Vec3(0.0)) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Wave {
    Vec3 k;
    double phase, amp;
  };
  std::vector<Wave> waves;
  for (int w = 0; w < 8; ++w) waves.push_back({Vec3(u(rng), u(rng), u(rng)) * 0.6, u(rng) * 6.28, 0.5 + u(rng)});
  GridGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  g.origin = origin;
  DenseVolume v(g);
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) {
        double s = 0.0;
        for (const Wave& w : waves) s += w.amp * std::sin(w.k.x * double(i) + w.k.y * double(j) + w.k.z * double(k) + w.phase);
        v.at(i, j, k) = float(s);
      }
  return v;
}

TEST(MarchingCubes, MatchesVtkFlyingEdgesOnRandomFields) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const DenseVolume v = random_smooth_volume({40, 43, 38}, seed, Vec3(0.3, 1.0, 2.5), Vec3(-5.0, 2.0, 10.0));
    const ValueRange r = v.range();
    for (int t = 0; t < 24; ++t) {
      const double iso = r.min + (r.max - r.min) * (0.02 + 0.96 * t / 23.0);
      test::expect_same_as_vtk(v, iso);
    }
  }
}

// White noise holds every one of the 256 corner patterns many times: the
// triangles are VTK's in every case (mc's table takes VTK's diagonals).
TEST(MarchingCubes, SameTrianglesAsVtkInEveryCase) {
  GridGeometry g;
  g.dims = {36, 34, 32};
  DenseVolume v(g);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (std::size_t n = 0; n < v.size(); ++n) v.data()[n] = u(rng);
  std::vector<int> seen(256, 0);
  for (Index k = 0; k + 1 < g.nz(); ++k)
    for (Index j = 0; j + 1 < g.ny(); ++j)
      for (Index i = 0; i + 1 < g.nx(); ++i) {
        int c = 0;
        for (int b = 0; b < 8; ++b) c |= int(v.at(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1)) >= 0.0f) << b;
        seen[std::size_t(c)] = 1;
      }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 256);
  test::expect_same_as_vtk(v, 0.0);
}

// Rows are processed 64 samples to a word: check rows that end just before,
// on and after word boundaries.
TEST(MarchingCubes, MatchesVtkAcrossWordBoundaries) {
  for (Index nx : {2, 3, 63, 64, 65, 66, 127, 128, 129, 200}) {
    const DenseVolume v = random_smooth_volume({nx, 9, 8}, unsigned(nx));
    const ValueRange r = v.range();
    for (int t = 1; t < 8; ++t) test::expect_same_as_vtk(v, double(r.min) + (double(r.max) - double(r.min)) * t / 8.0);
  }
}

TEST(MarchingCubes, EmptyWhenThresholdOutsideRange) {
  const DenseVolume v = random_smooth_volume({12, 15, 10}, 7);
  const ValueRange r = v.range();
  EXPECT_EQ(marching_cubes(v, double(r.max) + 1.0).triangle_count(), 0u);
  EXPECT_EQ(marching_cubes(v, double(r.min) - 1.0).triangle_count(), 0u);
  GridGeometry flat;
  flat.dims = {1, 9, 9};
  EXPECT_EQ(marching_cubes(DenseVolume(flat, 1.0f), 0.5).triangle_count(), 0u);
}

// Two cells sharing a face, in every sign pattern of their 12 corners and each
// of the three orientations: every boundary edge of the mesh lies on the block's
// outer faces, never across the shared face (no crack).
TEST(MarchingCubes, NoCracksBetweenNeighbouringCells) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<float> mag(0.05f, 1.0f);
  for (int axis = 0; axis < 3; ++axis) {
    GridGeometry g;
    g.dims = {2, 2, 2};
    g.dims[std::size_t(axis)] = 3;
    for (int pattern = 0; pattern < 4096; ++pattern) {
      DenseVolume v(g);
      for (int s = 0; s < 12; ++s) v.data()[s] = ((pattern >> s) & 1) ? mag(rng) : -mag(rng);
      const IndexedMesh m = marching_cubes(v, 0.0, {false});
      std::map<std::pair<VertexId, VertexId>, int> uses;
      for (const Triangle& t : m.triangles)
        for (int e = 0; e < 3; ++e) {
          VertexId a = t[std::size_t(e)], b = t[std::size_t((e + 1) % 3)];
          uses[{std::min(a, b), std::max(a, b)}]++;
        }
      const Vec3 hi = g.bounds().hi;
      for (const auto& [edge, n] : uses) {
        ASSERT_LE(n, 2) << "non-manifold edge, pattern " << pattern;
        if (n == 2) continue;
        const Vec3 p = m.positions[edge.first], q = m.positions[edge.second];
        bool on_outer_face = false;
        for (int a = 0; a < 3; ++a) {
          on_outer_face |= (p[a] == 0.0 && q[a] == 0.0) || (p[a] == hi[a] && q[a] == hi[a]);
        }
        ASSERT_TRUE(on_outer_face) << "crack: axis " << axis << " pattern " << pattern;
      }
    }
  }
}

// Normals point outward and agree with the winding: for a blob with a known
// inside, each triangle's face normal agrees with its vertices' normals.
TEST(MarchingCubes, WindingAgreesWithNormals) {
  const DenseVolume v = random_smooth_volume({32, 35, 30}, 11);
  const IndexedMesh m = marching_cubes(v, 0.3);
  ASSERT_GT(m.triangle_count(), 1000u);
  std::size_t agree = 0, total = 0;
  for (const Triangle& t : m.triangles) {
    const Vec3 a = m.positions[t[0]], b = m.positions[t[1]], c = m.positions[t[2]];
    const Vec3 fn = glm::cross(b - a, c - a);
    if (glm::length(fn) < 1e-9) continue;
    const Vec3 vn = Vec3(m.normals[t[0]]) + Vec3(m.normals[t[1]]) + Vec3(m.normals[t[2]]);
    agree += glm::dot(fn, vn) > 0.0;
    ++total;
  }
  // Gradient normals and facet normals can disagree only on badly shaped,
  // nearly degenerate triangles.
  EXPECT_GT(double(agree), 0.999 * double(total));
}

TEST(MarchingCubes, SameOutputWhateverTheThreadCount) {
  const DenseVolume v = random_smooth_volume({130, 51, 46}, 5);
  IndexedMesh one, two;
  {
    ThreadLimit limit(1);
    one = marching_cubes(v, 0.1);
  }
  {
    ThreadLimit limit(2);
    two = marching_cubes(v, 0.1);
  }
  ASSERT_EQ(one.positions.size(), two.positions.size());
  EXPECT_TRUE(one.positions == two.positions);
  EXPECT_TRUE(one.normals == two.normals);
  EXPECT_TRUE(one.triangles == two.triangles);
}

}  // namespace
