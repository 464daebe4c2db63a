// Label meshers (mesher/label_surfaces.h) on label volumes built to break
// them: a sphere, nested spheres, touching boxes, one-voxel labels, random
// checkerboards of labels (every one of the 48 symmetries of the grid), 256
// labels in uint16, labels on the border. Discrete marching cubes must give,
// label by label, exactly the mesh of mc on the label's 0/1 field at 0.5;
// the interface mesh must enclose each label's voxels exactly, wind from
// inside label to outside label, and keep each vertex in its cell when
// smoothed.
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/label_surfaces.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <vector>

namespace isomesh {
namespace {

using LabelAt = std::function<int(Index, Index, Index)>;

template <typename T>
SampleVolume label_volume(const Index3& dims, const LabelAt& label, StoredType type, const Vec3& spacing = Vec3(1.0)) {
  GridGeometry g;
  g.dims = dims;
  g.spacing = spacing;
  g.origin = Vec3(-2.0, 0.5, 3.0);
  SampleVolume v(g, type);
  T* s = static_cast<T*>(v.stored_data());
  for (Index k = 0; k < dims[2]; ++k)
    for (Index j = 0; j < dims[1]; ++j)
      for (Index i = 0; i < dims[0]; ++i) s[g.linear(i, j, k)] = T(label(i, j, k));
  return v;
}
SampleVolume labels8(const Index3& dims, const LabelAt& label) { return label_volume<std::uint8_t>(dims, label, StoredType::uint8); }

// mc on the 0/1 field of one label at 0.5.
IndexedMesh indicator_mesh(const SampleVolume& v, Label l) {
  DenseVolume f(v.geometry());
  const Index3 d = v.dims();
  for (Index k = 0; k < d[2]; ++k)
    for (Index j = 0; j < d[1]; ++j)
      for (Index i = 0; i < d[0]; ++i) f.at(i, j, k) = v.value(i, j, k) == float(l) ? 1.0f : 0.0f;
  MarchingCubesOptions o;
  o.compute_normals = false;
  return marching_cubes(f, 0.5, o);
}

// Triangles as sorted triples of positions, in a canonical rotation: two
// meshes with the same triangles (any vertex numbering) compare equal.
std::vector<std::array<float, 9>> triangle_set(const IndexedMesh& m) {
  std::vector<std::array<float, 9>> out;
  for (const Triangle& t : m.triangles) {
    std::array<Vec3f, 3> p{m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]};
    auto less = [](const Vec3f& a, const Vec3f& b) { return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z); };
    while (!(less(p[0], p[1]) && less(p[0], p[2]))) std::rotate(p.begin(), p.begin() + 1, p.end());  // keeps winding
    out.push_back({p[0].x, p[0].y, p[0].z, p[1].x, p[1].y, p[1].z, p[2].x, p[2].y, p[2].z});
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::uint64_t voxels_of(const SampleVolume& v, Label l) {
  for (const LabelCount& c : label_counts(v))
    if (c.label == l) return c.samples;
  return 0;
}

// Each label's surface from label_surfaces is mc's on its 0/1 field.
void expect_each_label_is_mc(const SampleVolume& v, const LabelOptions& o = {}) {
  const LabeledMesh all = label_surfaces(v, o);
  const LabelTriangles index = triangles_by_label(all);
  std::size_t triangles = 0;
  for (std::size_t n = 0; n < index.labels.size(); ++n) {
    const IndexedMesh mine = label_surface(all, index, n), mc = indicator_mesh(v, index.labels[n]);
    EXPECT_EQ(mine.triangles.size(), mc.triangles.size()) << "label " << index.labels[n];
    EXPECT_EQ(mine.positions.size(), mc.positions.size()) << "label " << index.labels[n];
    EXPECT_TRUE(triangle_set(mine) == triangle_set(mc)) << "label " << index.labels[n];
    triangles += mine.triangles.size();
  }
  EXPECT_EQ(triangles, all.mesh.triangles.size());
}

int sphere_label(Index i, Index j, Index k, double cx, double r) {
  const double x = double(i) - cx, y = double(j) - cx, z = double(k) - cx;
  return x * x + y * y + z * z <= r * r ? 1 : 0;
}

// Label 2 a shell around a ball of label 1, label 3 a box touching the shell.
SampleVolume shell_ball_and_box() {
  return labels8({24, 22, 22}, [](Index i, Index j, Index k) {
    if (sphere_label(i, j, k, 10.0, 3.5)) return 1;
    if (sphere_label(i, j, k, 10.0, 7.0)) return 2;
    if (i >= 17 && i <= 21 && j >= 4 && j <= 14 && k >= 5 && k <= 15) return 3;
    return 0;
  });
}

TEST(LabelSurfaces, SphereIsMcOfItsIndicatorAndClosed) {
  const SampleVolume v = labels8({20, 20, 20}, [](Index i, Index j, Index k) { return 7 * sphere_label(i, j, k, 9.3, 6.2); });
  expect_each_label_is_mc(v);
  const LabeledMesh m = label_surfaces(v);
  ASSERT_EQ(labels_in(m), std::vector<Label>{7});
  const MeshMeasures mm = measure_mesh(m.mesh);
  EXPECT_TRUE(mm.closed());
  EXPECT_TRUE(mm.manifold());
  EXPECT_TRUE(mm.oriented());
  EXPECT_EQ(mm.euler, 2);
  EXPECT_GT(mm.volume, 0.0);
  // Vertices at edge midpoints: every coordinate is a sample's or halfway.
  for (const Vec3f& p : m.mesh.positions) {
    const Vec3 g = v.geometry().grid_coords(Vec3(p));
    for (int a = 0; a < 3; ++a) EXPECT_EQ(std::fmod(2.0 * g[a], 1.0), 0.0);
  }
}

TEST(LabelSurfaces, NestedAndTouchingLabelsEachClosedWithTheirOwnTopology) {
  const SampleVolume v = shell_ball_and_box();
  expect_each_label_is_mc(v);
  const LabeledMesh m = label_surfaces(v);
  std::map<Label, long long> euler_expected{{1, 2}, {2, 4}, {3, 2}};
  const LabelTriangles index = triangles_by_label(m);
  ASSERT_EQ(index.labels, (std::vector<Label>{1, 2, 3}));
  for (std::size_t n = 0; n < index.labels.size(); ++n) {
    const MeshMeasures mm = measure_mesh(label_surface(m, index, n));
    EXPECT_TRUE(mm.closed() && mm.manifold() && mm.oriented()) << "label " << index.labels[n];
    EXPECT_EQ(mm.euler, euler_expected[index.labels[n]]) << "label " << index.labels[n];
  }
}

TEST(LabelSurfaces, OneVoxelLabelIsAnOctahedron) {
  const SampleVolume v = labels8({5, 5, 5}, [](Index i, Index j, Index k) { return i == 2 && j == 2 && k == 2 ? 9 : 4; });
  LabelOptions o;
  o.labels = std::vector<Label>{9};
  const LabeledMesh m = label_surfaces(v, o);
  EXPECT_EQ(m.mesh.triangles.size(), 8u);
  EXPECT_EQ(m.mesh.positions.size(), 6u);
  const MeshMeasures mm = measure_mesh(m.mesh);
  EXPECT_TRUE(mm.closed() && mm.manifold());
  EXPECT_NEAR(mm.volume, 4.0 / 3.0 * 0.125, 1e-6);  // the octahedron of radius 1/2
}

// Random labels inside a frame of background, all 48 symmetries of the grid:
// ties everywhere, many labels per cell; per-label triangle counts and Euler
// characteristics must not depend on the symmetry.
TEST(LabelSurfaces, RandomLabelsUnderEverySymmetry) {
  constexpr Index n = 9;
  std::mt19937 rng(17);
  std::uniform_int_distribution<int> pick(0, 4);
  std::vector<int> base(std::size_t(n * n * n));
  for (int& b : base) b = pick(rng);
  auto base_at = [&](Index i, Index j, Index k) {
    if (i == 0 || j == 0 || k == 0 || i == n - 1 || j == n - 1 || k == n - 1) return 0;
    return base[std::size_t(i + n * (j + n * k))];
  };
  std::map<Label, std::pair<std::size_t, long long>> reference;
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& perm : perms)
    for (int flips = 0; flips < 8; ++flips) {
      const SampleVolume v = labels8({n, n, n}, [&](Index i, Index j, Index k) {
        const Index in[3] = {i, j, k};
        Index c[3];
        for (int a = 0; a < 3; ++a) c[perm[std::size_t(a)]] = (flips >> a & 1) ? n - 1 - in[a] : in[a];
        return base_at(c[0], c[1], c[2]);
      });
      if (perm == perms[0] && flips == 0) expect_each_label_is_mc(v);
      const LabeledMesh m = label_surfaces(v);
      const LabelTriangles index = triangles_by_label(m);
      ASSERT_EQ(index.labels.size(), 4u);
      for (std::size_t l = 0; l < index.labels.size(); ++l) {
        const MeshMeasures mm = measure_mesh(label_surface(m, index, l));
        EXPECT_TRUE(mm.closed() && mm.manifold() && mm.oriented()) << "label " << index.labels[l];
        const auto figures = std::make_pair(mm.triangles, mm.euler);
        auto [it, first] = reference.emplace(index.labels[l], figures);
        if (!first) {
          EXPECT_EQ(it->second, figures) << "label " << index.labels[l] << " perm " << perm[0] << perm[1] << perm[2] << " flips " << flips;
        }
      }
    }
}

// A 3-D checkerboard of labels 1 and 2 inside a frame of background: every
// voxel of a label meets the others of its label only diagonally. Each
// label's marching-cubes surface stays closed and manifold (mc's table cuts
// diagonal corners apart); the interfaces meet at non-manifold edges
// wherever four faces around a voxel edge alternate.
TEST(LabelSurfaces, CheckerboardOfLabels) {
  const SampleVolume v = labels8({9, 8, 7}, [](Index i, Index j, Index k) {
    if (i == 0 || j == 0 || k == 0 || i == 8 || j == 7 || k == 6) return 0;
    return (i + j + k) % 2 == 0 ? 1 : 2;
  });
  expect_each_label_is_mc(v);
  const LabeledMesh m = label_surfaces(v);
  const LabelTriangles index = triangles_by_label(m);
  ASSERT_EQ(index.labels, (std::vector<Label>{1, 2}));
  for (std::size_t n = 0; n < 2; ++n) {
    const MeshMeasures mm = measure_mesh(label_surface(m, index, n));
    EXPECT_TRUE(mm.closed() && mm.manifold() && mm.oriented()) << "label " << index.labels[n];
    // Every voxel of the label is a separate octahedron: one sphere each.
    EXPECT_EQ(mm.euler, 2 * (long long)(voxels_of(v, index.labels[n]))) << "label " << index.labels[n];
  }
  InterfaceCounts counts;
  const LabeledMesh net = label_interfaces(v, {}, {}, &counts);
  const MeshMeasures all = measure_mesh(net.mesh);
  EXPECT_GT(all.non_manifold_edges, 0u);
  EXPECT_EQ(counts.junction_edges, all.non_manifold_edges);
  for (const LabelFigures& f : label_figures(net, Vec3(4.0)))
    if (f.label != 0) EXPECT_NEAR(f.volume, double(voxels_of(v, f.label)), 1e-9) << "label " << f.label;
}

TEST(LabelSurfaces, SelectionBackgroundAndBorder) {
  // Labels 1..3 in slabs along x; label 1 touches the border.
  const SampleVolume v = labels8({12, 6, 6}, [](Index i, Index, Index) { return int(i / 4) + 1; });
  LabelOptions o;
  o.labels = std::vector<Label>{2};
  LabeledMesh m = label_surfaces(v, o);
  EXPECT_EQ(labels_in(m), std::vector<Label>{2});
  expect_each_label_is_mc(v, o);
  // Background 2: labels 1 and 3 only.
  o.labels.reset();
  o.background = 2;
  m = label_surfaces(v, o);
  EXPECT_EQ(labels_in(m), (std::vector<Label>{1, 3}));
  // The slabs reach the border: open surfaces (mc's own there).
  EXPECT_GT(measure_mesh(m.mesh).boundary_edges, 0u);
}

TEST(LabelSurfaces, ManyLabelsInUint16) {
  // 256 labels, 1000..1255, one per 2x2x2 block of a 18^3 grid's inside.
  auto at = [](Index i, Index j, Index k) {
    if (i == 0 || j == 0 || k == 0 || i > 16 || j > 16 || k > 16) return 0;
    return 1000 + int((i - 1) / 2 + 8 * ((j - 1) / 2) + 64 * ((k - 1) / 2)) % 256;
  };
  const SampleVolume v = label_volume<std::uint16_t>({18, 18, 18}, at, StoredType::uint16);
  const LabeledMesh m = label_surfaces(v);
  const std::vector<Label> present = labels_in(m);
  EXPECT_EQ(present.size(), 256u);
  EXPECT_EQ(present.front(), 1000);
  EXPECT_EQ(present.back(), 1255);
  expect_each_label_is_mc(v);
}

TEST(LabelSurfaces, RefusesSamplesThatAreNotLabels) {
  GridGeometry g;
  g.dims = {3, 3, 3};
  DenseVolume f(g);
  f.at(1, 1, 1) = 2.5f;
  try {
    label_surfaces(SampleVolume(std::move(f)));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "labels: sample (1, 1, 1) is 2.5, not an integer label");
  }
  // Float samples holding integers are labels.
  DenseVolume h(g);
  h.at(1, 1, 1) = 3.0f;
  EXPECT_EQ(label_surfaces(SampleVolume(std::move(h))).mesh.triangles.size(), 8u);
}

