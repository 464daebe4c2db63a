// Topology-correct marching cubes: per cell, the mesh is topologically
// equivalent to the isosurface of the trilinear interpolant of its samples.
//
// Faces: an ambiguous face (corners alternate inside/outside) joins its inside
// corners exactly when the bilinear interpolant's saddle value is inside
// (the asymptotic decider, Nielson & Hamann 1991). Both cells sharing a face
// compute the same value from the same samples in the same order, so the mesh
// stays crack-free.
//
// Interior: the boundary loops fixed by the faces bound either disks or, in a
// cell with two or more loops, possibly a tube joining two of them (the
// tunnels of Chernyaev's cases 4, 6, 7, 10, 12 and 13). A tube needs an interior
// critical point of the trilinear interpolant. The cell is split at the
// coordinates of its interior critical points (at most two); every sub-block then
// holds no critical point inside, so its surface is disks bounded by its
// face-decided loops (Carr, "(No) More Marching Cubes", splits cells the same
// way). Gluing the sub-blocks' loops tells which of the cell's loops belong to
// one surface component: a component with two loops is a tube, meshed as two
// cuffs that join each loop to a waist ring of vertices inside the cell
// (tube_cuffs); all other loops are meshed as disks.
#include "isomesh/mesher/marching_cubes_33.h"

#include "cell_extractor.h"
#include "isomesh/mesher/mc_table.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <cstdint>
#include <vector>

namespace isomesh {
namespace {

constexpr int kMaxLoops = 4;

// The loops of one (case, joined faces) pair, with a disk triangulation of each.
struct LoopSet {
  std::uint8_t loop_count = 0;
  std::array<std::uint8_t, kMaxLoops + 1> loop_begin{};  // into loop_edges
  std::array<std::int8_t, 12> loop_edges{};
  std::array<std::uint8_t, kMaxLoops + 1> tri_begin{};  // triangles, into tri_edges / 3
  std::array<std::int8_t, 3 * 12> tri_edges{};
  // Loops whose triangulation would need a diagonal lying in a cube face (a
  // joined face can leave no other choice): meshed as a fan around a vertex
  // inside the cell instead, so that the neighbour cannot share that edge.
  std::uint8_t needs_centre = 0;
};

class LoopTable {
 public:
  LoopTable() : sets_(256 * 64) {
    for (int cs = 0; cs < 256; ++cs) {
      ambiguous_[std::size_t(cs)] = std::uint8_t(mc::ambiguous_faces(cs));
      // Every subset of the ambiguous faces may be joined.
      const unsigned amb = ambiguous_[std::size_t(cs)];
      for (unsigned sub = amb;; sub = (sub - 1) & amb) {
        build(cs, sub);
        if (sub == 0) break;
      }
      const LoopSet& plain = get(cs, 0);
      needs_values_[std::size_t(cs)] = std::uint8_t(amb != 0 || plain.loop_count >= 2 || plain.needs_centre != 0);
      plain_triangles_[std::size_t(cs)] = plain.tri_begin[plain.loop_count];
      if (!needs_values_[std::size_t(cs)]) {
        const int n = 3 * plain.tri_begin[plain.loop_count];
        if (n > int(plain_edges_[0].size())) throw std::logic_error("mc33: a plain case with more triangles than expected");
        std::copy_n(plain.tri_edges.begin(), n, plain_edges_[std::size_t(cs)].begin());
      }
    }
  }
  unsigned ambiguous(int cs) const { return ambiguous_[std::size_t(cs)]; }
  const LoopSet& get(int cs, unsigned joined) const { return sets_[std::size_t(cs * 64) + joined]; }
  // Per case, in 256-byte arrays that stay in cache (the loop sets take 1.5 MB,
  // and every active cell asks): does it look at its samples (an ambiguous
  // face, or several loops that a tube might join), and its triangle count
  // when it does not.
  bool needs_values(int cs) const { return needs_values_[std::size_t(cs)] != 0; }
  std::uint32_t plain_triangle_count(int cs) const { return plain_triangles_[std::size_t(cs)]; }
  // The triangles of a case that does not look at its samples.
  const std::int8_t* plain_edges(int cs) const { return plain_edges_[std::size_t(cs)].data(); }

