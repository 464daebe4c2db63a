#pragma once
// SparseVolume's insides (private to src/volume): the OpenVDB grid.
#include "isomesh/volume/sparse_volume.h"

#include <openvdb/openvdb.h>

namespace isomesh {

struct SparseVolume::Impl {
  GridGeometry geometry;
  double iso = 0.0;
  float inside = 1.0f, outside = -1.0f;
  openvdb::FloatGrid::Ptr grid;
  std::vector<Index3> active_blocks;
};

}  // namespace isomesh
