#pragma once
// `extract --sparse`: a procedural INPUT voxelized only in the band around the
// threshold (voxelize_sparse), on the lattice the dense path would sample.
// The sparse grid is held behind a pointer, so that the extract command's
// code names no OpenVDB type: the front end (forwarding.h) links this file's
// stand-ins (front_stand_ins.cpp), which hand --sparse on to isomesh-full.
#include "report.h"

#include "isomesh/io/input_source.h"
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesher/method.h"

#include <memory>
#include <optional>
#include <string>

namespace isomesh::cli {

class SparseInput {
 public:
  struct Grid;  // the sparse volume and how it was voxelized
  explicit SparseInput(std::unique_ptr<Grid> grid);
  SparseInput(SparseInput&&) noexcept;
  ~SparseInput();

  LoadedInput input;  // as load_input() describes it, with an empty volume

  const GridGeometry& geometry() const;  // the lattice
  ValueRange range() const;               // of the stored samples
  bool has_active_blocks() const;
  IndexedMesh mesh(double iso, MeshMethod method, const MeshOptions& options) const;
  void save(const std::string& path) const;  // the sparse grid itself, as .vdb
  // "sparse": stored samples against the lattice's, blocks and how they were
  // discarded, the grid's memory.
  void add_to(Report& r) const;

 private:
  std::unique_ptr<Grid> grid_;
};

// Loads a built-in scene or scene file and voxelizes it sparsely around the
// given threshold, else the scene's; progress on stderr once it lasts a
// second (unless quiet). Throws InputError for volume files (they are read
// whole) and for non-finite samples in the band (the dense path replaces
// them with --nan-as).
SparseInput load_sparse_input(const std::string& input, const VoxelizeOptions& voxelize, const std::optional<double>& iso,
                              bool quiet);

}  // namespace isomesh::cli
