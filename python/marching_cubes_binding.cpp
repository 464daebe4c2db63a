// isomesh.marching_cubes's compiled half: scikit-image's call on numpy
// arrays read in place (python/isomesh/__init__.py checks the arguments as
// scikit-image does, then calls marching_cubes_in_place).
#include "bindings.h"
#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/mesher/cell_selection.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/array_view.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <utility>

namespace py = pybind11;

namespace isomesh::python {
namespace {

// Whether the array can be read in place: a dtype the library reads, native
// byte order, strides whole elements.
bool readable_in_place(const py::array& a) {
  const auto type = element_type(a.dtype());
  if (!type || a.ndim() != 3) return false;
  if (a.dtype().attr("isnative").cast<bool>() == false) return false;
  for (py::ssize_t d = 0; d < 3; ++d)
    if (a.strides(d) % py::ssize_t(element_bytes(*type)) != 0) return false;
  return true;
}

// A 3-D numpy array (axes 0, 1, 2), every `step`-th sample, as a grid whose x
// is the array's axis of smallest stride (so that rows are read in memory
// order whatever the layout). Grid axis c is array axis axis[c]; the grid is
// meshed in its own frame, in units of samples of the original array, and
// the coordinates are then put in array axis order (finish_vertices).
struct NumpyGrid {
  ArrayView view;
  std::array<int, 3> axis{0, 1, 2};
};

NumpyGrid numpy_grid(const void* data, ElementType type, const std::array<Index, 3>& shape, const std::array<Index, 3>& strides,
                     Index step) {
  NumpyGrid g;
  // Stable, from the last array axis: C order keeps x = axis 2.
  g.axis = {2, 1, 0};
  std::stable_sort(g.axis.begin(), g.axis.end(),
                   [&](int a, int b) { return std::abs(strides[std::size_t(a)]) < std::abs(strides[std::size_t(b)]); });
  g.view.data = data;
  g.view.type = type;
  for (int c = 0; c < 3; ++c) {
    const std::size_t a = std::size_t(g.axis[std::size_t(c)]);
    g.view.geometry.dims[std::size_t(c)] = (shape[a] - 1) / step + 1;
    g.view.geometry.spacing[c] = double(step);
    g.view.strides[std::size_t(c)] = strides[a] * step;
  }
  return g;
}

// Whether the grid's axes in array order are an odd permutation (a mirror).
bool mirrors(const NumpyGrid& g) {
  int inversions = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) inversions += g.axis[std::size_t(a)] > g.axis[std::size_t(b)];
  return inversions % 2 == 1;
}

std::array<Index, 3> element_strides(const py::array& a) {
  const auto bytes = py::ssize_t(a.itemsize());
  return {Index(a.strides(0) / bytes), Index(a.strides(1) / bytes), Index(a.strides(2) / bytes)};
}
std::array<Index, 3> shape_of(const py::array& a) { return {Index(a.shape(0)), Index(a.shape(1)), Index(a.shape(2))}; }

// The vertices of a mesh of the grid, in the grid's frame, made what
// scikit-image returns: positions and normals in array axis order (in
// place), and its `values`: for each vertex, the largest spread of samples
// (max - min, the level counted in both) over the meshed cells that hold it.
// A coordinate on a sample plane puts the vertex in the cells on both sides
// of it; the others in the one cell around them.
template <typename Reader>
void finish_vertices(const Reader& samples, const NumpyGrid& grid, double level, IndexedMesh& mesh, const std::uint8_t* mask,
                     const std::array<Index, 3>& mask_strides, float* values) {
  const GridGeometry& g = grid.view.geometry;
  const Index3& stride = grid.view.strides;
  const double step = g.spacing.x;
  const bool normals = !mesh.normals.empty();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.positions.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      Vec3f& position = mesh.positions[v];
      std::array<Index, 3> lo{}, hi{};
      int on_planes = 0, along = 0;  // coordinates on a sample plane; the one that is not
      for (int c = 0; c < 3; ++c) {
        const double x = double(position[c]) / step, f = std::floor(x);
        const bool on_plane = x == f;
        on_planes += on_plane;
        if (!on_plane) along = c;
        lo[std::size_t(c)] = std::max<Index>(0, Index(f) - (on_plane ? 1 : 0));
        hi[std::size_t(c)] = std::min<Index>(g.dims[std::size_t(c)] - 2, Index(f));
      }
      // The spread of the samples of each cell, from their min and max taken
      // exactly (in float), as scikit-image's (v - level) differences give it.
      auto spread = [level](float mn, float mx) { return std::max(0.0, double(mx) - level) - std::min(0.0, double(mn) - level); };
      double best = 0.0;
      if (on_planes == 2 && !mask) {
        // An edge vertex (nearly all of them): its cells share the edge; each
        // of the 3 x 3 sample pairs along it is read once.
        const std::size_t u = std::size_t((along + 1) % 3), w = std::size_t((along + 2) % 3);
        const Index su = stride[u], sw = stride[w];
        std::array<Index, 3> at{lo};
        at[std::size_t(along)] = Index(std::floor(double(position[along]) / step));
        const Index base = at[0] * stride[0] + at[1] * stride[1] + at[2] * stride[2];
        const Index step_along = stride[std::size_t(along)];
        float pmin[3][3], pmax[3][3];
        const Index nu = hi[u] - lo[u] + 1, nw = hi[w] - lo[w] + 1;  // 1 or 2 cells each way
        for (Index b = 0; b <= nw; ++b)
          for (Index a = 0; a <= nu; ++a) {
            const Index p = base + a * su + b * sw;
            const float x0 = samples.value(p), x1 = samples.value(p + step_along);
            pmin[b][a] = std::min(x0, x1);
            pmax[b][a] = std::max(x0, x1);
          }
        for (Index b = 0; b < nw; ++b)
          for (Index a = 0; a < nu; ++a) {
            const float mn = std::min({pmin[b][a], pmin[b][a + 1], pmin[b + 1][a], pmin[b + 1][a + 1]});
            const float mx = std::max({pmax[b][a], pmax[b][a + 1], pmax[b + 1][a], pmax[b + 1][a + 1]});
            best = std::max(best, spread(mn, mx));
          }
      } else {
        for (Index k = lo[2]; k <= hi[2]; ++k)
          for (Index j = lo[1]; j <= hi[1]; ++j)
            for (Index i = lo[0]; i <= hi[0]; ++i) {
              // Cells are picked by the mask at their far corner, as scikit-image does.
              if (mask && !mask[(i + 1) * mask_strides[0] + (j + 1) * mask_strides[1] + (k + 1) * mask_strides[2]]) continue;
              const Index p = i * stride[0] + j * stride[1] + k * stride[2];
              float mn = std::numeric_limits<float>::infinity(), mx = -mn;
              for (int corner = 0; corner < 8; ++corner) {
                const float x = samples.value(p + (corner & 1) * stride[0] + ((corner >> 1) & 1) * stride[1] + ((corner >> 2) & 1) * stride[2]);
                mn = std::min(mn, x);
                mx = std::max(mx, x);
              }
              best = std::max(best, spread(mn, mx));
            }
      }
      values[v] = float(best);
      const Vec3f p = position;
      for (int c = 0; c < 3; ++c) position[grid.axis[std::size_t(c)]] = p[c];
      if (normals) {
        const Vec3f n = mesh.normals[v];
        for (int c = 0; c < 3; ++c) mesh.normals[v][grid.axis[std::size_t(c)]] = n[c];
      }
    }
  });
}

