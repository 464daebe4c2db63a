#include "streamed_extraction.h"

#include "isomesh/core/error.h"
#include "isomesh/io/streamed_mesh_writer.h"
#include "isomesh/mesher/slab_mesher.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <vector>

namespace isomesh {
namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::uint64_t edge_key(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

// Edges of the triangles as they come, batch by batch: an edge of one batch
// can be used again by the next batch only if both its vertices are on the
// face the two slabs share, that is numbered from the later slab's first
// vertex on; every other edge is final once its batch is counted.
class EdgeTally {
 public:
  void add(const std::vector<Triangle>& batch, std::uint64_t shared_from, StreamedFigures& f) {
    std::unordered_map<std::uint64_t, std::uint32_t> uses;
    uses.reserve(batch.size() * 2);
    for (const Triangle& t : batch)
      for (int c = 0; c < 3; ++c) ++uses[edge_key(t[c], t[(c + 1) % 3])];
    for (const auto& [key, n] : carried_) uses[key] += n;  // the previous batch's shared edges
    carried_.clear();
    for (const auto& [key, n] : uses) {
      const std::uint64_t a = key >> 32, b = key & 0xFFFFFFFFu;
      if (a >= shared_from && b >= shared_from) {
        carried_.emplace(key, n);  // the next batch may use it too
        continue;
      }
      count(n, f);
    }
  }
  void finish(StreamedFigures& f) {
    for (const auto& [key, n] : carried_) count(n, f);
    carried_.clear();
  }

 private:
  static void count(std::uint32_t n, StreamedFigures& f) {
    ++f.edges;
    if (n == 1) ++f.boundary_edges;
    if (n > 2) ++f.non_manifold_edges;
  }
  std::unordered_map<std::uint64_t, std::uint32_t> carried_;
};

}  // namespace

Index slab_height_for(const GridGeometry& grid, std::size_t sample_bytes, std::uint64_t memory_limit) {
  // Per sample layer: the piece as stored, its float window, the part the
  // mesher copies, its inside mask, and room for a dense surface's mesh
  // (about one vertex and two triangles per cell: 24 + 12 bytes with
  // normals, 24 bytes of triangles, twice for the part's and the output's
  // copies). Two layers of halo and one slab's waiting triangles on top.
  const double layer = double(grid.nx()) * double(grid.ny());
  const double per_layer = layer * (double(sample_bytes) + 4.0 + 4.0 + 0.25 + 2.0 * (36.0 + 24.0));
  const double fixed = 3.0 * per_layer;
  const double h = (double(memory_limit) - fixed) / per_layer;
  return std::max<Index>(1, Index(std::min(h, double(std::max<Index>(1, grid.nz() - 1)))));
}

StreamedFigures extract_streamed(SlabReader& reader, const std::string& source, double iso, MeshMethod method,
                                 const MeshOptions& options, Index slab_height, const std::filesystem::path& output,
                                 MeshFormat format, const MeshWriteOptions& write, const std::function<void(double)>& progress) {
  const GridGeometry& g = reader.geometry();
  StreamedFigures f;
  f.slab_height = slab_height;
  SlabMesher mesher(g, iso, method, options);
  StreamedMeshWriter writer(output, format, write);
  EdgeTally edges;
  // Volume about the grid's centre, moved to the vertices' box centre at the
  // end: det(p0 - c, p1 - c, p2 - c) = det(p0, p1, p2) - c . (p0 x p1 + p1 x p2 + p2 x p0).
  const Vec3 grid_centre = g.bounds().center();
  double det_sum = 0.0;
  Vec3 cross_sum(0.0);
  Box3 box;
  std::vector<Vec3f> recent;  // positions of the vertices triangles may still use (this call's and the last)
  std::uint64_t recent_first = 0;

  std::vector<float> window;  // sample layers [window_first, window_first + layers held)
  Index window_first = 0;
  const std::size_t layer = std::size_t(g.nx() * g.ny());
  SlabOutput out;
  std::vector<Vec3f> previous_positions;
  std::uint64_t previous_first = 0;

  const auto position = [&](VertexId v) -> Vec3 {
    if (v >= recent_first) return Vec3(recent[v - recent_first]) - grid_centre;
    return Vec3(previous_positions[v - previous_first]) - grid_centre;
  };
  const auto take = [&](std::uint64_t shared_from) {
    auto t = std::chrono::steady_clock::now();
    for (const Vec3f& p : out.positions)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) box.expand(Vec3(p));
    previous_positions.swap(recent);
    previous_first = recent_first;
    recent_first = f.vertices;
    recent.assign(out.positions.begin(), out.positions.end());
    for (const Triangle& tri : out.triangles) {
      const Vec3 a = position(tri[0]), b = position(tri[1]), c = position(tri[2]);
      f.area += 0.5 * glm::length(glm::cross(b - a, c - a));
      det_sum += glm::dot(a, glm::cross(b, c));
      cross_sum += glm::cross(a, b) + glm::cross(b, c) + glm::cross(c, a);
    }
    edges.add(out.triangles, shared_from, f);
    writer.add_vertices(out.positions.data(), out.normals.empty() ? nullptr : out.normals.data(), out.positions.size());
    writer.add_triangles(out.triangles.data(), out.triangles.size());
    f.vertices += out.positions.size();
    f.triangles += out.triangles.size();
    out.clear();
    f.write_seconds += since(t);
  };

