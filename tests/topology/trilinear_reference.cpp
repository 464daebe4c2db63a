#include "trilinear_reference.h"

#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace isomesh::test {
namespace {

constexpr std::array<std::array<int, 4>, 6> kFaces{{
    {0, 2, 6, 4},  // x = 0
    {1, 3, 7, 5},  // x = 1
    {0, 1, 5, 4},  // y = 0
    {2, 3, 7, 6},  // y = 1
    {0, 1, 3, 2},  // z = 0
    {4, 5, 7, 6},  // z = 1
}};

// Sign patterns (bit c set: corner c inside) whose trilinear topology is not
// fixed by the signs: an ambiguous face, or Chernyaev's case 4 (two corners
// of one side at the ends of a body diagonal, the six others on the other).
std::array<bool, 256> make_ambiguous_table() {
  std::array<bool, 256> table{};
  for (int p = 0; p < 256; ++p) {
    bool ambiguous = false;
    for (const auto& f : kFaces) {
      const int a = p >> f[0] & 1, b = p >> f[1] & 1, c = p >> f[2] & 1, d = p >> f[3] & 1;
      if (a == c && b == d && a != b) ambiguous = true;
    }
    for (int c = 0; c < 8; ++c) {
      const int pair = (1 << c) | (1 << (7 - c));
      if (p == pair || p == (255 ^ pair)) ambiguous = true;
    }
    table[std::size_t(p)] = ambiguous;
  }
  return table;
}

const std::array<bool, 256>& ambiguous_table() {
  static const std::array<bool, 256> table = make_ambiguous_table();
  return table;
}

// The sub-samples along one axis, as coordinates u in [0, cells] (coarse
// sample c at u = c); every coarse sample is one of them. Sample s is
// evaluated in cell[s] at local coordinate t[s] (a sample between two cells
// belongs to the upper one, the last sample to the last cell; the value is
// the same either way). Sub-cell s, between samples s and s + 1, lies in
// cell[s] from t[s] to upper(s).
struct AxisMap {
  std::vector<Index> cell;
  std::vector<double> t;
  double upper(std::size_t s) const { return cell[s + 1] == cell[s] ? t[s + 1] : 1.0; }
};

AxisMap axis_map(const std::vector<double>& u, Index cells) {
  AxisMap a;
  for (double x : u) {
    const Index c = std::min<Index>(Index(std::floor(x)), cells - 1);
    a.cell.push_back(c);
    a.t.push_back(x - double(c));
  }
  return a;
}

// m positions per cell, evenly spaced but for a small fixed jitter (up to
// 1/8 of the spacing) so that they are not dyadic: data with a simple
// rational structure (integer samples) then does not put a sub-face saddle
// exactly at iso on a sub-grid plane, where refining would not help.
std::vector<double> initial_positions(Index cells, int m) {
  std::vector<double> u;
  for (Index c = 0; c < cells; ++c)
    for (int i = 0; i < m; ++i) {
      const double phase = double(i) * 0.6180339887498949 + double(c) * 0.4142135623730951;
      const double jitter = i == 0 ? 0.0 : 0.25 * (phase - std::floor(phase) - 0.5);
      u.push_back(double(c) + (double(i) + jitter) / double(m));
    }
  u.push_back(double(cells));
  return u;
}

// Moves the marked positions 0.29 of the way to the next one.
std::vector<double> move_positions(std::vector<double> u, const std::vector<bool>& marked) {
  for (std::size_t s = 0; s + 1 < u.size(); ++s)
    if (marked[s]) u[s] += 0.29 * (u[s + 1] - u[s]);
  return u;
}

// Cuts the marked intervals (between positions s and s + 1) in four, again
// at fractions that are not dyadic.
std::vector<double> refine_positions(const std::vector<double>& u, const std::vector<bool>& marked) {
  std::vector<double> out;
  for (std::size_t s = 0; s + 1 < u.size(); ++s) {
    out.push_back(u[s]);
    if (marked[s])
      for (double q : {0.2617, 0.5083, 0.7571}) out.push_back(u[s] + (u[s + 1] - u[s]) * q);
  }
  out.push_back(u.back());
  return out;
}

}  // namespace

const std::array<std::array<int, 4>, 6>& cell_faces() { return kFaces; }

bool sign_pattern_is_ambiguous(int pattern) { return ambiguous_table()[std::size_t(pattern & 255)]; }

