// The interfaces between materials of a label map, SurfaceNets-style
// (label_surfaces.h), and their constrained smoothing.
//
// Count, prefix sums, fill, parallel over z-layers, as label_surfaces.cpp.
// Cell (i, j, k) spans samples i..i+1, j..j+1, k..k+1; its vertex (if its
// corners hold two or more materials) belongs to cell row (j, k). The quad
// across the grid edge from sample (i, j, k) along an axis belongs to sample
// row (j, k); it needs the four cells around that edge, so edges on the
// volume's border get none (a surface reaching the border stays open there,
// as marching cubes' does).
#include "isomesh/mesher/label_surfaces.h"

#include "label_samples.h"
#include "layer_progress.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <atomic>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>

namespace isomesh {
namespace detail {
namespace {

constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

template <typename T>
class InterfaceNet {
 public:
  InterfaceNet(const LabelSamples<T>& s, const GridGeometry& g, const ProgressCallback& progress)
      : s_(s), g_(g), progress_(progress), nx_(s.nx), ny_(s.ny), nz_(s.nz) {}

  // The mesh edge between two cells that share a face is a side of one quad
  // for each of the face's four sample edges that is crossed and gets a quad
  // (not on the volume's border): shared by three or more where three or
  // four of them are.
  std::size_t junction_edges() const {
    return tbb::parallel_reduce(
        tbb::blocked_range<Index>(0, nz_), std::size_t(0),
        [&](const tbb::blocked_range<Index>& r, std::size_t n) {
          auto crossed = [&](Index i, Index j, Index k, int axis) {  // edge from sample (i, j, k) along axis, with a quad
            const Index at[3] = {i, j, k}, dims[3] = {nx_, ny_, nz_};
            for (int a = 0; a < 3; ++a)
              if (a != axis && (at[a] < 1 || at[a] + 1 >= dims[a])) return 0;
            if (at[axis] + 1 >= dims[axis]) return 0;
            Index i2 = i, j2 = j, k2 = k;
            (axis == 0 ? i2 : axis == 1 ? j2 : k2) += 1;
            return int(m(s_.row(j, k), i) != m(s_.row(j2, k2), i2));
          };
          for (Index k = r.begin(); k < r.end(); ++k)
            for (Index j = 0; j < ny_; ++j) {
              const std::size_t row = row_index(j, k);
              // The faces' samples all lie in rows (j..j+1, k..k+1): all one material there, no crossing.
              if (flat_[row] && (j + 1 >= ny_ || same_flat(j, k, j + 1, k)) &&
                  (k + 1 >= nz_ || same_flat(j, k, j, k + 1)) && (j + 1 >= ny_ || k + 1 >= nz_ || same_flat(j, k, j + 1, k + 1)))
                continue;
              for (Index i = 0; i < nx_; ++i) {
                // The face at x = i (cells i - 1 and i), its edges along y and z.
                if (i >= 1 && i + 1 < nx_ && j + 1 < ny_ && k + 1 < nz_)
                  n += crossed(i, j, k, 1) + crossed(i, j, k + 1, 1) + crossed(i, j, k, 2) + crossed(i, j + 1, k, 2) >= 3;
                // The face at y = j, its edges along x and z.
                if (j >= 1 && j + 1 < ny_ && i + 1 < nx_ && k + 1 < nz_)
                  n += crossed(i, j, k, 0) + crossed(i, j, k + 1, 0) + crossed(i, j, k, 2) + crossed(i + 1, j, k, 2) >= 3;
                // The face at z = k, its edges along x and y.
                if (k >= 1 && k + 1 < nz_ && i + 1 < nx_ && j + 1 < ny_)
                  n += crossed(i, j, k, 0) + crossed(i, j + 1, k, 0) + crossed(i, j, k, 1) + crossed(i + 1, j, k, 1) >= 3;
              }
            }
          return n;
        },
        std::plus<>());
  }

