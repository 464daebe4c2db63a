#include "isomesh/io/mesh_writer.h"

#include "mesh_encoders.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/vtk_polydata.h"

#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cctype>

namespace isomesh {

std::optional<MeshFormat> mesh_format_named(const std::string& name) {
  std::string n = name;
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (n == "ply") return MeshFormat::ply;
  if (n == "obj") return MeshFormat::obj;
  if (n == "stl") return MeshFormat::stl;
  if (n == "off") return MeshFormat::off;
  if (n == "vtp") return MeshFormat::vtp;
  return std::nullopt;
}

std::optional<MeshFormat> mesh_format_for(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext.size() < 2) return std::nullopt;
  return mesh_format_named(ext.substr(1));
}

std::string mesh_format_list() { return "ply, obj, stl, off, vtp"; }

namespace {

// VTK writes into memory; the bytes then go through the checked sink (VTK's
// file writer does not report every short write).
void write_vtp(ByteSink& sink, const IndexedMesh& mesh, const MeshWriteOptions& options) {
  vtkSmartPointer<vtkPolyData> pd = to_polydata(mesh);
  if (!options.normals) pd->GetPointData()->SetNormals(nullptr);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(pd);
  writer->WriteToOutputStringOn();
  if (options.ascii) writer->SetDataModeToAscii();
  else writer->SetDataModeToAppended();
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) throw std::runtime_error("VTK could not encode the polydata");
  sink.write(writer->GetOutputString());
}

}  // namespace

void write_mesh(ByteSink& sink, MeshFormat format, const IndexedMesh& mesh, const MeshWriteOptions& options) {
  const detail::MeshEncoding e{options.ascii, options.normals, options.progress};
  switch (format) {
    case MeshFormat::ply: return detail::encode_ply(sink, mesh, e);
    case MeshFormat::stl: return detail::encode_stl(sink, mesh, e);
    case MeshFormat::obj: return detail::encode_obj(sink, mesh, e);
    case MeshFormat::off: return detail::encode_off(sink, mesh, e);
    case MeshFormat::vtp: return write_vtp(sink, mesh, options);
  }
}

void write_mesh(const std::filesystem::path& path, const IndexedMesh& mesh, const MeshWriteOptions& options) {
  const auto format = options.format ? options.format : mesh_format_for(path);
  if (!format)
    throw InputError(output_name(path) + ": unknown mesh format '" + path.extension().string() + "' (use " + mesh_format_list() +
                     (path == "-" ? "; standard output needs --format" : "") + ")");
  OutputFile out(path);
  write_mesh(out, *format, mesh, options);
  out.commit();
}

void write_mesh(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options) {
  write_mesh(path, to_indexed(mesh), options);
}

}  // namespace isomesh
