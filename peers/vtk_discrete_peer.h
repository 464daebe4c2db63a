#pragma once
// VTK 9.1's label-map contouring as a peer for tests and benchmarks:
// vtkDiscreteFlyingEdges3D and vtkDiscreteMarchingCubes on the project's own
// label volume (its stored samples shared with VTK, not copied). Both emit,
// for each label asked for, that label's own closed surface with vertices at
// edge midpoints (the marching cubes surface of the label's indicator at
// 0.5), so an interface between two labels comes out twice, once per label.
// Flying edges gives each label its own points; marching cubes merges
// coincident points, across labels too.
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/volume/sample_volume.h"

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

namespace isomesh::peers {

enum class VtkDiscreteFilter { flying_edges, marching_cubes };

struct DiscreteResult {
  std::size_t triangles = 0;
  // Every label asked for, 0 for those with no surface; sums to `triangles`.
  std::map<std::int32_t, std::size_t> triangles_per_label;
  double filter_seconds = 0.0;  // VTK's Update() alone (not the counting)
};

class VtkDiscreteSurfaces {
 public:
  // `labels` must outlive this object (VTK reads its samples in place):
  // uint8, int8, uint16, int16 stored samples, or float32 ones holding the
  // label values. A label is a sample value (for integers with a slope or
  // intercept, the value the stored integer stands for).
  VtkDiscreteSurfaces(const SampleVolume& labels, VtkDiscreteFilter filter);
  // A temporary volume would be gone before VTK reads it.
  VtkDiscreteSurfaces(SampleVolume&& labels, VtkDiscreteFilter filter) = delete;
  ~VtkDiscreteSurfaces();
  VtkDiscreteSurfaces(const VtkDiscreteSurfaces&) = delete;
  VtkDiscreteSurfaces& operator=(const VtkDiscreteSurfaces&) = delete;

  // Contours these labels (each once, all in one filter run) at VTK's
  // current thread count (vtk_peer.h's set_vtk_threads); normals and
  // gradients off. The output is kept for mesh() and triangle_labels().
  DiscreteResult run(const std::vector<std::int32_t>& labels);
  // The last run's output in world coordinates (the volume's geometry,
  // rotated or mirrored axes included), triangles counter-clockwise seen
  // from outside their label (as VTK gives them on an unmirrored grid, and
  // as marching_cubes orients them); no normals.
  IndexedMesh mesh() const;
  // The label of each triangle of mesh(), in its order.
  const std::vector<std::int32_t>& triangle_labels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isomesh::peers