 private:
  void build(int cs, unsigned joined) {
    LoopSet& s = sets_[std::size_t(cs * 64) + joined];
    const auto loops = mc::trace_loops(cs, joined);
    if (loops.size() > kMaxLoops) throw std::logic_error("mc33: more than 4 loops in a cell");
    int e = 0, t = 0;
    for (std::size_t l = 0; l < loops.size(); ++l) {
      s.loop_begin[l] = std::uint8_t(e);
      s.tri_begin[l] = std::uint8_t(t);
      for (int edge : loops[l]) s.loop_edges[std::size_t(e++)] = std::int8_t(edge);
      const auto& loop = loops[l];
      for (const auto& tri : mc::triangulate_case_loop(cs, loop)) {
        for (int k = 0; k < 3; ++k) {
          s.tri_edges[std::size_t(3 * t + k)] = std::int8_t(tri[std::size_t(k)]);
          // A triangle side that is not a loop side is a diagonal.
          const int p = tri[std::size_t(k)], q = tri[std::size_t((k + 1) % 3)];
          const auto pi = std::find(loop.begin(), loop.end(), p) - loop.begin();
          const auto qi = std::find(loop.begin(), loop.end(), q) - loop.begin();
          const auto n = std::ptrdiff_t(loop.size());
          const bool side = (pi + 1) % n == qi || (qi + 1) % n == pi;
          if (!side && (mc::edge_faces(p) & mc::edge_faces(q)) != 0) s.needs_centre = std::uint8_t(s.needs_centre | (1u << l));
        }
        ++t;
      }
    }
    s.loop_count = std::uint8_t(loops.size());
    s.loop_begin[loops.size()] = std::uint8_t(e);
    s.tri_begin[loops.size()] = std::uint8_t(t);
  }

