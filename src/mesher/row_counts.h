#pragma once
// What the marching-cubes engine emits per x-row of samples (j, k), in this
// order within the row's vertices: its crossed x-edges, y-edges, z-edges (to
// layer k + 1), then the own vertices of the cells in cell row (j, k); and
// the triangles of those cells. Rows come in the order j + ny * k. Private
// to src/mesher: the slab mesher (slab_mesher.cpp) cuts a part's mesh into
// layers with it.
#include <cstdint>

namespace isomesh::detail {

struct RowCounts {
  std::uint32_t x = 0, y = 0, z = 0, interior = 0, triangles = 0;
  std::uint64_t vertices() const { return std::uint64_t(x) + y + z + interior; }
};

}  // namespace isomesh::detail
