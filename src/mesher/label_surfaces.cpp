// Discrete marching cubes for every label at once (label_surfaces.h).
//
// One pass in two parts, as the grey-value mesher's (cell_extractor.h):
// count per x-row of samples, prefix sums, fill at known offsets, parallel
// over z-layers, so the mesh does not depend on the thread count. A grid
// edge whose two samples differ holds one vertex for each of its two labels
// that is selected (the lower sample's first); sample (i, j, k) owns its x-,
// y- and z-edges' vertices, in that order. Rows that hold one label
// throughout (most of a segmentation's background) are passed over whole.
#include "isomesh/mesher/label_surfaces.h"

#include "isomesh/mesher/mc_table.h"
#include "label_samples.h"
#include "layer_progress.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <glm/matrix.hpp>

#include <atomic>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

namespace isomesh {
namespace detail {
namespace {

template <typename T>
class LabelMarcher {
 public:
  LabelMarcher(const LabelSamples<T>& s, const GridGeometry& g, const ProgressCallback& progress)
      : s_(s), g_(g), progress_(progress), nx_(s.nx), ny_(s.ny), nz_(s.nz) {}

  LabeledMesh run() {
    LabeledMesh out;
    if (nx_ < 2 || ny_ < 2 || nz_ < 2) return out;
    flat_ = uniform_rows(s_, [](T a, T b) { return a == b; });
    counts_.resize(flat_.size());
    tbb::parallel_for(tbb::blocked_range<Index>(0, nz_), [&](const tbb::blocked_range<Index>& r) { count(r.begin(), r.end()); });
    starts_ = row_starts(counts_, &RowCount::triangles);
    const std::uint64_t vertices = starts_.vertex.back(), triangles = starts_.element.back();
    out.mesh.positions.resize(vertices);
    out.mesh.triangles.resize(triangles);
    out.inside.resize(triangles);
    out_ = &out;
    tbb::parallel_for(tbb::blocked_range<Index>(0, nz_ - 1), [&](const tbb::blocked_range<Index>& r) { fill(r.begin(), r.end()); });
    if (glm::determinant(g_.axes) < 0.0)
      for (Triangle& t : out.mesh.triangles) std::swap(t[1], t[2]);  // mirrored axes turn the winding
    return out;
  }

 private:
  struct RowCount {
    std::uint32_t vertices = 0, triangles = 0;
  };
  // Per sample of a z-layer: its first vertex, and how many its x- and
  // y-edges hold (2 bits each), to find the y- and z-edges' vertices.
  struct Layer {
    std::vector<std::uint32_t> first;
    std::vector<std::uint8_t> held;
  };

  std::size_t row_index(Index j, Index k) const { return std::size_t(j + ny_ * k); }
  unsigned edge_vertices(T p, T q) const { return p == q ? 0u : unsigned(s_.selected(p)) + unsigned(s_.selected(q)); }

  // Rows (j, k) and its neighbours all one label: no vertex, no triangle.
  bool same_flat(Index j, Index k, Index j2, Index k2) const {
    return flat_[row_index(j2, k2)] && s_.row(j2, k2)[0] == s_.row(j, k)[0];
  }

  // Calls f(label value, case) for each selected label of the cell's corners.
  template <typename F>
  void for_each_label(const T* c, F&& f) const {
    for (int a = 0; a < 8; ++a) {
      const T v = c[a];
      bool seen = false;
      for (int b = 0; b < a; ++b) seen |= c[b] == v;
      if (seen || !s_.selected(v)) continue;
      int cs = 1 << a;
      for (int b = a + 1; b < 8; ++b) cs |= int(c[b] == v) << b;
      f(v, cs);
    }
  }

  // The corners of cell (i, j, k), corner c = x + 2y + 4z; false if all alike.
  bool corners(const T* r00, const T* r10, const T* r01, const T* r11, Index i, T* c) const {
    c[0] = r00[i], c[1] = r00[i + 1], c[2] = r10[i], c[3] = r10[i + 1];
    c[4] = r01[i], c[5] = r01[i + 1], c[6] = r11[i], c[7] = r11[i + 1];
    bool mixed = false;
    for (int n = 1; n < 8; ++n) mixed |= c[n] != c[0];
    return mixed;
  }

