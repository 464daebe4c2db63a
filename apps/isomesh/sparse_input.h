#pragma once
// `extract --sparse`: a procedural INPUT voxelized only in the band around the
// threshold (voxelize_sparse), on the lattice the dense path would sample.
#include "report.h"

#include "isomesh/io/input_source.h"
#include "isomesh/volume/sparse_voxelizer.h"

#include <optional>
#include <string>

namespace isomesh::cli {

struct SparseInput {
  LoadedInput input;  // as load_input() describes it, with an empty volume
  SparseVolume volume;
  SparseVoxelizeReport report;
};

// Loads a built-in scene or scene file and voxelizes it sparsely around the
// given threshold, else the scene's; progress on stderr once it lasts a
// second (unless quiet). Throws InputError for volume files (they are read
// whole) and for non-finite samples in the band (the dense path replaces
// them with --nan-as).
SparseInput load_sparse_input(const std::string& input, const VoxelizeOptions& voxelize, const std::optional<double>& iso,
                              bool quiet);

// "sparse": stored samples against the lattice's, blocks and how they were
// discarded, the grid's memory.
void add_sparse(Report& r, const SparseInput& in);

}  // namespace isomesh::cli
