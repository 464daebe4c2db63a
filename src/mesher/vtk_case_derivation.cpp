// VTK's case table in mc_table.h's numbering, derived from VTK itself at
// build time by write_vtk_case_table (vtk_case_triangles.h).
#include "vtk_case_triangles.h"

#include "isomesh/mesher/mc_table.h"

#include <vtkMarchingCubesTriangleCases.h>

#include <algorithm>
#include <stdexcept>

namespace isomesh::mc {
namespace {

// VTK numbers a voxel's corners as a hexahedron: (0,0,0), (1,0,0), (1,1,0),
// (0,1,0), then the same at z = 1; mc_table.h numbers corner c at
// (c & 1, (c >> 1) & 1, (c >> 2) & 1).
constexpr int kCornerOfVtkVertex[8] = {0, 1, 3, 2, 4, 5, 7, 6};

// VTK's edge numbers, derived from VTK's own table rather than typed in: the
// case with only vertex v inside has one triangle, on the three edges at v,
// so an edge is the one that the cases of its two end vertices share.
std::array<int, 12> our_edge_of_vtk_edge() {
  const vtkMarchingCubesTriangleCases* cases = vtkMarchingCubesTriangleCases::GetCases();
  std::array<unsigned, 12> ends{};  // bit v: VTK edge in the single-vertex case of v
  for (int v = 0; v < 8; ++v) {
    const auto& e = cases[1 << v].edges;
    for (int n = 0; n < 3; ++n) {
      if (e[n] < 0 || e[n] > 11) throw std::logic_error("VTK case table: unexpected single-vertex case");
      ends[std::size_t(e[n])] |= 1u << v;
    }
  }
  std::array<int, 12> out{};
  for (int ve = 0; ve < 12; ++ve) {
    std::array<int, 2> corners{};
    int found = 0;
    for (int v = 0; v < 8; ++v)
      if ((ends[std::size_t(ve)] >> v) & 1u) {
        if (found == 2) throw std::logic_error("VTK case table: an edge with more than two ends");
        corners[std::size_t(found++)] = kCornerOfVtkVertex[v];
      }
    if (found != 2) throw std::logic_error("VTK case table: an edge without two ends");
    out[std::size_t(ve)] = -1;
    for (int e = 0; e < 12; ++e) {
      const auto ec = edge_corners(e);
      if ((ec[0] == corners[0] && ec[1] == corners[1]) || (ec[0] == corners[1] && ec[1] == corners[0])) out[std::size_t(ve)] = e;
    }
    if (out[std::size_t(ve)] < 0) throw std::logic_error("VTK case table: an edge between corners that are not adjacent");
  }
  return out;
}

}  // namespace

std::vector<std::array<int, 3>> vtk_case_triangles_from_vtk(int case_index) {
  static const std::array<int, 12> edge_map = our_edge_of_vtk_edge();
  int vtk_index = 0;
  for (int v = 0; v < 8; ++v)
    if ((case_index >> kCornerOfVtkVertex[v]) & 1) vtk_index |= 1 << v;
  const auto& e = vtkMarchingCubesTriangleCases::GetCases()[vtk_index].edges;
  std::vector<std::array<int, 3>> out;
  for (int n = 0; n + 2 < 16 && e[n] >= 0; n += 3)
    out.push_back({edge_map[std::size_t(e[n])], edge_map[std::size_t(e[n + 1])], edge_map[std::size_t(e[n + 2])]});
  return out;
}

}  // namespace isomesh::mc
