#pragma once
// The extractors `isomesh bench` compares, behind one interface: isomesh's
// mc and mc33, mc with its vertices refined onto the field (mc-refine), VTK's vtkFlyingEdges3D and vtkMarchingCubes, OpenVDB's
// volumeToMesh (adaptivity 0), and CGAL's Surface_mesher on the scene's
// field itself (no voxels; facet size one voxel). Each is prepared once per
// volume (VTK wraps the samples, OpenVDB copies them into a grid), then run
// repeatedly. The list also names raymarch-iso, which renders an image of
// the volume instead of meshing it (bench_raymarch.h).
#include "isomesh/field/scene.h"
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

// What a method may mesh: the voxels, or (CGAL) the scene's field at the voxels' size.
struct BenchInput {
  const Scene& scene;
  const DenseVolume& volume;
  double voxel = 0.0;
  int threads = 1;  // also given to VTK's SMP tools
};

const std::vector<std::string>& bench_method_names();
// Methods that mesh the field instead of the voxels (slow; see --cgal-max-resolution).
bool meshes_the_field(const std::string& name);
// Methods that render the volume by rays instead of meshing it (raymarch-iso).
bool renders_rays(const std::string& name);
// Throws InputError for an unknown name, std::logic_error for raymarch-iso.
std::unique_ptr<BenchRunner> prepare_bench_method(const std::string& name, const BenchInput& input);

}  // namespace isomesh::cli
