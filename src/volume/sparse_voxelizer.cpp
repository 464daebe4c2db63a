#include "isomesh/volume/sparse_voxelizer.h"

#include "sparse_volume_impl.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <tuple>

namespace isomesh {
namespace {

constexpr Index B = SparseVolume::block_size;

// A box of blocks [lo, hi) per axis.
struct BlockBox {
  Index3 lo, hi;
  Index count() const { return (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]); }
  bool single() const { return count() == 1; }
};

enum class Side { unknown, inside, outside };

// Per thread: what the recursion found.
struct Findings {
  std::vector<Index3> active;
  std::vector<BlockBox> inside;  // boxes proven (or sampled) inside
  Index by_bounds = 0, by_lipschitz = 0, by_sampling = 0, evaluations = 0;
  std::vector<float> samples;    // scratch for rule 3
};

bool inside_value(float v, double iso) { return double(v) >= iso; }  // NaN: outside

class BandFinder {
 public:
  BandFinder(const Field& field, const GridGeometry& grid, double iso)
      : field_(field), grid_(grid), iso_(iso), bounds_(field.bounds()), outside_bound_(field.outside_bound()),
        lipschitz_(field.lipschitz_bound()) {
    for (int a = 0; a < 3; ++a) blocks_[a] = (grid.dims[a] + B - 1) / B;
  }

  const Index3& blocks() const { return blocks_; }

  void run(const std::function<void(Index)>& blocks_done) {
    done_callback_ = &blocks_done;
    visit({{0, 0, 0}, blocks_});
  }

  tbb::enumerable_thread_specific<Findings> findings;

 private:
  // Sample index range of a box's footprint: the corners of its cells.
  void footprint(const BlockBox& b, Index3& s0, Index3& s1) const {
    for (int a = 0; a < 3; ++a) {
      s0[a] = b.lo[a] * B;
      s1[a] = std::min(b.hi[a] * B, grid_.dims[a] - 1);
    }
  }

  Box3 world_box(const Index3& s0, const Index3& s1) const {
    Box3 box;
    for (int c = 0; c < 8; ++c)
      box.expand(grid_.world(double((c & 1) ? s1[0] : s0[0]), double((c & 2) ? s1[1] : s0[1]), double((c & 4) ? s1[2] : s0[2])));
    return box;
  }

  static double margin(double a, double b, double c) { return 1e-6 * (std::abs(a) + std::abs(b) + std::abs(c)); }

  Side prove(const BlockBox& b, Findings& f) const {
    Index3 s0, s1;
    footprint(b, s0, s1);
    const Box3 box = world_box(s0, s1);
    // Rule 1: outside the field's bounds.
    if (outside_bound_ && iso_ > *outside_bound_ + margin(*outside_bound_, iso_, 0.0)) {
      // With a hair of slack for rotated lattices, whose samples can lie
      // beyond the box of the corners by rounding.
      const double slack = 1e-9 * (glm::length(box.size()) + glm::length(box.center()));
      bool misses = false;
      for (int a = 0; a < 3; ++a) misses = misses || box.hi[a] + slack < bounds_.lo[a] || box.lo[a] - slack > bounds_.hi[a];
      if (misses) {
        f.by_bounds += b.count();
        return Side::outside;
      }
    }
    // Rule 2: a Lipschitz bound around the centre.
    if (lipschitz_) {
      const double radius = 0.5 * glm::length(box.size());
      const double spread = *lipschitz_ * radius;
      const double v = field_.value(box.center());
      ++f.evaluations;
      if (std::isfinite(v)) {
        const double m = margin(v, spread, iso_);
        if (v - spread > iso_ + m) {
          f.by_lipschitz += b.count();
          return Side::inside;
        }
        if (v + spread < iso_ - m) {
          f.by_lipschitz += b.count();
          return Side::outside;
        }
      }
    }
    return Side::unknown;
  }

