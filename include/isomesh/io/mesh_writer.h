#pragma once
// Mesh output, format chosen by the file extension: .ply and .stl binary by
// default, .obj and .off text (all through OpenMesh's IO), and .vtp, VTK's
// XML polydata (binary, compressed; through vtk_polydata.h and VTK's XML
// writer). Atomic (see AtomicOutput).
#include "isomesh/mesh/tri_mesh.h"

#include <filesystem>
#include <optional>
#include <string>

namespace isomesh {

enum class MeshFormat { ply, obj, stl, off, vtp };

// Lower-case extension lookup; nullopt if the extension names no format.
std::optional<MeshFormat> mesh_format_for(const std::filesystem::path& path);
std::string mesh_format_list();  // "ply, obj, stl, off, vtp" for messages

struct MeshWriteOptions {
  bool ascii = false;    // text PLY / STL / VTP instead of binary
  bool normals = true;   // write vertex normals where the format has them (PLY, OBJ, VTP)
};

// Throws InputError for an unknown extension and OutputError if writing fails.
void write_mesh(const std::filesystem::path& path, const TriMesh& mesh, const MeshWriteOptions& options = {});

}  // namespace isomesh
