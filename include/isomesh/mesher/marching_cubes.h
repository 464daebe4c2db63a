#pragma once
// Table-driven marching cubes over a dense volume (`--method mc`).
//
// Inside is value >= iso (NaN counts as outside). Every crossed grid edge gives
// exactly one vertex, linearly interpolated, so the mesh is indexed with no
// merging pass; normals come from central-difference gradients of the volume
// and point outward (towards lower values), in agreement with the winding.
// The work runs in two parallel passes over z-slabs: count per x-row, prefix
// sums, then fill at known offsets, so output does not depend on thread count.
#include "isomesh/core/progress.h"
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/volume/array_view.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

namespace isomesh {

class BlockRange;     // volume/block_range.h
class CellSelection;  // mesher/cell_selection.h

struct MarchingCubesOptions {
  bool compute_normals = true;
  // Samples equal to iso count as inside, so an edge from such a sample to an
  // outside one puts its vertex on the sample itself; several edges then give
  // coincident vertices and zero-area triangles. Keeping every vertex at least
  // this fraction of the edge away from both ends avoids both and moves the
  // surface by at most that much; the topology is that of the samples. 0 keeps
  // the raw output.
  double min_edge_fraction = 1e-6;
  // Optional min/max per block of this very volume (volume/block_range.h):
  // blocks that lie wholly on one side of iso are not read. The output is
  // identical; worth it when the ranges serve many thresholds (sweep, viewer)
  // and the volume is mostly empty, since building them reads every sample.
  const BlockRange* blocks = nullptr;
  // Optional: only these cells are meshed (mesher/cell_selection.h, of this
  // volume's cells); the surface ends in an open boundary where they end.
  const CellSelection* selection = nullptr;
  // Told the fraction of the volume's z-layers counted and filled (both
  // passes), from the worker threads (core/progress.h).
  ProgressCallback progress;
};

IndexedMesh marching_cubes(const DenseVolume& volume, double iso, const MarchingCubesOptions& options = {});
// Samples at their stored type: the same mesh as from their float copy.
IndexedMesh marching_cubes(const SampleVolume& volume, double iso, const MarchingCubesOptions& options = {});
// Samples read in place, in any layout (a numpy array): the same mesh as from
// their float copy.
IndexedMesh marching_cubes(const ArrayView& volume, double iso, const MarchingCubesOptions& options = {});

}  // namespace isomesh