double trilinear(const std::array<double, 8>& f, double x, double y, double z) {
  const double x00 = f[0] + (f[1] - f[0]) * x, x10 = f[2] + (f[3] - f[2]) * x;
  const double x01 = f[4] + (f[5] - f[4]) * x, x11 = f[6] + (f[7] - f[6]) * x;
  const double y0 = x00 + (x10 - x00) * y, y1 = x01 + (x11 - x01) * y;
  return y0 + (y1 - y0) * z;
}

std::optional<FaceSaddle> face_saddle(double a, double b, double c, double d) {
  const double k = a - b + c - d;
  if (k == 0.0) return std::nullopt;
  FaceSaddle s;
  s.u = (a - d) / k;
  s.v = (a - b) / k;
  s.value = (a * c - b * d) / k;
  if (!(s.u > 0.0 && s.u < 1.0 && s.v > 0.0 && s.v < 1.0)) return std::nullopt;
  return s;
}

bool face_ambiguous(double a, double b, double c, double d, double iso) {
  const bool ia = a >= iso, ib = b >= iso, ic = c >= iso, id = d >= iso;
  return ia == ic && ib == id && ia != ib;
}

bool face_joins_inside(double a, double b, double c, double d, double iso) {
  const std::optional<FaceSaddle> s = face_saddle(a - iso, b - iso, c - iso, d - iso);
  return s && s->value >= 0.0;
}

std::vector<CriticalPoint> interior_critical_points(const std::array<double, 8>& f) {
  // f = f[0] + b x + c y + d z + e xy + h xz + g yz + k xyz.
  const double b = f[1] - f[0], c = f[2] - f[0], d = f[4] - f[0];
  const double e = f[3] - f[1] - f[2] + f[0];
  const double h = f[5] - f[1] - f[4] + f[0];
  const double g = f[6] - f[2] - f[4] + f[0];
  const double k = f[7] - f[3] - f[5] - f[6] + f[1] + f[2] + f[4] - f[0];
  std::vector<CriticalPoint> out;
  auto keep = [&](double x, double y, double z) {
    if (x > 0.0 && x < 1.0 && y > 0.0 && y < 1.0 && z > 0.0 && z < 1.0) out.push_back({x, y, z, trilinear(f, x, y, z)});
  };
  const double scale = std::max({std::abs(b), std::abs(c), std::abs(d), std::abs(e), std::abs(g), std::abs(h), std::abs(k)});
  if (scale == 0.0) return out;
  if (std::abs(k) > 1e-12 * scale) {
    // With X = x + g/k, Y = y + h/k, Z = z + e/k: f = k XYZ + pX + qY + rZ + s,
    // grad = 0 at X = -t/p, Y = -t/q, Z = -t/r with t^2 = -pqr/k.
    const double p = b - h * e / k, q = c - g * e / k, r = d - g * h / k;
    if (p == 0.0 || q == 0.0 || r == 0.0) return out;
    const double t2 = -p * q * r / k;
    if (!(t2 > 0.0)) return out;
    for (double t : {std::sqrt(t2), -std::sqrt(t2)}) keep(-t / p - g / k, -t / q - h / k, -t / r - e / k);
    return out;
  }
  // No xyz term: grad = 0 is linear, [0 e h; e 0 g; h g 0] (x y z) = -(b c d).
  const double det = 2.0 * e * g * h;
  if (std::abs(det) <= 1e-12 * scale * scale * scale) return out;
  // Cramer's rule.
  const double rb = -b, rc = -c, rd = -d;
  const double x = (rb * (0.0 - g * g) - e * (rc * 0.0 - g * rd) + h * (rc * g - 0.0 * rd)) / det;
  const double y = (0.0 * (rc * 0.0 - g * rd) - rb * (e * 0.0 - g * h) + h * (e * rd - rc * h)) / det;
  const double z = (0.0 * (0.0 * rd - rc * g) - e * (e * rd - rc * h) + rb * (e * g - 0.0 * h)) / det;
  keep(x, y, z);
  return out;
}

double critical_gap(const std::array<double, 8>& f, double iso) {
  double scale = 0.0;
  for (double v : f) scale = std::max(scale, std::abs(v - iso));
  double gap = std::numeric_limits<double>::infinity();
  if (scale == 0.0) return 0.0;
  for (const auto& face : kFaces) {
    const std::optional<FaceSaddle> s = face_saddle(f[std::size_t(face[0])], f[std::size_t(face[1])], f[std::size_t(face[2])], f[std::size_t(face[3])]);
    if (s) gap = std::min(gap, std::abs(s->value - iso) / scale);
  }
  for (const CriticalPoint& p : interior_critical_points(f)) gap = std::min(gap, std::abs(p.value - iso) / scale);
  return gap;
}

