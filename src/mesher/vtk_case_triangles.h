#pragma once
// The triangles VTK's marching-cubes case table (vtkMarchingCubesTriangleCases,
// which vtkMarchingCubes and vtkFlyingEdges3D both mesh with) gives a case, in
// mc_table.h's corner and edge numbering. Private to src/mesher: mc's table
// takes VTK's choice of diagonals, so that its triangles are VTK's.
#include <array>
#include <vector>

namespace isomesh::mc {

// Case index in mc_table.h's numbering (bit c: corner c inside); edge triples
// in VTK's vertex order.
std::vector<std::array<int, 3>> vtk_case_triangles(int case_index);

}  // namespace isomesh::mc
