// VTP through VTK's vtkXMLPolyDataWriter (mesh_encoders.h).
#include "mesh_encoders.h"

#include "isomesh/io/vtk_polydata.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <stdexcept>

namespace isomesh::detail {

void check_vtp_encoder() {}

// VTK writes into memory; the bytes then go through the checked sink (VTK's
// file writer does not report every short write).
void encode_vtp(ByteSink& sink, const IndexedMesh& mesh, bool ascii, bool normals) {
  vtkSmartPointer<vtkPolyData> pd = to_polydata(mesh);
  if (!normals) pd->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(pd);
  writer->WriteToOutputStringOn();
  if (ascii) writer->SetDataModeToAscii();
  else writer->SetDataModeToAppended();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) throw std::runtime_error("VTK could not encode the polydata");
  sink.write(writer->GetOutputString());
}

}  // namespace isomesh::detail
