// Exact topological decisions on a cell's trilinear interpolant (cell_topology.h).
//
// Interior. The boundary loops fixed by the faces bound either disks or, in a
// cell with two or more loops, possibly a tube joining two of them (the
// tunnels of Chernyaev's cases 4, 6, 7, 10, 12 and 13). A tube needs an
// interior critical point of the trilinear interpolant. The cell is split at
// the coordinates of its interior critical points (at most two); every
// sub-block then holds no critical point inside, so its surface is disks
// bounded by its face-decided loops (Carr, "(No) More Marching Cubes", splits
// cells the same way). Gluing the sub-blocks' loops tells which of the cell's
// loops belong to one surface component.
//
// Every sign this takes is one of the tie rule's values (cell_topology.h): a
// sub-block's corner values, and its faces' saddle values, which on the
// cell's faces are the cell's own face saddles and on the cutting planes the
// critical values. One generic procedure computes them in a number type
// given as a parameter: first in interval arithmetic (CGAL's Interval_nt,
// which reports a sign it cannot certify), then, only where it cannot, in
// Q(sqrt(disc)) with exact rationals (CGAL's Sqrt_extension over Gmpq), where
// every coordinate and value is a + b sqrt(disc) and its sign is exact.
#include "cell_topology.h"

#include "isomesh/mesher/mc_table.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Sqrt_extension.h>

#include <cmath>
#include <cstdint>

