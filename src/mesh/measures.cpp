#include "isomesh/mesh/measures.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <stdexcept>
#include <vector>

// How the figures are computed.
//
//  A. Triangles, in fixed chunks of kChunk: area, volume, degenerate and
//     invalid counts, and the range of vertex indices each chunk's faces use.
//     Sums are per chunk and added in chunk order, so the figures are the same
//     for any thread count.
//  B. Vertices, in K blocks processed in parallel. A block gathers the corners
//     of the faces at its vertices by scanning the triangle chunks whose vertex
//     range meets the block (mesher output is coherent: each chunk meets one or
//     two blocks, so the scans add up to about one pass; a shuffled mesh costs
//     K passes, still without atomics), then sorts them by vertex (counting
//     sort in a buffer the thread reuses). For each vertex, the faces around
//     it give its edges (each edge is seen from both ends and counted at the
//     lower one), their use counts and directions, and its fan. The common
//     case, an interior vertex of an oriented manifold, is recognised by a
//     quadratic test on its few faces; anything else takes a general path.
//     Edges are merged into one lock-free union-find for the components.
//  C. Boundary edges, collected per thread (few), give the boundary loops.
//  D. Coincident vertices: a 32-bit hash per vertex, vertices gathered into
//     buckets by hash, each bucket sorted.
//
// Memory beyond the input: 4 bytes per vertex (the union-find, reused for the
// hashes) plus per-thread buffers of about 12 F / K bytes. On machines where fresh memory is slow to
// fault in, this matters more than the arithmetic; a global CSR or a parallel
// sort of 3F edge keys needs 12-24 bytes per face and is several times slower.

namespace isomesh {
namespace {

constexpr std::size_t kChunk = 4096;  // fixed: makes the sums independent of the thread count
constexpr double kDegenerateTolerance = 1e-12;
constexpr std::size_t kFastFan = 32;  // fans up to this many faces try the quadratic test first

// Lock-free union-find with link-by-index (a root always links under a
// smaller index, so parent chains strictly decrease and never cycle) and path
// halving by compare-and-swap. Concurrent unite() calls are safe; unite()
// returns true exactly when it joined two sets, so the number of sets is the
// number of elements minus the number of true returns.
class ConcurrentUnionFind {
 public:
  // Uses `words` (n of them, owned by the caller) as the parent array.
  ConcurrentUnionFind(std::atomic<std::uint32_t>* words, std::size_t n) : parent_(words) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 16), [&](const auto& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) parent_[i].store(std::uint32_t(i), std::memory_order_relaxed);
    });
  }

  std::uint32_t find(std::uint32_t x) const {
    for (;;) {
      std::uint32_t p = parent_[x].load(std::memory_order_acquire);
      if (p == x) return x;
      const std::uint32_t g = parent_[p].load(std::memory_order_acquire);
      if (g != p) parent_[x].compare_exchange_weak(p, g, std::memory_order_acq_rel, std::memory_order_relaxed);
      x = g;
    }
  }

  bool unite(std::uint32_t a, std::uint32_t b) {
    for (;;) {
      a = find(a);
      b = find(b);
      if (a == b) return false;
      if (a < b) std::swap(a, b);  // link the larger root under the smaller
      std::uint32_t expected = a;
      if (parent_[a].compare_exchange_strong(expected, b, std::memory_order_acq_rel, std::memory_order_relaxed)) {
        return true;
      }
    }
  }

 private:
  std::atomic<std::uint32_t>* parent_;
};

// Sequential union-find over 0..n-1, for fans and boundary loops.
struct LocalUnionFind {
  std::vector<std::uint32_t> parent;
  void reset(std::size_t n) {
    parent.resize(n);
    for (std::size_t i = 0; i < n; ++i) parent[i] = std::uint32_t(i);
  }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return false;
    if (a < b) std::swap(a, b);
    parent[a] = b;
    return true;
  }
};

struct Counts {
  std::size_t faces = 0, degenerate_triangles = 0, invalid_triangles = 0;
  std::size_t edges = 0, boundary_edges = 0, non_manifold_edges = 0, inconsistent_edges = 0;
  std::size_t non_manifold_vertices = 0, referenced_vertices = 0, unions = 0;

