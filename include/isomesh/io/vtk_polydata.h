#pragma once
// The one bridge between the project's meshes and VTK's vtkPolyData: the
// .vtp writer and the viewer both use it. Points keep the source's precision
// (float for the indexed mesh, double for OpenMesh's), triangles as one cell each in
// vertex order, vertex normals (when the mesh has them) as the point data's
// normals. Only vtkSmartPointer's header is pulled in here.
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesh/tri_mesh.h"

#include <vtkSmartPointer.h>

class vtkPolyData;

namespace isomesh {

vtkSmartPointer<vtkPolyData> to_polydata(const TriMesh& mesh);
vtkSmartPointer<vtkPolyData> to_polydata(const IndexedMesh& mesh);

// Back from VTK: triangles only (throws InputError naming the first cell that
// is not a triangle); normals kept if the point data has 3-component normals.
IndexedMesh indexed_from_polydata(vtkPolyData& polydata);

}  // namespace isomesh
