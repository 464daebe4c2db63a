#pragma once
// The shared engine of the marching-cubes meshers (private to src/mesher).
//
// Inside is value >= iso (NaN counts as outside). Every crossed grid edge gives
// exactly one vertex, so the mesh is indexed with no merging pass. Samples are
// classified once into a bit mask; crossed edges and cells with surface are
// found 64 at a time with word operations and counted with popcount, then the
// work runs in two parallel passes over z-slabs: count per x-row, prefix sums,
// fill at known offsets, so the output does not depend on the thread count.
//
// `Cells` says which triangles a cell gets, as triples of vertex numbers: its
// edges 0-11 (numbered as in mc_table.h), and 12 + n for extra vertex n inside
// the cell, placed by the policy in the cell's unit coordinates:
//   bool needs_values(int case) const;          // does the case look at samples?
//   std::uint32_t triangle_count(int case) const;  // for cases that do not,
//   const std::int8_t* plain_edges(int case) const;  // and their triangles
//   int triangles(int case, const double* g, std::int8_t* ids, CellExtras& extras) const;
// where g holds the cell's 8 samples minus iso, for the cases that need them.
// Plain cases are read from the policy's table in place, and value cases from
// the count pass's cache in place: no per-cell copy in the fill pass.
#include "isomesh/mesh/unreferenced_vertices.h"
#include "isomesh/mesher/cell_selection.h"
#include "isomesh/mesher/inside_mask.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/volume/array_view.h"
#include "layer_progress.h"
#include "row_counts.h"
#include "vertex_placement.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace isomesh::detail {

constexpr int kMaxCellTriangles = 40;
constexpr int kMaxCellExtras = 24;

struct CellExtras {
  int count = 0;
  std::array<glm::dvec3, kMaxCellExtras> position;  // unit cell coordinates
};


using mask_ops::next_sample;
using mask_ops::rank;
using mask_ops::valid_below;


// Crossing masks of one sample row, with running counts per word for ranks.
struct EdgeLine {
  std::vector<std::uint64_t> bits;
  std::vector<std::uint32_t> prefix;
  void resize(Index words) {
    bits.assign(std::size_t(words), 0);
    prefix.assign(std::size_t(words), 0);
  }
  void finish() {
    std::uint32_t sum = 0;
    for (std::size_t w = 0; w < bits.size(); ++w) {
      prefix[w] = sum;
      sum += std::uint32_t(std::popcount(bits[w]));
    }
  }
};

// Element strides of a reader's samples: its own (a view's StridedReader),
// else the dense layout, x fastest.
template <typename Samples>
Index3 sample_strides(const Samples& samples, const GridGeometry& g) {
  if constexpr (requires { samples.strides; })
    return samples.strides;
  else
    return {1, g.nx(), g.nx() * g.ny()};
}

// `Samples` reads the volume's values (volume/sample_volume.h's
// SampleReader<T>: floats, or stored integers through their value table;
// volume/array_view.h's StridedReader<T>: samples in place); `mask`
// classifies those same values.
template <typename Cells, typename Samples>
class CellExtractor {
 public:
  CellExtractor(const GridGeometry& geometry, Samples samples, InsideMask mask, double iso, const MarchingCubesOptions& options,
                const Cells& cells, const VertexFrame& frame)
      : cells_(cells), samples_(samples), g_(geometry), place_(frame.geometry ? *frame.geometry : geometry),
        offset_(frame.offset), iso_(iso), options_(options), nx_(g_.nx()), ny_(g_.ny()), nz_(g_.nz()),
        stride_(sample_strides(samples, geometry)), inverse_spacing_(1.0 / geometry.spacing), aligned_(place_.axis_aligned()),
        mask_(std::move(mask)) {
    if (options.selection && options.selection->cells() != Index3{nx_ - 1, ny_ - 1, nz_ - 1})
      throw std::invalid_argument("marching cubes: the cell selection is not of this volume's cells");
  }

  // Per row, what run() emitted (row_counts.h).
  const auto& rows() const { return rows_; }

