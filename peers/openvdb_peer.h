#pragma once
// OpenVDB's tools::volumeToMesh as a peer, on a copy of the project's volume
// in a FloatGrid (every voxel active; adaptivity 0, so no simplification).
// OpenVDB's inside is below the isovalue (level sets), the project's at or
// above it: the grid holds the negated samples and is meshed at −iso, which
// gives the same surface, wound outwards. Quads are split into two triangles.
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/volume/dense_volume.h"

#include <memory>

namespace isomesh::peers {

class VdbIsosurface {
 public:
  explicit VdbIsosurface(const DenseVolume& volume);  // builds the grid (not part of run's time)
  ~VdbIsosurface();
  VdbIsosurface(const VdbIsosurface&) = delete;
  VdbIsosurface& operator=(const VdbIsosurface&) = delete;

  // Meshes at iso; returns the number of triangles (quads count twice).
  std::size_t run(double iso);
  IndexedMesh mesh() const;  // the last run's output

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isomesh::peers
