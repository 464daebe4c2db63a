// The sparse path (voxelize_sparse + sparse_extract_isosurface) against the
// dense one (voxelize + marching_cubes / marching_cubes_33) on the same
// lattice: the same triangles as triples of vertex positions with the same
// winding, the same vertex positions to the bit (cell vertices too), normals
// within 0.01 degree, the same counts; and the sparse grid's size.
#include "isomesh/field/csg.h"
#include "isomesh/field/hypertexture.h"
#include "isomesh/field/noise_field.h"
#include "isomesh/field/scene.h"
#include "isomesh/field/shapes.h"
#include "isomesh/field/transform.h"
#include "isomesh/io/openvdb_volume.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"
#include "isomesh/mesher/sparse_marching_cubes.h"
#include "isomesh/volume/sparse_voxelizer.h"
#include "isomesh/volume/voxelizer.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace isomesh {
namespace {

using Key = std::array<std::int64_t, 3>;

// A vertex's lattice coordinates, quantized finely enough to tell vertices
// apart (the meshers keep them 1e-6 of an edge from each other) and coarsely
// enough that rounding in the last bits does not matter.
Key key_of(const GridGeometry& g, const Vec3f& p) {
  const Vec3 c = g.grid_coords(Vec3(p)) * double(1 << 20);
  return {std::llround(c.x), std::llround(c.y), std::llround(c.z)};
}

// Triangles as key triples rotated so that the smallest comes first (the
// winding kept), sorted.
std::vector<std::array<Key, 3>> triangle_keys(const IndexedMesh& m, const std::vector<Key>& keys) {
  std::vector<std::array<Key, 3>> out;
  out.reserve(m.triangles.size());
  for (const Triangle& t : m.triangles) {
    std::array<Key, 3> k{keys[t[0]], keys[t[1]], keys[t[2]]};
    const auto first = std::min_element(k.begin(), k.end()) - k.begin();
    std::rotate(k.begin(), k.begin() + first, k.end());
    out.push_back(k);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_same_mesh(const IndexedMesh& dense, const IndexedMesh& sparse, const GridGeometry& g) {
  ASSERT_EQ(sparse.vertex_count(), dense.vertex_count());
  ASSERT_EQ(sparse.triangle_count(), dense.triangle_count());
  ASSERT_EQ(sparse.normals.size(), dense.normals.size());
  std::map<Key, std::size_t> dense_at;
  std::vector<Key> dense_keys(dense.vertex_count()), sparse_keys(sparse.vertex_count());
  for (std::size_t v = 0; v < dense.vertex_count(); ++v) {
    dense_keys[v] = key_of(g, dense.positions[v]);
    ASSERT_TRUE(dense_at.emplace(dense_keys[v], v).second) << "two dense vertices at one place";
  }
  double worst_angle = 0.0;
  for (std::size_t v = 0; v < sparse.vertex_count(); ++v) {
    sparse_keys[v] = key_of(g, sparse.positions[v]);
    const auto it = dense_at.find(sparse_keys[v]);
    ASSERT_NE(it, dense_at.end()) << "sparse vertex " << v << " is not a dense vertex";
    ASSERT_EQ(sparse.positions[v], dense.positions[it->second]) << "vertex " << v;
    if (!dense.normals.empty()) {
      const Vec3 a(dense.normals[it->second]), b(sparse.normals[v]);
      worst_angle = std::max(worst_angle, std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / 3.14159265358979);
    }
  }
  EXPECT_LE(worst_angle, 0.01);
  EXPECT_TRUE(triangle_keys(dense, dense_keys) == triangle_keys(sparse, sparse_keys)) << "the triangles differ";
}

struct Compared {
  IndexedMesh dense, sparse;
  SparseVoxelizeReport report;
  std::size_t stored = 0;
};

Compared compare(const Field& field, const GridGeometry& grid, double iso, MeshMethod method) {
  Compared c;
  c.dense = extract_isosurface(voxelize(field, grid), iso, method);
  const SparseVolume sv = voxelize_sparse(field, grid, iso, {}, &c.report);
  c.stored = sv.stored_sample_count();
  c.sparse = sparse_extract_isosurface(sv, iso, method);
  return c;
}

GridGeometry scene_grid(const Scene& s, Index resolution) {
  return voxel_grid(s.bounds.empty() ? s.field->bounds() : s.bounds, {resolution, 0.0});
}

class SparseEqualsDense : public ::testing::TestWithParam<MeshMethod> {};

TEST_P(SparseEqualsDense, BuiltinScenes) {
  for (const std::string name : {"sphere", "torus", "csg", "double-torus", "gyroid", "cloud", "fire", "noisy-sphere", "marschner-lobb"}) {
    SCOPED_TRACE(name);
    const Scene s = builtin_scene(name);
    const GridGeometry g = scene_grid(s, 40);
    const Compared c = compare(*s.field, g, s.iso, GetParam());
    ASSERT_GT(c.dense.triangle_count(), 100u);
    expect_same_mesh(c.dense, c.sparse, g);
    EXPECT_GT(c.report.active_blocks, 0);
    EXPECT_LE(c.report.active_blocks, c.report.blocks);
  }
}

TEST_P(SparseEqualsDense, RandomThresholds) {
  std::mt19937_64 rng(11);
  const Scene sphere = builtin_scene("csg"), cloud = builtin_scene("cloud");
  for (int n = 0; n < 6; ++n) {
    const double iso_a = std::uniform_real_distribution<double>(-0.4, 0.4)(rng);
    const double iso_b = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
    SCOPED_TRACE("csg iso " + std::to_string(iso_a) + ", cloud iso " + std::to_string(iso_b));
    const GridGeometry ga = scene_grid(sphere, 33), gb = scene_grid(cloud, 33);
    Compared a = compare(*sphere.field, ga, iso_a, GetParam());
    expect_same_mesh(a.dense, a.sparse, ga);
    Compared b = compare(*cloud.field, gb, iso_b, GetParam());
    expect_same_mesh(b.dense, b.sparse, gb);
  }
}

// Dims that are not multiples of 8, and voxels of three different edges.
TEST_P(SparseEqualsDense, OddDimsAndAnisotropicSpacing) {
  GridGeometry g;
  g.dims = {37, 29, 45};
  g.spacing = Vec3(0.031, 0.043, 0.027);
  g.origin = Vec3(-0.55, -0.62, -0.6);
  for (const std::string name : {"torus", "cloud", "csg"}) {
    SCOPED_TRACE(name);
    const Scene s = builtin_scene(name);
    const Compared c = compare(*s.field, g, s.iso, GetParam());
    ASSERT_GT(c.dense.triangle_count(), 100u);
    expect_same_mesh(c.dense, c.sparse, g);
  }
}

// A rotated, mirrored lattice far from the origin.
TEST_P(SparseEqualsDense, RotatedMirroredLattice) {
  GridGeometry g;
  g.dims = {30, 26, 34};
  g.spacing = Vec3(0.05, 0.06, 0.045);
  glm::dmat3 r = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.6, Vec3(1.0, 2.0, 3.0)));
  r[2] = -r[2];  // mirror
  g.axes = r;
  g.origin = Vec3(1000.0) - r * (0.5 * Vec3(29 * 0.05, 25 * 0.06, 33 * 0.045));
  const auto field = std::make_shared<SphereField>(Vec3(1000.0), 0.6);
  const Compared c = compare(*field, g, 0.1, GetParam());
  ASSERT_GT(c.dense.triangle_count(), 100u);
  expect_same_mesh(c.dense, c.sparse, g);
}

TEST_P(SparseEqualsDense, ClosedManifoldWhereTheSurfaceStaysInside) {
  for (const std::string name : {"sphere", "torus", "csg", "double-torus", "cloud"}) {
    SCOPED_TRACE(name);
    const Scene s = builtin_scene(name);
    const GridGeometry g = scene_grid(s, 48);
    const SparseVolume sv = voxelize_sparse(*s.field, g, s.iso);
    const MeshMeasures m = measure_mesh(sparse_extract_isosurface(sv, s.iso, GetParam()));
    EXPECT_TRUE(m.closed());
    EXPECT_TRUE(m.manifold());
    EXPECT_TRUE(m.oriented());
    EXPECT_EQ(m.degenerate_triangles, 0u);
    EXPECT_EQ(m.coincident_vertices, 0u);
    if (name == "sphere") EXPECT_EQ(m.euler, 2);
    if (name == "torus") EXPECT_EQ(m.euler, 0);
    if (name == "double-torus") EXPECT_EQ(m.euler, -2);
  }
}

TEST_P(SparseEqualsDense, SameMeshAtOneAndTwoThreads) {
  const Scene s = builtin_scene("cloud");
  const GridGeometry g = scene_grid(s, 40);
  IndexedMesh one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = sparse_extract_isosurface(voxelize_sparse(*s.field, g, s.iso), s.iso, GetParam());
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = sparse_extract_isosurface(voxelize_sparse(*s.field, g, s.iso), s.iso, GetParam());
  }
  ASSERT_EQ(one.vertex_count(), two.vertex_count());
  ASSERT_EQ(one.triangle_count(), two.triangle_count());
  EXPECT_TRUE(std::equal(one.positions.begin(), one.positions.end(), two.positions.begin()));
  EXPECT_TRUE(std::equal(one.normals.begin(), one.normals.end(), two.normals.begin()));
  EXPECT_TRUE(std::equal(one.triangles.begin(), one.triangles.end(), two.triangles.begin()));
}