DenseVolume cell_volume(const std::array<float, 8>& corners) {
  GridGeometry g;
  g.dims = {2, 2, 2};
  DenseVolume v(g);
  for (int c = 0; c < 8; ++c) v.at(c & 1, c >> 1 & 1, c >> 2 & 1) = corners[std::size_t(c)];
  return v;
}

TrilinearTopology trilinear_topology(const std::array<float, 8>& corners, double iso, const TrilinearReferenceOptions& options) {
  return trilinear_topology(cell_volume(corners), iso, options);
}

namespace {

// Classic mc cuts off the inside corners of an ambiguous face one by one
// (mc_table.h). The reference relies on it: checked once on a case-3 cell.
void check_mc_face_rule() {
  static const bool separates = [] {
    const std::array<float, 8> c{0.5f, -0.5f, -0.5f, 0.5f, -1.0f, -1.0f, -1.0f, -1.0f};
    const MeshMeasures m = measure_mesh(extract_isosurface(cell_volume(c), 0.0, MeshMethod::mc));
    return m.components == 2;
  }();
  if (!separates) throw std::logic_error("trilinear_topology: mc no longer separates the inside corners of ambiguous faces");
}

}  // namespace

namespace {

// The reference of the samples relative to iso, in units of the largest
// |sample - iso|, every one raised by `raise` (the same for all).
TrilinearTopology raised_topology(const DenseVolume& samples, double iso, double raise, const TrilinearReferenceOptions& options) {
  TrilinearTopology out;
  const Index3 n = samples.dims();
  if (n[0] < 2 || n[1] < 2 || n[2] < 2) {
    out.certified = true;
    return out;
  }
  // Samples relative to iso, in units of the largest |sample - iso|.
  double scale = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) scale = std::max(scale, std::abs(double(samples.data()[i]) - iso));
  if (scale == 0.0) {  // every sample equals iso: all inside, no surface
    out.certified = true;
    return out;
  }
  const GridGeometry& sg = samples.geometry();
  std::vector<double> g(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) g[i] = (double(samples.data()[i]) - iso) / scale + raise;

  // Per coarse cell: corner values, interior critical points, critical gap.
  const Index cx = n[0] - 1, cy = n[1] - 1, cz = n[2] - 1;
  auto cell_index = [&](Index i, Index j, Index k) { return std::size_t(i + cx * (j + cy * k)); };
  std::vector<std::array<double, 8>> cell_values(std::size_t(cx * cy * cz));
  std::vector<std::vector<CriticalPoint>> cell_critical(cell_values.size());
  out.critical_gap = std::numeric_limits<double>::infinity();
  for (Index k = 0; k < cz; ++k)
    for (Index j = 0; j < cy; ++j)
      for (Index i = 0; i < cx; ++i) {
        const std::size_t c = cell_index(i, j, k);
        for (int q = 0; q < 8; ++q) cell_values[c][std::size_t(q)] = g[std::size_t(sg.linear(i + (q & 1), j + (q >> 1 & 1), k + (q >> 2 & 1)))];
        cell_critical[c] = interior_critical_points(cell_values[c]);
        out.critical_gap = std::min(out.critical_gap, critical_gap(cell_values[c], 0.0));
      }
  // A critical value at iso (up to rounding): the topology is not that of any
  // nearby threshold; refuse.
  const bool degenerate = out.critical_gap <= options.min_critical_gap;