  std::vector<LoopSet> sets_;
  std::array<std::uint8_t, 256> ambiguous_{}, needs_values_{}, plain_triangles_{};
  std::array<std::array<std::int8_t, 15>, 256> plain_edges_{};
};

const LoopTable& loop_table() {
  static const LoopTable table;
  return table;
}

// Faces that join their inside corners: the bilinear saddle value is inside.
unsigned joined_faces(const double* g, unsigned ambiguous) {
  unsigned joined = 0;
  const auto& faces = mc::face_corners();
  for (unsigned f = 0; f < 6; ++f) {
    if (!((ambiguous >> f) & 1u)) continue;
    const auto& c = faces[f];
    const double a = g[c[0]], b = g[c[1]], cc = g[c[2]], d = g[c[3]];
    // a, cc on one side and b, d on the other: the denominator is not zero.
    const double saddle = (a * cc - b * d) / (a + cc - b - d);
    if (saddle >= 0.0) joined |= 1u << f;
  }
  return joined;
}

int case_of(const double* g) {
  int cs = 0;
  for (int c = 0; c < 8; ++c)
    if (g[c] >= 0.0) cs |= 1 << c;
  return cs;
}

// Trilinear interpolant f(u,v,w) = k0 + k1 u + k2 v + k3 w + k4 uv + k5 uw + k6 vw + k7 uvw.
struct Trilinear {
  double k[8];
  explicit Trilinear(const double* g) {
    k[0] = g[0];
    k[1] = g[1] - g[0];
    k[2] = g[2] - g[0];
    k[3] = g[4] - g[0];
    k[4] = g[0] - g[1] - g[2] + g[3];
    k[5] = g[0] - g[1] - g[4] + g[5];
    k[6] = g[0] - g[2] - g[4] + g[6];
    k[7] = -g[0] + g[1] + g[2] - g[3] + g[4] - g[5] - g[6] + g[7];
  }
  double operator()(double u, double v, double w) const {
    return k[0] + k[1] * u + k[2] * v + k[3] * w + k[4] * u * v + k[5] * u * w + k[6] * v * w + k[7] * u * v * w;
  }
};

// Interior critical points (gradient zero) of the trilinear interpolant inside
// the open unit cube. From f_u = 0 and f_v = 0: v = -(k1 + k5 w)/D and
// u = -(k2 + k6 w)/D with D = k4 + k7 w; f_w = 0 times D^2 is then a quadratic in w.
int interior_critical_points(const Trilinear& f, std::array<glm::dvec3, 2>& out) {
  const double* k = f.k;
  // Polynomials in w as (c0, c1, c2).
  const double d0 = k[4], d1 = k[7];
  const double p0 = k[2], p1 = k[6];  // u = -(p0 + p1 w) / D
  const double q0 = k[1], q1 = k[5];  // v = -(q0 + q1 w) / D
  // k3 D^2 - k5 (p) D - k6 (q) D + k7 p q = 0
  const double c2 = k[3] * d1 * d1 - k[5] * p1 * d1 - k[6] * q1 * d1 + k[7] * p1 * q1;
  const double c1 = 2.0 * k[3] * d0 * d1 - k[5] * (p0 * d1 + p1 * d0) - k[6] * (q0 * d1 + q1 * d0) + k[7] * (p0 * q1 + p1 * q0);
  const double c0 = k[3] * d0 * d0 - k[5] * p0 * d0 - k[6] * q0 * d0 + k[7] * p0 * q0;
  double roots[2];
  int nroots = 0;
  const double scale = std::abs(c0) + std::abs(c1) + std::abs(c2);
  if (scale == 0.0) return 0;
  if (std::abs(c2) <= 1e-14 * scale) {
    if (std::abs(c1) > 1e-14 * scale) roots[nroots++] = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc < 0.0) return 0;
    const double sq = std::sqrt(disc);
    // Numerically stable pair of roots.
    const double qq = -0.5 * (c1 + std::copysign(sq, c1));
    roots[nroots++] = qq / c2;
    if (qq != 0.0) roots[nroots++] = c0 / qq;
  }
  int n = 0;
  for (int r = 0; r < nroots; ++r) {
    const double w = roots[r];
    const double dd = d0 + d1 * w;
    if (!(w > 0.0 && w < 1.0) || dd == 0.0) continue;
    const double u = -(p0 + p1 * w) / dd, v = -(q0 + q1 * w) / dd;
    if (u > 0.0 && u < 1.0 && v > 0.0 && v < 1.0) out[std::size_t(n++)] = glm::dvec3(u, v, w);
  }
  return n;
}

struct UnionFind {
  std::array<std::uint8_t, 3 * 64> parent;
  UnionFind() {
    for (std::size_t n = 0; n < parent.size(); ++n) parent[n] = std::uint8_t(n);
  }
  int find(int x) {
    while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[parent[std::size_t(x)]];
    return x;
  }
  void join(int a, int b) { parent[std::size_t(find(a))] = std::uint8_t(find(b)); }
};

// Which surface component each of the cell's loops belongs to (component ids
// are arbitrary but equal for loops of one component).
void loop_components(const double* g, const LoopSet& loops, const std::array<glm::dvec3, 2>& crit, int ncrit,
                     std::array<int, kMaxLoops>& component) {
  const Trilinear f(g);
  // Split coordinates per axis: 0, the critical points' coordinates, 1.
  std::array<std::array<double, 4>, 3> cut{};
  std::array<int, 3> ncut{};
  for (int a = 0; a < 3; ++a) {
    std::array<double, 4>& c = cut[std::size_t(a)];
    int n = 0;
    c[std::size_t(n++)] = 0.0;
    for (int p = 0; p < ncrit; ++p) c[std::size_t(n++)] = crit[std::size_t(p)][a];
    c[std::size_t(n++)] = 1.0;
    std::sort(c.begin(), c.begin() + n);
    n = int(std::unique(c.begin(), c.begin() + n) - c.begin());
    ncut[std::size_t(a)] = n;
  }
  const int nx = ncut[0], ny = ncut[1], nz = ncut[2];
  auto node = [&](int i, int j, int k) { return i + 4 * (j + 4 * k); };
  std::array<double, 64> value{};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) value[std::size_t(node(i, j, k))] = f(cut[0][std::size_t(i)], cut[1][std::size_t(j)], cut[2][std::size_t(k)]);
  // Sub-edge id: axis * 64 + lower node.
  auto edge_id = [&](int i, int j, int k, int local_edge) {
    const auto ec = mc::edge_corners(local_edge);
    const int c = ec[0];
    return (local_edge / 4) * 64 + node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
  };
  const LoopTable& table = loop_table();
  UnionFind uf;
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        double sub[8];
        for (int c = 0; c < 8; ++c) sub[c] = value[std::size_t(node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1)))];
        const int cs = case_of(sub);
        if (cs == 0 || cs == 255) continue;
        const LoopSet& s = table.get(cs, joined_faces(sub, table.ambiguous(cs)));
        for (int l = 0; l < s.loop_count; ++l) {
          const int first = edge_id(i, j, k, s.loop_edges[s.loop_begin[std::size_t(l)]]);
          for (int e = s.loop_begin[std::size_t(l)] + 1; e < s.loop_begin[std::size_t(l + 1)]; ++e)
            uf.join(first, edge_id(i, j, k, s.loop_edges[std::size_t(e)]));
        }
      }
  // A cell edge is one straight run of sub-edges on which f is linear: exactly
  // one of them changes sign.
  auto cell_edge_id = [&](int e) {
    const auto ec = mc::edge_corners(e);
    const int axis = e / 4;
    int idx[3] = {(ec[0] & 1) ? nx - 1 : 0, ((ec[0] >> 1) & 1) ? ny - 1 : 0, ((ec[0] >> 2) & 1) ? nz - 1 : 0};
    const int n = ncut[std::size_t(axis)];
    for (int s = 0; s + 1 < n; ++s) {
      idx[axis] = s;
      const double v0 = value[std::size_t(node(idx[0], idx[1], idx[2]))];
      idx[axis] = s + 1;
      const double v1 = value[std::size_t(node(idx[0], idx[1], idx[2]))];
      if ((v0 >= 0.0) != (v1 >= 0.0)) {
        idx[axis] = s;
        return axis * 64 + node(idx[0], idx[1], idx[2]);
      }
    }
    return -1;
  };
  for (int l = 0; l < loops.loop_count; ++l) {
    const int id = cell_edge_id(loops.loop_edges[loops.loop_begin[std::size_t(l)]]);
    component[std::size_t(l)] = id < 0 ? -1 - l : uf.find(id);
  }
}

