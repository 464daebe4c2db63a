// VTP through VTK's vtkXMLPolyDataWriter (mesh_encoders.h).
#include "mesh_encoders.h"

#include "isomesh/io/vtk_polydata.h"

#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkStringArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <stdexcept>

namespace isomesh::detail {

void check_vtp_encoder() {}

// VTK writes into memory; the bytes then go through the checked sink (VTK's
// file writer does not report every short write).
void encode_vtp(ByteSink& sink, const IndexedMesh& mesh, bool ascii, bool normals, const std::vector<FaceProperty>& faces,
                const std::vector<std::string>& comments) {
  vtkSmartPointer<vtkPolyData> pd = to_polydata(mesh);
  if (!normals) pd->GetPointData()->SetNormals(nullptr);
  for (const FaceProperty& f : faces) {
    vtkNew<vtkIntArray> column;
    column->SetName(f.name.c_str());
    column->SetNumberOfTuples(vtkIdType(mesh.triangles.size()));
    std::copy(f.values, f.values + mesh.triangles.size(), column->GetPointer(0));
    pd->GetCellData()->AddArray(column);
  }
  if (!comments.empty()) {
    vtkNew<vtkStringArray> lines;
    lines->SetName("comments");
    for (const std::string& c : comments) lines->InsertNextValue(c);
    pd->GetFieldData()->AddArray(lines);
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(pd);
  writer->WriteToOutputStringOn();
  if (ascii) writer->SetDataModeToAscii();
  else writer->SetDataModeToAppended();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) throw std::runtime_error("VTK could not encode the polydata");
  sink.write(writer->GetOutputString());
}

}  // namespace isomesh::detail