INSTANTIATE_TEST_SUITE_P(Methods, SparseEqualsDense, ::testing::Values(MeshMethod::mc, MeshMethod::mc33),
                         [](const auto& info) { return to_string(info.param); });

// A small sphere in a big box: the stored samples are a small share of the
// lattice, with a Lipschitz bound (sphere) and without one (hypertexture,
// discarded by its bounds and by sampling).
TEST(SparseVolumeSize, SmallSphereInABigBox) {
  const GridGeometry g = voxel_grid(Box3::cube(1.0), {128, 0.0});
  const double dense = double(g.sample_count());
  const SphereField sphere(Vec3(0.1, -0.05, 0.02), 0.06);
  SparseVoxelizeReport rep;
  const SparseVolume sv = voxelize_sparse(sphere, g, 0.0, {}, &rep);
  const double ratio = double(sv.stored_sample_count()) / dense;
  std::printf("[sparse] sphere r 0.06 in [-1,1]^3 at 128: %zu of %.0f samples stored (%.3f%%), %lld of %lld blocks active, "
              "%zu bytes\n", sv.stored_sample_count(), dense, 100.0 * ratio, (long long)rep.active_blocks, (long long)rep.blocks,
              sv.memory_bytes());
  EXPECT_LT(ratio, 0.02);
  // The blocks within one block of an active one, no more.
  EXPECT_LE(sv.stored_sample_count(), std::size_t(27 * 512 * rep.active_blocks));
  EXPECT_GT(rep.by_lipschitz, rep.blocks / 2);  // most of the box is proven empty without sampling
  // Fewer field evaluations than the dense voxelizer's one per sample.
  EXPECT_LT(double(rep.field_evaluations), 0.05 * dense);
  expect_same_mesh(extract_isosurface(voxelize(sphere, g), 0.0, MeshMethod::mc),
                   sparse_extract_isosurface(sv, 0.0, MeshMethod::mc), g);

  const HypertextureField cloud(Vec3(0.1, -0.05, 0.02), 0.03, 0.08, NoiseField(NoiseKind::fbm, 3, 30.0, 4), 0.8);
  SparseVoxelizeReport crep;
  const SparseVolume cv = voxelize_sparse(cloud, g, 0.5, {}, &crep);
  const double cratio = double(cv.stored_sample_count()) / dense;
  std::printf("[sparse] hypertexture r 0.08 in [-1,1]^3 at 128: %.3f%% stored, %lld blocks by bounds, %lld by sampling\n",
              100.0 * cratio, (long long)crep.by_bounds, (long long)crep.by_sampling);
  EXPECT_LT(cratio, 0.02);
  EXPECT_GT(crep.by_bounds, crep.blocks * 9 / 10);
  EXPECT_EQ(crep.by_lipschitz, 0);
  expect_same_mesh(extract_isosurface(voxelize(cloud, g), 0.5, MeshMethod::mc33),
                   sparse_extract_isosurface(cv, 0.5, MeshMethod::mc33), g);
}

