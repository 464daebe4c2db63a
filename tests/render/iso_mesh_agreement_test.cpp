// Iso mode against the mesh of the same volume, from the same camera: the
// ray-marched iso surface of the VolumeField and the ray-cast mc / mc33 mesh
// agree in depth (RMSE in voxels), normals, and coverage. On the sphere
// voxelized at 64^3 and on the real CT skull_2.9.inr at 2.9.
#include "isomesh/render/iso_marcher.h"
#include "isomesh/render/mesh_raycaster.h"
#include "isomesh/render/surface_comparison.h"

#include "isomesh/field/shapes.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/volume_field.h"
#include "isomesh/volume/voxelizer.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace isomesh {
namespace {

struct Agreement {
  SurfaceComparison c;
  std::size_t covered = 0;  // pixels the mesh covers
};

double smallest_spacing(const GridGeometry& g) { return std::min({g.spacing.x, g.spacing.y, g.spacing.z}); }

Agreement mesh_against_march(const DenseVolume& volume, double iso, MeshMethod method, int size, const char* label) {
  const double voxel = smallest_spacing(volume.geometry());
  const Camera cam = frame_bounds(volume.geometry().bounds(), size, size);
  const IndexedMesh mesh = extract_isosurface(volume, iso, method);
  const SurfaceImages cast = raycast_mesh(mesh, cam);
  const VolumeField field(volume);
  IsoMarchOptions opt;
  opt.iso = iso;
  opt.voxel_size = voxel;
  const SurfaceImages marched = march_isosurface(field, cam, opt);
  Agreement a{compare_surfaces(cast, marched, voxel), cast.hit_count()};
  std::printf("[compare] %s %s %dx%d: depth RMSE %.4f voxel, max %.3f, normal angle mean %.3f deg, mesh only %zu, "
              "marched only %zu, both %zu, beyond 0.5 voxel %zu\n",
              label, to_string(method).c_str(), size, size, a.c.depth_rmse, a.c.depth_max, a.c.normal_angle_mean_degrees,
              a.c.a_only, a.c.b_only, a.c.both, a.c.beyond);
  return a;
}

TEST(IsoAgainstMesh, SphereAt64) {
  const SphereField sphere(Vec3(0.0), 0.6);
  const DenseVolume v = voxelize(sphere, sphere.bounds(), VoxelizeOptions{64});
  for (MeshMethod method : all_mesh_methods()) {
    SCOPED_TRACE(to_string(method));
    const Agreement a = mesh_against_march(v, 0.0, method, 192, "sphere 64^3");
    ASSERT_GT(a.c.both, 7000u);
    EXPECT_LT(a.c.depth_rmse, 0.25);
    // Planar triangles against the curved trilinear surface are about 0.01 voxel
    // apart along the normal; along a grazing ray at the silhouette that grows
    // as 1 / cos(incidence), so the largest difference is larger, but bounded.
    EXPECT_LT(a.c.depth_max, 0.5);
    EXPECT_LT(a.c.normal_angle_mean_degrees, 1.0);
    // Only silhouette pixels can differ: under 1% of the covered area.
    EXPECT_LT(double(a.c.a_only + a.c.b_only), 0.01 * double(a.covered));
  }
}

TEST(IsoAgainstMesh, SkullCt) {
  ISOMESH_REQUIRE_DATA(skull, "skull_2.9.inr");
  const DenseVolume v = read_volume(skull);
  for (MeshMethod method : all_mesh_methods()) {
    SCOPED_TRACE(to_string(method));
    const Agreement a = mesh_against_march(v, 2.9, method, 256, "skull_2.9.inr");
    ASSERT_GT(a.c.both, 8000u);
    EXPECT_LT(a.c.depth_rmse, 0.5);
    // The RMSE comes from a few pixels (17 of 8391 measured) where the two differ by more than half a voxel.
    EXPECT_LT(double(a.c.beyond), 0.01 * double(a.c.both));
    EXPECT_LT(double(a.c.a_only + a.c.b_only), 0.01 * double(a.covered));
  }
}

}  // namespace
}  // namespace isomesh
