#include "isomesh/io/mesh_writer.h"

// MeshIO registers OpenMesh's readers and writers; include it before the mesh.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "isomesh/core/error.h"
#include "isomesh/io/atomic_output.h"
#include "isomesh/io/vtk_polydata.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>

namespace isomesh {

std::optional<MeshFormat> mesh_format_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".ply") return MeshFormat::ply;
  if (ext == ".obj") return MeshFormat::obj;
  if (ext == ".stl") return MeshFormat::stl;
  if (ext == ".off") return MeshFormat::off;
  if (ext == ".vtp") return MeshFormat::vtp;
  return std::nullopt;
}

std::string mesh_format_list() { return "ply, obj, stl, off, vtp"; }

namespace {

void write_vtp(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options) {
  vtkSmartPointer<vtkPolyData> pd = to_polydata(mesh);
  if (!options.normals) pd->GetPointData()->SetNormals(nullptr);
  AtomicOutput out(path);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(pd);
  writer->SetFileName(out.temp_path().string().c_str());
  if (options.ascii) writer->SetDataModeToAscii();
  else writer->SetDataModeToAppended();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) throw OutputError(path.string() + ": VTK could not write the polydata");
  out.commit();
}

}  // namespace

void write_mesh(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options) {
  const auto format = mesh_format_for(path);
  if (!format) throw InputError(path.string() + ": unknown mesh format '" + path.extension().string() + "' (use " + mesh_format_list() + ")");
  if (*format == MeshFormat::vtp) return write_vtp(path, mesh, options);
  OpenMesh::IO::Options opt;
  const bool binary = !options.ascii && (*format == MeshFormat::ply || *format == MeshFormat::stl);
  if (binary) opt += OpenMesh::IO::Options::Binary;
  if (options.normals && mesh.has_vertex_normals() && (*format == MeshFormat::ply || *format == MeshFormat::obj))
    opt += OpenMesh::IO::Options::VertexNormal;
  AtomicOutput out(path);
  // OpenMesh logs every write ("[STLWriter] : write binary file"); the command's
  // own summary says what was written.
  omlog().disable();
  omout().disable();
  // 10 significant digits in the text formats keeps sub-micrometre detail at
  // scanner origins of 1e6 mm; OpenMesh's binary PLY and STL store float32.
  if (!OpenMesh::IO::write_mesh(mesh, out.temp_path().string(), opt, 10))
    throw OutputError(path.string() + ": OpenMesh could not write the mesh");
  out.commit();
}

}  // namespace isomesh
