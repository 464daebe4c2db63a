#pragma once
// A mesh written as it is made (extract --memory-limit): vertices and
// triangles handed in pieces, their counts known only at the end. PLY and
// STL (binary or text) and OBJ, the very bytes write_mesh writes for the
// whole mesh. STL's facets hold their vertices' positions: its triangles may
// use only the vertices of the last two pieces (as the slab mesher's do). The vertices and the faces go to two nameless temporary files in the
// output's folder (O_TMPFILE: they vanish with the process, whatever stops
// it); finish() writes the header and copies both under it through an
// OutputFile, so the output appears whole or not at all.
#include "isomesh/io/mesh_writer.h"
#include "isomesh/mesh/indexed_mesh.h"

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace isomesh {

class StreamedMeshWriter {
 public:
  // Throws InputError for a format that cannot be streamed (STL, OFF, VTP)
  // or face properties, OutputError for a folder it cannot write in.
  StreamedMeshWriter(const std::filesystem::path& output, MeshFormat format, const MeshWriteOptions& options = {});
  ~StreamedMeshWriter();
  StreamedMeshWriter(const StreamedMeshWriter&) = delete;
  StreamedMeshWriter& operator=(const StreamedMeshWriter&) = delete;

  // `normals` is null or one per position; it must be so for every piece.
  void add_vertices(const Vec3f* positions, const Vec3f* normals, std::size_t count);
  // Indices into every vertex added so far (and those of the next piece).
  void add_triangles(const Triangle* triangles, std::size_t count);
  // Header, vertices, faces: the output in place. Throws WriteError.
  void finish();

  std::uint64_t vertices() const { return vertices_; }
  std::uint64_t triangles() const { return triangles_; }
  // Bytes held in the temporary files (the output's size, less its header).
  std::uint64_t body_bytes() const;

  static bool can_stream(MeshFormat format) {
    return format == MeshFormat::ply || format == MeshFormat::obj || format == MeshFormat::stl;
  }

 private:
  class Part;
  std::filesystem::path output_;
  MeshFormat format_;
  MeshWriteOptions options_;
  std::unique_ptr<Part> vertex_part_, face_part_;
  std::uint64_t vertices_ = 0, triangles_ = 0;
  int normals_ = -1;  // unknown until the first piece: 0 without, 1 with
  // STL: the positions of the last two vertex pieces, and their first numbers.
  std::vector<Vec3f> previous_, current_;
  std::uint64_t previous_first_ = 0, current_first_ = 0;
};

}  // namespace isomesh