  // Rule 3: sample a single block's footprint as the dense voxelizer would.
  Side sample(const BlockBox& b, Findings& f) const {
    Index3 s0, s1;
    footprint(b, s0, s1);
    bool any_in = false, any_out = false;
    for (Index k = s0[2]; k <= s1[2]; ++k)
      for (Index j = s0[1]; j <= s1[1]; ++j)
        for (Index i = s0[0]; i <= s1[0]; ++i) {
          const float v = float(field_.value(grid_.world(double(i), double(j), double(k))));
          ++f.evaluations;
          (inside_value(v, iso_) ? any_in : any_out) = true;
        }
    if (any_in && any_out) return Side::unknown;
    ++f.by_sampling;
    return any_in ? Side::inside : Side::outside;
  }

  void visit(const BlockBox& b) {
    Findings& f = findings.local();
    Side side = prove(b, f);
    if (side == Side::unknown && b.single()) {
      side = sample(b, f);
      if (side == Side::unknown) f.active.push_back(b.lo);
    }
    if (side == Side::inside) f.inside.push_back(b);
    if (side != Side::unknown || b.single()) {
      (*done_callback_)(b.count());
      return;
    }
    // Split the longest side (in blocks) in half.
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (b.hi[a] - b.lo[a] > b.hi[axis] - b.lo[axis]) axis = a;
    BlockBox first = b, second = b;
    first.hi[axis] = second.lo[axis] = b.lo[axis] + (b.hi[axis] - b.lo[axis]) / 2;
    if (b.count() >= 64)
      tbb::parallel_invoke([&] { visit(first); }, [&] { visit(second); });
    else {
      visit(first);
      visit(second);
    }
  }

