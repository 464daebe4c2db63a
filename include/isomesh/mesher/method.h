#pragma once
// The meshing methods by name, behind one entry point, so that commands and
// tests can loop over them.
#include "isomesh/core/progress.h"
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/volume/array_view.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

#include <string>
#include <vector>

namespace isomesh {

class BlockRange;     // volume/block_range.h
class CellSelection;  // mesher/cell_selection.h

// mc: classic marching cubes; mc33: topology-correct marching cubes.
enum class MeshMethod { mc, mc33 };

struct MeshOptions {
  bool compute_normals = true;
  // Keep vertices at least this fraction of an edge away from its ends (no
  // coincident vertices or zero-area triangles where samples equal iso);
  // 0 keeps the raw output. See MarchingCubesOptions.
  double min_edge_fraction = 1e-6;
  // Block ranges of this volume, to skip blocks far from iso (see
  // MarchingCubesOptions::blocks); the output is the same.
  const BlockRange* blocks = nullptr;
  // Only these cells are meshed (see MarchingCubesOptions::selection).
  const CellSelection* selection = nullptr;
  // How far meshing has come (see MarchingCubesOptions::progress).
  ProgressCallback progress;
};

std::string to_string(MeshMethod method);
// Throws InputError naming the known methods.
MeshMethod mesh_method_from_name(const std::string& name);
const std::vector<MeshMethod>& all_mesh_methods();
std::vector<std::string> mesh_method_names();

IndexedMesh extract_isosurface(const DenseVolume& volume, double iso, MeshMethod method, const MeshOptions& options = {});
// Samples at their stored type: the same mesh as from their float copy.
IndexedMesh extract_isosurface(const SampleVolume& volume, double iso, MeshMethod method, const MeshOptions& options = {});
// Samples read in place, in any layout (a numpy array).
IndexedMesh extract_isosurface(const ArrayView& volume, double iso, MeshMethod method, const MeshOptions& options = {});

}  // namespace isomesh
