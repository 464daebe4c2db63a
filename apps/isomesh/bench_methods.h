#pragma once
// The extractors `isomesh bench` compares, behind one interface: isomesh's
// mc and mc33, VTK's vtkFlyingEdges3D and vtkMarchingCubes, OpenVDB's
// volumeToMesh (adaptivity 0). Each is prepared once per volume (VTK wraps
// the samples, OpenVDB copies them into a grid), then run repeatedly.
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/volume/dense_volume.h"

#include <memory>
#include <string>
#include <vector>

namespace isomesh::cli {

class BenchRunner {
 public:
  virtual ~BenchRunner() = default;
  virtual std::size_t run(double iso) = 0;  // triangles
  virtual IndexedMesh mesh() const = 0;     // the last run's mesh
};

const std::vector<std::string>& bench_method_names();
// Throws InputError for an unknown name. `threads` also goes to VTK's SMP tools.
std::unique_ptr<BenchRunner> prepare_bench_method(const std::string& name, const DenseVolume& volume, int threads);

}  // namespace isomesh::cli
