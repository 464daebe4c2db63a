#pragma once
// The meshers over a part of a bigger grid, with their vertices placed on the
// whole grid (private to src/mesher; vertex_placement.h's VertexFrame): what
// the sparse mesher runs on each block.
#include "isomesh/mesher/marching_cubes.h"
#include "vertex_placement.h"

namespace isomesh::detail {

IndexedMesh marching_cubes_in_frame(const DenseVolume& part, double iso, const MarchingCubesOptions& options, const VertexFrame& frame);
IndexedMesh marching_cubes_33_in_frame(const DenseVolume& part, double iso, const MarchingCubesOptions& options,
                                       const VertexFrame& frame);

}  // namespace isomesh::detail
