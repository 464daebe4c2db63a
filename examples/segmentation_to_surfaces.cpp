// A segmentation to one surface per label: build a small label map in code
// (a ball, a box that touches it, a shell around both), save it as NRRD,
// mesh every label in one pass and write one PLY whose faces carry their
// label (a face property "label").
//
//   segmentation_to_surfaces MAP.nrrd SURFACES.ply
//
// Prints, per label, its triangles, whether its surface is closed and its
// Euler characteristic; `isomesh labels MAP.nrrd -o OUT.ply --stats S.json`
// reports the same per-label triangles.
#include <isomesh/core/error.h>
#include <isomesh/io/mesh_writer.h>
#include <isomesh/io/nrrd.h>
#include <isomesh/mesh/labeled_mesh.h>
#include <isomesh/mesh/measures.h>
#include <isomesh/mesher/label_surfaces.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: segmentation_to_surfaces MAP.nrrd SURFACES.ply\n");
    return 2;
  }
  try {
    // 48^3 samples of 0.5 mm: label 1 a ball, 2 a box against it, 3 a shell
    // around both (every label inside the volume: closed surfaces).
    isomesh::GridGeometry grid;
    grid.dims = {48, 48, 48};
    grid.spacing = isomesh::Vec3(0.5);
    isomesh::DenseVolume map(grid);
    for (isomesh::Index k = 0; k < 48; ++k)
      for (isomesh::Index j = 0; j < 48; ++j)
        for (isomesh::Index i = 0; i < 48; ++i) {
          const double x = i - 20.0, y = j - 24.0, z = k - 24.0;
          const double r2 = x * x + y * y + z * z;
          float label = 0.0f;
          if (r2 <= 6.0 * 6.0) label = 1.0f;
          else if (i >= 27 && i <= 32 && j >= 20 && j <= 28 && k >= 20 && k <= 28) label = 2.0f;
          else if (r2 >= 14.0 * 14.0 && r2 <= 15.5 * 15.5) label = 3.0f;
          map.at(i, j, k) = label;
        }
    isomesh::write_nrrd(argv[1], map);

    const isomesh::SampleVolume samples(map);
    const isomesh::LabeledMesh surfaces = isomesh::label_surfaces(samples);
    for (isomesh::Label label : isomesh::labels_in(surfaces)) {
      const isomesh::MeshMeasures m = isomesh::measure_mesh(isomesh::label_surface(surfaces, label));
      std::printf("label %d: %zu triangles, %s, euler %lld\n", label, m.triangles, m.closed() ? "closed" : "open", m.euler);
    }
    isomesh::MeshWriteOptions options;
    options.face_properties = {{"label", surfaces.inside.data()}};
    isomesh::write_mesh(argv[2], surfaces.mesh, options);
  } catch (const isomesh::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "segmentation_to_surfaces: %s\n", e.what());
    return 1;
  }
  return 0;
}
