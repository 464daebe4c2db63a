#pragma once
// The triangles VTK's marching-cubes case table (vtkMarchingCubesTriangleCases,
// which vtkMarchingCubes and vtkFlyingEdges3D both mesh with) gives a case, in
// mc_table.h's corner and edge numbering. Private to src/mesher: mc's table
// takes VTK's choice of diagonals, so that its triangles are VTK's.
//
// The mesher does not link VTK: the build runs write_vtk_case_table, which
// derives the table from VTK's (vtk_case_derivation.cpp), and compiles the
// source it writes (vtk_case_table.cpp in the build folder).
#include <array>
#include <vector>

namespace isomesh::mc {

// Case index in mc_table.h's numbering (bit c: corner c inside); edge triples
// in VTK's vertex order.
std::vector<std::array<int, 3>> vtk_case_triangles(int case_index);

// The same, read from VTK's vtkMarchingCubesTriangleCases (the build tool's).
std::vector<std::array<int, 3>> vtk_case_triangles_from_vtk(int case_index);

}  // namespace isomesh::mc
