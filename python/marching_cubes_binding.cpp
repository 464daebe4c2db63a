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

// Whether grid axis c -> array axis axis[c] is an odd permutation (a mirror).
bool mirrors(const std::array<int, 3>& axis) {
  int inversions = 0;
  for (std::size_t p = 0; p < 3; ++p)
    for (std::size_t q = p + 1; q < 3; ++q) inversions += axis[p] > axis[q];
  return inversions % 2 == 1;
}

// The vertices of a mesh of the grid, in the grid's frame, made what
// scikit-image returns: positions and normals in array axis order (in
// place), and its `values`: for each vertex, the largest spread of samples
// (max - min, the level counted in both) over the meshed cells that hold it.
// A coordinate on a sample plane puts the vertex in the cells on both sides
// of it; the others in the one cell around them.
//
// The grid is the array in memory order (numpy_view, grid axis c = array
// axis axis[c]), meshed in its own frame in units of the array's samples;
// `mask` (may be null) holds the flags per cell with its `mask_strides`.
template <typename Reader>
void finish_vertices(const Reader& samples, const ArrayView& view, const std::array<int, 3>& axis, double level, IndexedMesh& mesh,
                     const std::uint8_t* mask, const Index3& mask_strides, float* values) {
  const GridGeometry& g = view.geometry;
  const Index3& stride = view.strides;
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
        const Index base = lo[0] * stride[0] + lo[1] * stride[1] + lo[2] * stride[2];  // lo[along]: the edge's start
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
      for (int c = 0; c < 3; ++c) position[axis[std::size_t(c)]] = p[c];
      if (normals) {
        const Vec3f n = mesh.normals[v];
        for (int c = 0; c < 3; ++c) mesh.normals[v][axis[std::size_t(c)]] = n[c];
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
  const std::array<int, 3> axis = memory_order(volume);
  const ArrayView view = numpy_view(volume, axis, step);

  // The mask (uint8 flags of the volume's shape) per cell, read at each
  // cell's far corner as scikit-image does, in the volume's grid order.
  std::optional<ArrayView> flags;
  if (mask) {
    if (!readable_in_place(*mask) || element_type(mask->dtype()) != ElementType::uint8)
      throw std::invalid_argument("marching_cubes: the mask is not a 3-D array of uint8 flags");
    ArrayView f = numpy_view(*mask, axis, step);
    f.data = static_cast<const std::uint8_t*>(f.data) + f.strides[0] + f.strides[1] + f.strides[2];
    for (std::size_t c = 0; c < 3; ++c) f.geometry.dims[c] = view.dims()[c] - 1;
    flags = f;
  }

  IndexedMesh mesh;
  MeshBuffer<float> values;
  {
    py::gil_scoped_release unlocked;
    ThreadLimit limit(threads);
    std::optional<CellSelection> selection;
    if (flags) selection.emplace(*flags);
    MeshOptions options;
    options.min_edge_fraction = min_edge_fraction;
    options.selection = selection ? &*selection : nullptr;
    mesh = extract_isosurface(view, level, topology_correct ? MeshMethod::mc33 : MeshMethod::mc, options);
    if (mesh.positions.size() > std::size_t(INT32_MAX))
      throw std::length_error("marching_cubes: more than 2^31 vertices do not fit scikit-image's int32 faces");
    // The mesh winds counter-clockwise seen from outside in the grid's frame;
    // scikit-image's `descent` winds clockwise in array axis order, `ascent`
    // counter-clockwise. A mirror between the two frames turns the winding.
    if (descent != mirrors(axis)) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 1 << 16),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t t = r.begin(); t < r.end(); ++t) std::swap(mesh.triangles[t][1], mesh.triangles[t][2]);
                        });
    }
    values.resize(mesh.positions.size());
    const std::uint8_t* mask_data = flags ? static_cast<const std::uint8_t*>(mask->data()) : nullptr;
    visit(view, [&](auto reader) {
      finish_vertices(reader, view, axis, level, mesh, mask_data, flags ? flags->strides : Index3{}, values.data());
    });
  }
  const auto nv = py::ssize_t(mesh.positions.size()), nt = py::ssize_t(mesh.triangles.size());
  py::array verts = owning_array<MeshBuffer<Vec3f>, float>(std::move(mesh.positions), {nv, 3});
  py::array normals = owning_array<MeshBuffer<Vec3f>, float>(std::move(mesh.normals), {nv, 3});
  // Vertex numbers below 2^31 read the same as int32 (scikit-image's dtype).
  py::array faces = owning_array<MeshBuffer<Triangle>, std::int32_t>(std::move(mesh.triangles), {nt, 3});
  py::array spreads = owning_array<MeshBuffer<float>, float>(std::move(values), {nv});
  return py::make_tuple(verts, faces, normals, spreads);
}

}  // namespace

void add_marching_cubes(py::module_& m) {
  m.def("readable_in_place", &readable_in_place, py::arg("array"));
  m.def("marching_cubes_in_place", &marching_cubes_in_place, py::arg("volume"), py::arg("level"), py::arg("step"),
        py::arg("topology_correct"), py::arg("mask"), py::arg("threads"), py::arg("min_edge_fraction"), py::arg("descent"));
}

}  // namespace isomesh::python