  IndexedMesh run() {
    IndexedMesh mesh;
    if (nx_ < 2 || ny_ < 2 || nz_ < 2) return mesh;
    words_ = mask_->words_per_row();
    rows_.resize(std::size_t(ny_ * nz_));  // every row is written by count()
    cell_cache_.assign(std::size_t(nz_), {});
    tbb::parallel_for(tbb::blocked_range<Index>(0, nz_), [&](const tbb::blocked_range<Index>& r) { count(r.begin(), r.end()); });

    // Prefix sums in row order give every row its vertex and triangle offsets.
    vertex_base_.resize(rows_.size());
    triangle_base_.resize(rows_.size());
    std::uint64_t vertices = 0, triangles = 0;
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      vertex_base_[r] = vertices;
      triangle_base_[r] = triangles;
      vertices += std::uint64_t(rows_[r].x) + rows_[r].y + rows_[r].z + rows_[r].interior;
      triangles += rows_[r].triangles;
    }
    if (vertices > std::numeric_limits<VertexId>::max())
      throw std::runtime_error("marching cubes: " + std::to_string(vertices) + " vertices exceed the 32-bit index range");

    mesh.positions.resize(vertices);
    if (options_.compute_normals) mesh.normals.resize(vertices);
    mesh.triangles.resize(triangles);
    out_ = &mesh;
    tbb::parallel_for(tbb::blocked_range<Index>(0, nz_), [&](const tbb::blocked_range<Index>& r) { fill(r.begin(), r.end()); });
    if (!g_.axis_aligned()) orient(mesh);
    if (options_.selection) remove_unreferenced_vertices(mesh);  // on edges of cells left out
    return mesh;
  }

 private:
  std::size_t row_index(Index j, Index k) const { return std::size_t(j + ny_ * k); }
  const std::uint64_t* bits(Index j, Index k) const { return mask_->row(j, k); }
  Index at(Index i, Index j, Index k) const { return i * stride_[0] + j * stride_[1] + k * stride_[2]; }

  // x-crossings of a sample row: sample i differs from sample i + 1.
  std::uint64_t x_crossings(const std::uint64_t* r, Index w) const { return (r[w] ^ next_sample(r, w)) & valid_below(nx_ - 1, w); }

  // Cells of cell row (j, k) with surface, not all 8 corners alike, and
  // selected. `a`..`d` are rows (j,k), (j+1,k), (j,k+1), (j+1,k+1).
  std::uint64_t active_cells(const std::uint64_t* a, const std::uint64_t* b, const std::uint64_t* c, const std::uint64_t* d,
                             Index j, Index k, Index w) const {
    const std::uint64_t across = (a[w] ^ b[w]) | (a[w] ^ c[w]) | (a[w] ^ d[w]);
    const std::uint64_t across_next = (a[w + 1] ^ b[w + 1]) | (a[w + 1] ^ c[w + 1]) | (a[w + 1] ^ d[w + 1]);
    const std::uint64_t across_at_next = (across >> 1) | (across_next << 63);
    const std::uint64_t selected = options_.selection ? options_.selection->row(j, k)[w] : ~std::uint64_t(0);
    return (across | across_at_next | (a[w] ^ next_sample(a, w))) & valid_below(nx_ - 1, w) & selected;
  }

  static int cell_case(const std::uint64_t* a, const std::uint64_t* b, const std::uint64_t* c, const std::uint64_t* d, Index i) {
    auto two = [i](const std::uint64_t* r) {
      const Index w = i >> 6, s = i & 63;
      const std::uint64_t lo = r[w] >> s;
      const std::uint64_t hi = s == 63 ? (r[w + 1] << 1) : 0;
      return int((lo | hi) & 3u);
    };
    return two(a) | (two(b) << 2) | (two(c) << 4) | (two(d) << 6);
  }

  // The 8 samples of cell (i, j, k) relative to iso, corner c = x + 2y + 4z.
  void cell_values(Index i, Index j, Index k, double* g) const {
    const Index p = at(i, j, k);
    for (int c = 0; c < 8; ++c)
      g[c] = double(samples_.value(p + (c & 1) * stride_[0] + ((c >> 1) & 1) * stride_[1] + ((c >> 2) & 1) * stride_[2])) - iso_;
  }

  int value_cell_triangles(int cs, Index i, Index j, Index k, std::int8_t* edges, CellExtras& extras) const {
    double g[8];
    cell_values(i, j, k, g);
    extras.count = 0;
    return cells_.triangles(cs, g, edges, extras);
  }

  // Cells whose triangles depend on their values are worked out once, in the
  // count pass, and kept per z-layer in cell order (the fill pass visits them
  // in the same order): triangle count, extra-vertex count, the triangles'
  // local vertex ids, the extra vertices' positions.
  static void store_cell(std::vector<std::uint8_t>& cache, int ntri, const std::int8_t* edges, const CellExtras& extras) {
    const std::size_t at = cache.size();
    const std::size_t edge_bytes = std::size_t(3 * ntri), extra_bytes = std::size_t(extras.count) * sizeof(glm::dvec3);
    cache.resize(at + 2 + edge_bytes + extra_bytes);
    cache[at] = std::uint8_t(ntri);
    cache[at + 1] = std::uint8_t(extras.count);
    std::memcpy(cache.data() + at + 2, edges, edge_bytes);
    if (extra_bytes) std::memcpy(cache.data() + at + 2 + edge_bytes, extras.position.data(), extra_bytes);
  }
  // Returns the cell's triangles' ids in place; the extra vertices are copied
  // (they are rare, and the cache does not keep them aligned).
  static const std::int8_t* load_cell(const std::uint8_t*& cursor, int& ntri, CellExtras& extras) {
    ntri = cursor[0];
    extras.count = cursor[1];
    const std::size_t edge_bytes = std::size_t(3 * ntri), extra_bytes = std::size_t(extras.count) * sizeof(glm::dvec3);
    const std::int8_t* edges = reinterpret_cast<const std::int8_t*>(cursor + 2);
    if (extra_bytes) std::memcpy(extras.position.data(), cursor + 2 + edge_bytes, extra_bytes);
    cursor += 2 + edge_bytes + extra_bytes;
    return edges;
  }

  void count(Index k0, Index k1) {
    std::int8_t edges[3 * kMaxCellTriangles];
    CellExtras extras;
    for (Index k = k0; k < k1; ++k) {
      std::vector<std::uint8_t>& cache = cell_cache_[std::size_t(k)];
      for (Index j = 0; j < ny_; ++j) {
        const std::uint64_t* a = bits(j, k);
        const std::uint64_t* b = j + 1 < ny_ ? bits(j + 1, k) : nullptr;
        const std::uint64_t* c = k + 1 < nz_ ? bits(j, k + 1) : nullptr;
        const std::uint64_t* d = b && c ? bits(j + 1, k + 1) : nullptr;
        RowCounts rc;
        for (Index w = 0; w < words_; ++w) {
          rc.x += std::uint32_t(std::popcount(x_crossings(a, w)));
          if (b) rc.y += std::uint32_t(std::popcount(a[w] ^ b[w]));
          if (c) rc.z += std::uint32_t(std::popcount(a[w] ^ c[w]));
          if (d) {
            for (std::uint64_t m = active_cells(a, b, c, d, j, k, w); m; m &= m - 1) {
              const Index i = w * 64 + std::countr_zero(m);
              const int cs = cell_case(a, b, c, d, i);
              if (cells_.needs_values(cs)) {
                const int ntri = value_cell_triangles(cs, i, j, k, edges, extras);
                store_cell(cache, ntri, edges, extras);
                rc.triangles += std::uint32_t(ntri);
                rc.interior += std::uint32_t(extras.count);
              } else {
                rc.triangles += cells_.triangle_count(cs);
              }
            }
          }
        }
        rows_[row_index(j, k)] = rc;
      }
      layers_.layer_done();
    }
  }

  // Rotated or mirrored grids: positions are placed in the world frame, but
  // the normals come from the grid frame's gradients; turn them, and rewind
  // the triangles if the axes mirror, so that they still wind
  // counter-clockwise seen from outside.
  void orient(IndexedMesh& mesh) const {
    const glm::dmat3& r = g_.axes;
    if (!mesh.normals.empty())
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.normals.size()), [&](const tbb::blocked_range<std::size_t>& b) {
        for (std::size_t v = b.begin(); v < b.end(); ++v) mesh.normals[v] = Vec3f(r * Vec3(mesh.normals[v]));
      });
    if (glm::determinant(r) < 0.0)
      for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  }

  // Central-difference gradient at a sample, one-sided at the border.
  Vec3 gradient(Index i, Index j, Index k) const {
    const Index idx[3] = {i, j, k};
    const Index n[3] = {nx_, ny_, nz_};
    const Index p = at(i, j, k);
    Vec3 g;
    for (int a = 0; a < 3; ++a) {
      const Index lo = idx[a] > 0 ? 1 : 0;
      const Index hi = idx[a] + 1 < n[a] ? 1 : 0;
      // Times the reciprocal spacing: two divisions per vertex fewer than
      // dividing, and the same to an ulp.
      g[a] = (double(samples_.value(p + hi * stride_[a])) - double(samples_.value(p - lo * stride_[a]))) *
             (lo + hi == 2 ? 0.5 * inverse_spacing_[a] : inverse_spacing_[a]);
    }
    return g;
  }

  void emit_vertex(std::uint64_t id, Index i, Index j, Index k, int axis) {
    Index i1 = i, j1 = j, k1 = k;
    (axis == 0 ? i1 : axis == 1 ? j1 : k1) += 1;
    const double a = samples_.value(at(i, j, k)), b = samples_.value(at(i1, j1, k1));
    double t = (iso_ - a) / (b - a);
    // An infinite end: the linear interpolant crosses iso at the finite end
    // (in the limit); two opposite infinities cross in the middle.
    if (std::isnan(t)) t = std::isinf(a) && std::isinf(b) ? 0.5 : std::isinf(a) ? 1.0 : 0.0;
    t = std::clamp(t, options_.min_edge_fraction, 1.0 - options_.min_edge_fraction);
    out_->positions[id] =
        edge_vertex_position(place_, aligned_, i + offset_[0], j + offset_[1], k + offset_[2], axis, t, options_.min_edge_fraction > 0.0);
    if (options_.compute_normals) {
      const Vec3 grad = (1.0 - t) * gradient(i, j, k) + t * gradient(i1, j1, k1);
      const double len = glm::length(grad);
      Vec3 n(0.0);
      if (len > 0.0 && std::isfinite(len)) {
        n = -grad / len;
      } else {
        // Flat gradient: fall back to the edge direction, from inside to outside.
        n[axis] = a >= b ? 1.0 : -1.0;
      }
      out_->normals[id] = Vec3f(n);
    }
  }

  // Calls emit(i) for every set bit i of `line`, in increasing i.
  template <typename Emit>
  void for_each_bit(const EdgeLine& line, Emit&& emit) const {
    for (std::size_t w = 0; w < line.bits.size(); ++w)
      for (std::uint64_t m = line.bits[w]; m; m &= m - 1) emit(Index(w) * 64 + std::countr_zero(m));
  }

  // An extra vertex inside cell (i, j, k) at unit coordinates p; its normal
  // blends the corners' gradients trilinearly.
  void emit_interior_vertex(std::uint64_t id, Index i, Index j, Index k, const glm::dvec3& p) {
    out_->positions[id] = cell_vertex_position(place_, i + offset_[0], j + offset_[1], k + offset_[2], p);
    if (!options_.compute_normals) return;
    Vec3 grad(0.0);
    for (int c = 0; c < 8; ++c) {
      const double wx = (c & 1) ? p.x : 1.0 - p.x, wy = ((c >> 1) & 1) ? p.y : 1.0 - p.y, wz = ((c >> 2) & 1) ? p.z : 1.0 - p.z;
      grad += wx * wy * wz * gradient(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
    }
    const double len = glm::length(grad);
    out_->normals[id] = len > 0.0 && std::isfinite(len) ? Vec3f(-grad / len) : Vec3f(0.0f, 0.0f, 1.0f);
  }

  void fill(Index k0, Index k1) {
    CellExtras extras;
    // x-lines of rows (j,k), (j+1,k), (j,k+1), (j+1,k+1); y-lines of (j,k) and
    // (j,k+1); z-lines of (j,k) and (j+1,k).
    EdgeLine x00, x10, x01, x11, y00, y01, z00, z10;
    for (EdgeLine* l : {&x00, &x10, &x01, &x11, &y00, &y01, &z00, &z10}) l->resize(words_);
    auto x_line = [&](EdgeLine& l, const std::uint64_t* r) {
      for (Index w = 0; w < words_; ++w) l.bits[std::size_t(w)] = x_crossings(r, w);
      l.finish();
    };
    auto across_line = [&](EdgeLine& l, const std::uint64_t* r, const std::uint64_t* s) {
      for (Index w = 0; w < words_; ++w) l.bits[std::size_t(w)] = s ? r[w] ^ s[w] : 0;
      l.finish();
    };

    for (Index k = k0; k < k1; ++k) {
      const std::uint8_t* cached = cell_cache_[std::size_t(k)].data();
      for (Index j = 0; j < ny_; ++j) {
        const std::uint64_t* a = bits(j, k);
        const std::uint64_t* b = j + 1 < ny_ ? bits(j + 1, k) : nullptr;
        const std::uint64_t* c = k + 1 < nz_ ? bits(j, k + 1) : nullptr;
        const std::uint64_t* d = b && c ? bits(j + 1, k + 1) : nullptr;
        const RowCounts& rc = rows_[row_index(j, k)];
        if (rc.x + rc.y + rc.z == 0 && rc.triangles == 0) continue;  // empty space: nothing to emit
        x_line(x00, a);
        across_line(y00, a, b);
        across_line(z00, a, c);

        // The vertices this row owns: x-edges, then y-edges, then z-edges.
        std::uint64_t id = vertex_base_[row_index(j, k)];
        for_each_bit(x00, [&](Index i) { emit_vertex(id++, i, j, k, 0); });
        for_each_bit(y00, [&](Index i) { emit_vertex(id++, i, j, k, 1); });
        for_each_bit(z00, [&](Index i) { emit_vertex(id++, i, j, k, 2); });

        if (!d || rc.triangles == 0) continue;
        x_line(x10, b);
        x_line(x01, c);
        x_line(x11, d);
        across_line(y01, c, d);
        across_line(z10, b, d);
        const std::uint64_t bx00 = vertex_base_[row_index(j, k)], bx10 = vertex_base_[row_index(j + 1, k)],
                            bx01 = vertex_base_[row_index(j, k + 1)], bx11 = vertex_base_[row_index(j + 1, k + 1)];
        const std::uint64_t by00 = bx00 + rc.x, by01 = bx01 + rows_[row_index(j, k + 1)].x;
        const std::uint64_t bz00 = by00 + rc.y, bz10 = bx10 + rows_[row_index(j + 1, k)].x + rows_[row_index(j + 1, k)].y;
        Triangle* tri = out_->triangles.data() + triangle_base_[row_index(j, k)];
        std::uint64_t next_interior = bz00 + rc.z;  // after this row's z-edge vertices
        for (Index w = 0; w < words_; ++w) {
          for (std::uint64_t m = active_cells(a, b, c, d, j, k, w); m; m &= m - 1) {
            const Index i = w * 64 + std::countr_zero(m);
            const int cs = cell_case(a, b, c, d, i);
            int ntri;
            const std::int8_t* edges;
            if (cells_.needs_values(cs)) {
              edges = load_cell(cached, ntri, extras);
            } else {
              ntri = int(cells_.triangle_count(cs));
              edges = cells_.plain_edges(cs);
              extras.count = 0;
            }
            const std::uint64_t yi00 = by00 + rank(y00.bits.data(), y00.prefix.data(), i);
            const std::uint64_t yi01 = by01 + rank(y01.bits.data(), y01.prefix.data(), i);
            const std::uint64_t zi00 = bz00 + rank(z00.bits.data(), z00.prefix.data(), i);
            const std::uint64_t zi10 = bz10 + rank(z10.bits.data(), z10.prefix.data(), i);
            // An edge at x = i + 1 follows the one at x = i if that one is crossed.
            auto crossed = [i](const EdgeLine& l) { return std::uint64_t((l.bits[std::size_t(i >> 6)] >> (i & 63)) & 1u); };
            // Edge vertices 0-11, then the cell's extra vertices (set below only
            // when there are any: no zeroing in the hot loop).
            std::uint64_t ids[12 + kMaxCellExtras];
            const std::uint64_t edge_ids[12] = {
                bx00 + rank(x00.bits.data(), x00.prefix.data(), i), bx10 + rank(x10.bits.data(), x10.prefix.data(), i),
                bx01 + rank(x01.bits.data(), x01.prefix.data(), i), bx11 + rank(x11.bits.data(), x11.prefix.data(), i),
                yi00, yi00 + crossed(y00), yi01, yi01 + crossed(y01),
                zi00, zi00 + crossed(z00), zi10, zi10 + crossed(z10)};
            std::copy(std::begin(edge_ids), std::end(edge_ids), ids);
            for (int n = 0; n < extras.count; ++n) {
              ids[12 + n] = next_interior;
              emit_interior_vertex(next_interior++, i, j, k, extras.position[std::size_t(n)]);
            }
            for (int t = 0; t < ntri; ++t)
              *tri++ = {VertexId(ids[edges[3 * t]]), VertexId(ids[edges[3 * t + 1]]), VertexId(ids[edges[3 * t + 2]])};
          }
        }
      }
      layers_.layer_done();
    }
  }

  const Cells& cells_;
  Samples samples_;
  const GridGeometry& g_;
  const GridGeometry& place_;  // where vertices go (VertexFrame)
  Index3 offset_;
  double iso_;
  MarchingCubesOptions options_;
  Index nx_, ny_, nz_;
  Index3 stride_;  // of the samples, in elements
  Vec3 inverse_spacing_;
  bool aligned_;  // place_ is axis-aligned
  std::optional<InsideMask> mask_;
  Index words_ = 0;
  std::vector<RowCounts, BulkAllocator<RowCounts>> rows_;
  std::vector<std::vector<std::uint8_t>> cell_cache_;  // per z-layer, see store_cell
  std::vector<std::uint64_t, BulkAllocator<std::uint64_t>> vertex_base_, triangle_base_;  // all written by run()
  IndexedMesh* out_ = nullptr;
  LayerProgress layers_{options_.progress, nz_};
};


}  // namespace isomesh::detail

