#include "isomesh/mesher/sparse_marching_cubes.h"

#include "framed_extraction.h"
#include "isomesh/mesher/marching_cubes.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace isomesh {
namespace {

constexpr Index B = SparseVolume::block_size;
constexpr std::uint64_t kInterior = std::numeric_limits<std::uint64_t>::max();

// One block's mesh in its own vertex numbering, vertices keyed by their grid
// edge (kInterior for a cell's own vertices); `shared` marks edges on the
// block's faces, which neighbouring blocks may mesh too.
struct BlockMesh {
  std::vector<Vec3f> positions;
  std::vector<Vec3f> normals;
  std::vector<std::uint64_t> keys;
  std::vector<std::uint8_t> shared;
  std::vector<Triangle> triangles;
};

class BlockMesher {
 public:
  BlockMesher(const SparseVolume& volume, double iso, MeshMethod method, const MeshOptions& options)
      : volume_(volume), g_(volume.geometry()), iso_(iso), method_(method), options_(options) {}

  BlockMesh mesh(const Index3& block) const {
    BlockMesh out;
    Index3 lo, hi, hlo, hd;
    for (int a = 0; a < 3; ++a) {
      lo[a] = block[a] * B;
      hi[a] = std::min(lo[a] + B, g_.dims[a] - 1);
      if (hi[a] <= lo[a]) return out;  // no whole cell
      // The samples the normals' central differences reach: one more each way.
      hlo[a] = std::max<Index>(lo[a] - 1, 0);
      hd[a] = std::min(hi[a] + 1, g_.dims[a] - 1) - hlo[a] + 1;
    }
    std::vector<float> halo(std::size_t(hd[0] * hd[1] * hd[2]));
    volume_.copy_samples(hlo, hd, halo.data());
    const auto sample = [&](Index i, Index j, Index k) {
      return halo[std::size_t((i - hlo[0]) + hd[0] * ((j - hlo[1]) + hd[1] * (k - hlo[2])))];
    };

    GridGeometry sg;
    sg.dims = {hi[0] - lo[0] + 1, hi[1] - lo[1] + 1, hi[2] - lo[2] + 1};
    sg.spacing = g_.spacing;
    sg.axes = g_.axes;  // for the winding; the vertices are placed by the frame below
    DenseVolume sub(sg);
    for (Index k = 0; k < sg.dims[2]; ++k)
      for (Index j = 0; j < sg.dims[1]; ++j)
        for (Index i = 0; i < sg.dims[0]; ++i) sub.at(i, j, k) = sample(lo[0] + i, lo[1] + j, lo[2] + k);

    MarchingCubesOptions mo;
    mo.compute_normals = false;
    mo.min_edge_fraction = options_.min_edge_fraction;
    // Vertices placed on the whole lattice: the bits the dense mesh has.
    const detail::VertexFrame frame{&g_, {lo[0], lo[1], lo[2]}};
    IndexedMesh m = method_ == MeshMethod::mc ? detail::marching_cubes_in_frame(sub, iso_, mo, frame)
                                              : detail::marching_cubes_33_in_frame(sub, iso_, mo, frame);
    if (m.triangles.empty()) return out;

    const std::size_t nv = m.positions.size();
    out.positions.resize(nv);
    if (options_.compute_normals) out.normals.resize(nv);
    out.keys.resize(nv);
    out.shared.resize(nv);
    out.triangles.assign(m.triangles.begin(), m.triangles.end());

    const bool aligned = g_.axis_aligned();
    // Central-difference gradient at a lattice sample, one-sided at the
    // lattice's border: the dense mesher's formula.
    const auto gradient = [&](Index i, Index j, Index k) {
      const Index idx[3] = {i, j, k};
      Vec3 grad;
      for (int a = 0; a < 3; ++a) {
        const Index below = idx[a] > 0 ? 1 : 0, above = idx[a] + 1 < g_.dims[a] ? 1 : 0;
        Index p[3] = {i, j, k}, q[3] = {i, j, k};
        p[a] += above;
        q[a] -= below;
        grad[a] = (double(sample(p[0], p[1], p[2])) - double(sample(q[0], q[1], q[2]))) / (double(below + above) * g_.spacing[a]);
      }
      return grad;
    };
    const auto to_world_normal = [&](const Vec3f& n) { return aligned ? n : Vec3f(g_.axes * Vec3(n)); };

    const auto interior = [&](std::size_t v) {
      out.positions[v] = m.positions[v];
      out.keys[v] = kInterior;
      out.shared[v] = 0;
      if (!options_.compute_normals) return;
      // The corners' gradients blended trilinearly, as the dense mesher does
      // (continuous across cell faces, so the cell chosen does not matter).
      const Vec3 c = g_.grid_coords(Vec3(m.positions[v])) - Vec3(double(lo[0]), double(lo[1]), double(lo[2]));
      Index cell[3];
      Vec3 t;
      for (int a = 0; a < 3; ++a) {
        cell[a] = std::clamp<Index>(Index(std::floor(c[a])), 0, sg.dims[a] - 2);
        t[a] = c[a] - double(cell[a]);
      }
      Vec3 grad(0.0);
      for (int q = 0; q < 8; ++q) {
        const int bx = q & 1, by = (q >> 1) & 1, bz = (q >> 2) & 1;
        const double w = (bx ? t.x : 1.0 - t.x) * (by ? t.y : 1.0 - t.y) * (bz ? t.z : 1.0 - t.z);
        grad += w * gradient(lo[0] + cell[0] + bx, lo[1] + cell[1] + by, lo[2] + cell[2] + bz);
      }
      const double len = glm::length(grad);
      out.normals[v] = to_world_normal(len > 0.0 && std::isfinite(len) ? Vec3f(-grad / len) : Vec3f(0.0f, 0.0f, 1.0f));
    };

    const double mef = options_.min_edge_fraction;
    const auto inside = [&](Index i, Index j, Index k) { return double(sub.at(i, j, k)) >= iso_; };  // NaN: outside
    std::size_t cursor = 0;
    // The vertex of the crossed edge from local sample (i, j, k) along `axis`:
    // the next one in the block's mesh at the very position the dense mesher
    // gives that edge, after any cell vertices before it.
    const auto edge = [&](Index i, Index j, Index k, int axis) {
      Index e[3] = {i, j, k};
      e[axis] += 1;
      const double va = sub.at(i, j, k), vb = sub.at(e[0], e[1], e[2]);
      const double t = std::clamp((iso_ - va) / (vb - va), mef, 1.0 - mef);
      const Index I[3] = {lo[0] + i, lo[1] + j, lo[2] + k};
      const Vec3f p = detail::edge_vertex_position(g_, I[0], I[1], I[2], axis, t, mef > 0.0);
      for (;; ++cursor) {
        if (cursor >= nv)
          throw std::logic_error("sparse marching cubes: a block's mesh lacks the vertex of a crossed edge "
                                 "(the mesher's vertex order is not the one expected)");
        if (m.positions[cursor] == p) break;
        interior(cursor);
      }
      const std::size_t v = cursor++;
      out.positions[v] = p;
      out.keys[v] = ((std::uint64_t(I[2]) * std::uint64_t(g_.dims[1]) + std::uint64_t(I[1])) * std::uint64_t(g_.dims[0]) +
                     std::uint64_t(I[0])) * 3u + std::uint64_t(axis);
      bool on_face = false;
      for (int b = 0; b < 3; ++b)
        if (b != axis) on_face = on_face || I[b] == lo[b] || I[b] == hi[b];
      out.shared[v] = on_face ? 1 : 0;
      if (options_.compute_normals) {
        Index J[3] = {I[0], I[1], I[2]};
        J[axis] += 1;
        const Vec3 grad = (1.0 - t) * gradient(I[0], I[1], I[2]) + t * gradient(J[0], J[1], J[2]);
        const double len = glm::length(grad);
        Vec3 n(0.0);
        if (len > 0.0 && std::isfinite(len)) {
          n = -grad / len;
        } else {
          n[axis] = va >= vb ? 1.0 : -1.0;  // flat: along the edge, inside to outside
        }
        out.normals[v] = to_world_normal(Vec3f(n));
      }
    };

    const Index nx = sg.dims[0], ny = sg.dims[1], nz = sg.dims[2];
    for (Index k = 0; k < nz; ++k)
      for (Index j = 0; j < ny; ++j) {
        for (Index i = 0; i + 1 < nx; ++i)
          if (inside(i, j, k) != inside(i + 1, j, k)) edge(i, j, k, 0);
        if (j + 1 < ny)
          for (Index i = 0; i < nx; ++i)
            if (inside(i, j, k) != inside(i, j + 1, k)) edge(i, j, k, 1);
        if (k + 1 < nz)
          for (Index i = 0; i < nx; ++i)
            if (inside(i, j, k) != inside(i, j, k + 1)) edge(i, j, k, 2);
      }
    for (; cursor < nv; ++cursor) interior(cursor);
    return out;
  }

