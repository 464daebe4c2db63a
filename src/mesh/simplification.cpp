#include "isomesh/mesh/simplification.h"

#include "isomesh/mesh/measures.h"

#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModHausdorffT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace isomesh {
namespace {

// Signed volume by the divergence theorem about the centroid c.
double enclosed_volume(const TriMesh& mesh, const OpenMesh::Vec3d& c) {
  double v = 0.0;
  for (const auto f : mesh.faces()) {
    OpenMesh::Vec3d p[3];
    int k = 0;
    for (const auto vh : f.vertices()) p[k++] = mesh.point(vh) - c;
    v += OpenMesh::dot(p[0], OpenMesh::cross(p[1], p[2])) / 6.0;
  }
  return v;
}

OpenMesh::Vec3d centroid(const TriMesh& mesh) {
  OpenMesh::Vec3d c(0.0, 0.0, 0.0);
  for (const auto v : mesh.vertices()) c += mesh.point(v);
  return mesh.n_vertices() ? c / double(mesh.n_vertices()) : c;
}

}  // namespace

std::size_t decimate(TriMesh& mesh, const DecimateOptions& options) {
  if (!(options.max_error > 0.0)) throw std::invalid_argument("decimate: max_error must be positive");
  mesh.request_vertex_status();
  mesh.request_edge_status();
  mesh.request_face_status();
  mesh.request_face_normals();
  mesh.update_face_normals();
  OpenMesh::Decimater::DecimaterT<TriMesh> decimater(mesh);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  OpenMesh::Decimater::ModHausdorffT<TriMesh>::Handle hausdorff;
  OpenMesh::Decimater::ModNormalFlippingT<TriMesh>::Handle flipping;
  decimater.add(quadric);
  decimater.add(hausdorff);
  decimater.add(flipping);
  decimater.module(quadric).unset_max_err();  // priority only; the bound is Hausdorff's
  decimater.module(hausdorff).set_tolerance(options.max_error);
  decimater.module(flipping).set_max_normal_deviation(90.0);
  decimater.initialize();
  const std::size_t collapses = options.min_triangles ? decimater.decimate_to_faces(0, options.min_triangles) : decimater.decimate();
  mesh.garbage_collection();
  mesh.update_normals();
  mesh.release_face_normals();
  return collapses;
}

void taubin_smooth(TriMesh& mesh, int iterations) {
  if (iterations <= 0 || mesh.n_vertices() == 0) return;
  const OpenMesh::Vec3d c0 = centroid(mesh);
  const double volume0 = enclosed_volume(mesh, c0);
  std::vector<OpenMesh::Vec3d> delta(mesh.n_vertices());
  auto step = [&](double factor) {
    for (const auto v : mesh.vertices()) {
      OpenMesh::Vec3d sum(0.0, 0.0, 0.0);
      int n = 0;
      for (const auto w : v.vertices()) {
        sum += mesh.point(w);
        ++n;
      }
      delta[std::size_t(v.idx())] = n ? (sum / double(n) - mesh.point(v)) * factor : OpenMesh::Vec3d(0.0, 0.0, 0.0);
    }
    for (const auto v : mesh.vertices()) mesh.point(v) += delta[std::size_t(v.idx())];
  };
  for (int i = 0; i < iterations; ++i) {
    step(0.5);
    step(-0.53);
  }
  // Taubin keeps the volume only nearly; a uniform scaling puts it back.
  const OpenMesh::Vec3d c = centroid(mesh);
  const double volume = enclosed_volume(mesh, c);
  if (volume != 0.0 && volume0 != 0.0 && (volume > 0.0) == (volume0 > 0.0)) {
    const double s = std::cbrt(volume0 / volume);
    for (const auto v : mesh.vertices()) mesh.point(v) = c + (mesh.point(v) - c) * s;
  }
  mesh.update_normals();
}

}  // namespace isomesh