glm::dvec3 crossing_point(const double* g, int e) {
  const auto ec = mc::edge_corners(e);
  const glm::dvec3 a(ec[0] & 1, (ec[0] >> 1) & 1, (ec[0] >> 2) & 1), b(ec[1] & 1, (ec[1] >> 1) & 1, (ec[1] >> 2) & 1);
  const double t = g[ec[0]] / (g[ec[0]] - g[ec[1]]);
  return a + t * (b - a);
}

// Vertices made inside a cell are pulled a fifth of the way to its centre: a
// one-to-one map, so distinct points stay distinct, and none lies on a face
// where a neighbouring cell's vertex could coincide with it.
glm::dvec3 keep_inside(const glm::dvec3& p) { return 0.8 * p + glm::dvec3(0.1); }

// The last resort for a tube when tube_cuffs finds no centre and axis (not
// reached where it was counted, with a counter since removed: the 10 240
// embedded cells with the border outside; its strips can cross themselves).
// A tube joining loop A (kept in its winding) and loop B (walked against its
// winding), which makes the tube's orientation agree with both loops. Over
// every starting pair, a dynamic programme picks the strip of chords between
// the loops with the fewest chords between two points on one cube face (which
// keeps the ring vertices placed on the chords away from the faces), then the
// best worst triangle; the strip is then split around a ring of vertices.
int tube_strip(const double* g, const std::int8_t* la, int na, const std::int8_t* lb, int nb, std::int8_t* out,
               detail::CellExtras& extras) {
  std::array<glm::dvec3, 12> pa, pb;
  for (int n = 0; n < na; ++n) pa[std::size_t(n)] = crossing_point(g, la[n]);
  for (int n = 0; n < nb; ++n) pb[std::size_t(n)] = crossing_point(g, lb[n]);
  auto in_face = [&](int a, int b) { return (mc::edge_faces(la[a]) & mc::edge_faces(lb[b])) != 0 ? 1 : 0; };
  auto quality = [](const glm::dvec3& p, const glm::dvec3& q, const glm::dvec3& r) {
    const double e = glm::dot(q - p, q - p) + glm::dot(r - q, r - q) + glm::dot(p - r, p - r);
    return e > 0.0 ? glm::length(glm::cross(q - p, r - p)) / e : 0.0;
  };
  struct Score {
    int in_faces = 1 << 20;
    double worst = -1.0;
    bool better_than(const Score& o) const { return in_faces != o.in_faces ? in_faces < o.in_faces : worst > o.worst; }
  };
  Score best_total;
  int best_start = 0;
  std::array<std::array<Score, 13>, 13> dp;
  std::array<std::array<std::uint8_t, 13>, 13> from_a{};
  std::array<std::array<std::uint8_t, 13>, 13> best_from{};
  for (int start = 0; start < nb; ++start) {
    auto bq = [&](int j) { return ((start - j) % nb + nb) % nb; };
    // dp[i][j]: best strip having advanced i steps on A and j on B; the chord
    // (a_{i mod na}, b_{bq(j)}) closes it.
    for (auto& row : dp) row.fill(Score{});
    dp[0][0] = Score{in_face(0, bq(0)), 2.0};
    // The strip starts with a step on A and ends with a step on B (every strip
    // can be rotated so), and never finishes A before starting on B: then no
    // chord is used twice and the strip is a proper annulus.
    for (int i = 0; i <= na; ++i)
      for (int j = 0; j <= nb; ++j) {
        if (i == 0 || (i == na && j == 0)) continue;
        Score s;
        bool via_a = false;
        if (i > 0 && !(i == na && j == nb)) {
          const Score& prev = dp[std::size_t(i - 1)][std::size_t(j)];
          const Score c{prev.in_faces + ((i == na && j == nb) ? 0 : in_face(i % na, bq(j))),
                        std::min(prev.worst, quality(pa[std::size_t((i - 1) % na)], pa[std::size_t(i % na)], pb[std::size_t(bq(j))]))};
          if (c.better_than(s)) {
            s = c;
            via_a = true;
          }
        }
        if (j > 0 && !(i == na && j == 1)) {
          const Score& prev = dp[std::size_t(i)][std::size_t(j - 1)];
          const Score c{prev.in_faces + ((i == na && j == nb) ? 0 : in_face(i % na, bq(j))),
                        std::min(prev.worst, quality(pb[std::size_t(bq(j))], pb[std::size_t(bq(j - 1))], pa[std::size_t(i % na)]))};
          if (c.better_than(s)) {
            s = c;
            via_a = false;
          }
        }
        dp[std::size_t(i)][std::size_t(j)] = s;
        from_a[std::size_t(i)][std::size_t(j)] = via_a;
      }
    if (dp[std::size_t(na)][std::size_t(nb)].better_than(best_total)) {
      best_total = dp[std::size_t(na)][std::size_t(nb)];
      best_start = start;
      best_from = from_a;
    }
  }
  // Walk back from (na, nb) and emit in forward order.
  auto bq = [&](int j) { return ((best_start - j) % nb + nb) % nb; };
  std::array<bool, 24> steps_a{};
  int nsteps = 0;
  for (int i = na, j = nb; i > 0 || j > 0; ++nsteps) {
    const bool a = best_from[std::size_t(i)][std::size_t(j)];
    steps_a[std::size_t(na + nb - 1 - nsteps)] = a;
    if (a) --i;
    else --j;
  }
  // Each chord of the strip gets a ring vertex inside the cell, halfway
  // between the chord's midpoint and the loops' centre, and each strip
  // triangle becomes three around it: the tube then has no edge between two points on the cell's faces, so
  // nothing it uses can be used by the neighbouring cell.
  const int chords = na + nb;
  const Trilinear f(g);
  glm::dvec3 centre(0.0);
  for (int n = 0; n < na; ++n) centre += pa[std::size_t(n)];
  for (int n = 0; n < nb; ++n) centre += pb[std::size_t(n)];
  centre /= double(na + nb);
  const int ring = 12 + extras.count;
  {
    int i = 0, j = 0;
    for (int step = 0; step < chords; ++step) {
      // (A hair towards the chord's A end keeps ring vertices of symmetric
      // configurations, whose chords share midpoints, apart.)
      const glm::dvec3 p0 = 0.25 * (pa[std::size_t(i % na)] + pb[std::size_t(bq(j))]) + 0.5 * centre;
      const glm::dvec3 p = p0 + 1e-3 * (pa[std::size_t(i % na)] - p0);
      extras.position[std::size_t(extras.count++)] = keep_inside(p);
      if (steps_a[std::size_t(step)]) ++i;
      else ++j;
    }
  }
  auto m = [&](int step) { return std::int8_t(ring + step % chords); };
  auto emit = [&](int t, std::int8_t p, std::int8_t q, std::int8_t r) {
    out[3 * t] = p;
    out[3 * t + 1] = q;
    out[3 * t + 2] = r;
  };
  int i = 0, j = 0, t = 0;
  for (int step = 0; step < chords; ++step) {
    if (steps_a[std::size_t(step)]) {
      // (a_i, a_i+1, b) split along m_step -> m_step+1.
      const std::int8_t a0 = la[i % na], a1 = la[(i + 1) % na], b0 = lb[bq(j)];
      emit(t++, a0, a1, m(step + 1));
      emit(t++, a0, m(step + 1), m(step));
      emit(t++, m(step), m(step + 1), b0);
      ++i;
    } else {
      // (b_next, b_cur, a) split along m_step -> m_step+1.
      const std::int8_t bn = lb[bq(j + 1)], bc = lb[bq(j)], a0 = la[i % na];
      emit(t++, bn, bc, m(step));
      emit(t++, bn, m(step), m(step + 1));
      emit(t++, m(step), a0, m(step + 1));
      ++j;
    }
  }
  return t;
}

