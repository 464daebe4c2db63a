#include "isomesh/render/mesh_raycaster.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <vector>

namespace isomesh {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using CgalTriangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<CgalTriangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 point(const Vec3& p) { return {p.x, p.y, p.z}; }

// Ray against the plane of triangle (a, b, c), then barycentric coordinates of
// the point (Möller–Trumbore). The tree has already said that the ray meets
// the triangle, so coordinates a rounding error outside are clamped.
bool intersect(const Ray& ray, const Vec3& a, const Vec3& b, const Vec3& c, double& t, Vec3& bary) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = glm::cross(ray.direction, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0 || !std::isfinite(det)) return false;
  const Vec3 s = ray.origin - a;
  const double u = glm::dot(s, p) / det;
  const Vec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.direction, q) / det;
  t = glm::dot(e2, q) / det;
  bary = glm::clamp(Vec3(1.0 - u - v, u, v), 0.0, 1.0);
  bary /= bary.x + bary.y + bary.z;
  return std::isfinite(t);
}

}  // namespace

struct MeshRaycaster::Tree {
  std::vector<CgalTriangle> triangles;
  std::vector<std::size_t> mesh_index;  // triangles[i] is mesh triangle mesh_index[i]
  AabbTree tree;
};

MeshRaycaster::MeshRaycaster(const IndexedMesh& mesh, MeshNormals normals)
    : mesh_(mesh), normals_(mesh.normals.size() == mesh.positions.size() ? normals : MeshNormals::face),
      tree_(std::make_unique<Tree>()) {
  tree_->triangles.reserve(mesh.triangle_count());
  tree_->mesh_index.reserve(mesh.triangle_count());
  for (std::size_t i = 0; i < mesh.triangle_count(); ++i) {
    const Triangle& tri = mesh.triangles[i];
    const CgalTriangle t(point(mesh.positions[tri[0]]), point(mesh.positions[tri[1]]), point(mesh.positions[tri[2]]));
    if (t.is_degenerate()) continue;
    tree_->triangles.push_back(t);
    tree_->mesh_index.push_back(i);
  }
  tree_->tree.insert(tree_->triangles.cbegin(), tree_->triangles.cend());
  tree_->tree.build();  // now, not lazily inside the first (concurrent) query
}

MeshRaycaster::~MeshRaycaster() = default;

std::optional<std::size_t> MeshRaycaster::first_triangle(const Ray& ray) const {
  if (tree_->triangles.empty()) return std::nullopt;
  const Kernel::Ray_3 query(point(ray.origin), Kernel::Vector_3(ray.direction.x, ray.direction.y, ray.direction.z));
  const auto id = tree_->tree.first_intersected_primitive(query);
  if (!id) return std::nullopt;
  return tree_->mesh_index[std::size_t(*id - tree_->triangles.cbegin())];
}

std::optional<SurfaceHit> MeshRaycaster::first_hit(const Ray& ray) const {
  const std::optional<std::size_t> index = first_triangle(ray);
  if (!index) return std::nullopt;
  const Triangle& tri = mesh_.triangles[*index];
  const Vec3 a(mesh_.positions[tri[0]]);
  const Vec3 b(mesh_.positions[tri[1]]);
  const Vec3 c(mesh_.positions[tri[2]]);
  double t = 0.0;
  Vec3 bary(0.0);
  if (!intersect(ray, a, b, c, t, bary)) {
    // The ray runs in the triangle's plane (a grazing hit): the depth of
    // the triangle's box centre along the ray is close enough.
    t = glm::dot(0.5 * (glm::min(glm::min(a, b), c) + glm::max(glm::max(a, b), c)) - ray.origin, ray.direction);
    bary = Vec3(1.0 / 3.0);
  }
  Vec3 n = glm::cross(b - a, c - a);
  if (normals_ == MeshNormals::interpolated)
    n = bary.x * Vec3(mesh_.normals[tri[0]]) + bary.y * Vec3(mesh_.normals[tri[1]]) + bary.z * Vec3(mesh_.normals[tri[2]]);
  const double len = glm::length(n);
  n = len > 0.0 ? n / len : -ray.direction;
  return SurfaceHit{std::max(t, 0.0), n};
}

SurfaceImages raycast_mesh(const IndexedMesh& mesh, const Camera& camera, const SurfaceRenderOptions& options, MeshNormals normals) {
  camera.validate();
  const MeshRaycaster caster(mesh, normals);
  return render_surface(camera, [&](const Ray& ray) { return caster.first_hit(ray); }, options);
}

}  // namespace isomesh
