#pragma once
// A sparse grid of float samples on the lattice of a GridGeometry: the
// narrow band around one threshold that voxelize_sparse() (sparse_voxelizer.h)
// made, held in an OpenVDB FloatGrid (index (i, j, k) is lattice sample
// (i, j, k); OpenVDB stays inside the .cpp files).
//
// The lattice is cut into blocks of 8³ samples, OpenVDB's leaf nodes: block b
// holds samples 8b .. 8b + 7 and owns the cells whose lowest corner it holds,
// so its cells read samples 8b .. 8b + 8 (its footprint). Active blocks are
// those whose footprint may hold a crossing; every sample within one voxel
// of an active block's footprint is stored (the stencil of the
// central-difference normals), the stored samples being exactly the dense
// voxelizer's. Every other lattice sample reads a stand-in on its true side
// of the threshold: inside_value() where the voxelizer proved the field
// inside, outside_value() (the background) elsewhere. So every sign change
// between neighbouring samples lies between stored samples, and meshing the
// whole lattice read through value() gives the dense mesh.
#include "isomesh/core/grid_geometry.h"
#include "isomesh/volume/dense_volume.h"

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace isomesh {

class SparseVolume {
 public:
  static constexpr Index block_size = 8;  // OpenVDB's leaf node edge

  SparseVolume();
  ~SparseVolume();
  SparseVolume(SparseVolume&&) noexcept;
  SparseVolume& operator=(SparseVolume&&) noexcept;

  const GridGeometry& geometry() const;  // the whole lattice
  double iso() const;                    // the threshold the band is around
  float inside_value() const;
  float outside_value() const;

  // Block coordinates (sample index / 8) of the active blocks, sorted by z,
  // then y, then x.
  const std::vector<Index3>& active_blocks() const;

  // The sample at lattice index (i, j, k) (a stand-in where none is stored).
  float value(Index i, Index j, Index k) const;
  // Samples lo .. lo + dims - 1 (inside the lattice) into out, x fastest.
  // Safe to call from several threads at once.
  void copy_samples(const Index3& lo, const Index3& dims, float* out) const;

  std::size_t stored_sample_count() const;  // OpenVDB's active voxels
  std::size_t leaf_count() const;
  std::size_t memory_bytes() const;         // OpenVDB's tree memory
  ValueRange range() const;                 // of the stored samples

  // One FloatGrid named grid_name: stored samples active, stand-ins inactive
  // (background: outside_value()), the lattice's spacing, axes and origin as
  // its linear transform, as an OpenVDB file's bytes onto a seekable stream
  // (io/openvdb_volume.h writes it to a file). Throws openvdb::Exception.
  void write_vdb(std::ostream& os, const std::string& grid_name) const;

  struct Impl;
  explicit SparseVolume(std::unique_ptr<Impl> impl);
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace isomesh
