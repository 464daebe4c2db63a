#include "streamed_extraction.h"

#include "piece_topology.h"

#include "isomesh/core/error.h"
#include "isomesh/io/streamed_mesh_writer.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/slab_mesher.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <stdexcept>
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

// The edge figures of the triangles as they come, batch by batch (a batch:
// one slab's triangles). measure_mesh counts each batch; an edge is used by
// two batches only if it lies in the face the two slabs share, between two
// vertices of that face, and for those edges the two counts are put together.
class EdgeTally {
 public:
  // `positions`: the vertices the batch may use, from `first` on; `below`
  // and `above`: the vertices of its slab's bottom and top faces.
  void add(const std::vector<Triangle>& batch, const std::vector<Vec3f>& positions, std::uint64_t first,
           const std::vector<std::uint64_t>& below, const std::vector<std::uint64_t>& above, StreamedFigures& f) {
    if (batch.empty()) {
      carried_.clear();
      return;
    }
    IndexedMesh local;
    local.positions.assign(positions.begin(), positions.end());
    local.triangles.resize(batch.size());
    for (std::size_t t = 0; t < batch.size(); ++t)
      for (int c = 0; c < 3; ++c) local.triangles[t][c] = VertexId(batch[t][c] - first);
    const MeshMeasures m = measure_mesh(local);
    f.edges += m.edges;
    f.boundary_edges += m.boundary_edges;
    f.non_manifold_edges += m.non_manifold_edges;
    f.area += m.area;

    // Edges between two vertices of one face, with their uses in this batch.
    std::vector<std::uint8_t> face(positions.size(), 0);  // bit 1: bottom face, bit 2: top face
    for (std::uint64_t v : below) face[std::size_t(v - first)] |= 1;
    for (std::uint64_t v : above) face[std::size_t(v - first)] |= 2;
    std::unordered_map<std::uint64_t, std::uint32_t> bottom, top;
    for (const Triangle& t : local.triangles)
      for (int c = 0; c < 3; ++c) {
        const VertexId a = t[c], b = t[(c + 1) % 3];
        const std::uint8_t both = face[a] & face[b];
        const std::uint64_t key = edge_key(VertexId(a + first), VertexId(b + first));
        if (both & 1) ++bottom[key];
        if (both & 2) ++top[key];
      }
    // Each bottom-face edge was counted by this batch and, if the batch below
    // used it too, by that one: count it once, classified by its total uses.
    for (const auto& [key, here] : bottom) {
      const auto it = carried_.find(key);
      if (it == carried_.end()) continue;
      cli::count_shared_edge(here, it->second, f.edges, f.boundary_edges, f.non_manifold_edges);
    }
    carried_ = std::move(top);
  }

 private:
  std::unordered_map<std::uint64_t, std::uint32_t> carried_;  // the batch below's top-face edges
};

// Connected components of the triangles (joined by shared vertices) as the
// batches come: a union-find over each batch's vertices, then over
// component ids across batches, joined where a component of one batch holds
// a vertex of the face it shares with the next. Only the ids of the current
// face's vertices are kept from batch to batch, and one parent per id.
class ComponentTally {
 public:
  void add(const std::vector<Triangle>& batch, std::size_t window_size, std::uint64_t first,
           const std::vector<std::uint64_t>& below, const std::vector<std::uint64_t>& above) {
    std::vector<std::uint64_t> label;
    const std::uint64_t local = cli::label_components(batch, window_size, [&](VertexId v) { return v - first; }, label);
    // A new id for each of this batch's components; joined with the ids its bottom-face vertices had.
    const std::uint64_t base = ids_.size();
    for (std::uint64_t k = 0; k < local; ++k) ids_.add();
    for (std::uint64_t v : below) {
      const auto it = face_ids_.find(v);
      const std::uint64_t here = label[std::size_t(v - first)];
      if (it != face_ids_.end() && here != cli::kNoComponent) ids_.join(it->second, base + here);
    }
    face_ids_.clear();
    for (std::uint64_t v : above) {
      const std::uint64_t here = label[std::size_t(v - first)];
      if (here != cli::kNoComponent) face_ids_[v] = base + here;
    }
  }
  std::uint64_t components() { return ids_.roots(); }

