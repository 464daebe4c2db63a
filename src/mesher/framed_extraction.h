#pragma once
// The meshers over a part of a bigger grid, with their vertices placed on the
// whole grid (private to src/mesher; vertex_placement.h's VertexFrame): what
// the sparse mesher runs on each block and the slab mesher on each slab.
#include "isomesh/mesher/marching_cubes.h"
#include "row_counts.h"
#include "vertex_placement.h"

#include <vector>

namespace isomesh::detail {

// `rows`, if given, gets the part's RowCounts (row_counts.h).
IndexedMesh marching_cubes_in_frame(const DenseVolume& part, double iso, const MarchingCubesOptions& options, const VertexFrame& frame,
                                    std::vector<RowCounts>* rows = nullptr);
IndexedMesh marching_cubes_33_in_frame(const DenseVolume& part, double iso, const MarchingCubesOptions& options,
                                       const VertexFrame& frame, std::vector<RowCounts>* rows = nullptr);

}  // namespace isomesh::detail
