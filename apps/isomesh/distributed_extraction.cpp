#include "distributed_extraction.h"

#include "piece_topology.h"
#include "mpi_session.h"

#include "isomesh/core/error.h"
#include "isomesh/io/byte_sink.h"
#include "isomesh/io/mesh_writer.h"
#include "isomesh/io/output_file.h"
#include "isomesh/mesh/measures.h"

#include <glm/geometric.hpp>
#include <mpi.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <exception>
#include <limits>
#include <unordered_map>

namespace isomesh::cli {
namespace {

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Whether every rank got here without an error (collective).
bool all_ok(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

// Bytes at `offset` of the shared file, in pieces MPI's int counts hold.
void write_at(MPI_File file, std::uint64_t offset, const std::string& bytes, const std::filesystem::path& output) {
  constexpr std::size_t kPiece = std::size_t(1) << 30;
  for (std::size_t done = 0; done < bytes.size(); done += kPiece) {
    const int n = int(std::min(kPiece, bytes.size() - done));
    MPI_Status status;
    if (MPI_File_write_at(file, MPI_Offset(offset + done), bytes.data() + done, n, MPI_BYTE, &status) != MPI_SUCCESS)
      throw WriteError(output_name(output) + ": MPI-IO could not write " + std::to_string(n) + " bytes at " +
                       std::to_string(offset + done));
  }
}

std::uint64_t edge_key(std::uint64_t a, std::uint64_t b) { return a < b ? (a << 32) | b : (b << 32) | a; }

// Sends a vector of 64-bit words to rank `to` (its size first).
void send_words(const std::vector<std::uint64_t>& words, int to, int tag) {
  const std::uint64_t size = words.size();
  MPI_Send(&size, 1, MPI_UINT64_T, to, tag, MPI_COMM_WORLD);
  MPI_Send(words.data(), int(words.size()), MPI_UINT64_T, to, tag + 1, MPI_COMM_WORLD);
}
std::vector<std::uint64_t> receive_words(int from, int tag) {
  std::uint64_t size = 0;
  MPI_Recv(&size, 1, MPI_UINT64_T, from, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::vector<std::uint64_t> words(static_cast<std::size_t>(size));
  MPI_Recv(words.data(), int(size), MPI_UINT64_T, from, tag + 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return words;
}

// The edge figures and the components of the whole mesh, from each rank's
// part: a rank's triangles meet the rank above's only in the face they
// share, so the edges between two vertices of that face are counted from
// both ranks' uses, and the components that hold a vertex of it are joined
// (the pairs gathered to rank 0, which counts the roots).
void add_topology(DistributedFigures& out, std::size_t own, std::uint64_t first, const std::vector<Triangle>& triangles,
                  const std::vector<std::uint64_t>& top, int r, int n, RankFigures& mine) {
  // Local numbers: own vertices, then the rank above's bottom face.
  std::unordered_map<std::uint64_t, std::uint32_t> above;
  for (std::size_t k = 0; k < top.size(); ++k) above.emplace(top[k], std::uint32_t(own + k));
  const auto local = [&](std::uint64_t g) {
    return g >= first && g < first + own ? std::uint32_t(g - first) : above.at(g);
  };
  const std::size_t count = own + top.size();
  // Edges, with their uses here.
  std::unordered_map<std::uint64_t, std::uint32_t> uses;
  uses.reserve(triangles.size() * 2);
  for (const Triangle& t : triangles)
    for (int c = 0; c < 3; ++c) ++uses[edge_key(t[c], t[(c + 1) % 3])];
  std::uint64_t figures[3] = {uses.size(), 0, 0};  // edges, boundary, non-manifold
  for (const auto& [key, k] : uses) figures[1] += k == 1, figures[2] += k > 2;
  // Edges of the face above go up with their uses; the rank below's come here.
  std::vector<std::uint64_t> face_edges;
  for (const auto& [key, k] : uses)
    if (above.count(key >> 32) && above.count(key & 0xFFFFFFFFu)) face_edges.insert(face_edges.end(), {key, k});
  if (r + 1 < n) {
    send_words(face_edges, r + 1, 10);
    mine.bytes_sent += 8 * (face_edges.size() + 1);
  }
  if (r > 0) {
    const std::vector<std::uint64_t> below = receive_words(r - 1, 10);
    for (std::size_t k = 0; k + 1 < below.size(); k += 2) {
      const auto it = uses.find(below[k]);
      if (it == uses.end()) continue;  // used only below: counted there
      count_shared_edge(it->second, below[k + 1], figures[0], figures[1], figures[2]);
    }
  }
  std::uint64_t sums[3] = {0, 0, 0};
  MPI_Allreduce(figures, sums, 3, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  out.edges = sums[0];
  out.boundary_edges = sums[1];
  out.non_manifold_edges = sums[2];
  out.euler = (long long)out.vertices - (long long)out.edges + (long long)out.triangles;

  // Components: labelled here, numbered after the ranks below's.
  std::vector<std::uint64_t> label;
  std::uint64_t components = label_components(triangles, count, local, label);
  std::uint64_t base = 0, total = 0;
  MPI_Exscan(&components, &base, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  if (r == 0) base = 0;
  MPI_Allreduce(&components, &total, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  const auto gid = [&](std::uint64_t v) { return base + label[std::size_t(v)]; };
  // The face above: (vertex, component) up; the face below's pairs joined here.
  std::vector<std::uint64_t> face;
  for (std::size_t k = 0; k < top.size(); ++k)
    if (label[own + k] != kNoComponent) face.insert(face.end(), {top[k], gid(own + k)});
  if (r + 1 < n) {
    send_words(face, r + 1, 20);
    mine.bytes_sent += 8 * (face.size() + 1);
  }
  std::vector<std::uint64_t> joins;
  if (r > 0) {
    const std::vector<std::uint64_t> below = receive_words(r - 1, 20);
    for (std::size_t k = 0; k + 1 < below.size(); k += 2) {
      const std::uint32_t v = local(below[k]);
      if (label[v] != kNoComponent) joins.insert(joins.end(), {below[k + 1], gid(v)});
    }
  }
  // Rank 0 joins every pair and counts the roots.
  const int joins_here = int(joins.size());
  std::vector<int> sizes(r == 0 ? std::size_t(n) : 0), starts(r == 0 ? std::size_t(n) : 0);
  MPI_Gather(&joins_here, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<std::uint64_t> all;
  if (r == 0) {
    int at = 0;
    for (int k = 0; k < n; ++k) starts[std::size_t(k)] = at, at += sizes[std::size_t(k)];
    all.resize(std::size_t(at));
  }
  MPI_Gatherv(joins.data(), joins_here, MPI_UINT64_T, all.data(), sizes.data(), starts.data(), MPI_UINT64_T, 0, MPI_COMM_WORLD);
  if (r != 0) return;
  UnionFind ids(total);
  for (std::size_t k = 0; k + 1 < all.size(); k += 2) ids.join(all[k], all[k + 1]);
  out.components = ids.roots();
}

}  // namespace

std::filesystem::path piece_path(const std::filesystem::path& output, int rank) {
  std::filesystem::path p = output;
  return p.replace_filename(output.stem().string() + "_" + std::to_string(rank) + ".vtp");
}

namespace {

// The .pvtp naming every rank's piece (VTK's parallel polydata, version 0.1).
std::string pvtp_text(const std::filesystem::path& output, int ranks, bool normals) {
  std::string x = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PPolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                  "  <PPolyData GhostLevel=\"0\">\n";
  if (normals)
    x += "    <PPointData Normals=\"Normals\">\n      <PDataArray type=\"Float32\" Name=\"Normals\" NumberOfComponents=\"3\"/>\n"
         "    </PPointData>\n";
  x += "    <PPoints>\n      <PDataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  for (int r = 0; r < ranks; ++r) x += "    <Piece Source=\"" + piece_path(output, r).filename().string() + "\"/>\n";
  return x + "  </PPolyData>\n</VTKFile>\n";
}

}  // namespace

namespace {

// Rank r's part of one binary PLY at its offsets in `temp` (`failure` gets
// what went wrong here).
void write_shared_file(const std::filesystem::path& output, const std::string& temp, int r, const std::vector<Vec3f>& positions,
                       const std::vector<Vec3f>& vertex_normals, bool normals, const std::vector<Triangle>& numbered,
                       const std::uint64_t* offsets, const std::uint64_t* totals, RankFigures& mine, std::string& failure) {
  StringSink vertex_bytes, face_bytes;
  ply_binary_vertices(vertex_bytes, positions.data(), normals ? vertex_normals.data() : nullptr, positions.size());
  ply_binary_faces(face_bytes, numbered.data(), numbered.size());
  MPI_File file;
  if (MPI_File_open(MPI_COMM_WORLD, temp.c_str(), MPI_MODE_CREATE | MPI_MODE_WRONLY, MPI_INFO_NULL, &file) != MPI_SUCCESS) {
    failure = output_name(output) + ": MPI-IO cannot create " + temp;
    return;
  }
  const std::string header = ply_binary_header(totals[0], totals[1], normals);
  const std::uint64_t vertex_size = normals ? 24 : 12;
  try {
    if (r == 0) write_at(file, 0, header, output);
    write_at(file, header.size() + offsets[0] * vertex_size, vertex_bytes.bytes(), output);
    write_at(file, header.size() + totals[0] * vertex_size + offsets[1] * 13, face_bytes.bytes(), output);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  MPI_File_close(&file);
  mine.bytes_written = vertex_bytes.bytes().size() + face_bytes.bytes().size() + (r == 0 ? header.size() : 0);
}

// Rank r's own .vtp: its vertices, then the rank above's bottom face
// (`above`: x y z, and nx ny nz with normals), and its triangles in the
// piece's numbers.
void write_piece(const std::filesystem::path& output, int r, const std::vector<Vec3f>& positions,
                 const std::vector<Vec3f>& vertex_normals, bool normals, const std::vector<Triangle>& closed,
                 const std::vector<std::array<std::uint64_t, 3>>& open, const std::vector<float>& above, RankFigures& mine,
                 std::string& failure) {
  try {
    IndexedMesh piece;
    piece.positions.assign(positions.begin(), positions.end());
    if (normals) piece.normals.assign(vertex_normals.begin(), vertex_normals.end());
    const std::size_t own = positions.size(), stride = normals ? 6 : 3;
    for (std::size_t k = 0; k + stride <= above.size(); k += stride) {
      piece.positions.push_back(Vec3f(above[k], above[k + 1], above[k + 2]));
      if (normals) piece.normals.push_back(Vec3f(above[k + 3], above[k + 4], above[k + 5]));
    }
    piece.triangles.assign(closed.begin(), closed.end());
    for (const auto& t : open) {
      Triangle tri;
      for (int c = 0; c < 3; ++c)
        tri[c] = VertexId(t[c] >= SlabMesher::pending_base ? own + (t[c] - SlabMesher::pending_base) : t[c]);
      piece.triangles.push_back(tri);
    }
    MeshWriteOptions w;
    w.format = MeshFormat::vtp;
    w.normals = normals;
    write_mesh(piece_path(output, r), piece, w);
    mine.bytes_written = std::filesystem::file_size(piece_path(output, r));
  } catch (const std::exception& e) {
    failure = e.what();
  }
}

}  // namespace

DistributedFigures extract_distributed(SlabReader& reader, const std::string& source, double iso, MeshMethod method,
                                       const MeshOptions& options, const SlabPlan& plan, const std::filesystem::path& output,
                                       bool normals, bool pieces) {
  const MpiWorld& world = mpi_world();
  const GridGeometry& g = reader.geometry();
  const Index cells = g.nz() - 1;
  const int r = world.rank, n = world.size;
  RankFigures mine;
  mine.rank = r;
  mine.z0 = cells * r / n;
  mine.z1 = cells * (r + 1) / n;

  // Each rank meshes its slab into memory, numbered from 0.
  std::vector<Vec3f> positions, vertex_normals;
  std::vector<Triangle> closed;                          // triangles whose vertices are all this rank's
  std::vector<std::array<std::uint64_t, 3>> open;        // the last ones, some vertices on the rank above
  std::vector<std::uint64_t> bottom;                     // this rank's bottom face, for the rank below
  std::string failure;
  try {
    if (n > cells) throw InputError(source + ": " + std::to_string(n) + " ranks for " + std::to_string(cells) +
                                    " cell layers: at most one rank per layer");
    SlabMesher mesher(g, iso, method, options, Index(mine.z0));
    reader.skip_layers(mesher.window_first(Index(mine.z0)));
    StreamedFigures f;
    bool first_call = true;
    mesh_slabs(reader, mesher, plan, Index(mine.z0), Index(mine.z1), source, f, [&](SlabOutput& out) {
      positions.insert(positions.end(), out.positions.begin(), out.positions.end());
      vertex_normals.insert(vertex_normals.end(), out.normals.begin(), out.normals.end());
      closed.insert(closed.end(), out.triangles.begin(), out.triangles.end());
      if (first_call) bottom = out.bottom_face;
      first_call = false;
    });
    if (mine.z1 == cells) {
      SlabOutput out;
      mesher.finish(out);
      closed.insert(closed.end(), out.triangles.begin(), out.triangles.end());
    } else {
      open = mesher.finish_open();
    }
    mine.bytes_read = f.bytes_read;
    mine.read_seconds = f.read_seconds;
    mine.mesh_seconds = f.mesh_seconds;
    mine.slabs = std::uint64_t(f.slabs);
  } catch (const std::exception& e) {
    failure = e.what();
  }
  if (!all_ok(failure.empty())) {
    if (!failure.empty()) throw InputError(failure);
    throw RankFailed{};
  }

  // Numbering: exclusive scans of the counts, the totals to everyone.
  auto t = std::chrono::steady_clock::now();
  std::uint64_t counts[2] = {positions.size(), closed.size() + open.size()}, offsets[2] = {0, 0}, totals[2] = {0, 0};
  MPI_Exscan(counts, offsets, 2, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  if (r == 0) offsets[0] = offsets[1] = 0;  // Exscan leaves rank 0's undefined
  MPI_Allreduce(counts, totals, 2, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
  mine.vertices = counts[0];
  mine.triangles = counts[1];
  // The bottom face goes down, numbered; the top face comes up.
  for (std::uint64_t& v : bottom) v += offsets[0];
  std::vector<std::uint64_t> top;
  if (r > 0) {
    const std::uint64_t size = bottom.size();
    MPI_Send(&size, 1, MPI_UINT64_T, r - 1, 1, MPI_COMM_WORLD);
    MPI_Send(bottom.data(), int(bottom.size()), MPI_UINT64_T, r - 1, 2, MPI_COMM_WORLD);
    mine.bytes_sent += 8 * (bottom.size() + 1);
  }
  if (r + 1 < n) {
    std::uint64_t size = 0;
    MPI_Recv(&size, 1, MPI_UINT64_T, r + 1, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    top.resize(std::size_t(size));
    MPI_Recv(top.data(), int(size), MPI_UINT64_T, r + 1, 2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  }
  const std::uint64_t header_normals_flag = normals && !vertex_normals.empty() ? 1 : 0;
  std::uint64_t any_normals = 0;
  MPI_Allreduce(&header_normals_flag, &any_normals, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
  // The bottom face's positions (and normals) go down too: the rank below's
  // area, volume and piece need them. `above`: x y z (nx ny nz) each.
  const std::size_t stride = any_normals ? 6 : 3;
  std::vector<float> above;
  {
    std::vector<float> face;
    for (std::uint64_t v : bottom) {
      const std::size_t k = std::size_t(v - offsets[0]);
      face.insert(face.end(), {positions[k].x, positions[k].y, positions[k].z});
      if (any_normals) face.insert(face.end(), {vertex_normals[k].x, vertex_normals[k].y, vertex_normals[k].z});
    }
    if (r > 0) {
      MPI_Send(face.data(), int(face.size()), MPI_FLOAT, r - 1, 3, MPI_COMM_WORLD);
      mine.bytes_sent += 4 * face.size();
    }
    if (r + 1 < n) {
      above.resize(top.size() * stride);
      MPI_Recv(above.data(), int(above.size()), MPI_FLOAT, r + 1, 3, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    }
  }
  mine.wait_seconds += since(t);

  // The triangles in the whole mesh's numbers.
  t = std::chrono::steady_clock::now();
  std::vector<Triangle> numbered(closed.size() + open.size());
  for (std::size_t f = 0; f < closed.size(); ++f)
    for (int c = 0; c < 3; ++c) numbered[f][c] = VertexId(closed[f][c] + offsets[0]);
  for (std::size_t f = 0; f < open.size(); ++f)
    for (int c = 0; c < 3; ++c) {
      const std::uint64_t v = open[f][c];
      numbered[closed.size() + f][c] =
          VertexId(v >= SlabMesher::pending_base ? top.at(std::size_t(v - SlabMesher::pending_base)) : v + offsets[0]);
    }
  // One file under a temporary name in the output's folder until whole, or
  // one piece per rank and the .pvtp naming them.
  std::string temp;
  if (!pieces) {
    if (r == 0) {
      const std::filesystem::path out = std::filesystem::absolute(output);
      temp = (out.parent_path() / ("." + out.filename().string() + ".isomesh-mpi-" + std::to_string(::getpid()))).string();
    }
    std::uint64_t temp_size = temp.size();
    MPI_Bcast(&temp_size, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    temp.resize(std::size_t(temp_size));
    MPI_Bcast(temp.data(), int(temp_size), MPI_CHAR, 0, MPI_COMM_WORLD);
    write_shared_file(output, temp, r, positions, vertex_normals, any_normals != 0, numbered, offsets, totals, mine, failure);
  } else {
    write_piece(output, r, positions, vertex_normals, any_normals != 0, closed, open, above, mine, failure);
  }
  mine.write_seconds = since(t);
  t = std::chrono::steady_clock::now();
  const bool written = all_ok(failure.empty());
  if (r == 0 && written) {
    try {
      if (pieces) {
        OutputFile list(output);
        list.write(pvtp_text(output, n, any_normals != 0));
        list.commit();
      } else {
        std::error_code ec;
        std::filesystem::rename(temp, output, ec);
        if (ec) failure = output_name(output) + ": cannot rename " + temp + " into place (" + ec.message() + ")";
      }
    } catch (const std::exception& e) {
      failure = e.what();
    }
  }
  const bool placed = all_ok(failure.empty());
  if (!placed) {
    // Nothing half-made stays: the temporary file, or every piece.
    std::error_code ec;
    if (!pieces && r == 0) std::filesystem::remove(temp, ec);
    if (pieces) std::filesystem::remove(piece_path(output, r), ec);
  }
  mine.wait_seconds += since(t);
  if (!placed) {
    if (!failure.empty()) throw WriteError(failure);
    throw RankFailed{};
  }

  // Figures: sums over ranks (the volume about the vertices' box centre, as measure_mesh).
  double local[6] = {0, 0, 0, 0, 0, 0};  // area, det, cross x y z, unused
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (const Vec3f& p : positions)
    for (int c = 0; c < 3; ++c)
      if (std::isfinite(p[c])) lo[c] = std::min(lo[c], double(p[c])), hi[c] = std::max(hi[c], double(p[c]));
  double glo[3], ghi[3];
  MPI_Allreduce(lo, glo, 3, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  MPI_Allreduce(hi, ghi, 3, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  const Vec3 centre = glo[0] <= ghi[0] ? 0.5 * (Vec3(glo[0], glo[1], glo[2]) + Vec3(ghi[0], ghi[1], ghi[2])) : Vec3(0.0);
  const auto position = [&](std::uint64_t local_or_pending) {
    if (local_or_pending >= SlabMesher::pending_base) {
      const std::size_t k = std::size_t(local_or_pending - SlabMesher::pending_base) * stride;
      return Vec3(above[k], above[k + 1], above[k + 2]) - centre;
    }
    return Vec3(positions[std::size_t(local_or_pending)]) - centre;
  };
  const auto add = [&](std::uint64_t a, std::uint64_t b, std::uint64_t c) {
    const Vec3 p = position(a), q = position(b), s = position(c);
    local[0] += 0.5 * glm::length(glm::cross(q - p, s - p));
    local[1] += glm::dot(p, glm::cross(q, s));
  };
  for (const Triangle& tri : closed) add(tri[0], tri[1], tri[2]);
  for (const auto& tri : open) add(tri[0], tri[1], tri[2]);
  double sums[2] = {0, 0};
  MPI_Allreduce(local, sums, 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);

  DistributedFigures out;
  out.vertices = totals[0];
  out.triangles = totals[1];
  out.area = sums[0];
  out.volume = sums[1] / 6.0;
  add_topology(out, positions.size(), offsets[0], numbered, top, r, n, mine);
  out.ranks.resize(r == 0 ? std::size_t(n) : 0);
  MPI_Gather(&mine, int(sizeof mine), MPI_BYTE, out.ranks.data(), int(sizeof mine), MPI_BYTE, 0, MPI_COMM_WORLD);
  return out;
}

}  // namespace isomesh::cli
