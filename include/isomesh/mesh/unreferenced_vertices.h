#pragma once
// Dropping the vertices no triangle uses (what a mesher leaves on edges of
// cells it was told to skip), keeping the others in their order.
#include "isomesh/mesh/indexed_mesh.h"

#include <cstddef>

namespace isomesh {

// Returns how many vertices were removed; triangles are renumbered.
std::size_t remove_unreferenced_vertices(IndexedMesh& mesh);

}  // namespace isomesh