// A tube as two cuffs around a waist ring on the interpolant's own surface.
// The ring lies in a plane through a centre c, normal to an axis: best, c is
// the interior critical point at the tube's neck and the axis its Hessian's
// (neck_axis). The ring's vertices are where rays from c in that plane first
// cross the surface (just inside the cell's face where a ray finds none).
// Each loop is joined to the ring by a strip merged by angle around the axis.
// A candidate (c, axis) is taken only if loop A lies strictly on one side of
// the plane and loop B on the other and each loop turns monotonically around
// the axis: the cuffs then lie in opposite half-spaces and each advances
// around the axis, which keeps them from crossing each other or themselves
// (the topology tests confirm it with CGAL). No cuff edge joins two points on
// the cell's faces, so no edge can be shared with a neighbouring cell.
// Returns the triangle count, or -1 if no candidate passes.
constexpr int kRingVertices = 8;

// The axis of a tube's neck at interior critical point c: the Hessian of a
// trilinear has a zero diagonal, so its eigenvalues sum to zero and one of
// them has the sign no other has. A neck of the inside (f(c) > 0) curves up
// along the tube and down across it: the lone eigenvalue is positive, and
// det H = product of the eigenvalues > 0; for a neck of the outside both
// signs flip. The axis is the lone eigenvalue's eigenvector. False if c is
// not such a neck.
bool neck_axis(const Trilinear& f, const glm::dvec3& c, glm::dvec3& axis) {
  const double* k = f.k;
  const double a = k[4] + k[7] * c.z, b = k[5] + k[7] * c.y, d = k[6] + k[7] * c.x;  // f_uv, f_uw, f_vw
  const double fc = f(c.x, c.y, c.z);
  const double det = 2.0 * a * b * d, p = a * a + b * b + d * d;
  if (!(p > 0.0) || det == 0.0 || (det > 0.0) != (fc > 0.0)) return false;
  // Roots of l^3 - p l - det = 0 (trigonometric form); the lone-sign one is
  // the largest in magnitude, with the sign of det.
  const double r = 2.0 * std::sqrt(p / 3.0);
  const double phase = std::acos(std::clamp(1.5 * det / p * std::sqrt(3.0 / p), -1.0, 1.0)) / 3.0;
  const double lambda = det > 0.0 ? r * std::cos(phase) : r * std::cos(phase + 2.0 * M_PI / 3.0);
  const glm::dvec3 r0(-lambda, a, b), r1(a, -lambda, d), r2(b, d, -lambda);
  glm::dvec3 best = glm::cross(r0, r1);
  for (const glm::dvec3& v : {glm::cross(r0, r2), glm::cross(r1, r2)})
    if (glm::dot(v, v) > glm::dot(best, best)) best = v;
  const double len = glm::length(best);
  if (!(len > 1e-12 * p)) return false;
  axis = best / len;
  return true;
}