// The stand-ins: every lattice sample reads its dense value where stored and
// a value on the dense value's side of iso elsewhere.
TEST(SparseVolumeSize, EverySampleOnItsSide) {
  const Scene s = builtin_scene("csg");
  const GridGeometry g = scene_grid(s, 30);
  const double iso = 0.05;
  const DenseVolume dense = voxelize(*s.field, g);
  const SparseVolume sv = voxelize_sparse(*s.field, g, iso);
  std::size_t equal = 0;
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) {
        const float d = dense.at(i, j, k), v = sv.value(i, j, k);
        ASSERT_EQ(double(d) >= iso, double(v) >= iso) << "at " << i << " " << j << " " << k;
        equal += d == v;
      }
  EXPECT_GE(equal, sv.stored_sample_count());
  EXPECT_LT(double(sv.inside_value()), iso + 2.0);
  EXPECT_GE(double(sv.inside_value()), iso);
  EXPECT_LT(double(sv.outside_value()), iso);
}

TEST(SparseVolumeSize, OtherThresholdIsRefused) {
  const Scene s = builtin_scene("sphere");
  const SparseVolume sv = voxelize_sparse(*s.field, scene_grid(s, 16), 0.0);
  EXPECT_THROW(sparse_extract_isosurface(sv, 0.1, MeshMethod::mc), std::invalid_argument);
}

// The saved grid, read back through the dense reader, meshes as the sparse one.
TEST(SparseVolumeFile, ReadBackMeshesTheSame) {
  Scene s = builtin_scene("torus");
  s.field = std::make_shared<TranslateField>(s.field, Vec3(0.2, -0.1, 0.3));
  const GridGeometry g = voxel_grid(Box3::cube(1.0), {48, 0.0});
  const SparseVolume sv = voxelize_sparse(*s.field, g, s.iso);
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / ("isomesh-sparse-" + std::to_string(::getpid()) + ".vdb");
  write_openvdb(path, sv);
  const DenseVolume back = read_openvdb(path);
  std::filesystem::remove(path);
  EXPECT_LT(back.geometry().sample_count(), g.sample_count());  // the active box only
  for (MeshMethod method : {MeshMethod::mc, MeshMethod::mc33}) {
    const IndexedMesh sparse = sparse_extract_isosurface(sv, s.iso, method);
    const IndexedMesh read = extract_isosurface(back, s.iso, method);
    ASSERT_EQ(read.triangle_count(), sparse.triangle_count());
    const MeshMeasures a = measure_mesh(read), b = measure_mesh(sparse);
    EXPECT_NEAR(a.area, b.area, 1e-9 * b.area);
    EXPECT_NEAR(a.volume, b.volume, 1e-9 * b.volume);
    EXPECT_TRUE(a.closed());
  }
}

}  // namespace
}  // namespace isomesh