  Counts& operator+=(const Counts& o) {
    faces += o.faces;
    degenerate_triangles += o.degenerate_triangles;
    invalid_triangles += o.invalid_triangles;
    edges += o.edges;
    boundary_edges += o.boundary_edges;
    non_manifold_edges += o.non_manifold_edges;
    inconsistent_edges += o.inconsistent_edges;
    non_manifold_vertices += o.non_manifold_vertices;
    referenced_vertices += o.referenced_vertices;
    unions += o.unions;
    return *this;
  }
};

bool is_face(const Triangle& t, std::size_t n) {
  return t[0] < n && t[1] < n && t[2] < n && t[0] != t[1] && t[1] != t[2] && t[0] != t[2];
}

bool finite(const Vec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

std::size_t block_count_for(std::size_t n) {
  const auto threads = std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
  const std::size_t k = std::max<std::size_t>(16, 4 * threads);
  return std::max<std::size_t>(1, std::min(k, n / 4096));
}

// ---- B: the faces around each vertex ------------------------------------

// Blocks of B: at least block_count_for's, and small enough (about 2^16
// vertices, 1.5 MB of corners) that a block's gathering and sorting stays in
// cache.
std::size_t vertex_block_count(std::size_t n) { return std::max(block_count_for(n), n >> 16); }

struct ChunkInfo {
  double area = 0.0;
  double volume = 0.0;
  std::uint32_t lo = std::numeric_limits<std::uint32_t>::max();  // vertex range of the chunk's faces;
  std::uint32_t hi = 0;                                          // lo > hi when it has none
};

struct VertexScratch {
  std::vector<std::uint32_t> gathered_vertex, gathered_corner;  // corners of the block, unsorted
  std::vector<std::uint32_t> start;                             // counting sort offsets, block size + 1
  std::vector<std::uint32_t> corners;                           // corners of the block by vertex
  std::vector<std::uint32_t> next, prev, sigma;                 // one vertex's fan
  std::vector<std::uint64_t> sides;
  std::vector<std::uint32_t> neighbours;
  LocalUnionFind fan;
  std::vector<std::array<std::uint32_t, 2>> boundary;  // boundary edges (lower, higher), all blocks of this thread
  Counts counts;
};

// True if the fan at a vertex is one closed, consistently oriented disk: each
// face's `prev` corner is the `next` corner of exactly one face, and following
// that successor from face 0 visits all k faces before coming back. Then every
// edge at the vertex is used twice, in opposite directions.
bool closed_oriented_fan(const std::uint32_t* next, const std::uint32_t* prev, std::uint32_t* sigma, std::size_t k) {
  for (std::size_t i = 0; i < k; ++i) {
    std::size_t match = k;
    for (std::size_t j = 0; j < k; ++j) {
      if (next[j] == prev[i]) {
        if (match != k) return false;
        match = j;
      }
    }
    if (match == k) return false;
    sigma[i] = std::uint32_t(match);
  }
  std::size_t face = 0;
  for (std::size_t step = 1; step < k; ++step) {
    face = sigma[face];
    if (face == 0) return false;  // a shorter cycle: more than one fan
  }
  return sigma[face] == 0;
}

// The general case: sort the sides at v by neighbour, count uses and
// directions per edge, and check the fan with a union-find over neighbours.
void general_vertex(std::uint32_t v, std::size_t k, VertexScratch& s, ConcurrentUnionFind& components) {
  Counts& c = s.counts;
  s.sides.clear();
  for (std::size_t i = 0; i < k; ++i) {
    s.sides.push_back(std::uint64_t(s.next[i]) << 1);        // v -> next
    s.sides.push_back((std::uint64_t(s.prev[i]) << 1) | 1);  // prev -> v
  }
  std::sort(s.sides.begin(), s.sides.end());

  bool bad = false;
  s.neighbours.clear();
  for (std::size_t i = 0; i < s.sides.size();) {
    const auto a = std::uint32_t(s.sides[i] >> 1);
    std::size_t out_uses = 0, in_uses = 0;
    for (; i < s.sides.size() && std::uint32_t(s.sides[i] >> 1) == a; ++i) ((s.sides[i] & 1) ? in_uses : out_uses) += 1;
    const std::size_t uses = out_uses + in_uses;
    s.neighbours.push_back(a);
    if (uses > 2) bad = true;
    if (a > v) {  // count each edge once, at its lower end
      ++c.edges;
      if (uses == 1) {
        ++c.boundary_edges;
        s.boundary.push_back({v, a});
      } else if (uses == 2) {
        if (out_uses == 2 || in_uses == 2) ++c.inconsistent_edges;
      } else {
        ++c.non_manifold_edges;
      }
      if (components.unite(v, a)) ++c.unions;
    }
  }

  // Each face at v links its two other corners. With every edge at v used at
  // most twice, the faces form one disk or half-disk exactly when these links
  // connect all of v's neighbours.
  if (!bad) {
    s.fan.reset(s.neighbours.size());
    std::size_t merged = 0;
    auto local = [&](std::uint32_t a) {
      return std::uint32_t(std::lower_bound(s.neighbours.begin(), s.neighbours.end(), a) - s.neighbours.begin());
    };
    for (std::size_t i = 0; i < k; ++i) {
      if (s.fan.unite(local(s.next[i]), local(s.prev[i]))) ++merged;
    }
    if (merged + 1 != s.neighbours.size()) bad = true;
  }
  if (bad) ++c.non_manifold_vertices;
}

void process_block(std::size_t v0, std::size_t v1, const MeshBuffer<Triangle>& tris, std::size_t n,
                   const std::vector<ChunkInfo>& chunks, VertexScratch& s, ConcurrentUnionFind& components) {
  const std::size_t m = tris.size();
  const std::size_t size = v1 - v0;

  // Gather the block's corners (about 6 per vertex on a closed surface).
  s.gathered_vertex.clear();
  s.gathered_vertex.reserve(7 * size);
  s.gathered_corner.reserve(7 * size);
  s.gathered_corner.clear();
  for (std::size_t ch = 0; ch < chunks.size(); ++ch) {
    if (chunks[ch].lo > chunks[ch].hi || chunks[ch].hi < v0 || chunks[ch].lo >= v1) continue;
    const std::size_t end = std::min(m, (ch + 1) * kChunk);
    for (std::size_t f = ch * kChunk; f < end; ++f) {
      const Triangle& t = tris[f];
      if (!is_face(t, n)) continue;
      for (std::uint32_t c = 0; c < 3; ++c) {
        const std::size_t local = std::size_t(t[c]) - v0;  // wraps to huge below v0
        if (local < size) {
          s.gathered_vertex.push_back(std::uint32_t(local));
          s.gathered_corner.push_back(std::uint32_t(3 * f + c));
        }
      }
    }
  }

  // Counting sort by vertex.
  s.start.assign(size + 1, 0);
  for (std::uint32_t lv : s.gathered_vertex) ++s.start[lv + 1];
  for (std::size_t i = 0; i < size; ++i) s.start[i + 1] += s.start[i];
  s.corners.resize(s.gathered_corner.size());
  for (std::size_t i = 0; i < s.gathered_corner.size(); ++i) {
    s.corners[s.start[s.gathered_vertex[i]]++] = s.gathered_corner[i];
  }
  // start[i] is now the end of vertex i's corners, start[i - 1] its beginning.

  Counts& c = s.counts;
  for (std::size_t lv = 0; lv < size; ++lv) {
    const std::size_t begin = lv == 0 ? 0 : s.start[lv - 1];
    const std::size_t k = s.start[lv] - begin;
    if (k == 0) continue;
    ++c.referenced_vertices;
    const auto v = std::uint32_t(v0 + lv);

    s.next.resize(k);
    s.prev.resize(k);
    s.sigma.resize(k);
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint32_t corner = s.corners[begin + i];
      const Triangle& t = tris[corner / 3];
      const std::uint32_t at = corner % 3;
      s.next[i] = t[(at + 1) % 3];
      s.prev[i] = t[(at + 2) % 3];
    }

    if (k <= kFastFan && closed_oriented_fan(s.next.data(), s.prev.data(), s.sigma.data(), k)) {
      // k distinct neighbours, each edge used twice, in opposite directions.
      for (std::size_t i = 0; i < k; ++i) {
        if (s.next[i] > v) {
          ++c.edges;
          if (components.unite(v, s.next[i])) ++c.unions;
        }
      }
    } else {
      general_vertex(v, k, s, components);
    }
  }
}

