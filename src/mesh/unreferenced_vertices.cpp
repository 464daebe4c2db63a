#include "isomesh/mesh/unreferenced_vertices.h"

#include <vector>

namespace isomesh {

std::size_t remove_unreferenced_vertices(IndexedMesh& mesh) {
  constexpr VertexId unused = ~VertexId(0);
  std::vector<VertexId> renumber(mesh.positions.size(), unused);
  for (const Triangle& t : mesh.triangles)
    for (VertexId v : t) renumber[v] = 0;
  VertexId next = 0;
  const bool normals = !mesh.normals.empty();
  for (std::size_t v = 0; v < renumber.size(); ++v) {
    if (renumber[v] == unused) continue;
    renumber[v] = next;
    mesh.positions[next] = mesh.positions[v];
    if (normals) mesh.normals[next] = mesh.normals[v];
    ++next;
  }
  const std::size_t removed = mesh.positions.size() - next;
  mesh.positions.resize(next);
  if (normals) mesh.normals.resize(next);
  for (Triangle& t : mesh.triangles)
    for (VertexId& v : t) v = renumber[v];
  return removed;
}

}  // namespace isomesh
