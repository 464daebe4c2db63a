#include "isomesh/io/mesh_writer.h"

#include "mesh_encoders.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"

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

void check_mesh_format_writable(MeshFormat format) {
  if (format == MeshFormat::vtp) detail::check_vtp_encoder();
}

void write_mesh(ByteSink& sink, MeshFormat format, const IndexedMesh& mesh, const MeshWriteOptions& options) {
  const detail::MeshEncoding e{options.ascii, options.normals, options.progress, &options.face_properties, &options.group_name,
                               &options.comments};
  switch (format) {
    case MeshFormat::ply: return detail::encode_ply(sink, mesh, e);
    case MeshFormat::stl: return detail::encode_stl(sink, mesh, e);
    case MeshFormat::obj: return detail::encode_obj(sink, mesh, e);
    case MeshFormat::off: return detail::encode_off(sink, mesh, e);
    case MeshFormat::vtp: return detail::encode_vtp(sink, mesh, options.ascii, options.normals, options.face_properties, options.comments);
  }
}

void write_mesh(const std::filesystem::path& path, const IndexedMesh& mesh, const MeshWriteOptions& options) {
  const auto format = options.format ? options.format : mesh_format_for(path);
  if (!format && path == "-") throw ParameterError("format", "", "standard output needs a mesh format (" + mesh_format_list() + ")");
  if (!format)
    throw InputError(output_name(path) + ": unknown mesh format '" + path.extension().string() + "' (use " + mesh_format_list() + ")");
  OutputFile out(path);
  write_mesh(out, *format, mesh, options);
  out.commit();
}

std::string ply_binary_header(std::uint64_t vertices, std::uint64_t triangles, bool normals) {
  const detail::MeshEncoding e;
  return detail::ply_header(std::size_t(vertices), std::size_t(triangles), normals, e);
}

void ply_binary_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count) {
  detail::encode_ply_vertices(sink, positions, normals, count, false);
}

void ply_binary_faces(ByteSink& sink, const Triangle* triangles, std::size_t count) {
  const detail::MeshEncoding e;
  detail::encode_ply_faces(sink, triangles, count, e);
}

void write_mesh(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options) {
  write_mesh(path, to_indexed(mesh), options);
}

}  // namespace isomesh
