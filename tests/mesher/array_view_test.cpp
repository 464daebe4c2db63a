// Meshing samples read in place (volume/array_view.h) gives exactly the mesh
// of their float copy, whatever the memory layout (x, y or z fastest,
// negative strides, every other sample) and element type; a cell selection
// meshes exactly the selected cells' triangles, with no unused vertex.
#include "isomesh/mesh/unreferenced_vertices.h"
#include "isomesh/mesher/cell_selection.h"
#include "isomesh/mesher/inside_mask.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/array_view.h"
#include "isomesh/volume/dense_volume.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <set>
#include <vector>

namespace isomesh {
namespace {

GridGeometry geometry(const Index3& dims) {
  GridGeometry g;
  g.dims = dims;
  g.spacing = Vec3(0.5, 1.25, 2.0);
  g.origin = Vec3(-3.0, 1.0, 0.5);
  return g;
}

// Random integers in [-3, 3] (ties at integer thresholds), as doubles.
std::vector<double> random_values(const Index3& dims, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> pick(-3, 3);
  std::vector<double> v(std::size_t(dims[0] * dims[1] * dims[2]));
  for (double& x : v) x = double(pick(rng));
  return v;
}

void expect_same_mesh(const IndexedMesh& a, const IndexedMesh& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  ASSERT_EQ(a.normals.size(), b.normals.size());
  EXPECT_TRUE(std::equal(a.positions.begin(), a.positions.end(), b.positions.begin()));
  EXPECT_TRUE(std::equal(a.normals.begin(), a.normals.end(), b.normals.begin()));
  EXPECT_TRUE(std::equal(a.triangles.begin(), a.triangles.end(), b.triangles.begin()));
}

// The samples of `values` (x fastest) stored with axis `order[0]` fastest,
// then order[1], order[2]; optionally mirrored along y (negative stride) and
// with every other element a gap. Returns the buffer and the view into it.
template <typename T>
struct Stored {
  std::vector<T> buffer;
  ArrayView view;
};

template <typename T>
Stored<T> store(const std::vector<double>& values, const GridGeometry& g, std::array<int, 3> order, bool mirror_y, Index gap) {
  Stored<T> s;
  s.buffer.assign(values.size() * std::size_t(gap), T(0));
  Index3 stride{};
  Index run = gap;
  for (int a : order) {
    stride[std::size_t(a)] = run;
    run *= g.dims[std::size_t(a)];
  }
  Index base = 0;
  if (mirror_y) {
    base = (g.dims[1] - 1) * stride[1];
    stride[1] = -stride[1];
  }
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i)
        s.buffer[std::size_t(base + i * stride[0] + j * stride[1] + k * stride[2])] = T(values[std::size_t(g.linear(i, j, k))]);
  s.view.data = s.buffer.data() + base;
  s.view.type = std::is_same_v<T, float> ? ElementType::float32 : std::is_same_v<T, double> ? ElementType::float64
              : std::is_same_v<T, std::int16_t> ? ElementType::int16 : std::is_same_v<T, std::uint8_t> ? ElementType::uint8
              : ElementType::int32;
  s.view.geometry = g;
  s.view.strides = stride;
  return s;
}

DenseVolume float_copy(const std::vector<double>& values, const GridGeometry& g) {
  DenseVolume v(g);
  for (std::size_t n = 0; n < values.size(); ++n) v.data()[n] = float(values[n]);
  return v;
}

template <typename T>
void check_layouts(double offset) {
  const Index3 dims{70, 9, 11};  // more than one word per row
  const GridGeometry g = geometry(dims);
  std::vector<double> values = random_values(dims, 7);
  for (double& v : values) v += offset;
  const DenseVolume floats = float_copy(values, g);
  for (MeshMethod method : all_mesh_methods())
    for (double iso : {offset - 0.5, offset, offset + 1.0, offset + 0.25}) {
      const IndexedMesh expected = extract_isosurface(floats, iso, method);
      for (std::array<int, 3> order : {std::array<int, 3>{0, 1, 2}, {2, 1, 0}, {1, 2, 0}})
        for (bool mirror : {false, true})
          for (Index gap : {1, 2}) {
            SCOPED_TRACE(testing::Message() << to_string(method) << " iso " << iso << " order " << order[0] << order[1] << order[2]
                                            << " mirror " << mirror << " gap " << gap);
            const Stored<T> s = store<T>(values, g, order, mirror, gap);
            expect_same_mesh(extract_isosurface(s.view, iso, method), expected);
          }
    }
}

TEST(ArrayView, EveryLayoutGivesTheFloatCopysMesh) {
  check_layouts<float>(0.0);
  check_layouts<double>(0.0);
  check_layouts<std::int16_t>(0.0);
  check_layouts<std::int32_t>(0.0);
  check_layouts<std::uint8_t>(100.0);
}

TEST(ArrayView, InsideMaskEqualsTheFloatCopys) {
  const Index3 dims{130, 5, 4};
  const GridGeometry g = geometry(dims);
  const std::vector<double> values = random_values(dims, 3);
  const InsideMask expected(float_copy(values, g), 0.0);
  for (bool mirror : {false, true}) {
    const Stored<std::int16_t> s = store<std::int16_t>(values, g, {0, 1, 2}, mirror, 1);
    const Stored<double> t = store<double>(values, g, {2, 0, 1}, mirror, 1);
    const InsideMask a(s.view, 0.0), b(t.view, 0.0);
    for (Index k = 0; k < dims[2]; ++k)
      for (Index j = 0; j < dims[1]; ++j)
        for (Index i = 0; i < dims[0]; ++i) {
          ASSERT_EQ(a.inside(i, j, k), expected.inside(i, j, k));
          ASSERT_EQ(b.inside(i, j, k), expected.inside(i, j, k));
        }
  }
}

// Triangles as sets of their corner positions, for comparing meshes whose
// vertices are numbered differently.
std::set<std::array<float, 9>> triangle_set(const IndexedMesh& m) {
  std::set<std::array<float, 9>> s;
  for (const Triangle& t : m.triangles) {
    std::array<float, 9> p{};
    for (int c = 0; c < 3; ++c)
      for (int a = 0; a < 3; ++a) p[std::size_t(3 * c + a)] = m.positions[t[std::size_t(c)]][a];
    s.insert(p);
  }
  return s;
}

TEST(CellSelection, MeshesExactlyTheSelectedCells) {
  const Index3 dims{40, 12, 10};
  const GridGeometry g = geometry(dims);
  std::vector<double> values = random_values(dims, 11);
  for (double& v : values) v += 0.5;  // no ties: cells are meshed independently of their neighbours
  const DenseVolume floats = float_copy(values, g);
  // Cells with i < 17: the same triangles as the sub-volume of samples 0..17.
  std::vector<std::uint8_t> flags(std::size_t((dims[0] - 1) * (dims[1] - 1) * (dims[2] - 1)));
  ArrayView view = ArrayView::dense(flags.data(), ElementType::uint8, geometry({dims[0] - 1, dims[1] - 1, dims[2] - 1}));
  for (Index k = 0; k < dims[2] - 1; ++k)
    for (Index j = 0; j < dims[1] - 1; ++j)
      for (Index i = 0; i < dims[0] - 1; ++i) flags[std::size_t(i + (dims[0] - 1) * (j + (dims[1] - 1) * k))] = i < 17 ? 1 : 0;
  const CellSelection selection(view);
  GridGeometry part = g;
  part.dims[0] = 18;
  DenseVolume sub(part);
  for (Index k = 0; k < dims[2]; ++k)
    for (Index j = 0; j < dims[1]; ++j)
      for (Index i = 0; i < 18; ++i) sub.at(i, j, k) = floats.at(i, j, k);
  for (MeshMethod method : all_mesh_methods()) {
    MeshOptions options;
    options.selection = &selection;
    const IndexedMesh selected = extract_isosurface(floats, 0.0, method, options);
    const IndexedMesh expected = extract_isosurface(sub, 0.0, method);
    EXPECT_EQ(selected.triangle_count(), expected.triangle_count());
    EXPECT_EQ(triangle_set(selected), triangle_set(expected));
    // Every vertex is used: those on edges of cells left out are dropped.
    std::vector<bool> used(selected.vertex_count());
    for (const Triangle& t : selected.triangles)
      for (VertexId v : t) used[v] = true;
    EXPECT_EQ(std::count(used.begin(), used.end(), true), std::ptrdiff_t(selected.vertex_count()));
    EXPECT_EQ(selected.vertex_count(), expected.vertex_count());
  }
  // A selection of other cells is refused.
  MeshOptions wrong;
  wrong.selection = &selection;
  EXPECT_THROW(extract_isosurface(sub, 0.0, MeshMethod::mc, wrong), std::invalid_argument);
}

TEST(UnreferencedVertices, AreDroppedAndTrianglesRenumbered) {
  IndexedMesh m;
  for (int v = 0; v < 6; ++v) {
    m.positions.push_back(Vec3f(float(v), 0.0f, 0.0f));
    m.normals.push_back(Vec3f(0.0f, 0.0f, float(v)));
  }
  m.triangles = {{1, 3, 4}, {4, 3, 5}};
  EXPECT_EQ(remove_unreferenced_vertices(m), 2u);
  ASSERT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.positions[0].x, 1.0f);
  EXPECT_EQ(m.normals[3].z, 5.0f);
  EXPECT_EQ(m.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(m.triangles[1], (Triangle{2, 1, 3}));
}

}  // namespace
}  // namespace isomesh
