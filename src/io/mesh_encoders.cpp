#include "mesh_encoders.h"

#include "isomesh/core/error.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace isomesh::detail {
namespace {

constexpr std::size_t kChunk = 1 << 15;  // elements per chunk
// Chunks encoded at once: enough to keep every thread busy, few enough that
// the encoded bytes held stay small beside the mesh (64 chunks of binary PLY
// vertices are 50 MB; at 2 threads, 8 are 6 MB).
constexpr std::size_t kChunksPerThread = 4, kMaxWindow = 64;

std::size_t window_chunks() {
  const std::size_t threads = std::min<std::size_t>(std::size_t(tbb::this_task_arena::max_concurrency()),
                                                    tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  return std::clamp<std::size_t>(kChunksPerThread * threads, kChunksPerThread, kMaxWindow);
}

// Encodes elements [0, count) in fixed chunks, in parallel, and writes the
// chunks in order. `encode(begin, end, out)` appends the bytes of [begin, end).
// Elements encoded of all of an encoder's passes, told to its progress.
struct Tally {
  const ProgressCallback& progress;
  std::size_t total, done = 0;
  void add(std::size_t n) {
    done += n;
    if (progress && total > 0) progress(double(done) / double(total));
  }
};

// `bytes_per_element`, where known (binary), sizes each chunk's buffer once.
template <typename Encode>
void encode_chunks(ByteSink& sink, std::size_t count, Tally& tally, Encode encode, std::size_t bytes_per_element = 0) {
  const std::size_t chunks = (count + kChunk - 1) / kChunk;
  std::vector<std::string> window(window_chunks());
  for (std::size_t first = 0; first < chunks; first += window.size()) {
    const std::size_t n = std::min(window.size(), chunks - first);
    tbb::parallel_for(std::size_t(0), n, [&](std::size_t c) {
      const std::size_t begin = (first + c) * kChunk, end = std::min(count, begin + kChunk);
      window[c].clear();
      window[c].reserve(bytes_per_element * (end - begin));
      encode(begin, end, window[c]);
    });
    for (std::size_t c = 0; c < n; ++c) sink.write(window[c]);
    tally.add(std::min(count, (first + n) * kChunk) - first * kChunk);
  }
}

const std::vector<FaceProperty>& face_properties(const MeshEncoding& e) {
  static const std::vector<FaceProperty> none;
  return e.face_properties ? *e.face_properties : none;
}

// Comment lines as given, one line each (a line break would end the comment).
std::string comment_lines(const MeshEncoding& e, const char* prefix) {
  std::string out;
  if (!e.comments) return out;
  for (std::string c : *e.comments) {
    std::replace(c.begin(), c.end(), '\n', ' ');
    std::replace(c.begin(), c.end(), '\r', ' ');
    out += prefix + c + "\n";
  }
  return out;
}

bool has_normals(const IndexedMesh& mesh, const MeshEncoding& e) {
  return e.normals && !mesh.normals.empty() && mesh.normals.size() == mesh.positions.size();
}

// The shortest text that reads back as the same float (positions and normals).
void put(std::string& s, float v) {
  char buf[32];
  s.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
void put(std::string& s, std::uint64_t v) {
  char buf[24];
  s.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}
void put_int(std::string& s, std::int32_t v) {
  char buf[16];
  s.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// STL and OFF have no place for per-face values: refuse rather than drop them.
void refuse_face_properties(const MeshEncoding& e, const char* format) {
  if (e.face_properties && !e.face_properties->empty())
    throw InputError(std::string(format) + " cannot hold per-face labels: write .ply, .vtp or .obj, or one file per label");
}
// Pieces of a mesh carry no per-face values (the streamed writer has none).
void refuse_face_properties_streamed(const MeshEncoding& e) {
  if (e.face_properties && !e.face_properties->empty())
    throw std::logic_error("encode_ply_faces: pieces of a mesh carry no face properties");
}
template <typename T>
void put3(std::string& s, const T& v) {
  put(s, v.x);
  s += ' ';
  put(s, v.y);
  s += ' ';
  put(s, v.z);
}

// "3 a b c\n": a triangle as PLY's and OFF's text faces write it.
void put_face(std::string& s, const Triangle& t) {
  s += '3';
  for (VertexId v : t) {
    s += ' ';
    put(s, std::uint64_t(v));
  }
  s += '\n';
}

template <typename T>
void put_binary(std::string& s, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));  // little-endian on every machine this builds for
  s.append(b, sizeof(T));
}

void check_index_range(const IndexedMesh& mesh, const char* format) {
  if (mesh.positions.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InputError(std::string(format) + ": more vertices than 32-bit indices can name");
}

}  // namespace

std::string ply_header(std::size_t vertices, std::size_t triangles, bool normals, const MeshEncoding& e) {
  std::string h = "ply\nformat ";
  h += e.ascii ? "ascii 1.0\n" : "binary_little_endian 1.0\n";
  h += "comment isomesh\n" + comment_lines(e, "comment ") + "element vertex " + std::to_string(vertices) + "\n";
  for (const char* axis : {"x", "y", "z"}) h += std::string("property float ") + axis + "\n";
  if (normals)
    for (const char* axis : {"nx", "ny", "nz"}) h += std::string("property float ") + axis + "\n";
  h += "element face " + std::to_string(triangles) + "\nproperty list uchar int vertex_indices\n";
  for (const FaceProperty& f : face_properties(e)) h += "property int " + f.name + "\n";
  h += "end_header\n";
  return h;
}

namespace {

void ply_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count, bool ascii, Tally& tally) {
  encode_chunks(sink, count, tally, [&](std::size_t b, std::size_t end, std::string& s) {
    for (std::size_t v = b; v < end; ++v) {
      const Vec3f& p = positions[v];
      if (ascii) {
        put3(s, p);
        if (normals) {
          s += ' ';
          put3(s, normals[v]);
        }
        s += '\n';
      } else {
        for (int a = 0; a < 3; ++a) put_binary(s, p[a]);
        if (normals)
          for (int a = 0; a < 3; ++a) put_binary(s, normals[v][a]);
      }
    }
  }, ascii ? 0 : (normals ? 24 : 12));
}

// `first`: the index of triangles[0] in the whole mesh (for the face properties).
void ply_faces(ByteSink& sink, const Triangle* triangles, std::size_t count, std::size_t first, const MeshEncoding& e, Tally& tally) {
  const std::vector<FaceProperty>& faces = face_properties(e);
  encode_chunks(sink, count, tally, [&](std::size_t b, std::size_t end, std::string& s) {
    for (std::size_t f = b; f < end; ++f) {
      const Triangle& t = triangles[f];
      if (e.ascii) {
        put_face(s, t);
        if (!faces.empty()) {
          s.pop_back();  // the line goes on with the face's properties
          for (const FaceProperty& p : faces) {
            s += ' ';
            put_int(s, p.values[first + f]);
          }
          s += '\n';
        }
      } else {
        put_binary(s, std::uint8_t(3));
        for (VertexId v : t) put_binary(s, std::int32_t(v));
        for (const FaceProperty& p : faces) put_binary(s, p.values[first + f]);
      }
    }
  }, e.ascii ? 0 : 13 + 4 * faces.size());
}

}  // namespace

void encode_ply_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count, bool ascii) {
  const ProgressCallback none;
  Tally tally{none, count};
  ply_vertices(sink, positions, normals, count, ascii, tally);
}