  // With `materials` (smoothing needs them), also each vertex's count of materials.
  LabeledMesh run(std::vector<std::uint8_t>* materials) {
    LabeledMesh out;
    if (nx_ < 2 || ny_ < 2 || nz_ < 2) return out;
    flat_ = uniform_rows(s_, [this](T a, T b) { return s_.material(a) == s_.material(b); });
    counts_.resize(flat_.size());
    tbb::parallel_for(tbb::blocked_range<Index>(0, nz_), [&](const tbb::blocked_range<Index>& r) { count(r.begin(), r.end()); });
    starts_ = row_starts(counts_, &RowCount::quads);
    const std::uint64_t vertices = starts_.vertex.back(), quads = starts_.element.back();
    out.mesh.positions.resize(vertices);
    out.mesh.triangles.resize(2 * quads);
    out.inside.resize(2 * quads);
    out.outside.resize(2 * quads);
    if (materials) materials->assign(vertices, 0);
    out_ = &out;
    materials_ = materials ? materials->data() : nullptr;
    tbb::parallel_for(tbb::blocked_range<Index>(0, nz_), [&](const tbb::blocked_range<Index>& r) { fill(r.begin(), r.end()); });
    return out;
  }

 private:
  struct RowCount {
    std::uint32_t vertices = 0, quads = 0;
  };

  std::size_t row_index(Index j, Index k) const { return std::size_t(j + ny_ * k); }
  std::int64_t m(const T* row, Index i) const { return s_.material(row[i]); }
  Label label_of(std::int64_t material) const {
    return material == LabelSamples<T>::kBackground ? s_.background : s_.label(T(material));
  }
  bool same_flat(Index j, Index k, Index j2, Index k2) const {
    return flat_[row_index(j2, k2)] && m(s_.row(j2, k2), 0) == m(s_.row(j, k), 0);
  }

  // Distinct materials among cell (i, j, k)'s corners (rows r00..r11 as in count()).
  int cell_materials(const T* r00, const T* r10, const T* r01, const T* r11, Index i) const {
    const std::int64_t c[8] = {m(r00, i), m(r00, i + 1), m(r10, i), m(r10, i + 1), m(r01, i), m(r01, i + 1), m(r11, i), m(r11, i + 1)};
    int distinct = 0;
    for (int a = 0; a < 8; ++a) {
      bool seen = false;
      for (int b = 0; b < a; ++b) seen |= c[b] == c[a];
      distinct += !seen;
    }
    return distinct;
  }

  // Calls f(axis, i, material at i, material past it) for every edge of
  // sample row (j, k) that gets a quad.
  template <typename F>
  void for_each_quad_edge(Index j, Index k, F&& f) const {
    const T* r = s_.row(j, k);
    const bool inner_j = j >= 1 && j + 1 < ny_, inner_k = k >= 1 && k + 1 < nz_;
    const T* rj = j + 1 < ny_ ? s_.row(j + 1, k) : nullptr;
    const T* rk = k + 1 < nz_ ? s_.row(j, k + 1) : nullptr;
    for (Index i = 0; i < nx_; ++i) {
      const std::int64_t p = m(r, i);
      const bool inner_i = i >= 1 && i + 1 < nx_;
      if (inner_j && inner_k && i + 1 < nx_)
        if (const std::int64_t q = m(r, i + 1); q != p) f(0, i, p, q);
      if (inner_i && inner_k && rj)
        if (const std::int64_t q = m(rj, i); q != p) f(1, i, p, q);
      if (inner_i && inner_j && rk)
        if (const std::int64_t q = m(rk, i); q != p) f(2, i, p, q);
    }
  }

  void count(Index k0, Index k1) {
    for (Index k = k0; k < k1; ++k) {
      for (Index j = 0; j < ny_; ++j) {
        RowCount rc;
        const bool has_j = j + 1 < ny_, has_k = k + 1 < nz_;
        const bool quiet = flat_[row_index(j, k)] && (!has_j || same_flat(j, k, j + 1, k)) && (!has_k || same_flat(j, k, j, k + 1));
        if (!quiet) for_each_quad_edge(j, k, [&](int, Index, std::int64_t, std::int64_t) { ++rc.quads; });
        if (has_j && has_k && !(quiet && same_flat(j, k, j + 1, k + 1))) {
          const T *r00 = s_.row(j, k), *r10 = s_.row(j + 1, k), *r01 = s_.row(j, k + 1), *r11 = s_.row(j + 1, k + 1);
          for (Index i = 0; i + 1 < nx_; ++i) rc.vertices += cell_materials(r00, r10, r01, r11, i) >= 2;
        }
        counts_[row_index(j, k)] = rc;
      }
      layers_.layer_done();
    }
  }