 private:
  const SparseVolume& volume_;
  const GridGeometry& g_;
  double iso_;
  MeshMethod method_;
  MeshOptions options_;
};

}  // namespace

IndexedMesh sparse_extract_isosurface(const SparseVolume& volume, double iso, MeshMethod method, const SparseMeshOptions& options) {
  if (!(iso == volume.iso()))
    throw std::invalid_argument("sparse marching cubes: iso " + std::to_string(iso) + " differs from the volume's band threshold " +
                                std::to_string(volume.iso()));
  const std::vector<Index3>& blocks = volume.active_blocks();
  const BlockMesher mesher(volume, iso, method, options.mesh);
  std::vector<BlockMesh> parts(blocks.size());
  std::mutex progress_mutex;
  std::size_t done = 0;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks.size(), 8), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t b = r.begin(); b < r.end(); ++b) parts[b] = mesher.mesh(blocks[b]);
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    done += r.size();
    options.progress(double(done) / double(blocks.size()));
  });

  // Weld in block order: an edge on a block face gets the id of its first
  // occurrence; every other vertex is new. Deterministic, whatever the threads.
  std::unordered_map<std::uint64_t, VertexId> shared_ids;
  std::size_t shared_count = 0;
  for (const BlockMesh& p : parts) shared_count += std::size_t(std::count(p.shared.begin(), p.shared.end(), std::uint8_t(1)));
  shared_ids.reserve(shared_count);
  std::vector<std::vector<VertexId>> remap(parts.size());
  std::vector<std::vector<std::uint8_t>> is_new(parts.size());
  std::vector<std::size_t> triangle_base(parts.size() + 1, 0);
  std::uint64_t next = 0;
  for (std::size_t b = 0; b < parts.size(); ++b) {
    const BlockMesh& p = parts[b];
    remap[b].resize(p.positions.size());
    is_new[b].assign(p.positions.size(), 1);
    for (std::size_t v = 0; v < p.positions.size(); ++v) {
      if (p.shared[v]) {
        const auto [it, inserted] = shared_ids.try_emplace(p.keys[v], VertexId(next));
        if (!inserted) {
          remap[b][v] = it->second;
          is_new[b][v] = 0;
          continue;
        }
      }
      remap[b][v] = VertexId(next++);
      if (next > std::numeric_limits<VertexId>::max())
        throw std::runtime_error("sparse marching cubes: the vertices exceed the 32-bit index range");
    }
    triangle_base[b + 1] = triangle_base[b] + p.triangles.size();
  }

  IndexedMesh mesh;
  mesh.positions.resize(next);
  if (options.mesh.compute_normals) mesh.normals.resize(next);
  mesh.triangles.resize(triangle_base.back());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, parts.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t b = r.begin(); b < r.end(); ++b) {
      const BlockMesh& p = parts[b];
      for (std::size_t v = 0; v < p.positions.size(); ++v) {
        if (!is_new[b][v]) continue;
        mesh.positions[remap[b][v]] = p.positions[v];
        if (!mesh.normals.empty()) mesh.normals[remap[b][v]] = p.normals[v];
      }
      Triangle* out = mesh.triangles.data() + triangle_base[b];
      for (const Triangle& t : p.triangles) *out++ = {remap[b][t[0]], remap[b][t[1]], remap[b][t[2]]};
    }
  });
  return mesh;
}

}  // namespace isomesh