 private:
  cli::UnionFind ids_;                                         // over component ids
  std::unordered_map<std::uint64_t, std::uint64_t> face_ids_;  // the last batch's top-face vertices -> ids
};

}  // namespace

Index slab_height_for(const GridGeometry& grid, std::size_t sample_bytes, std::uint64_t memory_limit, double mesh_bytes_per_layer) {
  // Per sample layer: the piece as stored, its float copy, the window the
  // mesher reads, the next window being filled, the mask and row counts of
  // the engine; and the slab's mesh (handed out, and waiting for the next
  // slab) at `mesh_bytes_per_layer`. Two layers of halo on top.
  const double layer = double(grid.nx()) * double(grid.ny());
  const double per_layer = layer * (double(sample_bytes) + 4.0 + 4.0 + 4.0 + 1.0) + mesh_bytes_per_layer;
  const double h = (double(memory_limit) - 2.0 * per_layer) / per_layer;
  return std::max<Index>(1, Index(std::min(h, double(std::max<Index>(1, grid.nz() - 1)))));
}

void mesh_slabs(SlabReader& reader, SlabMesher& mesher, const SlabPlan& plan, Index z_begin, Index z_end, const std::string& source,
                StreamedFigures& f, const std::function<void(SlabOutput&)>& take, const std::function<void(double)>& progress) {
  const GridGeometry& g = reader.geometry();
  const std::size_t layer = std::size_t(g.nx() * g.ny());
  DenseVolume window;  // sample layers [window_first, window_first + its nz)
  Index window_first = 0;
  SlabOutput out;
  // Without a height given, each slab's comes from the memory limit and the
  // mesh bytes per layer seen so far (a guess of one triangle per 50 samples
  // before the first slab), twice for safety.
  double mesh_per_layer = double(layer) / 50.0 * 180.0;
  for (Index z0 = z_begin; z0 < z_end;) {
    const Index height = plan.height > 0 ? plan.height : slab_height_for(g, plan.sample_bytes, plan.memory_limit, 2.0 * mesh_per_layer);
    f.slab_height = std::max(f.slab_height, height);
    const Index z1 = std::min(z_end, z0 + height);
    const Index first = mesher.window_first(z0), last = mesher.window_last(z1);
    auto t = std::chrono::steady_clock::now();
    // This slab's window: the layers the last one shares with it, then new ones.
    DenseVolume next(mesher.window_geometry(last - first + 1), DenseVolume::Uninitialized{});
    const Index held = window.size() == 0 ? 0 : std::max<Index>(0, window_first + window.geometry().nz() - first);
    if (held > 0)
      std::copy_n(window.data() + std::size_t(first - window_first) * layer, std::size_t(held) * layer, next.data());
    if (first + held <= last) {
      const Index from = first + held;
      if (reader.layers_read() != from) throw std::logic_error("mesh_slabs: the reader is not at layer " + std::to_string(from));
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
      std::copy_n(floats.data(), floats.size(), next.data() + std::size_t(held) * layer);
    }
    window = std::move(next);
    window_first = first;
    f.read_seconds += since(t);
    t = std::chrono::steady_clock::now();
    mesher.add(z0, z1, window, out);
    f.mesh_seconds += since(t);
    // Mesh bytes of this call, about one slab's worth: per triangle its copies
    // (the slab's mesh, the output, waiting for the next slab, the edge
    // tally's copy, the encoded bytes) and measure_mesh's work, about 120
    // bytes; per vertex about as much again (positions and normals in the
    // same places). Measured: 2.1 GiB peak at --memory-limit 2G on the 6 GiB
    // head with 48 bytes a triangle assumed (docs/large-volumes.md).
    const double bytes = double(out.positions.size()) * 120.0 + double(out.triangles.size()) * 120.0;
    if (out.triangles.size() > 0) mesh_per_layer = std::max(mesh_per_layer * 0.5, bytes / double(z1 - z0));
    take(out);
    out.clear();
    ++f.slabs;
    if (progress) progress(double(z1 - z_begin) / double(z_end - z_begin));
    z0 = z1;
  }
  f.bytes_read = reader.bytes_read();
}