// ---- C: boundary loops --------------------------------------------------

std::size_t count_boundary_loops(std::vector<std::array<std::uint32_t, 2>>& edges) {
  if (edges.empty()) return 0;
  std::vector<std::uint32_t> ids;
  ids.reserve(2 * edges.size());
  for (const auto& e : edges) {
    ids.push_back(e[0]);
    ids.push_back(e[1]);
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  auto local = [&](std::uint32_t v) { return std::uint32_t(std::lower_bound(ids.begin(), ids.end(), v) - ids.begin()); };
  LocalUnionFind uf;
  uf.reset(ids.size());
  std::size_t loops = ids.size();
  for (const auto& e : edges) {
    if (uf.unite(local(e[0]), local(e[1]))) --loops;
  }
  return loops;
}

// ---- D: coincident vertices ---------------------------------------------

std::uint64_t coordinate_bits(double x) {
  if (x == 0.0) x = 0.0;  // -0.0 equals 0.0: give them one bit pattern
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

std::uint64_t mix(std::uint64_t x) {  // splitmix64 finaliser
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ULL;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebULL;
  x ^= x >> 31;
  return x;
}

// Equal positions (as ==) have equal hashes. Pass 1 stores a 32-bit hash per
// vertex in `words` (0 marks a NaN position, which equals nothing). Pass 2:
// each bucket (the hash's top bits) is gathered by one task, scanning the
// compact hash array, into a reused buffer of (hash, vertex) keys, which a
// counting sort on further hash bits splits into short runs; within a run,
// keys of equal hash have their positions sorted by bit pattern and equal
// neighbours counted.
template <class PositionAt>
std::size_t count_coincident(std::size_t n, const PositionAt& position_at, std::atomic<std::uint32_t>* words) {
  if (n < 2) return 0;
  auto bits_of = [](const Vec3& p) {
    return std::array<std::uint64_t, 3>{coordinate_bits(p.x), coordinate_bits(p.y), coordinate_bits(p.z)};
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 14), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Vec3 p = position_at(i);
      std::uint32_t h = 0;
      if (!(std::isnan(p.x) || std::isnan(p.y) || std::isnan(p.z))) {
        const auto b = bits_of(p);
        h = std::uint32_t(mix(b[0] + mix(b[1] + mix(b[2]))) >> 32);
        h += h == 0 ? 1 : 0;
      }
      words[i].store(h, std::memory_order_relaxed);
    }
  });

  unsigned bucket_bits = 0;
  while ((std::size_t(1) << bucket_bits) < block_count_for(n)) ++bucket_bits;
  const std::size_t buckets = std::size_t(1) << bucket_bits;
  const std::size_t expected = n / buckets + n / (4 * buckets) + 64;

  struct Buffers {
    std::vector<std::uint64_t> keys, sorted;
    std::vector<std::uint32_t> start;
    std::vector<std::array<std::uint64_t, 3>> group;
  };
  tbb::enumerable_thread_specific<Buffers> buffers;
  tbb::combinable<std::size_t> coincident([] { return std::size_t(0); });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, buckets, 1), [&](const auto& r) {
    Buffers& b = buffers.local();
    std::size_t& count = coincident.local();
    b.keys.reserve(expected);
    for (std::size_t bucket = r.begin(); bucket != r.end(); ++bucket) {
      b.keys.clear();
      for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t h = words[i].load(std::memory_order_relaxed);
        if (h == 0 || (bucket_bits > 0 && (h >> (32 - bucket_bits)) != bucket)) continue;
        b.keys.push_back((std::uint64_t(h) << 32) | i);
      }
      // The hashes are uniform: a counting sort on the next bits splits the
      // bucket into runs of a few keys, equal hashes always in the same run.
      unsigned sub_bits = 0;
      while (sub_bits < 32 - bucket_bits && (std::size_t(4) << sub_bits) < b.keys.size()) ++sub_bits;
      const unsigned shift = 64 - bucket_bits - sub_bits;  // in [32, 63] when sub_bits > 0
      const std::uint64_t mask = (std::uint64_t(1) << sub_bits) - 1;
      auto run_of = [&](std::uint64_t k) { return sub_bits == 0 ? std::size_t(0) : std::size_t((k >> shift) & mask); };
      b.start.assign((std::size_t(1) << sub_bits) + 1, 0);
      for (std::uint64_t k : b.keys) ++b.start[run_of(k) + 1];
      for (std::size_t i = 1; i < b.start.size(); ++i) b.start[i] += b.start[i - 1];
      b.sorted.resize(b.keys.size());
      for (std::uint64_t k : b.keys) b.sorted[b.start[run_of(k)]++] = k;
      // start[s] is now the end of run s.
      std::size_t begin = 0;
      for (std::size_t run = 0; run + 1 < b.start.size(); ++run) {
        const std::size_t end = b.start[run];
        if (end - begin > 1) {
          std::sort(b.sorted.begin() + std::ptrdiff_t(begin), b.sorted.begin() + std::ptrdiff_t(end));
          for (std::size_t i = begin; i < end;) {
            std::size_t j = i + 1;
            while (j < end && (b.sorted[j] >> 32) == (b.sorted[i] >> 32)) ++j;
            if (j - i > 1) {
              b.group.clear();
              for (std::size_t q = i; q < j; ++q) b.group.push_back(bits_of(position_at(b.sorted[q] & 0xffffffffULL)));
              std::sort(b.group.begin(), b.group.end());
              for (std::size_t q = 1; q < b.group.size(); ++q) count += b.group[q] == b.group[q - 1] ? 1 : 0;
            }
            i = j;
          }
        }
        begin = end;
      }
    }
  });
  return coincident.combine(std::plus<>());
}

