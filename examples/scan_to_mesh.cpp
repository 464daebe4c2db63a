// A scan to a mesh file: read any volume isomesh reads (NRRD, NIfTI,
// MetaImage, VTK, raw with a layout, a DICOM folder, INRIMAGE, OpenVDB) at
// its stored sample type, extract the isosurface with the topology-correct
// mc33 and write it (PLY, OBJ, STL, OFF or VTP by the extension).
//
//   scan_to_mesh INPUT ISO OUTPUT
//
// Prints the triangle count, the Euler characteristic and the area, as
// `isomesh extract INPUT --iso ISO --method mc33 --stats` reports them.
#include <isomesh/core/error.h>
#include <isomesh/io/mesh_writer.h>
#include <isomesh/io/volume_reader.h>
#include <isomesh/mesh/measures.h>
#include <isomesh/mesher/method.h>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: scan_to_mesh INPUT ISO OUTPUT\n");
    return 2;
  }
  try {
    isomesh::VolumeInfo info;
    const isomesh::SampleVolume volume = isomesh::read_volume_samples(argv[1], {}, &info);
    const isomesh::IndexedMesh mesh = isomesh::extract_isosurface(volume, std::atof(argv[2]), isomesh::MeshMethod::mc33);
    isomesh::write_mesh(argv[3], mesh);
    const isomesh::MeshMeasures m = isomesh::measure_mesh(mesh);
    std::printf("%zu triangles, euler %lld, area %.6g\n", mesh.triangle_count(), m.euler, m.area);
  } catch (const isomesh::InputError& e) {  // one line naming the file and the problem
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scan_to_mesh: %s\n", e.what());
    return 1;
  }
  return 0;
}
