#include "isomesh/io/streamed_mesh_writer.h"

#include "isomesh/core/error.h"
#include "isomesh/io/byte_sink.h"
#include "isomesh/io/output_file.h"
#include "mesh_encoders.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace isomesh {
namespace fs = std::filesystem;

// A nameless temporary file in the output's folder, written through a buffer.
class StreamedMeshWriter::Part final : public ByteSink {
 public:
  Part(const fs::path& folder, const fs::path& output) : output_(output) {
    fd_ = ::open(folder.c_str(), O_TMPFILE | O_RDWR, 0600);
    if (fd_ < 0)
      throw OutputError(output_name(output) + ": cannot make a temporary file in " + folder.string() + " (" +
                        std::strerror(errno) + ")");
  }
  ~Part() override {
    if (fd_ >= 0) ::close(fd_);
  }
  using ByteSink::write;
  void write(const void* data, std::size_t size) override {
    buffer_.append(static_cast<const char*>(data), size);
    bytes_ += size;
    if (buffer_.size() >= kBuffer) flush();
  }
  void flush() {
    const char* p = buffer_.data();
    std::size_t left = buffer_.size();
    while (left > 0) {
      const ssize_t n = ::write(fd_, p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) throw WriteError(output_name(output_) + ": cannot write a temporary file (" + std::strerror(errno) + ")");
      p += n;
      left -= std::size_t(n);
    }
    buffer_.clear();
  }
  // Copies the whole file to `out`.
  void copy_to(ByteSink& out) {
    flush();
    std::vector<char> chunk(std::size_t(1) << 20);
    for (off_t at = 0;;) {
      const ssize_t n = ::pread(fd_, chunk.data(), chunk.size(), at);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw WriteError(output_name(output_) + ": cannot read back a temporary file (" + std::strerror(errno) + ")");
      if (n == 0) return;
      out.write(chunk.data(), std::size_t(n));
      at += n;
    }
  }
  std::uint64_t bytes() const { return bytes_; }

 private:
  static constexpr std::size_t kBuffer = std::size_t(1) << 22;
  fs::path output_;
  int fd_ = -1;
  std::string buffer_;
  std::uint64_t bytes_ = 0;
};

namespace {

fs::path folder_of(const fs::path& output) {
  const fs::path parent = fs::absolute(output).parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

}  // namespace

StreamedMeshWriter::StreamedMeshWriter(const fs::path& output, MeshFormat format, const MeshWriteOptions& options)
    : output_(output), format_(format), options_(options) {
  if (!can_stream(format))
    throw InputError(output_name(output) + ": a mesh written as it is made must be PLY, OBJ or STL");
  if (!options.face_properties.empty()) throw InputError(output_name(output) + ": a streamed mesh carries no face properties");
  if (written_in_place(output))
    throw InputError(output_name(output) + ": a mesh written as it is made goes to a file, not to a device or a pipe");
  const fs::path folder = folder_of(output);
  vertex_part_ = std::make_unique<Part>(folder, output);
  face_part_ = std::make_unique<Part>(folder, output);
}

StreamedMeshWriter::~StreamedMeshWriter() = default;

void StreamedMeshWriter::add_vertices(const Vec3f* positions, const Vec3f* normals, std::size_t count) {
  // STL's facets hold their vertices: the last two pieces' positions are kept for them.
  if (format_ == MeshFormat::stl) {
    previous_.swap(current_);
    previous_first_ = current_first_;
    current_.assign(positions, positions + count);
    current_first_ = vertices_;
    vertices_ += count;
    return;
  }
  if (count == 0) return;
  const int with = normals && options_.normals ? 1 : 0;
  if (normals_ == -1) normals_ = with;
  if (normals_ != with) throw std::logic_error("StreamedMeshWriter: pieces with and without normals");
  if (vertices_ + count > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
    throw InputError(output_name(output_) + ": more vertices than 32-bit indices can name");
  if (format_ == MeshFormat::ply)
    detail::encode_ply_vertices(*vertex_part_, positions, with ? normals : nullptr, count, options_.ascii);
  else
    detail::encode_obj_vertices(*vertex_part_, positions, with ? normals : nullptr, count);
  vertices_ += count;
}

void StreamedMeshWriter::add_triangles(const Triangle* triangles, std::size_t count) {
  if (count == 0) return;
  if (format_ == MeshFormat::stl) {
    // The two pieces are contiguous: previous_ then current_.
    std::vector<Vec3f> both(previous_);
    both.insert(both.end(), current_.begin(), current_.end());
    const std::uint64_t first = previous_.empty() ? current_first_ : previous_first_;
    for (std::size_t f = 0; f < count; ++f)
      for (VertexId v : triangles[f])
        if (v < first || v >= first + both.size())
          throw std::logic_error("StreamedMeshWriter: an STL triangle uses a vertex older than the last two pieces");
    detail::encode_stl_facets(*face_part_, triangles, count, both.data(), first, options_.ascii);
  } else if (format_ == MeshFormat::ply) {
    detail::MeshEncoding e;
    e.ascii = options_.ascii;
    detail::encode_ply_faces(*face_part_, triangles, count, e);
  } else {
    detail::encode_obj_faces(*face_part_, triangles, count, normals_ == 1);
  }
  triangles_ += count;
}

std::uint64_t StreamedMeshWriter::body_bytes() const { return vertex_part_->bytes() + face_part_->bytes(); }

void StreamedMeshWriter::finish() {
  detail::MeshEncoding e;
  e.ascii = options_.ascii;
  e.normals = options_.normals;
  e.comments = &options_.comments;
  OutputFile out(output_);
  if (format_ == MeshFormat::ply) out.write(detail::ply_header(std::size_t(vertices_), std::size_t(triangles_), normals_ == 1, e));
  if (format_ == MeshFormat::obj) out.write(detail::obj_header(e));
  if (format_ == MeshFormat::stl) out.write(detail::stl_header(triangles_, options_.ascii));
  vertex_part_->copy_to(out);
  face_part_->copy_to(out);
  if (format_ == MeshFormat::stl) out.write(detail::stl_footer(options_.ascii));
  out.commit();
}

}  // namespace isomesh