// ---- interfaces

// Per label, from the interface mesh: closed, and (unsmoothed) enclosing
// exactly its voxels, with an area of one per voxel face it shows.
TEST(LabelInterfaces, EachLabelEnclosesExactlyItsVoxels) {
  const SampleVolume v = shell_ball_and_box();
  const LabeledMesh net = label_interfaces(v);
  const LabelTriangles index = triangles_by_label(net);
  ASSERT_EQ(index.labels, (std::vector<Label>{0, 1, 2, 3}));
  for (std::size_t n = 1; n < index.labels.size(); ++n) {
    const Label l = index.labels[n];
    const MeshMeasures mm = measure_mesh(label_surface(net, index, n));
    EXPECT_TRUE(mm.closed() && mm.oriented()) << "label " << l;
    EXPECT_NEAR(mm.volume, double(voxels_of(v, l)), 1e-6) << "label " << l;
    EXPECT_EQ(std::fmod(mm.area + 1e-9, 1.0) < 1e-6, true) << "label " << l;  // whole voxel faces
  }
  // label_figures gives label_surface's figures without building it.
  for (const LabelFigures& f : label_figures(net, Vec3(8.0))) {
    if (f.label == 0) continue;
    EXPECT_NEAR(f.volume, double(voxels_of(v, f.label)), 1e-6) << "label " << f.label;
  }
  // Each interface once: no two triangles alike.
  const auto tris = triangle_set(net.mesh);
  EXPECT_EQ(std::adjacent_find(tris.begin(), tris.end()), tris.end());
}

