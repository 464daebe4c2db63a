#pragma once
// Empty-space skipping for the ray marcher: which blocks of a grid may give
// any density after the transfer function, and the parts of a ray that pass
// through those (a 3D DDA over the blocks).
//
// From a volume (for VolumeField) the answer is exact and conservative: the
// trilinear interpolant stays within its block's sample range (BlockRange), so
// a block whose range maps to density 0 everywhere gives density 0 at every
// point in it. From a procedural Field it is a safe-side estimate: the field
// is sampled on a coarse grid, each block's range is widened by a margin
// (a fraction of the whole sampled range) and occupied blocks are dilated by
// one block, so that detail finer than the sampling cannot fall in a block
// marked empty unless it rises by more than the margin between samples.
#include "isomesh/field/field.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/transfer.h"
#include "isomesh/volume/block_range.h"

#include <cstdint>
#include <vector>

namespace isomesh {

struct RayInterval {
  double t0 = 0.0, t1 = 0.0;
};

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(const BlockRange& blocks, const TransferFunction& transfer);

  // Samples `field` on voxel_grid(box, resolution) and builds the grid from it
  // as described above.
  static OccupancyGrid from_field(const Field& field, const Box3& box, const TransferFunction& transfer,
                                  Index resolution = 64, Index block_cells = 4, double margin_fraction = 0.05);

  bool occupied(Index bi, Index bj, Index bk) const {
    return occupied_[std::size_t(bi + blocks_[0] * (bj + blocks_[1] * bk))] != 0;
  }
  const Index3& blocks() const { return blocks_; }
  double occupied_fraction() const;
  // The world box around every occupied block (empty when none is; what a
  // camera frames to show what is visible rather than the whole box). A
  // default-constructed grid knows nothing: empty too.
  Box3 occupied_box() const;

  // The parts of [t0, t1] along the ray that may hold density, in order,
  // merged where they touch; parts outside the grid count as occupied.
  // `out` is cleared first.
  void occupied_intervals(const Ray& ray, double t0, double t1, std::vector<RayInterval>& out) const;

 private:
  GridGeometry geometry_;  // of the samples the blocks were made from
  Index block_cells_ = 1;
  Index3 blocks_{0, 0, 0};
  std::vector<std::uint8_t> occupied_;
};

}  // namespace isomesh
