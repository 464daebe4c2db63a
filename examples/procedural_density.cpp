// A procedural density to a mesh: a sphere displaced by fBm noise with a box
// cut out of it (CSG), voxelized inside its own bounds and meshed at iso 0
// with marching cubes.
//
//   procedural_density RESOLUTION OUTPUT
//
// Prints the triangle count, whether the mesh is closed and its Euler
// characteristic (2: the bitten, bumpy sphere is still a sphere).
#include <isomesh/core/error.h>
#include <isomesh/field/csg.h>
#include <isomesh/field/displace.h>
#include <isomesh/field/noise_field.h>
#include <isomesh/field/shapes.h>
#include <isomesh/io/mesh_writer.h>
#include <isomesh/mesh/measures.h>
#include <isomesh/mesher/method.h>
#include <isomesh/volume/voxelizer.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: procedural_density RESOLUTION OUTPUT\n");
    return 2;
  }
  try {
    using namespace isomesh;
    // Signed distances are stored negated (positive inside): iso 0 is the surface.
    const FieldPtr sphere = std::make_shared<SphereField>(Vec3(0.0), 1.0);
    const NoiseField fbm(NoiseKind::fbm, /*seed=*/7, /*frequency=*/3.0, /*octaves=*/4);
    const FieldPtr bumpy = std::make_shared<DisplaceField>(sphere, fbm, /*amplitude=*/0.05);
    const FieldPtr bite = std::make_shared<BoxField>(Vec3(0.9, 0.0, 0.0), Vec3(0.4));
    const DifferenceField shape(bumpy, bite);
    const DenseVolume volume = voxelize(shape, shape.bounds(), {Index(std::atoi(argv[1])), 0.0});
    const IndexedMesh mesh = extract_isosurface(volume, 0.0, MeshMethod::mc);
    write_mesh(argv[2], mesh);
    const MeshMeasures m = measure_mesh(mesh);
    std::printf("%zu triangles, %s, euler %lld\n", mesh.triangle_count(), m.closed() ? "closed" : "open", m.euler);
  } catch (const isomesh::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "procedural_density: %s\n", e.what());
    return 1;
  }
  return 0;
}
