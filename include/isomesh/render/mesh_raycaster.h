#pragma once
// Ray casting of a triangle mesh: the nearest triangle along each ray, found
// through CGAL's AABB tree (double precision; CGAL stays inside the .cpp),
// then the exact ray-triangle distance and barycentric coordinates computed
// here. The normal is the barycentric blend of the vertex normals when the
// mesh has them, else the face normal (counter-clockwise seen from outside).
// Triangles of zero area are left out (no ray can hit them).
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/render/camera.h"
#include "isomesh/render/surface_images.h"

#include <memory>
#include <optional>

namespace isomesh {

enum class MeshNormals { interpolated, face };

// Builds the tree once; then casts rays from any number of threads. The mesh
// must outlive the caster.
class MeshRaycaster {
 public:
  explicit MeshRaycaster(const IndexedMesh& mesh, MeshNormals normals = MeshNormals::interpolated);
  ~MeshRaycaster();
  MeshRaycaster(const MeshRaycaster&) = delete;
  MeshRaycaster& operator=(const MeshRaycaster&) = delete;

  // The nearest hit at t >= 0 (either side of a triangle), or nothing.
  std::optional<SurfaceHit> first_hit(const Ray& ray) const;
  // The index of the triangle first_hit() found, for tests.
  std::optional<std::size_t> first_triangle(const Ray& ray) const;

 private:
  struct Tree;
  const IndexedMesh& mesh_;
  MeshNormals normals_;
  std::unique_ptr<Tree> tree_;
};

// The mesh rendered with the shared surface loop (see surface_images.h).
SurfaceImages raycast_mesh(const IndexedMesh& mesh, const Camera& camera, const SurfaceRenderOptions& options = {},
                           MeshNormals normals = MeshNormals::interpolated);

}  // namespace isomesh
