#include "isomesh/mesher/marching_cubes.h"

#include "cell_extractor.h"
#include "framed_extraction.h"
#include "isomesh/mesher/mc_table.h"

namespace isomesh {
namespace {

// Classic marching cubes: the triangles depend on the case alone.
struct TableCells {
  const std::array<mc::CellCase, 256>& table = mc::case_table();
  bool needs_values(int) const { return false; }
  std::uint32_t triangle_count(int cs) const { return table[std::size_t(cs)].triangle_count; }
  const std::int8_t* plain_edges(int cs) const { return table[std::size_t(cs)].edges.data(); }
  int triangles(int, const double*, std::int8_t*, detail::CellExtras&) const { return 0; }  // no value cases
};

}  // namespace

IndexedMesh marching_cubes(const DenseVolume& volume, double iso, const MarchingCubesOptions& options) {
  return detail::extract_cells(volume, iso, options, TableCells{});
}

IndexedMesh detail::marching_cubes_in_frame(const DenseVolume& part, double iso, const MarchingCubesOptions& options,
                                            const VertexFrame& frame, std::vector<RowCounts>* rows) {
  return detail::extract_cells(part, iso, options, TableCells{}, frame, rows);
}

IndexedMesh marching_cubes(const SampleVolume& volume, double iso, const MarchingCubesOptions& options) {
  return detail::extract_cells(volume, iso, options, TableCells{});
}

IndexedMesh marching_cubes(const ArrayView& volume, double iso, const MarchingCubesOptions& options) {
  return detail::extract_cells(volume, iso, options, TableCells{});
}

}  // namespace isomesh