// Each triangle's normal points from its inside label into its outside one.
TEST(LabelInterfaces, NormalsPointFromInsideToOutsideLabel) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pick(0, 3);
  std::vector<int> r(10 * 10 * 10);
  for (int& x : r) x = pick(rng);
  const SampleVolume v = labels8({10, 10, 10}, [&](Index i, Index j, Index k) { return r[std::size_t(i + 10 * (j + 10 * k))]; });
  const LabeledMesh net = label_interfaces(v);
  ASSERT_GT(net.mesh.triangles.size(), 100u);
  for (std::size_t t = 0; t < net.mesh.triangles.size(); ++t) {
    const Triangle& tri = net.mesh.triangles[t];
    const Vec3 a(net.mesh.positions[tri[0]]), b(net.mesh.positions[tri[1]]), c(net.mesh.positions[tri[2]]);
    const Vec3 n = glm::normalize(glm::cross(b - a, c - a)), centre = (a + b + c) / 3.0;
    auto label_near = [&](const Vec3& p) {
      const Vec3 g = glm::round(v.geometry().grid_coords(p));
      return Label(v.value(Index(g.x), Index(g.y), Index(g.z)));
    };
    ASSERT_EQ(label_near(centre - 0.5 * n), net.inside[t]) << "triangle " << t;
    ASSERT_EQ(label_near(centre + 0.5 * n), net.outside[t]) << "triangle " << t;
  }
}

