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
constexpr std::uint64_t kPending = SlabMesher::pending_base;
constexpr std::uint64_t kDropped = ~std::uint64_t(0);

}  // namespace

SlabMesher::SlabMesher(const GridGeometry& geometry, double iso, MeshMethod method, const MeshOptions& options, Index first_layer)
    : g_(geometry), iso_(iso), method_(method), options_(options), nz_(geometry.nz()), first_layer_(first_layer),
      next_z_(first_layer) {
  if (first_layer < 0 || (first_layer > 0 && first_layer >= nz_ - 1))
    throw std::invalid_argument("slab mesher: first cell layer " + std::to_string(first_layer) + " is not in the volume");
  if (options.blocks || options.selection)
    throw std::invalid_argument("slab mesher: block ranges and cell selections are of a whole volume; a slab takes neither");
}

GridGeometry SlabMesher::window_geometry(Index layers) const {
  GridGeometry w;
  w.dims = {g_.nx(), g_.ny(), layers};
  w.spacing = g_.spacing;
  w.axes = g_.axes;  // the winding; the frame below places the vertices
  return w;
}

void SlabMesher::add(Index z0, Index z1, const DenseVolume& window, SlabOutput& out) {
  if (z0 != next_z_ || z1 <= z0 || z1 > nz_ - 1)
    throw std::invalid_argument("slab mesher: cell layers [" + std::to_string(z0) + ", " + std::to_string(z1) +
                                ") do not follow layer " + std::to_string(next_z_) + " within the volume's " +
                                std::to_string(nz_ - 1));
  const Index first = window_first(z0), last_layer = window_last(z1);
  const GridGeometry pg = window_geometry(last_layer - first + 1);
  const GridGeometry& wg = window.geometry();
  if (wg.dims != pg.dims || wg.spacing != pg.spacing || wg.axes != pg.axes)
    throw std::invalid_argument("slab mesher: the window is not of sample layers " + std::to_string(first) + " .. " +
                                std::to_string(last_layer) + " (window_geometry)");
  const DenseVolume& part = window;
  next_z_ = z1;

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
  out.positions.reserve(out.positions.size() + m.positions.size());
  if (!m.normals.empty()) out.normals.reserve(out.normals.size() + m.normals.size());
  // Row r's vertices start at vertex_base[r]; its triangles at triangle_base[r].
  std::vector<std::uint64_t> vertex_base(rows.size() + 1, 0), triangle_base(rows.size() + 1, 0);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    vertex_base[r + 1] = vertex_base[r] + rows[r].vertices();
    triangle_base[r + 1] = triangle_base[r] + rows[r].triangles;
  }
  if (vertex_base.back() != m.positions.size()) throw std::logic_error("slab mesher: the rows do not account for the part's vertices");
  const auto row_start = [&](Index k) { return vertex_base[std::min(rows.size(), std::size_t(k * ny))]; };
  // The rows of layers [c0, c1) hold every vertex of this slab but its top
  // face, in one run: handed out as they are.
  const std::uint64_t core_begin = rows.empty() ? 0 : row_start(c0), core_end = rows.empty() ? 0 : row_start(c1);
  const std::uint64_t numbered_from = emitted_;
  const auto hand_out = [&](std::uint64_t from, std::uint64_t to) {
    out.positions.insert(out.positions.end(), m.positions.begin() + std::ptrdiff_t(from), m.positions.begin() + std::ptrdiff_t(to));
    if (!m.normals.empty())
      out.normals.insert(out.normals.end(), m.normals.begin() + std::ptrdiff_t(from), m.normals.begin() + std::ptrdiff_t(to));
    emitted_ += to - from;
  };
  hand_out(core_begin, core_end);
  // The top face's x- and y-edge vertices (rows of layer c1, before each
  // row's halo z-edge and cell vertices): the next slab's first rows, or the
  // volume's last layer. top[v - core_end]: the number given, or pending.
  const std::uint64_t top_end = rows.empty() ? 0 : row_start(c1 + 1);
  std::vector<std::uint64_t> top(std::size_t(top_end - core_end), kDropped);
  std::uint64_t pending = 0;
  for (Index j = 0; j < ny && !rows.empty(); ++j) {
    const std::size_t r = std::size_t(j + ny * c1);
    const std::uint64_t from = vertex_base[r], to = from + rows[r].x + rows[r].y;
    for (std::uint64_t v = from; v < to; ++v) top[std::size_t(v - core_end)] = top_is_last ? emitted_ + (v - from) : kPending + pending++;
    if (top_is_last) hand_out(from, to);
  }
  const auto number = [&](std::uint64_t v) {
    if (v >= core_begin && v < core_end) return numbered_from + (v - core_begin);
    if (v >= core_end && v < top_end) return top[std::size_t(v - core_end)];
    return kDropped;
  };
  // This slab's bottom face: the x- and y-edge vertices of layer c0's rows.
  std::vector<std::uint64_t> bottom;
  if (z0 > 0)
    for (Index j = 0; j < ny && !rows.empty(); ++j) {
      const std::size_t r = std::size_t(j + ny * c0);
      for (std::uint64_t v = vertex_base[r]; v < vertex_base[r] + rows[r].x + rows[r].y; ++v) bottom.push_back(number(v));
    }
  // A part's first slab: its bottom face is its own (the part below numbers
  // nothing of it); the list goes out for that part.
  const bool part_start = z0 == first_layer_ && first_layer_ > 0;
  if (!part_start && bottom.size() != pending_count_)
    throw std::logic_error("slab mesher: " + std::to_string(bottom.size()) + " vertices on a slab's bottom face, " +
                           std::to_string(pending_count_) + " left by the slab below");

  out.bottom_face.insert(out.bottom_face.end(), bottom.begin(), bottom.end());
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
        t[c] = number(m.triangles[f][c]);
        if (t[c] == kDropped) throw std::logic_error("slab mesher: a slab's triangle uses a vertex of its halo");
      }
      waiting_.push_back(t);
    }
  }
  pending_count_ = pending;
}

std::vector<std::array<std::uint64_t, 3>> SlabMesher::finish_open() {
  triangles_out_ += waiting_.size();
  return std::move(waiting_);
}

void SlabMesher::finish(SlabOutput& out) {
  if (nz_ >= 2 && next_z_ != nz_ - 1) throw std::logic_error("slab mesher: finish before the last slab");
  for (const auto& t : waiting_) out.triangles.push_back({VertexId(t[0]), VertexId(t[1]), VertexId(t[2])});
  triangles_out_ += waiting_.size();
  waiting_.clear();
}

}  // namespace isomesh