StreamedFigures extract_streamed(SlabReader& reader, const std::string& source, double iso, MeshMethod method,
                                 const MeshOptions& options, const SlabPlan& plan, const std::filesystem::path& output,
                                 MeshFormat format, const MeshWriteOptions& write, const std::function<void(double)>& progress) {
  const GridGeometry& g = reader.geometry();
  StreamedFigures f;
  SlabMesher mesher(g, iso, method, options);
  StreamedMeshWriter writer(output, format, write);
  EdgeTally edges;
  ComponentTally components;
  // Volume about the grid's centre, moved to the vertices' box centre at the
  // end: det(p0 - c, p1 - c, p2 - c) = det(p0, p1, p2) - c . (p0 x p1 + p1 x p2 + p2 x p0).
  const Vec3 grid_centre = g.bounds().center();
  double det_sum = 0.0;
  Vec3 cross_sum(0.0);
  Box3 box;
  // The vertices the next batch of triangles may use: the last call's and
  // this call's (a slab's triangles come with the next slab's vertices).
  std::vector<Vec3f> window_positions;
  std::uint64_t window_first_vertex = 0;
  std::vector<std::uint64_t> last_bottom;  // the previous call's bottom face

  SlabOutput out;
  const auto take_output = [&](SlabOutput& call) {
    auto t = std::chrono::steady_clock::now();
    for (const Vec3f& p : call.positions)
      if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) box.expand(Vec3(p));
    window_positions.insert(window_positions.end(), call.positions.begin(), call.positions.end());
    for (const Triangle& tri : call.triangles) {
      const Vec3 a = Vec3(window_positions[tri[0] - window_first_vertex]) - grid_centre;
      const Vec3 b = Vec3(window_positions[tri[1] - window_first_vertex]) - grid_centre;
      const Vec3 c = Vec3(window_positions[tri[2] - window_first_vertex]) - grid_centre;
      det_sum += glm::dot(a, glm::cross(b, c));
      cross_sum += glm::cross(a, b) + glm::cross(b, c) + glm::cross(c, a);
    }
    // These triangles are the previous slab's: its bottom face is the last
    // call's, its top face this call's.
    edges.add(call.triangles, window_positions, window_first_vertex, last_bottom, call.bottom_face, f);
    components.add(call.triangles, window_positions.size(), window_first_vertex, last_bottom, call.bottom_face);
    writer.add_vertices(call.positions.data(), call.normals.empty() ? nullptr : call.normals.data(), call.positions.size());
    writer.add_triangles(call.triangles.data(), call.triangles.size());
    // Keep only this call's vertices for the next batch.
    const std::size_t keep = call.positions.size();
    window_positions.erase(window_positions.begin(), window_positions.end() - std::ptrdiff_t(keep));
    f.vertices += keep;
    window_first_vertex = f.vertices - keep;
    f.triangles += call.triangles.size();
    last_bottom = call.bottom_face;
    call.clear();
    f.write_seconds += since(t);
  };

  mesh_slabs(reader, mesher, plan, 0, g.nz() - 1, source, f, take_output, progress);
  mesher.finish(out);
  take_output(out);
  const Vec3 c = (box.empty() ? grid_centre : box.center()) - grid_centre;
  f.volume = (det_sum - glm::dot(c, cross_sum)) / 6.0;
  f.euler = (long long)f.vertices - (long long)f.edges + (long long)f.triangles;
  f.components = components.components();
  f.bytes_read = reader.bytes_read();
  auto t = std::chrono::steady_clock::now();
  writer.finish();
  f.write_seconds += since(t);
  return f;
}

}  // namespace isomesh
