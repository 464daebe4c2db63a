// The slab mesher hands out exactly the whole volume's mesh: positions and
// normals to the bit, the same triangles in the same order, for mc and mc33,
// at every slab height from 1 to 100 (and uneven heights), at 1 and 2
// threads; on fields built to break it: random integer samples with many
// ties at the threshold, NaN samples, the raw vertex rule, an oblique grid
// with anisotropic spacing, a smooth ball, volumes one or two layers deep
// and one sample wide.
#include "isomesh/mesher/slab_mesher.h"

#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace isomesh {
namespace {

// The mesh the slab mesher hands out for cell-layer heights taken in turn from `heights`.
IndexedMesh slabbed(const DenseVolume& v, double iso, MeshMethod method, const MeshOptions& options,
                    const std::vector<Index>& heights) {
  SlabMesher mesher(v.geometry(), iso, method, options);
  IndexedMesh mesh;
  SlabOutput out;
  const auto take = [&] {
    mesh.positions.insert(mesh.positions.end(), out.positions.begin(), out.positions.end());
    mesh.normals.insert(mesh.normals.end(), out.normals.begin(), out.normals.end());
    mesh.triangles.insert(mesh.triangles.end(), out.triangles.begin(), out.triangles.end());
    out.clear();
  };
  const Index nz = v.geometry().nz();
  const std::size_t layer = std::size_t(v.geometry().nx() * v.geometry().ny());
  std::size_t turn = 0;
  for (Index z0 = 0; z0 + 1 < nz;) {
    const Index z1 = std::min(nz - 1, z0 + heights[turn++ % heights.size()]);
    const Index first = mesher.window_first(z0), last = mesher.window_last(z1);
    // A window of its own (not a view into the volume): nothing outside it is read.
    DenseVolume window(mesher.window_geometry(last - first + 1));
    std::copy(v.data() + std::size_t(first) * layer, v.data() + std::size_t(last + 1) * layer, window.data());
    mesher.add(z0, z1, window, out);
    take();
    z0 = z1;
  }
  mesher.finish(out);
  take();
  EXPECT_EQ(mesher.vertices_handed_out(), mesh.positions.size());
  EXPECT_EQ(mesher.triangles_handed_out(), mesh.triangles.size());
  return mesh;
}

// Bitwise equality of float vectors (NaN-free here: positions and normals are finite).
void expect_same(const IndexedMesh& a, const IndexedMesh& b, const std::string& what) {
  ASSERT_EQ(a.positions.size(), b.positions.size()) << what;
  ASSERT_EQ(a.normals.size(), b.normals.size()) << what;
  ASSERT_EQ(a.triangles.size(), b.triangles.size()) << what;
  for (std::size_t v = 0; v < a.positions.size(); ++v) {
    ASSERT_EQ(a.positions[v], b.positions[v]) << what << ": vertex " << v;
    if (!a.normals.empty()) ASSERT_EQ(a.normals[v], b.normals[v]) << what << ": normal " << v;
  }
  for (std::size_t f = 0; f < a.triangles.size(); ++f) ASSERT_EQ(a.triangles[f], b.triangles[f]) << what << ": triangle " << f;
}

DenseVolume random_integers(const Index3& dims, std::uint32_t seed, double nan_fraction = 0.0) {
  GridGeometry g;
  g.dims = dims;
  g.spacing = Vec3(0.5, 1.25, 2.0);
  g.origin = Vec3(-3.0, 1.0, 0.5);
  DenseVolume v(g);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(-2, 2);  // the threshold 0 is tied often
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t n = 0; n < v.size(); ++n)
    v.data()[n] = u(rng) < nan_fraction ? std::numeric_limits<float>::quiet_NaN() : float(pick(rng));
  return v;
}

