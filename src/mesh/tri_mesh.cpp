#include "isomesh/mesh/tri_mesh.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace isomesh {
namespace {

// OpenMesh reports every face it refuses on omerr ("complex edge"), which for a
// non-manifold mesher output means millions of lines on stderr. Silence it for
// the duration of the build and restore its previous state afterwards. The
// stream is process-global: concurrent OpenMesh diagnostics from other threads
// are muted meanwhile too.
class MuteOmerr {
 public:
  MuteOmerr() : was_enabled_(::omerr().is_enabled()) {
    if (was_enabled_) ::omerr().disable();
  }
  ~MuteOmerr() {
    if (was_enabled_) ::omerr().enable();
  }
  MuteOmerr(const MuteOmerr&) = delete;
  MuteOmerr& operator=(const MuteOmerr&) = delete;

 private:
  bool was_enabled_;
};

constexpr std::size_t kGrain = 1 << 14;

void check_size(const IndexedMesh& mesh) {
  if (mesh.positions.size() > std::size_t(std::numeric_limits<int>::max()) ||
      mesh.triangles.size() > std::size_t(std::numeric_limits<int>::max() / 3)) {
    throw std::length_error("to_trimesh: mesh too large for OpenMesh's int handles");
  }
}

// Points and normals of vertices [0, n) already in `out`.
void copy_vertex_data(const IndexedMesh& mesh, TriMesh& out) {
  const std::size_t nv = mesh.positions.size();
  const bool with_normals = mesh.normals.size() == nv;
  auto& points = out.property(out.points_pph()).data_vector();
  // OpenMesh leaves new vertices' normals uninitialised: without normals to
  // copy, they are set to zero (call update_normals() to compute them).
  auto& normals = out.property(out.vertex_normals_pph()).data_vector();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, kGrain), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3f& p = mesh.positions[i];
      points[i] = TriMesh::Point(double(p.x), double(p.y), double(p.z));
      if (with_normals) {
        const Vec3f& n = mesh.normals[i];
        normals[i] = TriMesh::Normal(double(n.x), double(n.y), double(n.z));
      } else {
        normals[i] = TriMesh::Normal(0.0, 0.0, 0.0);
      }
    }
  });
}

// ---- the direct build -------------------------------------------------------
//
// For a mesh that is an oriented 2-manifold (boundaries allowed) every face
// would be accepted by add_face, and the halfedge structure is determined by
// the triangles alone. It is built here in a few passes over flat arrays
// instead of one add_face call per triangle, with the same numbering add_face
// gives: edges in order of first use (face by face, corner by corner), the
// halfedge of a new edge pointing along the face that created it, each face's
// halfedge the one entering its first corner. Anything else (a repeated or
// out-of-range index, an edge used twice in one direction, a vertex whose
// faces are not one disk or half-disk) makes it decline, and the general path
// runs instead.
//
// A "slot" s = 3 f + c is the halfedge of face f leaving corner c.

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
constexpr std::uint32_t kBit = std::uint32_t(1) << 31;  // flags an unpaired slot, or a boundary vertex
constexpr std::size_t kMaxDirectFaces = std::size_t(1) << 28;  // keeps 2 E and 3 F below 2^31

