// Block skipping in the dense meshers (MarchingCubesOptions::blocks): the
// mask and the mesh are the same bit for bit with and without the block
// ranges, for every block size, and samples in blocks wholly on one side of
// the threshold are not read.
#include "isomesh/mesher/inside_mask.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/mesher/marching_cubes_33.h"
#include "isomesh/volume/block_range.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace isomesh {
namespace {

// A few smooth blobs in a volume that is mostly far below them, so that many
// blocks are wholly outside, some wholly inside, and the rest hold surface;
// optionally with NaN and infinite samples sprinkled in.
DenseVolume blobs(Index3 dims, unsigned seed, bool non_finite) {
  GridGeometry g;
  g.dims = dims;
  g.spacing = Vec3(0.5, 1.0, 1.5);
  g.origin = Vec3(-3.0, 2.0, 7.0);
  DenseVolume v(g);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Blob {
    Vec3 c;
    double r;
  };
  std::vector<Blob> bs;
  for (int b = 0; b < 3; ++b)
    bs.push_back({Vec3(u(rng) * double(dims[0]), u(rng) * double(dims[1]), u(rng) * double(dims[2])), 2.0 + 6.0 * u(rng)});
  for (Index k = 0; k < dims[2]; ++k)
    for (Index j = 0; j < dims[1]; ++j)
      for (Index i = 0; i < dims[0]; ++i) {
        double f = 0.0;
        for (const Blob& b : bs) {
          const Vec3 d = Vec3(double(i), double(j), double(k)) - b.c;
          f += std::exp(-glm::dot(d, d) / (b.r * b.r));
        }
        v.at(i, j, k) = float(f);
      }
  if (non_finite) {
    std::uniform_int_distribution<Index> x(0, dims[0] - 1), y(0, dims[1] - 1), z(0, dims[2] - 1);
    const float special[] = {std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity(),
                             -std::numeric_limits<float>::infinity()};
    for (int n = 0; n < 12; ++n) v.at(x(rng), y(rng), z(rng)) = special[n % 3];
  }
  return v;
}

void expect_same_mesh(const IndexedMesh& a, const IndexedMesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t v = 0; v < a.positions.size(); ++v) {
    ASSERT_TRUE(std::isfinite(a.positions[v].x) && std::isfinite(a.positions[v].y) && std::isfinite(a.positions[v].z)) << "vertex " << v;
    ASSERT_EQ(a.positions[v], b.positions[v]) << "vertex " << v;
    ASSERT_EQ(a.normals[v], b.normals[v]) << "vertex " << v;
  }
  for (std::size_t t = 0; t < a.triangles.size(); ++t) ASSERT_EQ(a.triangles[t], b.triangles[t]) << "triangle " << t;
}

TEST(BlockSkip, MaskAndMeshesAreIdenticalForEveryBlockSize) {
  const Index3 shapes[] = {{70, 33, 41}, {130, 17, 9}, {64, 64, 3}, {1, 20, 20}, {2, 2, 2}};
  int meshes = 0;
  std::size_t triangles = 0;
  for (const Index3& dims : shapes)
    for (bool non_finite : {false, true}) {
      const DenseVolume v = blobs(dims, unsigned(dims[0] * 7 + dims[1] + non_finite), non_finite);
      for (Index block : {1, 3, 8, 16, 100}) {
        const BlockRange blocks(v, block);
        for (double iso : {0.05, 0.3, 0.7, 1.2, -1.0, 10.0}) {
          const InsideMask plain(v, iso), skipping(v, iso, &blocks);
          for (Index k = 0; k < dims[2]; ++k)
            for (Index j = 0; j < dims[1]; ++j)
              for (Index w = 0; w <= plain.words_per_row(); ++w)
                ASSERT_EQ(plain.row(j, k)[w], skipping.row(j, k)[w])
                    << dims[0] << "x" << dims[1] << "x" << dims[2] << " block " << block << " iso " << iso << " row " << j << "," << k;
          MarchingCubesOptions with;
          with.blocks = &blocks;
          const IndexedMesh mc = marching_cubes(v, iso), mc_blocks = marching_cubes(v, iso, with);
          expect_same_mesh(mc, mc_blocks);
          expect_same_mesh(marching_cubes_33(v, iso), marching_cubes_33(v, iso, with));
          triangles += mc.triangle_count();
          ++meshes;
        }
      }
    }
  EXPECT_EQ(meshes, 5 * 2 * 5 * 6);
  EXPECT_GT(triangles, 10000u);  // the cases hold surface, not only empty volumes
}

TEST(BlockSkip, SamplesOfUniformBlocksAreNotRead) {
  DenseVolume v = blobs({96, 40, 40}, 5, false);
  const BlockRange blocks(v, 8);
  // Find a block wholly below iso and change one of its inner samples after
  // the ranges were taken: the skipping mask must not see the change.
  const double iso = 0.5;
  for (Index b = 0; b < blocks.block_count(); ++b) {
    if (!(blocks.max(b) < iso)) continue;
    const Index bi = b % blocks.blocks()[0], bj = (b / blocks.blocks()[0]) % blocks.blocks()[1], bk = b / (blocks.blocks()[0] * blocks.blocks()[1]);
    const Index i = bi * 8 + 3, j = bj * 8 + 3, k = bk * 8 + 3;
    v.at(i, j, k) = 100.0f;
    const InsideMask plain(v, iso), skipping(v, iso, &blocks);
    EXPECT_TRUE(plain.inside(i, j, k));
    EXPECT_FALSE(skipping.inside(i, j, k));
    return;
  }
  FAIL() << "no block wholly outside";
}

TEST(BlockSkip, RangesOfAnotherVolumeAreRefused) {
  const DenseVolume a = blobs({20, 20, 20}, 1, false), b = blobs({20, 21, 20}, 1, false);
  const BlockRange blocks(b, 8);
  MarchingCubesOptions with;
  with.blocks = &blocks;
  EXPECT_THROW(marching_cubes(a, 0.5, with), std::invalid_argument);
}

}  // namespace
}  // namespace isomesh