// isomesh.marching_cubes after its arguments are checked (in Python):
// returns (verts, faces, normals, values) in array axis order, verts in
// samples of the original array, faces wound as scikit-image winds them for
// `descent` when `descent` is set.
py::tuple marching_cubes_in_place(const py::array& volume, double level, Index step, bool topology_correct,
                                  const std::optional<py::array>& mask, int threads, double min_edge_fraction, bool descent) {
  if (!readable_in_place(volume)) throw std::invalid_argument("marching_cubes: the volume cannot be read in place");
  const ElementType type = *element_type(volume.dtype());
  const NumpyGrid grid = numpy_grid(volume.data(), type, shape_of(volume), element_strides(volume), step);
  const GridGeometry& g = grid.view.geometry;

  // The mask as flags per cell, read at each cell's far corner (as
  // scikit-image does), in the volume's grid axis order.
  std::optional<ArrayView> flags;
  std::array<Index, 3> mask_strides{};  // per grid axis, stepped, in bytes
  const std::uint8_t* mask_data = nullptr;
  if (mask) {
    if (mask->itemsize() != 1) throw std::invalid_argument("marching_cubes: the mask is not of bool");
    mask_data = static_cast<const std::uint8_t*>(mask->data());
    ArrayView f;
    f.type = ElementType::uint8;
    f.data = mask_data + step * (mask->strides(0) + mask->strides(1) + mask->strides(2));
    for (std::size_t c = 0; c < 3; ++c) {
      mask_strides[c] = Index(mask->strides(grid.axis[c])) * step;
      f.strides[c] = mask_strides[c];
      f.geometry.dims[c] = g.dims[c] - 1;
    }
    flags = f;
  }

  IndexedMesh mesh;
  py::array_t<float> values;
  {
    py::gil_scoped_release unlocked;
    ThreadLimit limit(threads);
    std::optional<CellSelection> selection;
    if (flags) selection.emplace(*flags);
    MeshOptions options;
    options.min_edge_fraction = min_edge_fraction;
    options.selection = selection ? &*selection : nullptr;
    mesh = extract_isosurface(grid.view, level, topology_correct ? MeshMethod::mc33 : MeshMethod::mc, options);
    // The mesh winds counter-clockwise seen from outside in the grid's frame;
    // scikit-image's `descent` winds clockwise in array axis order, `ascent`
    // counter-clockwise. A mirror between the two frames turns the winding.
    if (descent != mirrors(grid)) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 1 << 16),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t t = r.begin(); t < r.end(); ++t) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
                        });
    }
  }
  if (mesh.positions.size() > std::size_t(INT32_MAX))
    throw std::length_error("marching_cubes: more than 2^31 vertices do not fit scikit-image's int32 faces");
  const auto nv = py::ssize_t(mesh.positions.size()), nt = py::ssize_t(mesh.triangles.size());
  values = py::array_t<float>(nv);
  {
    float* out = values.mutable_data();
    py::gil_scoped_release unlocked;
    ThreadLimit limit(threads);
    visit(grid.view, [&](auto reader) { finish_vertices(reader, grid, level, mesh, mask_data, mask_strides, out); });
  }
  py::array verts = owning_array<MeshBuffer<Vec3f>, float>(std::move(mesh.positions), {nv, 3});
  py::array normals = owning_array<MeshBuffer<Vec3f>, float>(std::move(mesh.normals), {nv, 3});
  // Vertex numbers below 2^31 read the same as int32 (scikit-image's dtype).
  py::array faces = owning_array<MeshBuffer<Triangle>, std::int32_t>(std::move(mesh.triangles), {nt, 3});
  return py::make_tuple(verts, faces, normals, values);
}

}  // namespace

void add_marching_cubes(py::module_& m) {
  m.def("readable_in_place", &readable_in_place, py::arg("array"));
  m.def("marching_cubes_in_place", &marching_cubes_in_place, py::arg("volume"), py::arg("level"), py::arg("step"),
        py::arg("topology_correct"), py::arg("mask"), py::arg("threads"), py::arg("min_edge_fraction"), py::arg("descent"));
}

}  // namespace isomesh::python

