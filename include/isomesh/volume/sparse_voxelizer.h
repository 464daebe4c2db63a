#pragma once
// Voxelizes a Field into a SparseVolume: the samples of the dense voxelizer's
// lattice (voxel_grid(), the same positions and float values), but only in the
// narrow band where the surface {f = iso} can be.
//
// Boxes of blocks (8³ samples, OpenVDB's leaves) are split in halves from the
// whole lattice down to single blocks. A box is discarded when the samples of
// its footprint (its cells' corners) provably all lie on one side of iso:
//   1. outside the field's bounds(): the box misses bounds() and
//      iso > Field::outside_bound() (plus margin);
//   2. Lipschitz: with L = Field::lipschitz_bound(), c the box's centre and
//      R its half-diagonal, |f(c) - iso| > L·R + margin;
//   3. a single block still undecided is sampled (its footprint, as the dense
//      voxelizer would) and discarded when no two samples differ in side.
// The margin, 1e-6·(|f(c)| + L·R + |iso|), covers the rounding of the field
// to float32 and of its evaluation. A discarded block's cells have all eight
// corners on one side in the dense volume too, so they give no triangles
// there: the sparse mesh cannot miss any surface the dense mesh has. As a
// block with a sign change in its footprint is never discarded and rule 3
// keeps only such blocks, the active blocks are exactly the blocks whose
// cells the dense mesher gives triangles (or, at the lattice's far faces,
// whose samples change sign without whole cells).
#include "isomesh/field/field.h"
#include "isomesh/volume/sparse_volume.h"

#include <cstddef>
#include <functional>

namespace isomesh {

struct SparseVoxelizeOptions {
  // Called with the fraction done (0..1), from one thread at a time.
  std::function<void(double)> progress;
};

// What the voxelizer did, in blocks of the lattice.
struct SparseVoxelizeReport {
  Index blocks = 0;              // all blocks of the lattice
  Index active_blocks = 0;
  Index by_bounds = 0;           // discarded by rule 1
  Index by_lipschitz = 0;        // by rule 2
  Index by_sampling = 0;         // by rule 3
  Index field_evaluations = 0;   // all value() calls
};

// Throws InputError as voxel_grid() does for a bad grid, std::invalid_argument
// for a non-finite iso or dims beyond OpenVDB's 32-bit indices.
SparseVolume voxelize_sparse(const Field& field, const GridGeometry& grid, double iso,
                             const SparseVoxelizeOptions& options = {}, SparseVoxelizeReport* report = nullptr);

}  // namespace isomesh
