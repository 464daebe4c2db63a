#include "isomesh/mesh/surface_refinement.h"

#include "isomesh/field/surface_distance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <glm/geometric.hpp>

#include <vector>

namespace isomesh {
namespace {

// In double: the float positions' differences are exact there.
template <typename Positions>
Vec3 triangle_normal(const Positions& p, const Triangle& t) {
  const Vec3 a(p[t[0]]);
  return glm::cross(Vec3(p[t[1]]) - a, Vec3(p[t[2]]) - a);
}

}  // namespace

RefineReport refine_to_surface(IndexedMesh& mesh, const Field& field, double iso, const RefineOptions& options) {
  const std::size_t nv = mesh.positions.size();
  const std::vector<Vec3f> original(mesh.positions.begin(), mesh.positions.end());
  std::vector<std::uint8_t> state(nv, 0);  // 0 moved, 1 too far, 2 would flip
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t v = r.begin(); v < r.end(); ++v) {
      const Vec3 q = project_to_surface(field, iso, Vec3(original[v]), options.newton_steps);
      if (options.max_move > 0.0 && !(glm::length(q - Vec3(original[v])) <= options.max_move)) {
        state[v] = 1;
        continue;
      }
      mesh.positions[v] = Vec3f(q);
    }
  });
  // Triangles turned over (or collapsed): put their moved corners back, and
  // look again, since a corner put back may turn a neighbour over.
  std::vector<std::uint8_t> flipped(mesh.triangles.size());
  for (int round = 0; round < 8; ++round) {
    // Each triangle marks only itself (no shared writes); corners are put back serially.
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh.triangles.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t t = r.begin(); t < r.end(); ++t) {
        const Triangle& tri = mesh.triangles[t];
        const Vec3 before = triangle_normal(original, tri);
        flipped[t] = glm::dot(before, before) > 0.0 && !(glm::dot(triangle_normal(mesh.positions, tri), before) > 0.0);
      }
    });
    bool changed = false;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (!flipped[t]) continue;
      for (VertexId v : mesh.triangles[t])
        if (state[v] == 0) {
          state[v] = 2;
          mesh.positions[v] = original[v];
          changed = true;
        }
    }
    if (!changed) break;
  }
  RefineReport report;
  for (std::size_t v = 0; v < nv; ++v) {
    if (state[v] == 0) ++report.moved;
    else if (state[v] == 1) ++report.kept_too_far;
    else ++report.kept_would_flip;
  }
  if (mesh.normals.size() == nv) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t v = r.begin(); v < r.end(); ++v) {
        if (state[v] != 0) continue;
        const Vec3 g = field.gradient(Vec3(mesh.positions[v]));
        const double len = glm::length(g);
        if (len > 0.0) mesh.normals[v] = Vec3f(-g / len);
      }
    });
  }
  return report;
}

}  // namespace isomesh
