#include "isomesh/render/occupancy_grid.h"

#include "isomesh/volume/voxelizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isomesh {
namespace {

bool block_may_hold_density(const BlockRange& b, Index block, const TransferFunction& tf, double margin) {
  // NaN samples spread NaN through the interpolant, which the transfer function maps as its lowest value.
  if (b.has_nan(block) && tf.density(std::numeric_limits<double>::quiet_NaN()) > 0.0) return true;
  if (b.min(block) > b.max(block)) return false;
  return tf.max_density(double(b.min(block)) - margin, double(b.max(block)) + margin) > 0.0;
}

}  // namespace

OccupancyGrid::OccupancyGrid(const BlockRange& blocks, const TransferFunction& transfer)
    : geometry_(blocks.geometry()), block_cells_(blocks.block_cells()), blocks_(blocks.blocks()) {
  occupied_.resize(std::size_t(blocks.block_count()));
  for (Index b = 0; b < blocks.block_count(); ++b) occupied_[std::size_t(b)] = block_may_hold_density(blocks, b, transfer, 0.0);
}

OccupancyGrid OccupancyGrid::from_field(const Field& field, const Box3& box, const TransferFunction& transfer,
                                        Index resolution, Index block_cells, double margin_fraction) {
  const DenseVolume volume = voxelize(field, voxel_grid(box, {resolution, 0.0}));
  const BlockRange range(volume, block_cells);
  const ValueRange all = volume.range();
  const double margin = all.has_finite ? margin_fraction * (double(all.max) - double(all.min)) : 0.0;
  OccupancyGrid g;
  g.geometry_ = range.geometry();
  g.block_cells_ = block_cells;
  g.blocks_ = range.blocks();
  std::vector<std::uint8_t> raw(std::size_t(range.block_count()));
  for (Index b = 0; b < range.block_count(); ++b) raw[std::size_t(b)] = block_may_hold_density(range, b, transfer, margin);
  g.occupied_.assign(raw.size(), 0);
  const Index3 n = g.blocks_;
  for (Index k = 0; k < n[2]; ++k)
    for (Index j = 0; j < n[1]; ++j)
      for (Index i = 0; i < n[0]; ++i) {
        bool any = false;
        for (Index dk = -1; dk <= 1 && !any; ++dk)
          for (Index dj = -1; dj <= 1 && !any; ++dj)
            for (Index di = -1; di <= 1 && !any; ++di) {
              const Index a = i + di, b = j + dj, c = k + dk;
              if (a >= 0 && b >= 0 && c >= 0 && a < n[0] && b < n[1] && c < n[2]) any = raw[std::size_t(range.linear(a, b, c))];
            }
        g.occupied_[std::size_t(range.linear(i, j, k))] = any;
      }
  return g;
}

double OccupancyGrid::occupied_fraction() const {
  if (occupied_.empty()) return 1.0;
  return double(std::count(occupied_.begin(), occupied_.end(), std::uint8_t(1))) / double(occupied_.size());
}

Box3 OccupancyGrid::occupied_box() const {
  Box3 box;
  const Index3 last{geometry_.dims[0] - 1, geometry_.dims[1] - 1, geometry_.dims[2] - 1};
  for (Index k = 0; k < blocks_[2]; ++k)
    for (Index j = 0; j < blocks_[1]; ++j)
      for (Index i = 0; i < blocks_[0]; ++i) {
        if (!occupied(i, j, k)) continue;
        const Index lo[3] = {i * block_cells_, j * block_cells_, k * block_cells_};
        Index hi[3];
        for (int a = 0; a < 3; ++a) hi[a] = std::min(lo[a] + block_cells_, std::max<Index>(last[a], 0));
        // The block's eight corners (the grid may be rotated or mirrored).
        for (int c = 0; c < 8; ++c)
          box.expand(geometry_.world(double((c & 1) ? hi[0] : lo[0]), double((c & 2) ? hi[1] : lo[1]),
                                     double((c & 4) ? hi[2] : lo[2])));
      }
  return box;
}

void OccupancyGrid::occupied_intervals(const Ray& ray, double t0, double t1, std::vector<RayInterval>& out) const {
  out.clear();
  if (!(t1 > t0)) return;
  auto add = [&out](double a, double b) {
    if (!(b > a)) return;
    if (!out.empty() && a <= out.back().t1) out.back().t1 = std::max(out.back().t1, b);
    else out.push_back({a, b});
  };
  if (occupied_.empty()) {
    add(t0, t1);
    return;
  }
  // The ray in block coordinates: b(t) = o + t·d (grid coordinates over the block size).
  const Vec3 go = geometry_.grid_coords(ray.origin);
  const Vec3 gd = geometry_.grid_coords(ray.origin + ray.direction) - go;
  const double inv_b = 1.0 / double(block_cells_);
  const Vec3 o = go * inv_b, d = gd * inv_b;
  Box3 domain{Vec3(0.0), Vec3(0.0)};
  for (int a = 0; a < 3; ++a) domain.hi[a] = double(geometry_.dims[a] - 1) * inv_b;
  double ta = 0.0, tb = 0.0;
  if (!clip_ray(Ray{o, d}, domain, ta, tb)) {  // clip_ray needs no unit direction
    add(t0, t1);
    return;
  }
  ta = std::max(ta, t0);
  tb = std::min(tb, t1);
  if (!(tb > ta)) {
    add(t0, t1);
    return;
  }
  add(t0, ta);  // outside the grid: no knowledge, march it
  // Amanatides–Woo traversal from ta to tb.
  const double tmid = ta + 1e-9 * (tb - ta);
  Index cell[3];
  double next[3], delta[3];
  Index stepv[3];
  for (int a = 0; a < 3; ++a) {
    const double x = o[a] + tmid * d[a];
    cell[a] = std::clamp<Index>(Index(std::floor(x)), 0, blocks_[a] - 1);
    if (d[a] > 0.0) {
      stepv[a] = 1;
      next[a] = (double(cell[a] + 1) - o[a]) / d[a];
      delta[a] = 1.0 / d[a];
    } else if (d[a] < 0.0) {
      stepv[a] = -1;
      next[a] = (double(cell[a]) - o[a]) / d[a];
      delta[a] = -1.0 / d[a];
    } else {
      stepv[a] = 0;
      next[a] = std::numeric_limits<double>::infinity();
      delta[a] = std::numeric_limits<double>::infinity();
    }
  }
  double t = ta;
  // A small pad on both sides of each occupied run keeps samples on a block face
  // (and rounding in the parameter) on the marched side.
  const double pad = 1e-7 * (tb - ta) + 1e-12;
  for (;;) {
    const int axis = next[0] < next[1] ? (next[0] < next[2] ? 0 : 2) : (next[1] < next[2] ? 1 : 2);
    const double exit = std::min(next[axis], tb);
    if (occupied(cell[0], cell[1], cell[2])) add(std::max(ta, t - pad), std::min(tb, exit + pad));
    if (exit >= tb) break;
    t = exit;
    cell[axis] += stepv[axis];
    if (cell[axis] < 0 || cell[axis] >= blocks_[axis]) {  // left the grid early (rounding): march the rest
      add(t, tb);
      break;
    }
    next[axis] += delta[axis];
  }
  add(tb, t1);
}

}  // namespace isomesh
