// The slab mesher: each slab's window meshed by the dense engine with its
// vertices placed on the whole grid, then cut into the rows the whole mesh
// has (row_counts.h): halo rows and halo cells dropped, the top layer's
// vertices left to the next slab.
#include "isomesh/mesher/slab_mesher.h"

#include "framed_extraction.h"
#include "row_counts.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

namespace isomesh {
namespace {

// Vertex numbers at and above this stand for the n-th vertex of a slab's top
// layer, numbered by the next slab (VertexId is 32-bit: no real number is this big).
constexpr std::uint64_t kPending = std::uint64_t(1) << 40;
constexpr std::uint64_t kDropped = ~std::uint64_t(0);

}  // namespace

SlabMesher::SlabMesher(const GridGeometry& geometry, double iso, MeshMethod method, const MeshOptions& options)
    : g_(geometry), iso_(iso), method_(method), options_(options), nz_(geometry.nz()) {
  if (options.blocks || options.selection)
    throw std::invalid_argument("slab mesher: block ranges and cell selections are of a whole volume; a slab takes neither");
}

void SlabMesher::add(Index z0, Index z1, const float* window, SlabOutput& out) {
  if (z0 != next_z_ || z1 <= z0 || z1 > nz_ - 1)
    throw std::invalid_argument("slab mesher: cell layers [" + std::to_string(z0) + ", " + std::to_string(z1) +
                                ") do not follow layer " + std::to_string(next_z_) + " within the volume's " +
                                std::to_string(nz_ - 1));
  next_z_ = z1;
  const Index first = window_first(z0), last_layer = window_last(z1);
  GridGeometry pg;
  pg.dims = {g_.nx(), g_.ny(), last_layer - first + 1};
  pg.spacing = g_.spacing;
  pg.axes = g_.axes;  // the winding; the frame below places the vertices
  DenseVolume part(pg, DenseVolume::Uninitialized{});
  std::copy_n(window, pg.sample_count(), part.data());

  MarchingCubesOptions mo;
  mo.compute_normals = options_.compute_normals;
  mo.min_edge_fraction = options_.min_edge_fraction;
  const detail::VertexFrame frame{&g_, {0, 0, first}};
  std::vector<detail::RowCounts> rows;
  const IndexedMesh m = method_ == MeshMethod::mc ? detail::marching_cubes_in_frame(part, iso_, mo, frame, &rows)
                                                  : detail::marching_cubes_33_in_frame(part, iso_, mo, frame, &rows);

  // Local layers: cells [c0, c1) are this slab's; sample layer c1 is its top face.
  const Index ny = pg.ny();
  const Index c0 = z0 - first, c1 = z1 - first;
  const bool top_is_last = z1 == nz_ - 1;
  std::vector<std::uint64_t> global(m.positions.size(), kDropped);
  std::vector<std::uint64_t> bottom;  // this slab's bottom-face vertices, in order: the previous slab's pending ones
  std::uint64_t pending = 0;
  const auto emit = [&](std::uint64_t v) {
    global[v] = emitted_++;
    out.positions.push_back(m.positions[std::size_t(v)]);
    if (!m.normals.empty()) out.normals.push_back(m.normals[std::size_t(v)]);
  };
  std::uint64_t base = 0;
  std::vector<std::uint64_t> triangle_base(rows.size() + 1, 0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const detail::RowCounts& rc = rows[r];
    const Index k = Index(r) / ny;
    triangle_base[r + 1] = triangle_base[r] + rc.triangles;
    if (k >= c0 && k < c1) {
      for (std::uint64_t v = base; v < base + rc.vertices(); ++v) emit(v);
      if (k == c0 && z0 > 0)
        for (std::uint64_t v = base; v < base + rc.x + rc.y; ++v) bottom.push_back(global[v]);
    } else if (k == c1) {
      // The top face's x- and y-edge vertices: the next slab's first rows, or
      // the volume's last layer.
      for (std::uint64_t v = base; v < base + rc.x + rc.y; ++v) {
        if (top_is_last)
          emit(v);
        else
          global[v] = kPending + pending++;
      }
    }
    base += rc.vertices();
  }
  if (base != m.positions.size()) throw std::logic_error("slab mesher: the rows do not account for the part's vertices");
  if (bottom.size() != pending_count_)
    throw std::logic_error("slab mesher: " + std::to_string(bottom.size()) + " vertices on a slab's bottom face, " +
                           std::to_string(pending_count_) + " left by the slab below");

  // The previous slab's triangles, now that its top layer is numbered.
  for (const auto& t : waiting_) {
    Triangle resolved;
    for (int c = 0; c < 3; ++c) resolved[c] = VertexId(t[c] >= kPending ? bottom[std::size_t(t[c] - kPending)] : t[c]);
    out.triangles.push_back(resolved);
  }
  triangles_out_ += waiting_.size();
  waiting_.clear();

  // This slab's triangles (cell rows of layers [c0, c1)) wait for the next
  // call: their top-layer vertices are numbered there.
  if (!rows.empty()) {
    const std::size_t from = std::size_t(triangle_base[std::size_t(c0 * ny)]);
    const std::size_t to = std::size_t(triangle_base[std::size_t(c1 * ny)]);
    waiting_.reserve(to - from);
    for (std::size_t f = from; f < to; ++f) {
      std::array<std::uint64_t, 3> t;
      for (int c = 0; c < 3; ++c) {
        t[c] = global[m.triangles[f][c]];
        if (t[c] == kDropped) throw std::logic_error("slab mesher: a slab's triangle uses a vertex of its halo");
      }
      waiting_.push_back(t);
    }
  }
  pending_count_ = pending;
}

void SlabMesher::finish(SlabOutput& out) {
  if (nz_ >= 2 && next_z_ != nz_ - 1) throw std::logic_error("slab mesher: finish before the last slab");
  for (const auto& t : waiting_) out.triangles.push_back({VertexId(t[0]), VertexId(t[1]), VertexId(t[2])});
  triangles_out_ += waiting_.size();
  waiting_.clear();
}

}  // namespace isomesh