  void count(Index k0, Index k1) {
    const auto& table = mc::case_table();
    T c[8];
    for (Index k = k0; k < k1; ++k) {
      for (Index j = 0; j < ny_; ++j) {
        RowCount rc;
        const bool has_j = j + 1 < ny_, has_k = k + 1 < nz_;
        const bool quiet = flat_[row_index(j, k)] && (!has_j || same_flat(j, k, j + 1, k)) && (!has_k || same_flat(j, k, j, k + 1));
        if (!quiet) {
          const T* r = s_.row(j, k);
          const T* rj = has_j ? s_.row(j + 1, k) : nullptr;
          const T* rk = has_k ? s_.row(j, k + 1) : nullptr;
          for (Index i = 0; i < nx_; ++i) {
            if (i + 1 < nx_) rc.vertices += edge_vertices(r[i], r[i + 1]);
            if (rj) rc.vertices += edge_vertices(r[i], rj[i]);
            if (rk) rc.vertices += edge_vertices(r[i], rk[i]);
          }
        }
        if (has_j && has_k && !(quiet && same_flat(j, k, j + 1, k + 1))) {
          const T *r00 = s_.row(j, k), *r10 = s_.row(j + 1, k), *r01 = s_.row(j, k + 1), *r11 = s_.row(j + 1, k + 1);
          for (Index i = 0; i + 1 < nx_; ++i)
            if (corners(r00, r10, r01, r11, i, c))
              for_each_label(c, [&](T, int cs) { rc.triangles += table[std::size_t(cs)].triangle_count; });
        }
        counts_[row_index(j, k)] = rc;
      }
      layers_.layer_done();
    }
  }

  // Fills `layer` for sample layer k and, if `emit`, writes its vertices.
  void make_layer(Index k, Layer& layer, bool emit) {
    layer.first.resize(std::size_t(nx_ * ny_));
    layer.held.resize(std::size_t(nx_ * ny_));
    for (Index j = 0; j < ny_; ++j) {
      const std::size_t row = row_index(j, k);
      std::uint32_t next = std::uint32_t(starts_.vertex[row]);
      std::uint32_t* first = layer.first.data() + j * nx_;
      std::uint8_t* held = layer.held.data() + j * nx_;
      if (counts_[row].vertices == 0) {
        std::fill(first, first + nx_, next);
        std::fill(held, held + nx_, std::uint8_t(0));
        continue;
      }
      const T* r = s_.row(j, k);
      const T* rj = j + 1 < ny_ ? s_.row(j + 1, k) : nullptr;
      const T* rk = k + 1 < nz_ ? s_.row(j, k + 1) : nullptr;
      for (Index i = 0; i < nx_; ++i) {
        first[i] = next;
        const T p = r[i];
        const T ends[3] = {i + 1 < nx_ ? r[i + 1] : p, rj ? rj[i] : p, rk ? rk[i] : p};
        unsigned counts[3];
        for (int axis = 0; axis < 3; ++axis) {
          const T q = ends[axis];
          counts[axis] = edge_vertices(p, q);
          if (emit && counts[axis] != 0) {
            Vec3 at{double(i), double(j), double(k)};
            at[axis] += 0.5;
            const Vec3f position(g_.world(at.x, at.y, at.z));
            for (unsigned n = 0; n < counts[axis]; ++n) out_->mesh.positions[next + n] = position;
          }
          next += counts[axis];
        }
        held[i] = std::uint8_t(counts[0] | (counts[1] << 2));
      }
    }
  }