// ---- all of it ----------------------------------------------------------

template <class PositionAt>
MeshMeasures measure(std::size_t n, const PositionAt& position_at, const MeshBuffer<Triangle>& tris,
                     const ProgressCallback& progress = {}) {
  auto tell = [&](double fraction) {
    if (progress) progress(fraction);
  };
  const std::size_t m = tris.size();
  if (n > std::size_t(std::numeric_limits<std::uint32_t>::max())) {
    throw std::length_error("measure_mesh: 2^32 vertices or more");
  }
  if (m > (std::size_t(std::numeric_limits<std::uint32_t>::max()) - 1) / 3) {
    throw std::length_error("measure_mesh: more than (2^32 - 1) / 3 triangles");
  }

  MeshMeasures out;
  out.vertices = n;
  out.triangles = m;

  // Reference point for the volume: centre of the finite vertices' box.
  const Box3 box = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1 << 14), Box3{},
      [&](const auto& r, Box3 b) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const Vec3 p = position_at(i);
          if (finite(p)) b.expand(p);
        }
        return b;
      },
      [](const Box3& a, const Box3& b) { return Box3::merge(a, b); });
  const Vec3 centre = box.empty() ? Vec3(0.0) : box.center();

  // A.
  std::vector<ChunkInfo> chunks((m + kChunk - 1) / kChunk);
  tbb::combinable<Counts> triangle_counts;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, chunks.size(), 4), [&](const auto& r) {
    Counts& c = triangle_counts.local();
    for (std::size_t ch = r.begin(); ch != r.end(); ++ch) {
      ChunkInfo info;
      const std::size_t end = std::min(m, (ch + 1) * kChunk);
      for (std::size_t f = ch * kChunk; f < end; ++f) {
        const Triangle& t = tris[f];
        if (t[0] >= n || t[1] >= n || t[2] >= n) {
          ++c.invalid_triangles;
          continue;
        }
        if (!is_face(t, n)) {  // a repeated index: degenerate, no area, no volume
          ++c.degenerate_triangles;
          continue;
        }
        const Vec3 p0 = position_at(t[0]), p1 = position_at(t[1]), p2 = position_at(t[2]);
        const Vec3 e1 = p1 - p0, e2 = p2 - p0, e3 = p2 - p1;
        const double cross_length = glm::length(glm::cross(e1, e2));
        const double longest2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
        info.area += 0.5 * cross_length;
        info.volume += glm::dot(p0 - centre, glm::cross(p1 - centre, p2 - centre));
        if (!(cross_length > kDegenerateTolerance * longest2)) ++c.degenerate_triangles;
        ++c.faces;
        info.lo = std::min({info.lo, t[0], t[1], t[2]});
        info.hi = std::max({info.hi, t[0], t[1], t[2]});
      }
      chunks[ch] = info;
    }
  });
  for (const ChunkInfo& info : chunks) {
    out.area += info.area;
    out.volume += info.volume;
  }
  out.volume /= 6.0;
  tell(0.2);

  // B. One word per vertex: the union-find's parents, later the hashes of D.
  std::unique_ptr<std::atomic<std::uint32_t>[]> words(new std::atomic<std::uint32_t>[std::max<std::size_t>(n, 1)]);
  ConcurrentUnionFind components(words.get(), n);
  tbb::enumerable_thread_specific<VertexScratch> scratch;
  const std::size_t blocks = vertex_block_count(n);
  const std::size_t block_size = (n + blocks - 1) / std::max<std::size_t>(1, blocks);
  std::atomic<std::size_t> blocks_done{0};
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks, 1), [&](const auto& r) {
    VertexScratch& s = scratch.local();
    for (std::size_t b = r.begin(); b != r.end(); ++b) {
      const std::size_t v0 = std::min(n, b * block_size), v1 = std::min(n, v0 + block_size);
      if (v0 < v1) process_block(v0, v1, tris, n, chunks, s, components);
      tell(0.2 + 0.6 * double(blocks_done.fetch_add(1, std::memory_order_relaxed) + 1) / double(blocks));
    }
  });

  Counts total = triangle_counts.combine([](Counts a, const Counts& b) { return a += b; });
  std::vector<std::array<std::uint32_t, 2>> boundary;
  for (VertexScratch& s : scratch) {
    total += s.counts;
    boundary.insert(boundary.end(), s.boundary.begin(), s.boundary.end());
  }
  out.edges = total.edges;
  out.boundary_edges = total.boundary_edges;
  out.non_manifold_edges = total.non_manifold_edges;
  out.inconsistent_edges = total.inconsistent_edges;
  out.non_manifold_vertices = total.non_manifold_vertices;
  out.isolated_vertices = n - total.referenced_vertices;
  out.degenerate_triangles = total.degenerate_triangles;
  out.invalid_triangles = total.invalid_triangles;
  out.euler = static_cast<long long>(total.referenced_vertices) - static_cast<long long>(total.edges) +
              static_cast<long long>(total.faces);
  out.components = total.referenced_vertices - total.unions;

  // C, D.
  out.boundary_loops = count_boundary_loops(boundary);
  out.coincident_vertices = count_coincident(n, position_at, words.get());
  tell(1.0);
  return out;
}

}  // namespace

MeshMeasures measure_mesh(const IndexedMesh& mesh, const ProgressCallback& progress) {
  const MeshBuffer<Vec3f>& positions = mesh.positions;
  return measure(
      positions.size(), [&](std::size_t i) { return Vec3(positions[i]); }, mesh.triangles, progress);
}

MeshMeasures measure_mesh(const TriMesh& mesh) {
  if (mesh.has_vertex_status() || mesh.has_face_status()) return measure_mesh(to_indexed(mesh));

  const std::size_t nf = mesh.n_faces();
  MeshBuffer<Triangle> tris(nf);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, nf, 1 << 14), [&](const auto& r) {
    for (std::size_t f = r.begin(); f != r.end(); ++f) {
      auto h = mesh.halfedge_handle(OpenMesh::FaceHandle(int(f)));
      for (VertexId& c : tris[f]) {
        c = VertexId(mesh.to_vertex_handle(h).idx());
        h = mesh.next_halfedge_handle(h);
      }
    }
  });
  const TriMesh::Point* points = mesh.points();
  return measure(
      mesh.n_vertices(), [points](std::size_t i) { return Vec3(points[i][0], points[i][1], points[i][2]); }, tris);
}

}  // namespace isomesh