TEST(LabelInterfaces, JunctionsAreSharedEdges) {
  // Three labels meeting along a line: x < 5 is 1, else y < 5 is 2, else 3.
  const SampleVolume v = labels8({10, 10, 10}, [](Index i, Index j, Index k) {
    if (i == 0 || j == 0 || k == 0 || i == 9 || j == 9 || k == 9) return 0;
    return i < 5 ? 1 : j < 5 ? 2 : 3;
  });
  const LabeledMesh net = label_interfaces(v);
  const MeshMeasures mm = measure_mesh(net.mesh);
  EXPECT_GT(mm.non_manifold_edges, 0u);  // where three interfaces meet
  EXPECT_EQ(mm.boundary_edges, 0u);
  const LabelTriangles index = triangles_by_label(net);
  for (std::size_t n = 0; n < index.labels.size(); ++n) {
    const MeshMeasures one = measure_mesh(label_surface(net, index, n));
    EXPECT_TRUE(one.closed()) << "label " << index.labels[n];
  }
}

// The junction edges counted from the volume are the mesh's non-manifold
// edges: random labels (junctions, checkerboard faces, the border), selections.
TEST(LabelInterfaces, JunctionEdgesAreTheNonManifoldEdges) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> pick(0, int(seed % 3) + 2);
    const Index3 dims{Index(6 + seed), 9, Index(13 - seed)};
    std::vector<int> r(std::size_t(dims[0] * dims[1] * dims[2]));
    for (int& x : r) x = pick(rng);
    const SampleVolume v = labels8(dims, [&](Index i, Index j, Index k) { return r[std::size_t(i + dims[0] * (j + dims[1] * k))]; });
    for (const bool some : {false, true}) {
      LabelOptions o;
      if (some) o.labels = std::vector<Label>{1, 2};
      InterfaceCounts counts;
      const LabeledMesh net = label_interfaces(v, o, {}, &counts);
      const MeshMeasures mm = measure_mesh(net.mesh);
      EXPECT_GT(mm.non_manifold_edges, 0u);
      EXPECT_EQ(counts.junction_edges, mm.non_manifold_edges) << "seed " << seed << (some ? " labels 1,2" : "");
    }
  }
}