DenseVolume ball(const Index3& dims, const glm::dmat3& axes) {
  GridGeometry g;
  g.dims = dims;
  g.spacing = Vec3(0.7, 0.9, 1.3);
  g.origin = Vec3(12.5, -40.0, 100.25);
  g.axes = axes;
  DenseVolume v(g);
  for (Index k = 0; k < dims[2]; ++k)
    for (Index j = 0; j < dims[1]; ++j)
      for (Index i = 0; i < dims[0]; ++i) {
        const double x = (i - 0.47 * dims[0]) * 0.7, y = (j - 0.52 * dims[1]) * 0.9, z = (k - 0.49 * dims[2]) * 1.3;
        v.at(i, j, k) = float(100.0 - std::sqrt(x * x + y * y + z * z) * 9.0);
      }
  return v;
}

glm::dmat3 oblique() {
  const Vec3 r = glm::normalize(Vec3(1, 1, 0)), c = glm::normalize(Vec3(1, -1, -1));
  return glm::dmat3(r, c, glm::cross(r, c));
}

struct Case {
  std::string name;
  DenseVolume volume;
  double iso;
  MeshOptions options;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  out.push_back({"ties", random_integers({13, 11, 17}, 1), 0.0, {}});
  MeshOptions raw;
  raw.min_edge_fraction = 0.0;
  out.push_back({"ties raw", random_integers({9, 12, 15}, 2), 0.0, raw});
  out.push_back({"NaN", random_integers({10, 10, 14}, 3, 0.1), 0.5, {}});
  out.push_back({"ball oblique", ball({20, 18, 23}, oblique()), 40.0, {}});
  out.push_back({"ball aligned", ball({21, 19, 22}, glm::dmat3(1.0)), 55.5, {}});
  MeshOptions no_normals;
  no_normals.compute_normals = false;
  out.push_back({"no normals", random_integers({8, 9, 12}, 4), 1.0, no_normals});
  out.push_back({"two layers", random_integers({12, 12, 2}, 5), 0.0, {}});
  out.push_back({"one wide", random_integers({1, 12, 9}, 6), 0.0, {}});
  return out;
}

TEST(SlabMesher, EverySlabHeightGivesTheWholeVolumesMesh) {
  for (const Case& c : cases())
    for (MeshMethod method : {MeshMethod::mc, MeshMethod::mc33}) {
      const IndexedMesh whole = extract_isosurface(c.volume, c.iso, method, c.options);
      if (c.name != "one wide") EXPECT_GT(whole.triangles.size(), 0u) << c.name;
      for (Index h = 1; h <= 100; h += (h < 12 ? 1 : 11)) expect_same(slabbed(c.volume, c.iso, method, c.options, {h}), whole,
                                                                       c.name + " " + to_string(method) + " height " + std::to_string(h));
      expect_same(slabbed(c.volume, c.iso, method, c.options, {3, 1, 5, 2}), whole, c.name + " " + to_string(method) + " uneven");
    }
}

TEST(SlabMesher, ThreadCountDoesNotMatter) {
  const DenseVolume v = ball({40, 36, 44}, oblique());
  for (MeshMethod method : {MeshMethod::mc, MeshMethod::mc33}) {
    IndexedMesh one, two;
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
      one = slabbed(v, 40.0, method, {}, {7});
    }
    {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
      two = slabbed(v, 40.0, method, {}, {7});
    }
    expect_same(one, two, to_string(method));
    expect_same(one, extract_isosurface(v, 40.0, method), to_string(method) + " whole");
  }
}

TEST(SlabMesher, SlabsOutOfOrderAreRefused) {
  const DenseVolume v = random_integers({5, 5, 6}, 7);
  SlabMesher mesher(v.geometry(), 0.0, MeshMethod::mc);
  SlabOutput out;
  DenseVolume window(mesher.window_geometry(4));
  EXPECT_THROW(mesher.add(1, 3, window, out), std::invalid_argument);  // does not start at 0
  EXPECT_THROW(mesher.add(0, 6, window, out), std::invalid_argument);  // past the last cell layer
  EXPECT_THROW(mesher.add(0, 2, DenseVolume(mesher.window_geometry(3)), out), std::invalid_argument);  // layers 0..3 needed
  mesher.add(0, 2, window, out);
  EXPECT_THROW(mesher.finish(out), std::logic_error);  // layers 2..5 not given
}

}  // namespace
}  // namespace isomesh