bool build_directly(const IndexedMesh& mesh, TriMesh& out) {
  const std::size_t nv = mesh.positions.size();
  const std::size_t nf = mesh.triangles.size();
  const auto& tris = mesh.triangles;
  if (nf == 0 || nf > kMaxDirectFaces) return false;
  const std::size_t slots = 3 * nf;

  const bool clean = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, nf, kGrain), true,
      [&](const auto& r, bool ok) {
        for (std::size_t f = r.begin(); ok && f != r.end(); ++f) {
          const Triangle& t = tris[f];
          ok = t[0] < nv && t[1] < nv && t[2] < nv && t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
        }
        return ok;
      },
      [](bool a, bool b) { return a && b; });
  if (!clean) return false;

  // Outgoing slots per vertex (CSR), in increasing slot order.
  MeshBuffer<std::uint32_t> start(nv + 1), outgoing(slots);
  std::fill(start.begin(), start.end(), 0u);
  for (const Triangle& t : tris) {
    for (VertexId v : t) ++start[v + 1];
  }
  for (std::size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  {
    MeshBuffer<std::uint32_t> cursor(start.begin(), start.end() - 1);
    for (std::size_t s = 0; s < slots; ++s) outgoing[cursor[tris[s / 3][s % 3]]++] = std::uint32_t(s);
  }

  // Per vertex: pair each outgoing slot a->b with the incoming slot b->a (the
  // slot before an outgoing one in its face), check the fan, and pick the
  // vertex's halfedge. opposite[s] is written by s's own corner vertex only.
  MeshBuffer<std::uint32_t> opposite(slots), vertex_slot(nv);
  std::atomic<bool> manifold{true};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, 1024), [&](const auto& r) {
    std::vector<std::uint32_t> to, from, succ;
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      if (!manifold.load(std::memory_order_relaxed)) return;
      const std::uint32_t begin = start[v], end = start[v + 1];
      const std::size_t k = end - begin;
      if (k == 0) {
        vertex_slot[v] = kNone;  // isolated
        continue;
      }
      to.resize(k);
      from.resize(k);
      succ.resize(k);
      for (std::size_t i = 0; i < k; ++i) {
        const std::uint32_t s = outgoing[begin + i];
        const Triangle& t = tris[s / 3];
        to[i] = t[(s % 3 + 1) % 3];    // s runs v -> to[i]
        from[i] = t[(s % 3 + 2) % 3];  // the face's previous slot runs from[i] -> v
      }
      std::size_t unpaired_out = 0, unpaired_in = 0, open_face = 0, last_face = 0;
      bool ok = true;
      for (std::size_t i = 0; ok && i < k; ++i) {
        // The face after i around v is the one whose outgoing slot runs back
        // along i's incoming edge (v -> from[i]).
        succ[i] = std::uint32_t(k);
        std::size_t matches_out = 0, matches_in = 0;
        for (std::size_t j = 0; j < k; ++j) {
          if (to[j] == from[i]) {
            succ[i] = std::uint32_t(j);
            ++matches_out;
          }
          if (j != i && to[j] == to[i]) ok = false;      // v -> to[i] twice
          if (from[j] == to[i]) ++matches_in;
        }
        if (matches_out > 1 || matches_in > 1) ok = false;
        if (matches_out == 0) {
          ++unpaired_in;  // edge from[i] -> v has no face on its other side
          last_face = i;
        }
        const std::uint32_t s = outgoing[begin + i];
        if (matches_in == 0) {
          ++unpaired_out;
          open_face = i;
          opposite[s] = kNone;
        } else {
          for (std::size_t j = 0; j < k; ++j) {
            if (from[j] == to[i]) {
              const std::uint32_t sj = outgoing[begin + j];
              opposite[s] = 3 * (sj / 3) + (sj % 3 + 2) % 3;  // the slot to[i] -> v
            }
          }
        }
      }
      if (ok) ok = unpaired_out == unpaired_in && unpaired_out <= 1;
      if (ok) {
        // One fan: following the successors from the open face (or any face)
        // visits all k faces.
        std::size_t face = unpaired_out == 1 ? open_face : 0, visited = 1;
        while (visited <= k) {
          const std::uint32_t next = succ[face];
          if (next == k || next == (unpaired_out == 1 ? open_face : 0)) break;
          face = next;
          ++visited;
        }
        ok = visited == k;
      }
      if (!ok) {
        manifold.store(false, std::memory_order_relaxed);
        return;
      }
      if (unpaired_out == 1) {
        // The boundary halfedge leaving v is the opposite of its unpaired
        // incoming slot.
        const std::uint32_t s = outgoing[begin + last_face];
        vertex_slot[v] = (3 * (s / 3) + (s % 3 + 2) % 3) | kBit;
      } else {
        vertex_slot[v] = outgoing[begin];
      }
    }
  });
  if (!manifold.load()) return false;

  // Halfedge numbers, in place of the opposites, in add_face's order.
  std::uint32_t edges = 0;
  for (std::size_t s = 0; s < slots; ++s) {
    const std::uint32_t o = opposite[s];
    if (o == kNone) {
      opposite[s] = (2 * edges++) | kBit;
    } else if (o < s) {
      opposite[s] = (opposite[o] & ~kBit) ^ 1u;
    } else {
      opposite[s] = 2 * edges++;
    }
  }
  const MeshBuffer<std::uint32_t>& halfedge = opposite;
  auto he = [&](std::size_t s) { return OpenMesh::HalfedgeHandle(int(halfedge[s] & ~kBit)); };

  out.resize(nv, edges, nf);
  copy_vertex_data(mesh, out);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, kGrain), [&](const auto& r) {
    for (std::size_t f = r.begin(); f != r.end(); ++f) {
      const Triangle& t = tris[f];
      const OpenMesh::FaceHandle fh{int(f)};
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t s = 3 * f + c;
        const auto h = he(s);
        out.set_vertex_handle(h, OpenMesh::VertexHandle(int(t[(c + 1) % 3])));
        out.set_face_handle(h, fh);
        out.set_next_halfedge_handle(h, he(3 * f + (c + 1) % 3));
        if (halfedge[s] & kBit) {
          // The boundary halfedge t[c + 1] -> t[c], followed by the boundary
          // halfedge leaving t[c].
          const auto b = out.opposite_halfedge_handle(h);
          const VertexId a = t[c];
          out.set_vertex_handle(b, OpenMesh::VertexHandle(int(a)));
          out.set_boundary(b);
          out.set_next_halfedge_handle(b, out.opposite_halfedge_handle(he(vertex_slot[a] & ~kBit)));
        }
      }
      out.set_halfedge_handle(fh, he(3 * f + 2));
    }
  });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, kGrain), [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) {
      const std::uint32_t s = vertex_slot[v];
      if (s == kNone) continue;  // isolated: the halfedge stays invalid
      const auto h = he(s & ~kBit);
      out.set_halfedge_handle(OpenMesh::VertexHandle(int(v)), (s & kBit) ? out.opposite_halfedge_handle(h) : h);
    }
  });
  return true;
}