  void fill(Index k0, Index k1) {
    const auto& table = mc::case_table();
    std::array<std::array<int, 2>, 12> ends;
    for (int e = 0; e < 12; ++e) ends[std::size_t(e)] = mc::edge_corners(e);
    Layer lower, upper;
    make_layer(k0, lower, true);
    T c[8];
    for (Index k = k0; k < k1; ++k) {
      // Layer k + 1's vertices are written by the task that owns its cells
      // (the last layer, which has no cells, by the last task).
      make_layer(k + 1, upper, k + 1 < k1 || k + 1 == nz_ - 1);
      const Layer* layers[2] = {&lower, &upper};
      for (Index j = 0; j + 1 < ny_; ++j) {
        const std::size_t row = row_index(j, k);
        if (counts_[row].triangles == 0) continue;
        Triangle* tri = out_->mesh.triangles.data() + starts_.element[row];
        Label* tag = out_->inside.data() + starts_.element[row];
        const T *r00 = s_.row(j, k), *r10 = s_.row(j + 1, k), *r01 = s_.row(j, k + 1), *r11 = s_.row(j + 1, k + 1);
        for (Index i = 0; i + 1 < nx_; ++i) {
          if (!corners(r00, r10, r01, r11, i, c)) continue;
          for_each_label(c, [&](T v, int cs) {
            const mc::CellCase& cell = table[std::size_t(cs)];
            const Label label = s_.label(v);
            VertexId ids[12];
            for (int e = 0; e < 12; ++e) {
              if (!(cell.edge_mask >> e & 1)) continue;
              const int c0 = ends[std::size_t(e)][0], axis = e >> 2;
              const Layer& l = *layers[(c0 >> 2) & 1];
              const std::size_t at = std::size_t((j + ((c0 >> 1) & 1)) * nx_ + i + (c0 & 1));
              const unsigned held = l.held[at];
              std::uint32_t id = l.first[at] + (axis >= 1 ? (held & 3u) : 0u) + (axis == 2 ? (held >> 2) & 3u : 0u);
              // The lower sample's vertex comes first, where it has one.
              if (c[c0] != v) id += unsigned(s_.selected(c[c0]));
              ids[e] = id;
            }
            for (int t = 0; t < cell.triangle_count; ++t) {
              *tri++ = {ids[cell.edges[std::size_t(3 * t)]], ids[cell.edges[std::size_t(3 * t + 1)]],
                        ids[cell.edges[std::size_t(3 * t + 2)]]};
              *tag++ = label;
            }
          });
        }
      }
      std::swap(lower, upper);
      layers_.layer_done();
    }
  }

  const LabelSamples<T>& s_;
  const GridGeometry& g_;
  const ProgressCallback& progress_;
  Index nx_, ny_, nz_;
  std::vector<std::uint8_t> flat_;  // per row: one label throughout
  std::vector<RowCount> counts_;
  RowStarts starts_;
  LabeledMesh* out_ = nullptr;
  LayerProgress layers_{progress_, nz_};
};

}  // namespace
}  // namespace detail

LabeledMesh label_surfaces(const SampleVolume& volume, const LabelOptions& options) {
  return volume.visit([&](auto reader) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(reader.samples)>>;
    const detail::LabelSamples<T> samples = detail::label_samples(volume, reader, options);
    return detail::LabelMarcher<T>(samples, volume.geometry(), options.progress).run();
  });
}

std::vector<LabelCount> label_counts(const SampleVolume& volume) {
  std::map<Label, std::uint64_t> counts;
  volume.visit([&](auto reader) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(reader.samples)>>;
    const detail::LabelSamples<T> s = detail::label_samples(volume, reader, {});
    if constexpr (detail::LabelSamples<T>::kTable) {
      const std::vector<std::uint64_t>& stored = volume.stored_counts();
      for (std::size_t n = 0; n < stored.size(); ++n)
        if (stored[n] != 0) counts[s.label_table[n]] += stored[n];
    } else {
      // Runs of one label counted at once: a map lookup per run, not per sample.
      const std::size_t size = volume.size();
      for (std::size_t n = 0; n < size;) {
        std::size_t end = n + 1;
        while (end < size && s.data[end] == s.data[n]) ++end;
        counts[Label(s.data[n])] += end - n;
        n = end;
      }
    }
  });
  std::vector<LabelCount> out;
  for (const auto& [label, n] : counts) out.push_back({label, n});
  return out;
}

}  // namespace isomesh