namespace isomesh::detail {

int case_of(const double* g) {
  int cs = 0;
  for (int c = 0; c < 8; ++c)
    if (g[c] >= 0.0) cs |= 1 << c;
  return cs;
}

namespace {

// Exact sign of a c - b d for doubles: each product is p + e exactly (fma
// gives e), rounding is monotone, so p1 > p2 means a c > b d, and on p1 == p2
// the sign is that of e1 - e2 (a rounded difference keeps its sign). The
// extractor's samples (float - double) keep the products far from underflow.
// Antisymmetric in (a, c) <-> (b, d), so both cells sharing a face, which may
// list its corners from different starts, decide alike; also with infinite
// samples (inf * 0 and inf - inf count as 0).
int sign_of_ac_minus_bd(double a, double c, double b, double d) {
  const double p1 = a * c, p2 = b * d;
  if (std::isnan(p1) || std::isnan(p2)) return 0;
  if (p1 != p2) return p1 > p2 ? 1 : -1;
  const double e = std::fma(a, c, -p1) - std::fma(b, d, -p2);
  return e > 0.0 ? 1 : e < 0.0 ? -1 : 0;
}

// On an ambiguous face with diagonals a, c and b, d, one diagonal is inside
// and the other outside, so a + c - b - d is not zero and has the sign of
// the inside diagonal's side: the saddle is >= 0 when a c - b d is zero or
// has that sign.
bool saddle_inside(int sign_of_ac_minus_bd, bool ac_inside) {
  return sign_of_ac_minus_bd == 0 || (sign_of_ac_minus_bd > 0) == ac_inside;
}

}  // namespace

unsigned joined_faces(const double* g, unsigned ambiguous) {
  unsigned joined = 0;
  const auto& faces = mc::face_corners();
  for (unsigned f = 0; f < 6; ++f) {
    if (!((ambiguous >> f) & 1u)) continue;
    const auto& c = faces[f];
    const double a = g[c[0]], b = g[c[1]], cc = g[c[2]], d = g[c[3]];
    if (std::isnan(a) || std::isnan(b) || std::isnan(cc) || std::isnan(d)) continue;  // NaN is outside: separated
    if (saddle_inside(sign_of_ac_minus_bd(a, cc, b, d), a >= 0.0)) joined |= 1u << f;
  }
  return joined;
}

namespace {

// The coefficients of f = k0 + k1 u + k2 v + k3 w + k4 uv + k5 uw + k6 vw + k7 uvw
// from the corner samples s, in any number type.
template <typename T>
void trilinear_coefficients(const T* s, T* k) {
  k[0] = s[0];
  k[1] = s[1] - s[0];
  k[2] = s[2] - s[0];
  k[3] = s[4] - s[0];
  k[4] = s[0] - s[1] - s[2] + s[3];
  k[5] = s[0] - s[1] - s[4] + s[5];
  k[6] = s[0] - s[2] - s[4] + s[6];
  k[7] = s[1] + s[2] - s[3] + s[4] - s[5] - s[6] + s[7] - s[0];
}

}  // namespace

Trilinear::Trilinear(const double* g) { trilinear_coefficients(g, k); }

namespace {

// The two number types and what the procedure needs of them: a value from a
// double, the sign (the interval's throws CGAL::Uncertain_conversion_exception
// when it cannot tell), the square root of a positive value, and a double.
using Interval = CGAL::Interval_nt<false>;  // needs CGAL::Protect_FPU_rounding in scope
using Rational = CGAL::Gmpq;
using Surd = CGAL::Sqrt_extension<Rational, Rational, CGAL::Tag_true, CGAL::Tag_true>;

inline int sign(const Interval& x) { return int(CGAL::sign(x).make_certain()); }
inline int sign(const Surd& x) { return int(CGAL::sign(x)); }
Interval square_root(const Interval& x) { return CGAL::sqrt(x); }
// The discriminant is rational (made of the samples alone).
Surd square_root(const Surd& x) { return Surd(Rational(0), Rational(1), x.a0()); }
Interval number(double x, const Interval*) { return Interval(x); }
Surd number(double x, const Surd*) { return Surd(Rational(x)); }

template <typename NT>
NT num(double x) {
  return number(x, static_cast<const NT*>(nullptr));
}

template <typename NT>
struct TrilinearOf {
  NT k[8];
  explicit TrilinearOf(const double* g) {
    NT s[8];
    for (int c = 0; c < 8; ++c) s[c] = num<NT>(g[c]);
    trilinear_coefficients(s, k);
  }
};

template <typename NT>
using Point = std::array<NT, 3>;

template <typename NT>
bool strictly_inside_unit(const NT& x) {
  return sign(x) > 0 && sign(num<NT>(1.0) - x) > 0;
}

// Interior critical points (gradient zero) strictly inside the unit cube. From
// f_u = 0 and f_v = 0: v = -(k1 + k5 w)/D and u = -(k2 + k6 w)/D with
// D = k4 + k7 w; f_w = 0 times D^2 is then a quadratic in w. A double root is
// one point; where the quadratic vanishes identically, or D does at a root,
// the critical points are not isolated and none is counted (the face loops
// then bound disks).
template <typename NT>
int critical_points(const TrilinearOf<NT>& f, std::array<Point<NT>, 2>& out) {
  const NT* k = f.k;
  const NT &d0 = k[4], &d1 = k[7];
  const NT &p0 = k[2], &p1 = k[6];  // u = -(p0 + p1 w) / D
  const NT &q0 = k[1], &q1 = k[5];  // v = -(q0 + q1 w) / D
  // k3 D^2 - k5 P D - k6 Q D + k7 P Q = 0
  const NT c2 = k[3] * d1 * d1 - k[5] * p1 * d1 - k[6] * q1 * d1 + k[7] * p1 * q1;
  const NT c1 = num<NT>(2.0) * k[3] * d0 * d1 - k[5] * (p0 * d1 + p1 * d0) - k[6] * (q0 * d1 + q1 * d0) + k[7] * (p0 * q1 + p1 * q0);
  const NT c0 = k[3] * d0 * d0 - k[5] * p0 * d0 - k[6] * q0 * d0 + k[7] * p0 * q0;
  NT roots[2];
  int nroots = 0;
  if (sign(c2) == 0) {
    if (sign(c1) != 0) roots[nroots++] = -c0 / c1;
  } else {
    const NT disc = c1 * c1 - num<NT>(4.0) * c2 * c0;
    const int s = sign(disc);
    if (s < 0) return 0;
    const NT twice = num<NT>(2.0) * c2;
    if (s == 0) {
      roots[nroots++] = -c1 / twice;
    } else {
      const NT r = square_root(disc);
      roots[nroots++] = (-c1 - r) / twice;
      roots[nroots++] = (-c1 + r) / twice;
    }
  }
  int n = 0;
  for (int r = 0; r < nroots; ++r) {
    const NT& w = roots[r];
    if (!strictly_inside_unit(w)) continue;
    const NT dd = d0 + d1 * w;
    if (sign(dd) == 0) continue;
    const NT u = -(p0 + p1 * w) / dd, v = -(q0 + q1 * w) / dd;
    if (strictly_inside_unit(u) && strictly_inside_unit(v)) out[std::size_t(n++)] = Point<NT>{u, v, w};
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

// The cuts along one axis: 0, the critical points' coordinates, 1, sorted,
// equal ones once (exact comparisons: a sub-block of width zero would glue
// wrongly).
template <typename NT>
int axis_cuts(const std::array<Point<NT>, 2>& crit, int ncrit, int axis, std::array<NT, 4>& cut) {
  int n = 0;
  cut[std::size_t(n++)] = num<NT>(0.0);
  for (int p = 0; p < ncrit; ++p) {
    const NT& x = crit[std::size_t(p)][std::size_t(axis)];
    bool seen = false;
    for (int q = 1; q < n && !seen; ++q) seen = sign(x - cut[std::size_t(q)]) == 0;
    if (!seen) cut[std::size_t(n++)] = x;
  }
  if (n == 3 && sign(cut[1] - cut[2]) > 0) std::swap(cut[1], cut[2]);
  cut[std::size_t(n++)] = num<NT>(1.0);
  return n;
}

// Which surface component each of the cell's loops belongs to.
template <typename NT>
void loop_components(const TrilinearOf<NT>& f, const LoopSet& loops, const std::array<Point<NT>, 2>& crit, int ncrit,
                     std::array<int, kMaxLoops>& component) {
  std::array<std::array<NT, 4>, 3> cut;
  std::array<int, 3> ncut{};
  for (int a = 0; a < 3; ++a) ncut[std::size_t(a)] = axis_cuts(crit, ncrit, a, cut[std::size_t(a)]);
  const int nx = ncut[0], ny = ncut[1], nz = ncut[2];
  auto node = [&](int i, int j, int k) { return i + 4 * (j + 4 * k); };
  std::array<NT, 64> value;
  std::array<bool, 64> inside{};
  // f = A(v, w) + B(v, w) u: two bilinears per (v, w) row, then one product
  // per node.
  const NT* kk = f.k;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      const NT& v = cut[1][std::size_t(j)];
      const NT& w = cut[2][std::size_t(k)];
      const NT vw = v * w;
      const NT a = kk[0] + kk[2] * v + kk[3] * w + kk[6] * vw, b = kk[1] + kk[4] * v + kk[5] * w + kk[7] * vw;
      for (int i = 0; i < nx; ++i) {
        const int n = node(i, j, k);
        value[std::size_t(n)] = a + b * cut[0][std::size_t(i)];
        inside[std::size_t(n)] = sign(value[std::size_t(n)]) >= 0;
      }
    }
  // Sub-edge id: axis * 64 + lower node.
  auto edge_id = [&](int i, int j, int k, int local_edge) {
    const auto ec = mc::edge_corners(local_edge);
    const int c = ec[0];
    return (local_edge / 4) * 64 + node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
  };
  const LoopTable& table = loop_table();
  const auto& faces = mc::face_corners();
  UnionFind uf;
  for (int k = 0; k + 1 < nz; ++k)
    for (int j = 0; j + 1 < ny; ++j)
      for (int i = 0; i + 1 < nx; ++i) {
        std::array<int, 8> corner{};
        int cs = 0;
        for (int c = 0; c < 8; ++c) {
          corner[std::size_t(c)] = node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
          if (inside[std::size_t(corner[std::size_t(c)])]) cs |= 1 << c;
        }
        if (cs == 0 || cs == 255) continue;
        const unsigned amb = table.ambiguous(cs);
        unsigned joined = 0;
        for (unsigned fc = 0; fc < 6; ++fc) {
          if (!((amb >> fc) & 1u)) continue;
          const auto& q = faces[fc];
          const NT& a = value[std::size_t(corner[std::size_t(q[0])])];
          const NT& b = value[std::size_t(corner[std::size_t(q[1])])];
          const NT& c = value[std::size_t(corner[std::size_t(q[2])])];
          const NT& d = value[std::size_t(corner[std::size_t(q[3])])];
          if (saddle_inside(sign(a * c - b * d), inside[std::size_t(corner[std::size_t(q[0])])])) joined |= 1u << fc;
        }
        const LoopSet& s = table.get(cs, joined);
        for (int l = 0; l < s.loop_count; ++l) {
          const int first = edge_id(i, j, k, s.loop_edges[s.loop_begin[std::size_t(l)]]);
          for (int e = s.loop_begin[std::size_t(l)] + 1; e < s.loop_begin[std::size_t(l + 1)]; ++e)
            uf.join(first, edge_id(i, j, k, s.loop_edges[std::size_t(e)]));
        }
      }
  // A cell edge is one straight run of sub-edges on which f is linear: exactly
  // one of them changes side.
  auto cell_edge_id = [&](int e) {
    const auto ec = mc::edge_corners(e);
    const int axis = e / 4;
    int idx[3] = {(ec[0] & 1) ? nx - 1 : 0, ((ec[0] >> 1) & 1) ? ny - 1 : 0, ((ec[0] >> 2) & 1) ? nz - 1 : 0};
    const int n = ncut[std::size_t(axis)];
    for (int s = 0; s + 1 < n; ++s) {
      idx[axis] = s;
      const bool in0 = inside[std::size_t(node(idx[0], idx[1], idx[2]))];
      idx[axis] = s + 1;
      const bool in1 = inside[std::size_t(node(idx[0], idx[1], idx[2]))];
      if (in0 != in1) {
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

bool all_finite(const double* g) {
  for (int c = 0; c < 8; ++c)
    if (!std::isfinite(g[c])) return false;
  return true;
}

// A certain "no interior critical point", exact and cheap: f_u is the
// bilinear interpolant of the four x-edge differences g[c + 1] - g[c] (and
// likewise for y and z), so if those four have one strict sign, f_u has it
// everywhere in the cell and f is monotone along x. The sign of a rounded
// difference is the exact one. Most cells of smooth fields stop here.
bool monotone_along_an_axis(const double* g) {
  for (int axis = 0; axis < 3; ++axis) {
    const int step = 1 << axis;
    int positive = 0, negative = 0;
    for (int c = 0; c < 8; ++c) {
      if (c & step) continue;
      const double d = g[c + step] - g[c];
      positive += d > 0.0;
      negative += d < 0.0;
    }
    if (positive == 4 || negative == 4) return true;
  }
  return false;
}

template <typename NT>
InteriorTopology decide(const double* g, const LoopSet& loops) {
  InteriorTopology out;
  const TrilinearOf<NT> f(g);
  std::array<Point<NT>, 2> crit;
  out.critical_points = critical_points(f, crit);
  for (int p = 0; p < out.critical_points; ++p)
    for (int a = 0; a < 3; ++a) out.critical[std::size_t(p)][a] = CGAL::to_double(crit[std::size_t(p)][std::size_t(a)]);
  if (out.critical_points > 0) loop_components(f, loops, crit, out.critical_points, out.component);
  return out;
}

}  // namespace

InteriorTopology interior_topology_exact(const double* g, const LoopSet& loops) {
  if (!all_finite(g)) return {};
  InteriorTopology out = decide<Surd>(g, loops);
  out.exact = true;
  return out;
}

InteriorTopology interior_topology(const double* g, const LoopSet& loops) {
  if (!all_finite(g) || monotone_along_an_axis(g)) return {};
  try {
    const CGAL::Protect_FPU_rounding<true> upward;
    return decide<Interval>(g, loops);
  } catch (const CGAL::Uncertain_conversion_exception&) {
  }
  return interior_topology_exact(g, loops);
}

}  // namespace isomesh::detail