void encode_ply_faces(ByteSink& sink, const Triangle* triangles, std::size_t count, const MeshEncoding& e) {
  refuse_face_properties_streamed(e);
  Tally tally{e.progress, count};
  ply_faces(sink, triangles, count, 0, e, tally);
}

void encode_ply(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e) {
  Tally tally{e.progress, mesh.positions.size() + mesh.triangles.size()};
  check_index_range(mesh, "PLY");
  const bool normals = has_normals(mesh, e);
  sink.write(ply_header(mesh.positions.size(), mesh.triangles.size(), normals, e));
  ply_vertices(sink, mesh.positions.data(), normals ? mesh.normals.data() : nullptr, mesh.positions.size(), e.ascii, tally);
  ply_faces(sink, mesh.triangles.data(), mesh.triangles.size(), 0, e, tally);
}

namespace {

Vec3f face_normal_of(const Vec3f& a0, const Vec3f& b0, const Vec3f& c0) {
  const Vec3 a = a0, b = b0, c = c0;
  const Vec3 n = glm::cross(b - a, c - a);
  const double len = glm::length(n);
  return len > 0.0 ? Vec3f(n / len) : Vec3f(0.0f);
}

// STL facets of triangles [0, count), `position(v)` the position of vertex v.
template <class Position>
void stl_facets(ByteSink& sink, const Triangle* triangles, std::size_t count, const Position& position, bool ascii, Tally& tally) {
  encode_chunks(sink, count, tally, [&](std::size_t b, std::size_t end, std::string& s) {
    for (std::size_t f = b; f < end; ++f) {
      const Triangle& t = triangles[f];
      const Vec3f n = face_normal_of(position(t[0]), position(t[1]), position(t[2]));
      if (ascii) {
        s += "facet normal ";
        put3(s, n);
        s += "\n  outer loop\n";
        for (VertexId v : t) {
          s += "    vertex ";
          put3(s, position(v));
          s += '\n';
        }
        s += "  endloop\nendfacet\n";
      } else {
        for (int a = 0; a < 3; ++a) put_binary(s, n[a]);
        for (VertexId v : t)
          for (int a = 0; a < 3; ++a) put_binary(s, position(v)[a]);
        put_binary(s, std::uint16_t(0));
      }
    }
  }, ascii ? 0 : 50);
}

}  // namespace