  const Field& field_;
  const GridGeometry& grid_;
  double iso_;
  Box3 bounds_;
  std::optional<double> outside_bound_, lipschitz_;
  Index3 blocks_{0, 0, 0};
  const std::function<void(Index)>* done_callback_ = nullptr;
};

bool block_less(const Index3& a, const Index3& b) {
  return std::tie(a[2], a[1], a[0]) < std::tie(b[2], b[1], b[0]);
}

// Stand-ins strictly on each side of iso as the meshers classify float
// samples (v >= iso is inside).
float float_below(double x, double iso) {
  float f = float(x);
  while (!(double(f) < iso)) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float float_at_or_above(double x, double iso) {
  float f = float(x);
  while (!(double(f) >= iso)) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

}  // namespace

SparseVolume voxelize_sparse(const Field& field, const GridGeometry& grid, double iso, const SparseVoxelizeOptions& options,
                             SparseVoxelizeReport* report) {
  if (!std::isfinite(iso)) throw std::invalid_argument("voxelize_sparse: the threshold must be finite");
  for (Index d : grid.dims)
    if (d > Index(std::numeric_limits<openvdb::Int32>::max()) - 2 * B)
      throw std::invalid_argument("voxelize_sparse: dims beyond OpenVDB's 32-bit index range");
  openvdb::initialize();

  auto impl = std::make_unique<SparseVolume::Impl>();
  impl->geometry = grid;
  impl->iso = iso;
  const double scale = std::max(1.0, std::abs(iso));
  const std::optional<double> below = field.outside_bound();
  // The background: the field's own value outside its bounds when that lies
  // below iso (0 for densities), else iso - max(1, |iso|).
  impl->outside = below && std::isfinite(*below) && *below < iso ? float_below(*below, iso) : float_below(iso - scale, iso);
  impl->inside = float_at_or_above(iso + scale, iso);
  impl->grid = openvdb::FloatGrid::create(impl->outside);

  SparseVoxelizeReport rep;
  if (grid.empty()) {
    if (report) *report = rep;
    return SparseVolume(std::move(impl));
  }

  // Progress: the band search is the first half, filling the leaves the second.
  std::mutex progress_mutex;
  auto progress = [&](double fraction) {
    if (!options.progress) return;
    std::lock_guard<std::mutex> lock(progress_mutex);
    options.progress(fraction);
  };

  BandFinder finder(field, grid, iso);
  const Index3 nb = finder.blocks();
  const Index total_blocks = nb[0] * nb[1] * nb[2];
  std::atomic<Index> blocks_done{0};
  const std::function<void(Index)> on_blocks = [&](Index n) {
    const Index done = blocks_done += n;
    // Once per percent crossed.
    if ((done * 100) / total_blocks != ((done - n) * 100) / total_blocks) progress(0.5 * double(done) / double(total_blocks));
  };
  finder.run(on_blocks);

  std::vector<Index3> active;
  std::vector<BlockBox> inside;
  for (Findings& f : finder.findings) {
    active.insert(active.end(), f.active.begin(), f.active.end());
    inside.insert(inside.end(), f.inside.begin(), f.inside.end());
    rep.by_bounds += f.by_bounds;
    rep.by_lipschitz += f.by_lipschitz;
    rep.by_sampling += f.by_sampling;
    rep.field_evaluations += f.evaluations;
  }
  std::sort(active.begin(), active.end(), block_less);
  std::sort(inside.begin(), inside.end(), [](const BlockBox& a, const BlockBox& b) { return block_less(a.lo, b.lo); });

  // The leaves to store: every block within one block of an active one (the
  // stored samples reach one voxel below and two above an active block).
  std::vector<Index3> leaves;
  leaves.reserve(active.size() * 4);
  for (const Index3& a : active)
    for (Index dz = -1; dz <= 1; ++dz)
      for (Index dy = -1; dy <= 1; ++dy)
        for (Index dx = -1; dx <= 1; ++dx) {
          const Index3 n{a[0] + dx, a[1] + dy, a[2] + dz};
          if (n[0] >= 0 && n[1] >= 0 && n[2] >= 0 && n[0] < nb[0] && n[1] < nb[1] && n[2] < nb[2]) leaves.push_back(n);
        }
  std::sort(leaves.begin(), leaves.end(), block_less);
  leaves.erase(std::unique(leaves.begin(), leaves.end()), leaves.end());

  // Stand-ins for the blocks proven inside, then the stored leaves over them.
  openvdb::FloatTree& tree = impl->grid->tree();
  for (const BlockBox& b : inside)
    tree.fill(openvdb::CoordBBox(openvdb::Coord(openvdb::Int32(b.lo[0] * B), openvdb::Int32(b.lo[1] * B), openvdb::Int32(b.lo[2] * B)),
                                 openvdb::Coord(openvdb::Int32(b.hi[0] * B - 1), openvdb::Int32(b.hi[1] * B - 1),
                                                openvdb::Int32(b.hi[2] * B - 1))),
              impl->inside, false);

  // Every lattice sample of a stored leaf is the field's (the dense voxelizer's
  // value); the leaves are filled in parallel and added in order.
  using Leaf = openvdb::FloatTree::LeafNodeType;
  std::vector<Leaf*> made(leaves.size(), nullptr);
  std::atomic<std::size_t> leaves_done{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, leaves.size(), 16), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t l = r.begin(); l < r.end(); ++l) {
      const Index3 o{leaves[l][0] * B, leaves[l][1] * B, leaves[l][2] * B};
      auto* leaf = new Leaf(openvdb::Coord(openvdb::Int32(o[0]), openvdb::Int32(o[1]), openvdb::Int32(o[2])), impl->outside, false);
      for (Index k = o[2]; k < std::min(o[2] + B, grid.dims[2]); ++k)
        for (Index j = o[1]; j < std::min(o[1] + B, grid.dims[1]); ++j)
          for (Index i = o[0]; i < std::min(o[0] + B, grid.dims[0]); ++i)
            leaf->setValueOn(openvdb::Coord(openvdb::Int32(i), openvdb::Int32(j), openvdb::Int32(k)),
                             float(field.value(grid.world(double(i), double(j), double(k)))));
      made[l] = leaf;
    }
    const std::size_t done = leaves_done += r.size();
    progress(0.5 + 0.5 * double(done) / double(leaves.size()));
  });
  for (std::size_t l = 0; l < leaves.size(); ++l) {
    rep.field_evaluations += Index(made[l]->onVoxelCount());
    tree.addLeaf(made[l]);  // the tree owns it now
  }

  rep.blocks = total_blocks;
  rep.active_blocks = Index(active.size());
  impl->active_blocks = std::move(active);
  if (report) *report = rep;
  return SparseVolume(std::move(impl));
}

}  // namespace isomesh