  // The vertex numbers of cell layer k (kNoVertex for cells without one);
  // with `emit`, the vertices themselves.
  void cell_layer(Index k, std::vector<std::uint32_t>& ids, bool emit) {
    ids.assign(std::size_t((nx_ - 1) * (ny_ - 1)), kNoVertex);
    for (Index j = 0; j + 1 < ny_; ++j) {
      const std::size_t row = row_index(j, k);
      if (counts_[row].vertices == 0) continue;
      std::uint32_t next = std::uint32_t(starts_.vertex[row]);
      const T *r00 = s_.row(j, k), *r10 = s_.row(j + 1, k), *r01 = s_.row(j, k + 1), *r11 = s_.row(j + 1, k + 1);
      for (Index i = 0; i + 1 < nx_; ++i) {
        const int distinct = cell_materials(r00, r10, r01, r11, i);
        if (distinct < 2) continue;
        ids[std::size_t(j * (nx_ - 1) + i)] = next;
        if (emit) {
          out_->mesh.positions[next] = Vec3f(g_.world(double(i) + 0.5, double(j) + 0.5, double(k) + 0.5));
          if (materials_) materials_[next] = std::uint8_t(distinct);
        }
        ++next;
      }
    }
  }

  void fill(Index k0, Index k1) {
    std::vector<std::uint32_t> lower, upper;  // cell layers k - 1 and k
    if (k0 >= 1) cell_layer(k0 - 1, lower, false);
    const Index cx = nx_ - 1;
    for (Index k = k0; k < k1; ++k) {
      if (k + 1 < nz_) cell_layer(k, upper, true);
      const std::size_t row_count = std::size_t(ny_);
      for (std::size_t jj = 0; jj < row_count; ++jj) {
        const Index j = Index(jj);
        const std::size_t row = row_index(j, k);
        if (counts_[row].quads == 0) continue;
        std::size_t t = 2 * starts_.element[row];
        auto cell = [&](const std::vector<std::uint32_t>& layer, Index i, Index jc) { return layer[std::size_t(jc * cx + i)]; };
        for_each_quad_edge(j, k, [&](int axis, Index i, std::int64_t p, std::int64_t q) {
          std::uint32_t a, b, c, d;  // counter-clockwise seen from the + side of the edge's axis
          if (axis == 0) {
            a = cell(lower, i, j - 1), b = cell(lower, i, j), c = cell(upper, i, j), d = cell(upper, i, j - 1);
          } else if (axis == 1) {
            a = cell(lower, i - 1, j), b = cell(upper, i - 1, j), c = cell(upper, i, j), d = cell(lower, i, j);
          } else {
            a = cell(upper, i - 1, j - 1), b = cell(upper, i, j - 1), c = cell(upper, i, j), d = cell(upper, i - 1, j);
          }
          const Label from = label_of(p), to = label_of(q);
          out_->mesh.triangles[t] = {a, b, c};
          out_->mesh.triangles[t + 1] = {a, c, d};
          out_->inside[t] = out_->inside[t + 1] = from;
          out_->outside[t] = out_->outside[t + 1] = to;
          t += 2;
        });
      }
      std::swap(lower, upper);
      layers_.layer_done();
    }
  }