  const Index nz = g.nz();
  for (Index z0 = 0; z0 + 1 < nz;) {
    const Index z1 = std::min(nz - 1, z0 + slab_height);
    const Index first = mesher.window_first(z0), last = mesher.window_last(z1);
    auto t = std::chrono::steady_clock::now();
    // Drop the layers below the window, read the ones above what is held.
    const Index drop = first - window_first;
    if (drop > 0) {
      window.erase(window.begin(), window.begin() + std::ptrdiff_t(std::size_t(drop) * layer));
      window_first = first;
    }
    const Index held = Index(window.size() / layer);
    if (window_first + held <= last) {
      const Index from = window_first + held;
      SampleVolume piece = reader.next_layers(last + 1 - from);
      const bool may_be_non_finite = piece.is_float();
      const DenseVolume floats = std::move(piece).to_dense();
      // The whole-volume command refuses non-finite samples unless told how
      // to treat them (--nan-as, --inf-as), which a streamed run cannot do.
      if (may_be_non_finite)
        for (std::size_t n = 0; n < floats.size(); ++n)
          if (!std::isfinite(floats.data()[n])) {
            const std::size_t i = n % std::size_t(g.nx()), j = (n / std::size_t(g.nx())) % std::size_t(g.ny());
            const std::size_t k = std::size_t(from) + n / layer;
            throw InputError(source + ": a non-finite sample (" + std::to_string(floats.data()[n]) + ") at (" +
                             std::to_string(i) + ", " + std::to_string(j) + ", " + std::to_string(k) +
                             "): a streamed run meshes finite samples only (without --memory-limit, --nan-as and "
                             "--inf-as say how to treat them)");
          }
      window.insert(window.end(), floats.data(), floats.data() + floats.size());
    }
    f.read_seconds += since(t);
    t = std::chrono::steady_clock::now();
    const std::uint64_t before = mesher.vertices_handed_out();
    mesher.add(z0, z1, window.data() + std::size_t(first - window_first) * layer, out);
    f.mesh_seconds += since(t);
    take(before);  // the previous slab's triangles: shared face from this slab's first vertex
    ++f.slabs;
    if (progress) progress(double(z1) / double(nz - 1));
    z0 = z1;
  }
  mesher.finish(out);
  take(f.vertices);
  edges.finish(f);
  const Vec3 c = (box.empty() ? grid_centre : box.center()) - grid_centre;
  f.volume = (det_sum - glm::dot(c, cross_sum)) / 6.0;
  f.euler = (long long)f.vertices - (long long)f.edges + (long long)f.triangles;
  f.bytes_read = reader.bytes_read();
  auto t = std::chrono::steady_clock::now();
  writer.finish();
  f.write_seconds += since(t);
  return f;
}

}  // namespace isomesh
