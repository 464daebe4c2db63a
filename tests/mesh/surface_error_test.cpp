#include "isomesh/mesh/surface_error.h"

#include "isomesh/field/scene.h"
#include "isomesh/field/shapes.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/voxelizer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace isomesh;

TEST(SurfaceError, OctahedronInASphereInClosedForm) {
  // The octahedron with vertices on the sphere of radius R, faces wound outwards.
  const double R = 0.625;  // exact in the mesh's float positions
  IndexedMesh m;
  for (int a = 0; a < 3; ++a)
    for (int s : {1, -1}) {
      Vec3 p(0.0);
      p[a] = s * R;
      m.positions.push_back(p);
    }
  // Vertex 2a is +axis a, 2a+1 is -axis a.
  for (int sx : {0, 1})
    for (int sy : {0, 1})
      for (int sz : {0, 1}) {
        Triangle t{VertexId(sx), VertexId(2 + sy), VertexId(4 + sz)};
        if ((sx + sy + sz) % 2) std::swap(t[1], t[2]);  // keep every face counter-clockwise from outside
        m.triangles.push_back(t);
      }
  const SphereField sphere(Vec3(0.0), R);
  const SurfaceError e = measure_surface_error(m, sphere, 0.0);
  EXPECT_EQ(e.samples, 32u);
  // Centroids at R/sqrt(3) from the centre, the other points at R sqrt(18)/6.
  const double dc = R - R / std::sqrt(3.0), dp = R - R * std::sqrt(18.0) / 6.0;
  EXPECT_NEAR(e.max_distance, dc, 1e-12);
  EXPECT_NEAR(e.mean_distance, (dc + 3.0 * dp) / 4.0, 1e-12);
  // The face normal is radial at the centroid; at (4,1,1)/6 it is acos(6/sqrt(54)) off.
  const double off = std::acos(6.0 / std::sqrt(54.0)) * 180.0 / M_PI;
  EXPECT_NEAR(e.mean_normal_degrees, 3.0 * off / 4.0, 1e-9);
  // Wound inwards, every angle becomes its supplement.
  for (Triangle& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_NEAR(measure_surface_error(m, sphere, 0.0).mean_normal_degrees, 180.0 - 3.0 * off / 4.0, 1e-9);
}

TEST(SurfaceError, MarchingCubesErrorShrinksQuadraticallyOnTheGyroid) {
  // No exact distance for the gyroid: the closest-point search is used.
  const Scene s = builtin_scene("gyroid");
  double mean[2] = {0, 0}, deg[2] = {0, 0};
  int n = 0;
  for (Index res : {24, 48}) {
    const IndexedMesh m = extract_isosurface(voxelize(*s.field, s.bounds, {res, 0.0}), s.iso, MeshMethod::mc);
    const SurfaceError e = measure_surface_error(m, *s.field, s.iso);
    EXPECT_EQ(e.samples, 4 * m.triangles.size());
    EXPECT_LT(e.max_distance, 2.0 / double(res));  // within a voxel
    mean[n] = e.mean_distance;
    deg[n] = e.mean_normal_degrees;
    ++n;
  }
  EXPECT_GT(mean[0] / mean[1], 2.5);  // O(h^2): 4 in the limit
  EXPECT_GT(deg[0] / deg[1], 1.5);    // normals: O(h)
}

TEST(SurfaceError, SubsamplingTakesEveryKthTriangle) {
  const Scene s = builtin_scene("sphere");
  const IndexedMesh m = extract_isosurface(voxelize(*s.field, s.bounds, {32, 0.0}), s.iso, MeshMethod::mc);
  const SurfaceError all = measure_surface_error(m, *s.field, s.iso);
  const SurfaceError some = measure_surface_error(m, *s.field, s.iso, m.triangles.size() / 10);
  EXPECT_EQ(all.triangles_sampled, m.triangles.size());
  const std::size_t k = (m.triangles.size() + m.triangles.size() / 10 - 1) / (m.triangles.size() / 10);
  EXPECT_EQ(some.triangles_sampled, (m.triangles.size() + k - 1) / k);
  EXPECT_LE(some.max_distance, all.max_distance);
  EXPECT_NEAR(some.mean_distance, all.mean_distance, 0.2 * all.mean_distance);
}