std::string stl_header(std::uint64_t triangles, bool ascii) {
  if (ascii) return "solid isomesh\n";
  if (triangles > std::numeric_limits<std::uint32_t>::max())
    throw InputError("STL: more triangles than binary STL's 32-bit count holds");
  std::string h(80, ' ');
  const char title[] = "binary STL written by isomesh";
  std::memcpy(h.data(), title, sizeof title - 1);
  put_binary(h, std::uint32_t(triangles));
  return h;
}

std::string stl_footer(bool ascii) { return ascii ? "endsolid isomesh\n" : ""; }

void encode_stl_facets(ByteSink& sink, const Triangle* triangles, std::size_t count, const Vec3f* positions, std::uint64_t first,
                       bool ascii) {
  const ProgressCallback none;
  Tally tally{none, count};
  stl_facets(sink, triangles, count, [&](VertexId v) -> const Vec3f& { return positions[v - first]; }, ascii, tally);
}

void encode_stl(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e) {
  refuse_face_properties(e, "STL");
  Tally tally{e.progress, mesh.triangles.size()};
  sink.write(stl_header(mesh.triangles.size(), e.ascii));
  stl_facets(sink, mesh.triangles.data(), mesh.triangles.size(), [&](VertexId v) -> const Vec3f& { return mesh.positions[v]; },
             e.ascii, tally);
  sink.write(stl_footer(e.ascii));
}

namespace {

void obj_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count, Tally& tally) {
  encode_chunks(sink, count, tally, [&](std::size_t b, std::size_t end, std::string& s) {
    for (std::size_t v = b; v < end; ++v) {
      s += "v ";
      put3(s, positions[v]);
      s += '\n';
      if (normals) {
        s += "vn ";
        put3(s, normals[v]);
        s += '\n';
      }
    }
  });
}

}  // namespace

std::string obj_header(const MeshEncoding& e) { return "# isomesh\n" + comment_lines(e, "# "); }

void encode_obj_vertices(ByteSink& sink, const Vec3f* positions, const Vec3f* normals, std::size_t count) {
  const ProgressCallback none;
  Tally tally{none, count};
  obj_vertices(sink, positions, normals, count, tally);
}

namespace {

// "f a b c" lines (a//a with normals); `before(f, s)` may start a group first.
template <class Before>
void obj_faces(ByteSink& sink, const Triangle* triangles, std::size_t count, bool normals, Tally& tally, const Before& before) {
  encode_chunks(sink, count, tally, [&](std::size_t b, std::size_t end, std::string& s) {
    for (std::size_t f = b; f < end; ++f) {
      before(f, s);
      s += 'f';
      for (VertexId v : triangles[f]) {
        s += ' ';
        put(s, std::uint64_t(v) + 1);  // OBJ counts from 1
        if (normals) {
          s += "//";
          put(s, std::uint64_t(v) + 1);
        }
      }
      s += '\n';
    }
  });
}

}  // namespace

void encode_obj_faces(ByteSink& sink, const Triangle* triangles, std::size_t count, bool normals) {
  const ProgressCallback none;
  Tally tally{none, count};
  obj_faces(sink, triangles, count, normals, tally, [](std::size_t, std::string&) {});
}

void encode_obj(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e) {
  Tally tally{e.progress, mesh.positions.size() + mesh.triangles.size()};
  const bool normals = has_normals(mesh, e);
  sink.write(obj_header(e));
  const std::vector<FaceProperty>& faces = face_properties(e);
  const std::int32_t* group = faces.empty() ? nullptr : faces.front().values;
  auto group_line = [&](std::string& s, std::int32_t value) {
    s += "g ";
    std::string name = e.group_name && *e.group_name ? (*e.group_name)(value) : std::to_string(value);
    std::replace_if(name.begin(), name.end(), [](unsigned char c) { return std::isspace(c); }, '_');
    s += name;
    s += '\n';
  };
  obj_vertices(sink, mesh.positions.data(), normals ? mesh.normals.data() : nullptr, mesh.positions.size(), tally);
  obj_faces(sink, mesh.triangles.data(), mesh.triangles.size(), normals, tally, [&](std::size_t f, std::string& s) {
    if (group && (f == 0 || group[f] != group[f - 1])) group_line(s, group[f]);
  });
}

void encode_off(ByteSink& sink, const IndexedMesh& mesh, const MeshEncoding& e) {
  refuse_face_properties(e, "OFF");
  Tally tally{e.progress, mesh.positions.size() + mesh.triangles.size()};
  sink.write("OFF\n" + std::to_string(mesh.positions.size()) + " " + std::to_string(mesh.triangles.size()) + " 0\n");
  encode_chunks(sink, mesh.positions.size(), tally, [&](std::size_t b, std::size_t end, std::string& s) {
    for (std::size_t v = b; v < end; ++v) {
      put3(s, mesh.positions[v]);
      s += '\n';
    }
  });
  encode_chunks(sink, mesh.triangles.size(), tally, [&](std::size_t b, std::size_t end, std::string& s) {
    for (std::size_t f = b; f < end; ++f) {
      put_face(s, mesh.triangles[f]);
    }
  });
}

}  // namespace isomesh::detail
