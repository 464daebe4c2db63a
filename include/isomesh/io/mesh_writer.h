#pragma once
// Mesh output, format chosen by the file extension (or given): .ply and .stl
// binary by default, .obj and .off text, and .vtp, VTK's XML polydata (binary,
// compressed; through vtk_polydata.h and VTK's XML writer, into memory). Every
// byte goes through an OutputFile (see output_file.h): checked, synced,
// renamed into place.
#include "isomesh/core/progress.h"
#include "isomesh/io/byte_sink.h"
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesh/tri_mesh.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace isomesh {

enum class MeshFormat { ply, obj, stl, off, vtp };

// Lower-case extension lookup; nullopt if the extension names no format.
std::optional<MeshFormat> mesh_format_for(const std::filesystem::path& path);
// A format's name ("ply") and back; nullopt for an unknown name.
std::optional<MeshFormat> mesh_format_named(const std::string& name);
// Throws LibraryNeeded (without_libraries.h) if this program cannot write
// the format: a program linked with io's stand-ins writes no VTP.
void check_mesh_format_writable(MeshFormat format);
std::string mesh_format_list();  // "ply, obj, stl, off, vtp" for messages

// An integer per triangle (a label), `values` one per triangle of the mesh written.
struct FaceProperty {
  std::string name;
  const std::int32_t* values = nullptr;
};

struct MeshWriteOptions {
  bool ascii = false;    // text PLY / STL / VTP instead of binary
  bool normals = true;   // write vertex normals where the format has them (PLY, OBJ, VTP)
  std::optional<MeshFormat> format;  // else from the extension (needed for "-", standard output)
  ProgressCallback progress;  // PLY, STL, OBJ, OFF: the fraction of vertices and triangles written
  // Written as PLY face properties (int) and VTP cell data (Int32); OBJ
  // starts a group ("g NAME") wherever the first property's value changes,
  // NAME from group_name (else the value). STL and OFF cannot hold them:
  // writing them there throws InputError.
  std::vector<FaceProperty> face_properties;
  std::function<std::string(std::int32_t)> group_name;
  // One line each: PLY comments, OBJ comments, VTP field data "comments".
  std::vector<std::string> comments;
};

// Throws InputError for an unknown format, OutputError if the target cannot
// be made and WriteError if writing fails.
void write_mesh(const std::filesystem::path& path, const IndexedMesh& mesh, const MeshWriteOptions& options = {});
void write_mesh(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options = {});

// A binary PLY made of pieces that several writers put at their offsets
// (extract under mpirun): the header for the final counts (with vertex
// normals or without), and the bytes of a run of vertices (12 or 24 bytes
// each) or of triangles (13 bytes each), exactly as write_mesh writes them.
std::string ply_binary_header(std::uint64_t vertices, std::uint64_t triangles, bool normals);
void ply_binary_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count);
void ply_binary_faces(ByteSink& sink, const Triangle* triangles, std::size_t count);
// The same bytes into any sink (tests write to memory).
void write_mesh(ByteSink& sink, MeshFormat format, const IndexedMesh& mesh, const MeshWriteOptions& options = {});

}  // namespace isomesh
