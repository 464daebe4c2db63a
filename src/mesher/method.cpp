#include "isomesh/mesher/method.h"

#include "isomesh/core/error.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/mesher/marching_cubes_33.h"

namespace isomesh {

const std::vector<MeshMethod>& all_mesh_methods() {
  static const std::vector<MeshMethod> methods{MeshMethod::mc, MeshMethod::mc33};
  return methods;
}

std::string to_string(MeshMethod method) {
  switch (method) {
    case MeshMethod::mc: return "mc";
    case MeshMethod::mc33: return "mc33";
  }
  return "unknown";
}

std::vector<std::string> mesh_method_names() {
  std::vector<std::string> names;
  for (MeshMethod m : all_mesh_methods()) names.push_back(to_string(m));
  return names;
}

MeshMethod mesh_method_from_name(const std::string& name) {
  std::string known;
  for (MeshMethod m : all_mesh_methods()) {
    if (to_string(m) == name) return m;
    known += (known.empty() ? "" : ", ") + to_string(m);
  }
  throw InputError("unknown method '" + name + "' (methods: " + known + ")");
}

namespace {

MarchingCubesOptions marching_cubes_options(const MeshOptions& options) {
  MarchingCubesOptions o;
  o.compute_normals = options.compute_normals;
  o.min_edge_fraction = options.min_edge_fraction;
  o.blocks = options.blocks;
  o.selection = options.selection;
  o.progress = options.progress;
  return o;
}

// Float volumes and samples at their stored type alike.
template <class Volume>
IndexedMesh extract(const Volume& volume, double iso, MeshMethod method, const MeshOptions& options) {
  const MarchingCubesOptions o = marching_cubes_options(options);
  switch (method) {
    case MeshMethod::mc: return marching_cubes(volume, iso, o);
    case MeshMethod::mc33: return marching_cubes_33(volume, iso, o);
  }
  throw std::logic_error("extract_isosurface: unknown method");
}

}  // namespace

IndexedMesh extract_isosurface(const SampleVolume& volume, double iso, MeshMethod method, const MeshOptions& options) {
  return extract(volume, iso, method, options);
}

IndexedMesh extract_isosurface(const ArrayView& volume, double iso, MeshMethod method, const MeshOptions& options) {
  return extract(volume, iso, method, options);
}

IndexedMesh extract_isosurface(const DenseVolume& volume, double iso, MeshMethod method, const MeshOptions& options) {
  return extract(volume, iso, method, options);
}

}  // namespace isomesh