namespace isomesh::detail {

// The extractor over a float volume, or over samples at their stored type
// (the same mesh as over their float copy: both read the same values).
template <typename Cells>
IndexedMesh extract_cells(const DenseVolume& volume, double iso, const MarchingCubesOptions& options, const Cells& cells,
                          const VertexFrame& frame = {}, std::vector<RowCounts>* rows = nullptr) {
  CellExtractor<Cells, SampleReader<float>> extractor(volume.geometry(), {volume.data(), nullptr},
                                                      InsideMask(volume, iso, options.blocks), iso, options, cells, frame);
  IndexedMesh mesh = extractor.run();
  if (rows) rows->assign(extractor.rows().begin(), extractor.rows().end());
  return mesh;
}

template <typename Cells>
IndexedMesh extract_cells(const SampleVolume& volume, double iso, const MarchingCubesOptions& options, const Cells& cells) {
  if (volume.is_float()) return extract_cells(volume.floats(), iso, options, cells);
  return volume.visit([&](auto samples) {
    return CellExtractor<Cells, decltype(samples)>(volume.geometry(), samples, InsideMask(volume, iso), iso, options, cells, {}).run();
  });
}

// Samples read in place (volume/array_view.h): the same mesh as from their
// float copy.
template <typename Cells>
IndexedMesh extract_cells(const ArrayView& view, double iso, const MarchingCubesOptions& options, const Cells& cells) {
  return visit(view, [&](auto samples) {
    return CellExtractor<Cells, decltype(samples)>(view.geometry, samples, InsideMask(view, iso), iso, options, cells, {}).run();
  });
}

}  // namespace isomesh::detail