// Smoothing keeps each vertex within its cell, the interfaces shared, and
// each label's volume near its voxel count (measured: +0.9% on the
// sphere, -3.4% on the one-voxel slab).
TEST(LabelInterfaces, SmoothingStaysInCellsAndKeepsVolume) {
  auto at = [](Index i, Index j, Index k) {
    if (sphere_label(i, j, k, 12.0, 8.3)) return i >= 12 && j == 12 ? 2 : 1;  // a sphere with a one-voxel slab of label 2
    return 0;
  };
  const SampleVolume v = labels8({25, 25, 25}, at);
  const LabeledMesh flat = label_interfaces(v);
  InterfaceOptions o;
  o.smoothing_iterations = 20;
  const LabeledMesh smooth = label_interfaces(v, {}, o);
  ASSERT_EQ(flat.mesh.positions.size(), smooth.mesh.positions.size());
  for (std::size_t n = 0; n < flat.mesh.positions.size(); ++n) {
    const Vec3 d = glm::abs(Vec3(smooth.mesh.positions[n]) - Vec3(flat.mesh.positions[n]));
    ASSERT_LE(std::max({d.x, d.y, d.z}), 0.49 + 1e-5) << "vertex " << n;
  }
  for (const LabelFigures& f : label_figures(smooth, Vec3(12.0))) {
    if (f.label == 0) continue;
    const double voxels = double(voxels_of(v, f.label));
    EXPECT_NEAR(f.volume / voxels, 1.0, f.label == 1 ? 0.015 : 0.05) << "label " << f.label;
  }
  const MeshMeasures before = measure_mesh(flat.mesh), after = measure_mesh(smooth.mesh);
  EXPECT_LT(after.area, before.area);  // the staircase relaxed
  EXPECT_EQ(after.non_manifold_edges, before.non_manifold_edges);  // same connectivity
  EXPECT_EQ(after.boundary_edges, 0u);
}

}  // namespace
}  // namespace isomesh
