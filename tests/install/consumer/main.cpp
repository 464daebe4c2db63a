// Meshes the built-in sphere at 64 voxels with the installed library and
// prints its triangle count and Euler characteristic (compared by
// install_test.cmake with what `isomesh extract sphere -r 64` says).
#include <isomesh/field/scene.h>
#include <isomesh/mesh/measures.h>
#include <isomesh/mesher/method.h>
#include <isomesh/version.h>
#include <isomesh/volume/voxelizer.h>
#ifndef MESHER_ONLY
#include <isomesh/io/mesh_writer.h>
#endif

#include <cstdio>

int main(int argc, char** argv) {
  const isomesh::Scene sphere = isomesh::builtin_scene("sphere");
  const isomesh::Box3 box = sphere.bounds.empty() ? sphere.field->bounds() : sphere.bounds;
  const isomesh::DenseVolume v = isomesh::voxelize(*sphere.field, box, {64, 0.0});
  const isomesh::IndexedMesh mesh = isomesh::extract_isosurface(v, sphere.iso, isomesh::MeshMethod::mc);
  const isomesh::MeshMeasures m = isomesh::measure_mesh(mesh);
#ifndef MESHER_ONLY
  if (argc > 1) isomesh::write_mesh(argv[1], mesh);
#else
  (void)argc;
  (void)argv;
#endif
  std::printf("isomesh %s: %zu triangles, euler %lld\n", ISOMESH_VERSION_STRING, mesh.triangle_count(), m.euler);
  return 0;
}
