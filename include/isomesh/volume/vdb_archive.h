#pragma once
// OpenVDB grids to bytes, shared by the dense and sparse writers: the
// lattice's transform, and io::File's archive layout onto any seekable
// stream (so that the bytes can go through a checked OutputFile). Includes
// OpenVDB: for .cpp files that use it anyway.
#include "isomesh/core/grid_geometry.h"

#include <openvdb/Grid.h>

#include <ostream>

namespace isomesh {

// Index (i, j, k) to world: origin + axes (index * spacing).
openvdb::math::Transform::Ptr vdb_transform(const GridGeometry& g);

// What io::File::write writes, onto `os`, which must support seekp/tellp.
void write_vdb_archive(std::ostream& os, openvdb::GridBase::ConstPtr grid);

}  // namespace isomesh