  const LabelSamples<T>& s_;
  const GridGeometry& g_;
  const ProgressCallback& progress_;
  Index nx_, ny_, nz_;
  std::vector<std::uint8_t> flat_;
  std::vector<RowCount> counts_;
  RowStarts starts_;
  LabeledMesh* out_ = nullptr;
  std::uint8_t* materials_ = nullptr;
  LayerProgress layers_{progress_, nz_};
};

// Triangles 2q and 2q + 1 are quad q = (a, b, c, d) split along a-c.
std::array<VertexId, 4> quad(const IndexedMesh& mesh, std::size_t q) {
  const Triangle& t = mesh.triangles[2 * q];
  return {t[0], t[1], t[2], mesh.triangles[2 * q + 1][2]};
}

// Relaxation in grid coordinates, each vertex held in its cell (its
// unsmoothed position is the cell's centre); every quad's four sides pull
// both ways. A vertex follows only the
// neighbours whose cells hold at least as many materials: a surface vertex
// all of them, a junction vertex those along its junction.
void smooth(LabeledMesh& net, const GridGeometry& g, const std::vector<std::uint8_t>& materials, const InterfaceOptions& o) {
  IndexedMesh& mesh = net.mesh;
  const std::size_t nv = mesh.positions.size(), nq = mesh.triangles.size() / 2;
  // Who follows whom, once: vertex v's neighbours are follow[first[v] ..
  // first[v + 1]), a side shared by two quads counted twice (as each quad
  // pulls once), so every step is a parallel gather.
  std::vector<std::uint32_t> first(nv + 1, 0), follow;
  auto sides = [&](auto&& f) {
    for (std::size_t q = 0; q < nq; ++q) {
      const auto v = quad(mesh, q);
      for (int e = 0; e < 4; ++e) {
        const VertexId u = v[std::size_t(e)], w = v[std::size_t((e + 1) & 3)];
        if (materials[w] >= materials[u]) f(u, w);
        if (materials[u] >= materials[w]) f(w, u);
      }
    }
  };
  sides([&](VertexId u, VertexId) { ++first[u + 1]; });
  for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
  follow.resize(first[nv]);
  {
    std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
    sides([&](VertexId u, VertexId w) { follow[next[u]++] = w; });
  }
  // Within 0.49 of the centre: two vertices never meet on a shared face.
  // Grid coordinates in float: steps of 2^-11 voxel at 4096 samples across.
  constexpr float kReach = 0.49f;
  std::vector<Vec3f> at(nv), centre(nv), moved(nv);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) at[v] = centre[v] = Vec3f(g.grid_coords(Vec3(mesh.positions[v])));
  });
  // Taubin's two steps per iteration (Taubin 1995, "A signal processing
  // approach to fair surface design"): forward by the relaxation, back by a
  // little more, so that the staircase is smoothed and the shape does not
  // shrink (pass band 1/lambda + 1/mu = 0.1).
  const double lambda = o.relaxation, mu = -1.0 / (1.0 / lambda - 0.1);
  auto step = [&](float factor) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 1 << 12), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t v = r.begin(); v < r.end(); ++v) {
        const std::uint32_t b = first[v], e = first[v + 1];
        if (b == e) {
          moved[v] = at[v];
          continue;
        }
        Vec3f sum(0.0f);
        for (std::uint32_t n = b; n < e; ++n) sum += at[follow[n]];
        const Vec3f target = sum / float(e - b);
        moved[v] = glm::clamp(at[v] + factor * (target - at[v]), centre[v] - kReach, centre[v] + kReach);
      }
    });
    at.swap(moved);
  };
  for (int it = 0; it < o.smoothing_iterations; ++it) {
    step(float(lambda));
    step(float(mu));
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) mesh.positions[v] = Vec3f(g.world(at[v].x, at[v].y, at[v].z));
  });
  // Each quad split along its shorter diagonal, now that it is not flat.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nq, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t q = r.begin(); q < r.end(); ++q) {
      const auto [a, b, c, d] = quad(mesh, q);
      const float ac = glm::length(at[a] - at[c]), bd = glm::length(at[b] - at[d]);
      if (bd < ac) {
        mesh.triangles[2 * q] = {a, b, d};
        mesh.triangles[2 * q + 1] = {b, c, d};
      }
    }
  });
}

}  // namespace
}  // namespace detail

LabeledMesh label_interfaces(const SampleVolume& volume, const LabelOptions& options, const InterfaceOptions& interface,
                             InterfaceCounts* counts) {
  if (interface.smoothing_iterations < 0) throw ParameterError("smoothing_iterations", std::to_string(interface.smoothing_iterations), "must be 0 or more");
  if (!(interface.relaxation > 0.0 && interface.relaxation <= 1.0))
    throw ParameterError("relaxation", std::to_string(interface.relaxation), "must be in (0, 1]");
  std::vector<std::uint8_t> materials;
  LabeledMesh net = volume.visit([&](auto reader) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(reader.samples)>>;
    const detail::LabelSamples<T> samples = detail::label_samples(volume, reader, options);
    detail::InterfaceNet<T> builder(samples, volume.geometry(), options.progress);
    LabeledMesh mesh = builder.run(interface.smoothing_iterations > 0 ? &materials : nullptr);
    if (counts) counts->junction_edges = builder.junction_edges();
    return mesh;
  });
  if (interface.smoothing_iterations > 0) detail::smooth(net, volume.geometry(), materials, interface);
  // Wound in the grid's frame: mirrored axes turn the winding (after
  // smoothing, which reads each quad from its two triangles).
  if (glm::determinant(volume.geometry().axes) < 0.0)
    for (Triangle& t : net.mesh.triangles) std::swap(t[1], t[2]);
  return net;
}

}  // namespace isomesh
