#pragma once
// The bytes of a mesh in PLY, STL, OBJ and OFF, written here rather than by
// OpenMesh so that every byte goes through a checked sink (OpenMesh's writers
// do not report a short write) and large meshes are encoded in parallel. The
// output is the same whatever the thread count: fixed chunks, written in order.
#include "isomesh/core/progress.h"
#include "isomesh/io/byte_sink.h"
#include "isomesh/io/mesh_writer.h"
#include "isomesh/mesh/indexed_mesh.h"

namespace isomesh::detail {

struct MeshEncoding {
  bool ascii = false;    // PLY and STL: text instead of binary
  bool normals = true;   // PLY and OBJ: vertex normals, if the mesh has them
  ProgressCallback progress;  // the fraction of vertices and triangles written
  const std::vector<FaceProperty>* face_properties = nullptr;  // PLY, OBJ (see mesh_writer.h)
  const std::function<std::string(std::int32_t)>* group_name = nullptr;
  const std::vector<std::string>* comments = nullptr;
};

void encode_ply(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e);
// encode_ply's parts, for a mesh written in pieces (streamed_mesh_writer.cpp):
// the header for the final counts, then vertices and faces as they come.
std::string ply_header(std::size_t vertices, std::size_t triangles, bool normals, const MeshEncoding& e);
void encode_ply_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count, bool ascii);
void encode_ply_faces(ByteSink& sink, const Triangle* triangles, std::size_t count, const MeshEncoding& e);
void encode_stl(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e);
// encode_stl's parts: the header for the final count, facets of triangles
// whose vertices are positions[v - first], and the text form's last line.
std::string stl_header(std::uint64_t triangles, bool ascii);
void encode_stl_facets(ByteSink& sink, const Triangle* triangles, std::size_t count, const Vec3f* positions, std::uint64_t first,
                       bool ascii);
std::string stl_footer(bool ascii);
void encode_obj(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e);
// encode_obj's parts (without groups): the header, vertex lines, face lines.
std::string obj_header(const MeshEncoding& e);
void encode_obj_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count);
void encode_obj_faces(ByteSink& sink, const Triangle* triangles, std::size_t count, bool normals);
void encode_off(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e);

// VTK's XML polydata, encoded by VTK (vtp_encoder.cpp; its own file, for
// which without_libraries.cpp has stand-ins): binary appended or ASCII.
void encode_vtp(ByteSink& sink, const IndexedMesh& mesh, bool ascii, bool normals, const std::vector<FaceProperty>& faces = {},
                const std::vector<std::string>& comments = {});
// Returns if encode_vtp can run here; the stand-in throws LibraryNeeded.
void check_vtp_encoder();

}  // namespace isomesh::detail
