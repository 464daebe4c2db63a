#include "cgal_peer.h"

#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>

#include <glm/geometric.hpp>

#include <functional>
#include <stdexcept>

namespace isomesh::peers {
namespace {

using Tr = CGAL::Surface_mesh_default_triangulation_3;
using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
using GT = Tr::Geom_traits;
using Point = GT::Point_3;
using Function = std::function<GT::FT(Point)>;
using Surface = CGAL::Implicit_surface_3<GT, Function>;

// The sample of a coarse lattice over the bounds deepest inside (largest f − iso).
Vec3 inside_point(const Field& field, double iso, const Box3& b) {
  const int n = 24;
  Vec3 best = b.center();
  double best_value = field.value(best) - iso;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Vec3 p = b.lo + b.size() * Vec3(i, j, k) / double(n);
        const double v = field.value(p) - iso;
        if (v > best_value) {
          best_value = v;
          best = p;
        }
      }
  if (!(best_value > 0.0)) throw std::runtime_error("cgal_surface_mesh: no point of the bounds lies inside the surface");
  return best;
}

}  // namespace

IndexedMesh cgal_surface_mesh(const Field& field, double iso, const Box3& bounds, double size) {
  const Vec3 c = inside_point(field, iso, bounds);
  // A sphere around c holding the whole box (CGAL's function is negative inside).
  double r = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? bounds.hi.x : bounds.lo.x, (k & 2) ? bounds.hi.y : bounds.lo.y, (k & 4) ? bounds.hi.z : bounds.lo.z);
    r = std::max(r, glm::length(corner - c));
  }
  r *= 1.01;
  Function f = [&](Point p) { return iso - field.value(Vec3(p.x(), p.y(), p.z())); };
  Tr tr;
  C2t3 c2t3(tr);
  const Surface surface(f, GT::Sphere_3(Point(c.x, c.y, c.z), r * r), 1e-6);
  const CGAL::Surface_mesh_default_criteria_3<Tr> criteria(30.0, size, size / 10.0);
  CGAL::make_surface_mesh(c2t3, surface, criteria, CGAL::Manifold_tag());
  CGAL::Surface_mesh<Point> sm;
  CGAL::facets_in_complex_2_to_triangle_mesh(c2t3, sm);
  IndexedMesh m;
  m.positions.resize(sm.number_of_vertices());
  for (auto v : sm.vertices()) {
    const Point& p = sm.point(v);
    m.positions[std::size_t(v.idx())] = Vec3(p.x(), p.y(), p.z());
  }
  m.triangles.resize(sm.number_of_faces());
  std::size_t t = 0;
  for (auto face : sm.faces()) {
    Triangle tri{};
    int k = 0;
    for (auto v : sm.vertices_around_face(sm.halfedge(face))) tri[std::size_t(k++)] = VertexId(v.idx());
    m.triangles[t++] = tri;
  }
  return m;
}

}  // namespace isomesh::peers