// Face by face through add_face, into an empty `out`.
void build_by_faces(const IndexedMesh& mesh, TriMesh& out, std::size_t* rejected) {
  const std::size_t nv = mesh.positions.size();
  const std::size_t nf = mesh.triangles.size();
  // A closed triangle mesh has E = 3F/2; an open one a little more. Reserving
  // up front keeps the property vectors from reallocating while faces arrive.
  out.reserve(nv, nf + nf / 2 + 16, nf);
  for (std::size_t i = 0; i < nv; ++i) out.new_vertex();
  copy_vertex_data(mesh, out);

  std::size_t refused = 0;
  {
    MuteOmerr mute;
    for (const Triangle& t : mesh.triangles) {
      // OpenMesh does not guard against these: an index out of range reads past
      // its arrays and a repeated index builds a self-loop edge.
      if (t[0] >= nv || t[1] >= nv || t[2] >= nv || t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
        ++refused;
        continue;
      }
      const auto fh = out.add_face(OpenMesh::VertexHandle(int(t[0])), OpenMesh::VertexHandle(int(t[1])),
                                   OpenMesh::VertexHandle(int(t[2])));
      if (!fh.is_valid()) ++refused;
    }
  }
  if (rejected) *rejected = refused;
}

}  // namespace

namespace detail {

TriMesh to_trimesh_by_faces(const IndexedMesh& mesh, std::size_t* rejected) {
  check_size(mesh);
  TriMesh out;
  build_by_faces(mesh, out, rejected);
  return out;
}

}  // namespace detail

TriMesh to_trimesh(const IndexedMesh& mesh, std::size_t* rejected) {
  check_size(mesh);
  // One named result, returned once: OpenMesh meshes have no move
  // constructor, and a copy of a large mesh costs as much as building it.
  TriMesh out;
  if (build_directly(mesh, out)) {  // declines before touching `out`
    if (rejected) *rejected = 0;
  } else {
    build_by_faces(mesh, out, rejected);
  }
  return out;
}

IndexedMesh to_indexed(const TriMesh& mesh) {
  IndexedMesh out;
  const std::size_t nv = mesh.n_vertices();
  const std::size_t nf = mesh.n_faces();
  if (nv > std::size_t(std::numeric_limits<VertexId>::max())) {
    throw std::length_error("to_indexed: more vertices than 32-bit indices address");
  }

  // Deleted elements (status flags set, garbage not yet collected) are left
  // out; the others keep their order, renumbered densely.
  const bool check_vertices = mesh.has_vertex_status();
  const bool check_faces = mesh.has_face_status();
  std::vector<VertexId> remap;
  std::size_t kept_vertices = nv;
  if (check_vertices) {
    remap.assign(nv, std::numeric_limits<VertexId>::max());
    kept_vertices = 0;
    for (std::size_t i = 0; i < nv; ++i) {
      if (!mesh.status(OpenMesh::VertexHandle(int(i))).deleted()) remap[i] = VertexId(kept_vertices++);
    }
  }

  const bool with_normals = mesh.has_vertex_normals();
  out.positions.resize(kept_vertices);
  if (with_normals) out.normals.resize(kept_vertices);
  const TriMesh::Point* points = mesh.points();
  const TriMesh::Normal* normals = with_normals ? mesh.vertex_normals() : nullptr;
  auto copy_vertex = [&](std::size_t from, std::size_t to) {
    const TriMesh::Point& p = points[from];
    out.positions[to] = Vec3f(float(p[0]), float(p[1]), float(p[2]));
    if (normals) {
      const TriMesh::Normal& n = normals[from];
      out.normals[to] = Vec3f(float(n[0]), float(n[1]), float(n[2]));
    }
  };
  if (!check_vertices) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nv, kGrain), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) copy_vertex(i, i);
    });
  } else {
    for (std::size_t i = 0; i < nv; ++i) {
      if (remap[i] != std::numeric_limits<VertexId>::max()) copy_vertex(i, remap[i]);
    }
  }

  // add_face(v0, v1, v2) makes the face's halfedge the one entering v0, so
  // walking from it gives back the corners in their original order.
  auto corners = [&](std::size_t f) {
    auto h = mesh.halfedge_handle(OpenMesh::FaceHandle(int(f)));
    Triangle t;
    for (auto& c : t) {
      const auto v = std::size_t(mesh.to_vertex_handle(h).idx());
      c = check_vertices ? remap[v] : VertexId(v);
      h = mesh.next_halfedge_handle(h);
    }
    return t;
  };
  if (!check_faces) {
    out.triangles.resize(nf);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, kGrain), [&](const auto& r) {
      for (std::size_t f = r.begin(); f != r.end(); ++f) out.triangles[f] = corners(f);
    });
  } else {
    out.triangles.reserve(nf);
    for (std::size_t f = 0; f < nf; ++f) {
      if (!mesh.status(OpenMesh::FaceHandle(int(f))).deleted()) out.triangles.push_back(corners(f));
    }
  }
  return out;
}

}  // namespace isomesh