int tube_cuffs(const double* g, const std::int8_t* la, int na, const std::int8_t* lb, int nb, const std::array<glm::dvec3, 2>& crit,
               int ncrit, std::int8_t* out, detail::CellExtras& extras) {
  if (extras.count + kRingVertices > detail::kMaxCellExtras) return -1;
  std::array<glm::dvec3, 12> pa, pb;
  glm::dvec3 ca(0.0), cb(0.0);
  for (int n = 0; n < na; ++n) ca += pa[std::size_t(n)] = crossing_point(g, la[n]);
  for (int n = 0; n < nb; ++n) cb += pb[std::size_t(n)] = crossing_point(g, lb[n]);
  ca /= double(na);
  cb /= double(nb);
  const Trilinear f(g);
  glm::dvec3 e1, e2;
  auto angle = [&](const glm::dvec3& p, const glm::dvec3& c) { return std::atan2(glm::dot(p - c, e2), glm::dot(p - c, e1)); };
  // Angles of a loop's vertices around the axis through c, unwrapped and
  // signed so that they increase; false unless the loop turns once, strictly
  // monotonically, around the axis.
  auto loop_angles = [&](const std::array<glm::dvec3, 12>& p, int n, const glm::dvec3& c, std::array<double, 13>& phi, int& sense) {
    double total = 0.0;
    std::array<double, 12> step{};
    for (int i = 0; i < n; ++i) {
      double d = angle(p[std::size_t((i + 1) % n)], c) - angle(p[std::size_t(i)], c);
      if (d > M_PI) d -= 2.0 * M_PI;
      if (d < -M_PI) d += 2.0 * M_PI;
      step[std::size_t(i)] = d;
      total += d;
    }
    if (std::abs(std::abs(total) - 2.0 * M_PI) > 1e-6) return false;
    sense = total > 0.0 ? 1 : -1;
    phi[0] = 0.0;
    for (int i = 0; i < n; ++i) {
      if (!(sense * step[std::size_t(i)] > 1e-9)) return false;
      phi[std::size_t(i + 1)] = phi[std::size_t(i)] + sense * step[std::size_t(i)];
    }
    return true;
  };
  // One (centre, axis) candidate: -1 unless the loops lie on opposite sides
  // of the plane through the centre and each turns monotonically around the
  // axis, in opposite senses.
  auto try_candidate = [&](const glm::dvec3& c, glm::dvec3 axis) -> int {
    if (glm::dot(cb - ca, axis) < 0.0) axis = -axis;
    const glm::dvec3 helper = std::abs(axis.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    e1 = glm::normalize(glm::cross(axis, helper));
    e2 = glm::cross(axis, e1);
    for (int n = 0; n < na; ++n)
      if (!(glm::dot(pa[std::size_t(n)] - c, axis) < -1e-6)) return -1;
    for (int n = 0; n < nb; ++n)
      if (!(glm::dot(pb[std::size_t(n)] - c, axis) > 1e-6)) return -1;
    std::array<double, 13> phi_a{}, phi_b{};
    int sense_a = 0, sense_b = 0;
    if (!loop_angles(pa, na, c, phi_a, sense_a) || !loop_angles(pb, nb, c, phi_b, sense_b) || sense_a == sense_b) return -1;
    const double fc = f(c.x, c.y, c.z);
    // The ring: on each ray, the first crossing of the surface inside the cell.
    std::array<glm::dvec3, kRingVertices> ring;
    for (int r = 0; r < kRingVertices; ++r) {
      const double theta = 2.0 * M_PI * r / kRingVertices;
      const glm::dvec3 d = std::cos(theta) * e1 + std::sin(theta) * e2;
      double exit = 1e300;
      for (int a = 0; a < 3; ++a) {
        if (d[a] > 1e-12) exit = std::min(exit, (1.0 - c[a]) / d[a]);
        if (d[a] < -1e-12) exit = std::min(exit, -c[a] / d[a]);
      }
      constexpr int kSteps = 16;
      double lo = 0.0, hi = -1.0;
      for (int s2 = 1; s2 <= kSteps; ++s2) {
        const double t = exit * s2 / kSteps;
        const glm::dvec3 q = c + t * d;
        if ((f(q.x, q.y, q.z) > 0.0) != (fc > 0.0)) {
          hi = t;
          break;
        }
        lo = t;
      }
      if (hi < 0.0) {
        // No crossing before the cell's face (the centre is not inside the
        // tube, or the waist leaves the cell): the ring vertex stays just
        // inside the face, off the surface; the cuffs stay embedded.
        ring[std::size_t(r)] = c + 0.98 * exit * d;
        continue;
      }
      for (int it = 0; it < 24; ++it) {
        const double mid = 0.5 * (lo + hi);
        const glm::dvec3 q = c + mid * d;
        ((f(q.x, q.y, q.z) > 0.0) == (fc > 0.0) ? lo : hi) = mid;
      }
      // Strictly inside the cell, so that no ring vertex lies on a face.
      ring[std::size_t(r)] = c + std::min(0.5 * (lo + hi), 0.98 * exit) * d;
    }
    const int base = 12 + extras.count;
    std::copy(ring.begin(), ring.end(), extras.position.begin() + extras.count);
    extras.count += kRingVertices;
    int t = 0;
    // One cuff: the loop in its own winding, the ring in the loop's sense of
    // turning, merged by angle; winds like the loop's own disk would.
    auto cuff = [&](const std::int8_t* loop, const std::array<glm::dvec3, 12>& p, int n, const std::array<double, 13>& phi, int sense) {
      const double a0 = angle(p[0], c);
      // The ring vertex nearest in angle to the loop's first vertex, and the
      // ring's angles relative to it in the loop's sense.
      double best = 1e300;
      int j0 = 0;
      for (int r = 0; r < kRingVertices; ++r) {
        double d = sense * (2.0 * M_PI * r / kRingVertices - a0);
        d = std::remainder(d, 2.0 * M_PI);
        if (std::abs(d) < best) {
          best = std::abs(d);
          j0 = r;
        }
      }
      const double psi0 = std::remainder(sense * (2.0 * M_PI * j0 / kRingVertices - a0), 2.0 * M_PI);
      auto ring_id = [&](int m) { return std::int8_t(base + ((j0 + sense * m) % kRingVertices + kRingVertices) % kRingVertices); };
      auto psi = [&](int m) { return psi0 + 2.0 * M_PI * m / kRingVertices; };
      int i = 0, m = 0;
      while (i < n || m < kRingVertices) {
        const bool on_loop = m == kRingVertices || (i < n && phi[std::size_t(i + 1)] <= psi(m + 1));
        if (on_loop) {
          out[3 * t] = loop[i];
          out[3 * t + 1] = loop[(i + 1) % n];
          out[3 * t + 2] = ring_id(m);
          ++i;
        } else {
          out[3 * t] = loop[i % n];
          out[3 * t + 1] = ring_id(m + 1);
          out[3 * t + 2] = ring_id(m);
          ++m;
        }
        ++t;
      }
    };
    cuff(la, pa, na, phi_a, sense_a);
    cuff(lb, pb, nb, phi_b, sense_b);
    return t;
  };
  // Candidates, best first: each critical point with its neck axis; the
  // critical points and the centroids' midpoint with the axis between the
  // centroids, with the loops' area vector (Newell's; the loops face
  // opposite ways), and with the 13 directions of the cube's symmetry axes.
  int t = -1;
  for (int ci = 0; ci < ncrit && t < 0; ++ci) {
    glm::dvec3 axis;
    if (neck_axis(f, crit[std::size_t(ci)], axis)) t = try_candidate(crit[std::size_t(ci)], axis);
  }
  if (t >= 0) return t;
  glm::dvec3 area(0.0);
  for (int n = 0; n < na; ++n) area += glm::cross(pa[std::size_t(n)], pa[std::size_t((n + 1) % na)]);
  for (int n = 0; n < nb; ++n) area -= glm::cross(pb[std::size_t(n)], pb[std::size_t((n + 1) % nb)]);
  std::array<glm::dvec3, 15> axes{cb - ca, area};
  int naxes = 2;
  for (int x = -1; x <= 1; ++x)
    for (int y = -1; y <= 1; ++y)
      for (int z = -1; z <= 1; ++z)
        if (x > 0 || (x == 0 && y > 0) || (x == 0 && y == 0 && z > 0)) axes[std::size_t(naxes++)] = glm::dvec3(x, y, z);
  const std::array<glm::dvec3, 3> centres{crit[0], crit[1], 0.5 * (ca + cb)};
  for (int ai = 0; ai < naxes && t < 0; ++ai) {
    const double len = glm::length(axes[std::size_t(ai)]);
    if (!(len > 1e-9)) continue;
    for (int ci = 0; ci < 3 && t < 0; ++ci)
      if (ci >= ncrit && ci < 2) continue;
      else t = try_candidate(centres[std::size_t(ci)], axes[std::size_t(ai)] / len);
  }
  return t;
}

struct TopologyCells {
  const LoopTable& table = loop_table();

  bool needs_values(int cs) const { return table.needs_values(cs); }
  std::uint32_t triangle_count(int cs) const { return table.plain_triangle_count(cs); }
  const std::int8_t* plain_edges(int cs) const { return table.plain_edges(cs); }

  // For the cases that need values only.
  int triangles(int cs, const double* samples, std::int8_t* out, detail::CellExtras& extras) const {
    // Samples exactly at iso count as inside; for the interpolant's topology
    // they are raised by a hair, as if infinitesimally (the case index, and so
    // the vertices on edges, are unchanged).
    double g[8];
    double scale = 0.0;
    for (int c = 0; c < 8; ++c) scale = std::max(scale, std::abs(samples[c]));
    for (int c = 0; c < 8; ++c) g[c] = samples[c] == 0.0 ? 1e-9 * scale : samples[c];
    const unsigned amb = table.ambiguous(cs);
    const LoopSet& s = table.get(cs, joined_faces(g, amb));
    std::array<glm::dvec3, 2> crit{};
    const int ncrit = s.loop_count >= 2 ? interior_critical_points(Trilinear(g), crit) : 0;
    // Most cells: every loop a disk from the table (no tube is possible
    // without an interior critical point).
    if (ncrit == 0 && s.needs_centre == 0) {
      const int ntri = s.tri_begin[s.loop_count];
      std::copy_n(s.tri_edges.begin(), 3 * ntri, out);
      return ntri;
    }
    std::array<int, kMaxLoops> component{};
    for (int l = 0; l < kMaxLoops; ++l) component[std::size_t(l)] = -1 - l;
    if (ncrit > 0) loop_components(g, s, crit, ncrit, component);
    int t = 0;
    std::array<bool, kMaxLoops> done{};
    for (int l = 0; l < s.loop_count; ++l) {
      if (done[std::size_t(l)]) continue;
      int partner = -1, members = 0;
      for (int m = 0; m < s.loop_count; ++m)
        if (component[std::size_t(m)] == component[std::size_t(l)]) {
          if (m != l) partner = m;
          ++members;
        }
      if (members == 2) {
        done[std::size_t(partner)] = true;
        const int cuffs = tube_cuffs(g, &s.loop_edges[s.loop_begin[std::size_t(l)]], s.loop_begin[std::size_t(l + 1)] - s.loop_begin[std::size_t(l)],
                                     &s.loop_edges[s.loop_begin[std::size_t(partner)]],
                                     s.loop_begin[std::size_t(partner + 1)] - s.loop_begin[std::size_t(partner)], crit, ncrit, out + 3 * t, extras);
        if (cuffs >= 0) {
          t += cuffs;
          done[std::size_t(l)] = true;
          continue;
        }
        t += tube_strip(g, &s.loop_edges[s.loop_begin[std::size_t(l)]], s.loop_begin[std::size_t(l + 1)] - s.loop_begin[std::size_t(l)],
                        &s.loop_edges[s.loop_begin[std::size_t(partner)]],
                        s.loop_begin[std::size_t(partner + 1)] - s.loop_begin[std::size_t(partner)], out + 3 * t, extras);
      } else if ((s.needs_centre >> l) & 1u) {
        // A disk as a fan around a vertex at the loop's centroid.
        const int b = s.loop_begin[std::size_t(l)], n = s.loop_begin[std::size_t(l + 1)] - b;
        glm::dvec3 centre(0.0);
        for (int k = 0; k < n; ++k) centre += crossing_point(g, s.loop_edges[std::size_t(b + k)]);
        const std::int8_t c = std::int8_t(12 + extras.count);
        centre /= double(n);
        // A hair towards the loop's first point keeps the centres of two
        // loops of a symmetric configuration apart.
        centre += 1e-3 * (crossing_point(g, s.loop_edges[std::size_t(b)]) - centre);
        extras.position[std::size_t(extras.count++)] = keep_inside(centre);
        for (int k = 0; k < n; ++k) {
          out[3 * t] = s.loop_edges[std::size_t(b + k)];
          out[3 * t + 1] = s.loop_edges[std::size_t(b + (k + 1) % n)];
          out[3 * t + 2] = c;
          ++t;
        }
      } else {
        // A disk (more than two loops in one component does not occur for a
        // trilinear interpolant; disks keep the mesh closed if it ever did).
        for (int k = s.tri_begin[std::size_t(l)]; k < s.tri_begin[std::size_t(l + 1)]; ++k) {
          out[3 * t] = s.tri_edges[std::size_t(3 * k)];
          out[3 * t + 1] = s.tri_edges[std::size_t(3 * k + 1)];
          out[3 * t + 2] = s.tri_edges[std::size_t(3 * k + 2)];
          ++t;
        }
      }
      done[std::size_t(l)] = true;
    }
    return t;
  }
};

}  // namespace

IndexedMesh marching_cubes_33(const DenseVolume& volume, double iso, const MarchingCubesOptions& options) {
  const TopologyCells cells;
  return detail::CellExtractor<TopologyCells>(volume, iso, options, cells).run();
}

}  // namespace isomesh