  const double tolerance = 1e-9;  // for sub-face saddles, in units of the block's scale
  std::array<std::vector<double>, 3> u{initial_positions(cx, std::max(1, options.subdivisions)),
                                       initial_positions(cy, std::max(1, options.subdivisions)),
                                       initial_positions(cz, std::max(1, options.subdivisions))};
  const auto& table = ambiguous_table();
  for (int attempt = 0;; ++attempt) {
    const AxisMap ax = axis_map(u[0], cx), ay = axis_map(u[1], cy), az = axis_map(u[2], cz);
    GridGeometry fg;
    fg.dims = {Index(u[0].size()), Index(u[1].size()), Index(u[2].size())};
    out.attempts = attempt + 1;
    out.fine_samples = std::size_t(fg.sample_count());
    double finest = 1.0;
    for (const auto& axis : u)
      for (std::size_t s = 0; s + 1 < axis.size(); ++s) finest = std::min(finest, axis[s + 1] - axis[s]);
    out.finest_spacing = finest;

    // The sub-samples, in double (their signs and the sub-face saddles are of
    // f itself). mc gets them as float with the same signs.
    std::vector<double> d(std::size_t(fg.sample_count()));
    for (Index k = 0; k < fg.nz(); ++k)
      for (Index j = 0; j < fg.ny(); ++j)
        for (Index i = 0; i < fg.nx(); ++i) {
          const std::size_t c = cell_index(ax.cell[std::size_t(i)], ay.cell[std::size_t(j)], az.cell[std::size_t(k)]);
          d[std::size_t(fg.linear(i, j, k))] = trilinear(cell_values[c], ax.t[std::size_t(i)], ay.t[std::size_t(j)], az.t[std::size_t(k)]);
        }

    // Sub-cells whose sign pattern does not fix their topology. Sub-faces are
    // visited once per sub-cell that has them (twice inside the block).
    struct Flag {
      Index i, j, k;      // the sub-cell
      int vote;           // +1: an ambiguous sub-face the decider joins, -1: separates, 0: fails either way
      int axis = -1;      // the sub-face's normal axis, -1 for the sub-cell's interior
      Index plane = 0;    // the sub-face's position index along that axis
    };
    std::vector<Flag> flags;
    std::size_t ambiguous = 0;
    long long joined = 0, separated = 0;
    const Index sx = 1, sy = fg.nx(), sz = fg.nx() * fg.ny();
    const std::array<Index, 8> offset{0, sx, sy, sx + sy, sz, sx + sz, sy + sz, sx + sy + sz};
    std::array<double, 8> v{};
    for (Index k = 0; k + 1 < fg.nz(); ++k)
      for (Index j = 0; j + 1 < fg.ny(); ++j)
        for (Index i = 0; i + 1 < fg.nx(); ++i) {
          const Index base = fg.linear(i, j, k);
          int p = 0;
          for (int q = 0; q < 8; ++q) {
            v[std::size_t(q)] = d[std::size_t(base + offset[std::size_t(q)])];
            p |= int(v[std::size_t(q)] >= 0.0) << q;
          }
          if (!table[std::size_t(p)]) continue;
          ++ambiguous;
          const std::size_t cell = cell_index(ax.cell[std::size_t(i)], ay.cell[std::size_t(j)], az.cell[std::size_t(k)]);
          // Each ambiguous sub-face: which way does the decider resolve it?
          for (std::size_t q = 0; q < kFaces.size(); ++q) {
            const auto& f = kFaces[q];
            const double a = v[std::size_t(f[0])], b = v[std::size_t(f[1])], c = v[std::size_t(f[2])], e = v[std::size_t(f[3])];
            if (!face_ambiguous(a, b, c, e, 0.0)) continue;
            const double saddle = (a * c - b * e) / (a - b + c - e);
            const int axis = int(q / 2);
            const Index plane = std::array<Index, 3>{i, j, k}[std::size_t(axis)] + Index(q % 2);
            const int vote = std::abs(saddle) <= tolerance ? 0 : saddle > 0.0 ? +1 : -1;
            joined += vote > 0;
            separated += vote < 0;
            flags.push_back({i, j, k, vote, axis, plane});
          }
          // The interior: without a critical point of f inside the sub-cell,
          // two inside (or outside) patches of its boundary cannot meet inside
          // it (no tunnel), so one disk per boundary cycle is right.
          const double x0 = ax.t[std::size_t(i)], x1 = ax.upper(std::size_t(i));
          const double y0 = ay.t[std::size_t(j)], y1 = ay.upper(std::size_t(j));
          const double z0 = az.t[std::size_t(k)], z1 = az.upper(std::size_t(k));
          const double slack = 1e-9;
          for (const CriticalPoint& cp : cell_critical[cell])
            if (cp.x >= x0 - slack && cp.x <= x1 + slack && cp.y >= y0 - slack && cp.y <= y1 + slack && cp.z >= z0 - slack && cp.z <= z1 + slack)
              flags.push_back({i, j, k, 0});
        }
    // mc separates the inside corners of ambiguous faces; meshing -f instead
    // joins them. Take the way most ambiguous sub-faces want; the others fail.
    const bool invert = joined > separated;
    // What the next attempt changes: intervals to cut (around interior
    // critical points and ambiguous sub-faces) and sub-grid planes to move
    // (where the surface touches one at a saddle-like point, cutting alone
    // would keep the plane and the trouble).
    std::array<std::vector<bool>, 3> cut, move;
    for (std::size_t a = 0; a < 3; ++a) {
      cut[a].assign(u[a].size() - 1, false);
      move[a].assign(u[a].size(), false);
    }
    std::size_t unresolved = 0;
    for (const Flag& f : flags) {
      if (f.vote != 0 && (f.vote > 0) == invert) continue;
      ++unresolved;
      const std::array<Index, 3> sub{f.i, f.j, f.k};
      if (f.axis < 0) {
        for (std::size_t a = 0; a < 3; ++a) cut[a][std::size_t(sub[a])] = true;
        continue;
      }
      // An ambiguous sub-face: cut it (its saddle then lies in a sub-face too
      // small to be ambiguous unless the saddle value is within |f''| h^2
      // of iso), and move its plane unless it is a face of the cells.
      const std::size_t a = std::size_t(f.axis);
      for (std::size_t b = 0; b < 3; ++b)
        if (b != a) cut[b][std::size_t(sub[b])] = true;
      const double at = u[a][std::size_t(f.plane)];
      if (at != std::floor(at)) move[a][std::size_t(f.plane)] = true;
    }
    out.ambiguous_subcells = ambiguous;
    out.unresolved_subcells = unresolved;
    out.inverted = invert;
    out.certified = unresolved == 0 && !degenerate;

    std::array<std::vector<double>, 3> next;
    for (std::size_t a = 0; a < 3; ++a) next[a] = refine_positions(move_positions(u[a], move[a]), cut[a]);
    const bool last = attempt + 1 >= std::max(1, options.attempts) || degenerate ||
                      next[0].size() * next[1].size() * next[2].size() > options.max_fine_samples;
    if (out.certified || last) {
      DenseVolume fine(fg);
      for (std::size_t i = 0; i < d.size(); ++i) {
        // Same sign as d for mc (value >= 0 is inside), also below float range.
        const float f = float(invert ? -d[i] : d[i]);
        const bool inside = invert ? !(d[i] >= 0.0) : d[i] >= 0.0;
        fine.data()[i] = (f >= 0.0f) == inside ? f : (inside ? 0.0f : -std::numeric_limits<float>::denorm_min());
      }
      MeshOptions mo;
      mo.compute_normals = false;
      const MeshMeasures mm = measure_mesh(extract_isosurface(fine, 0.0, MeshMethod::mc, mo));
      out.components = mm.components;
      out.euler = mm.euler;
      out.boundary_loops = mm.boundary_loops;
      return out;
    }
    u = std::move(next);
  }
}

// Ties: does any sample equal iso, or any critical value (computed in
// double) lie within 1e-12 of the scale of it?
bool has_ties(const DenseVolume& samples, double iso) {
  const Index3 n = samples.dims();
  double scale = 0.0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double d = double(samples.data()[i]) - iso;
    if (d == 0.0) return true;
    scale = std::max(scale, std::abs(d));
  }
  const GridGeometry& sg = samples.geometry();
  for (Index k = 0; k + 1 < n[2]; ++k)
    for (Index j = 0; j + 1 < n[1]; ++j)
      for (Index i = 0; i + 1 < n[0]; ++i) {
        std::array<double, 8> f{};
        for (int q = 0; q < 8; ++q) f[std::size_t(q)] = (double(samples.data()[sg.linear(i + (q & 1), j + (q >> 1 & 1), k + (q >> 2 & 1))]) - iso) / scale;
        if (critical_gap(f, 0.0) < 1e-12) return true;
      }
  return false;
}

}  // namespace

TrilinearTopology trilinear_topology(const DenseVolume& samples, double iso, const TrilinearReferenceOptions& options) {
  check_mc_face_rule();
  const Index3 n = samples.dims();
  if (n[0] < 2 || n[1] < 2 || n[2] < 2 || !has_ties(samples, iso)) return raised_topology(samples, iso, 0.0, options);
  // The limit from below, as two raises that must agree.
  const TrilinearTopology coarse = raised_topology(samples, iso, std::ldexp(1.0, -19), options);
  TrilinearTopology fine = raised_topology(samples, iso, std::ldexp(1.0, -22), options);
  const bool agree = coarse.components == fine.components && coarse.euler == fine.euler && coarse.boundary_loops == fine.boundary_loops;
  fine.certified = fine.certified && coarse.certified && agree;
  fine.tied = true;
  fine.raises_agree = agree;
  return fine;
}

}  // namespace isomesh::test
