// Topology-correct marching cubes: per cell, the mesh is topologically
// equivalent to the isosurface of the trilinear interpolant of its samples.
//
// The decisions (cell_topology.h, exact, one rule for ties): which ambiguous
// faces join their inside corners (the asymptotic decider, Nielson & Hamann
// 1991; both cells sharing a face decide alike, so the mesh stays
// crack-free), and which of the cell's face-decided loops belong to one
// surface component. A component with two loops is a tube, meshed here as two
// cuffs that join each loop to a waist ring of vertices inside the cell
// (tube_cuffs); all other loops are meshed as disks.
#include "isomesh/mesher/marching_cubes_33.h"

#include "cell_extractor.h"
#include "cell_topology.h"
#include "framed_extraction.h"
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

using detail::kMaxLoops;
using detail::LoopSet;
using detail::LoopTable;
using detail::Trilinear;

// Where the extractor puts edge e's vertex: kept off a sample at iso by the
// same minimum edge fraction (distinct crossing points keep the vertices made
// from them distinct).
glm::dvec3 crossing_point(const double* g, int e, double fraction) {
  const auto ec = mc::edge_corners(e);
  const glm::dvec3 a(ec[0] & 1, (ec[0] >> 1) & 1, (ec[0] >> 2) & 1), b(ec[1] & 1, (ec[1] >> 1) & 1, (ec[1] >> 2) & 1);
  const double t = std::clamp(g[ec[0]] / (g[ec[0]] - g[ec[1]]), fraction, 1.0 - fraction);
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
int tube_strip(const double* g, double fraction, const std::int8_t* la, int na, const std::int8_t* lb, int nb, std::int8_t* out,
               detail::CellExtras& extras) {
  std::array<glm::dvec3, 12> pa, pb;
  for (int n = 0; n < na; ++n) pa[std::size_t(n)] = crossing_point(g, la[n], fraction);
  for (int n = 0; n < nb; ++n) pb[std::size_t(n)] = crossing_point(g, lb[n], fraction);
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
  if (!(p > 0.0) || det == 0.0 || (det > 0.0) != (fc >= 0.0)) return false;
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

int tube_cuffs(const double* g, double fraction, double min_radius, const std::int8_t* la, int na, const std::int8_t* lb, int nb, const std::array<glm::dvec3, 2>& crit,
               int ncrit, std::int8_t* out, detail::CellExtras& extras) {
  if (extras.count + kRingVertices > detail::kMaxCellExtras) return -1;
  std::array<glm::dvec3, 12> pa, pb;
  glm::dvec3 ca(0.0), cb(0.0);
  for (int n = 0; n < na; ++n) ca += pa[std::size_t(n)] = crossing_point(g, la[n], fraction);
  for (int n = 0; n < nb; ++n) cb += pb[std::size_t(n)] = crossing_point(g, lb[n], fraction);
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
        if ((f(q.x, q.y, q.z) >= 0.0) != (fc >= 0.0)) {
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
        ((f(q.x, q.y, q.z) >= 0.0) == (fc >= 0.0) ? lo : hi) = mid;
      }
      // Strictly inside the cell, so that no ring vertex lies on a face; and
      // no closer to c than min_radius, so that a neck pinched to a point
      // (its critical value at iso) keeps 8 distinct vertices once rounded.
      ring[std::size_t(r)] = c + std::min(std::max(0.5 * (lo + hi), min_radius), 0.98 * exit) * d;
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
  const LoopTable& table = detail::loop_table();
  double min_edge_fraction = MarchingCubesOptions{}.min_edge_fraction;  // the extractor's, for placing inner vertices
  double min_ring_radius = 0.0;  // cell units; see cells_for()

  bool needs_values(int cs) const { return table.needs_values(cs); }
  std::uint32_t triangle_count(int cs) const { return table.plain_triangle_count(cs); }
  const std::int8_t* plain_edges(int cs) const { return table.plain_edges(cs); }

  // For the cases that need values only.
  int triangles(int cs, const double* g, std::int8_t* out, detail::CellExtras& extras) const {
    const LoopSet& s = table.get(cs, detail::joined_faces(g, table.ambiguous(cs)));
    // Most cells: every loop a disk from the table (no tube is possible with
    // one loop, nor without an interior critical point).
    detail::InteriorTopology interior;
    if (s.loop_count >= 2) interior = detail::interior_topology(g, s);
    const int ncrit = interior.critical_points;
    if (ncrit == 0 && s.needs_centre == 0) {
      const int ntri = s.tri_begin[s.loop_count];
      std::copy_n(s.tri_edges.begin(), 3 * ntri, out);
      return ntri;
    }
    const auto& component = interior.component;
    const auto& crit = interior.critical;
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
        const int cuffs = tube_cuffs(g, min_edge_fraction, min_ring_radius, &s.loop_edges[s.loop_begin[std::size_t(l)]], s.loop_begin[std::size_t(l + 1)] - s.loop_begin[std::size_t(l)],
                                     &s.loop_edges[s.loop_begin[std::size_t(partner)]],
                                     s.loop_begin[std::size_t(partner + 1)] - s.loop_begin[std::size_t(partner)], crit, ncrit, out + 3 * t, extras);
        if (cuffs >= 0) {
          t += cuffs;
          done[std::size_t(l)] = true;
          continue;
        }
        t += tube_strip(g, min_edge_fraction, &s.loop_edges[s.loop_begin[std::size_t(l)]], s.loop_begin[std::size_t(l + 1)] - s.loop_begin[std::size_t(l)],
                        &s.loop_edges[s.loop_begin[std::size_t(partner)]],
                        s.loop_begin[std::size_t(partner + 1)] - s.loop_begin[std::size_t(partner)], out + 3 * t, extras);
      } else if ((s.needs_centre >> l) & 1u) {
        // A disk as a fan around a vertex at the loop's centroid.
        const int b = s.loop_begin[std::size_t(l)], n = s.loop_begin[std::size_t(l + 1)] - b;
        glm::dvec3 centre(0.0);
        for (int k = 0; k < n; ++k) centre += crossing_point(g, s.loop_edges[std::size_t(b + k)], min_edge_fraction);
        const std::int8_t c = std::int8_t(12 + extras.count);
        centre /= double(n);
        // A hair towards the loop's first point keeps the centres of two
        // loops of a symmetric configuration apart.
        centre += 1e-3 * (crossing_point(g, s.loop_edges[std::size_t(b)], min_edge_fraction) - centre);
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

// The cells for vertices placed on `placement`: tube rings at least a few
// float steps of its positions wide.
TopologyCells cells_for(const GridGeometry& placement, const MarchingCubesOptions& options) {
  TopologyCells cells;
  cells.min_edge_fraction = options.min_edge_fraction;
  cells.min_ring_radius = 8.0 * detail::float_step_in_cells(placement);
  return cells;
}

}  // namespace

IndexedMesh marching_cubes_33(const DenseVolume& volume, double iso, const MarchingCubesOptions& options) {
  return detail::extract_cells(volume, iso, options, cells_for(volume.geometry(), options));
}

IndexedMesh detail::marching_cubes_33_in_frame(const DenseVolume& part, double iso, const MarchingCubesOptions& options,
                                               const VertexFrame& frame, std::vector<RowCounts>* rows) {
  return detail::extract_cells(part, iso, options, cells_for(frame.geometry ? *frame.geometry : part.geometry(), options), frame,
                               rows);
}

IndexedMesh marching_cubes_33(const SampleVolume& volume, double iso, const MarchingCubesOptions& options) {
  return detail::extract_cells(volume, iso, options, cells_for(volume.geometry(), options));
}

IndexedMesh marching_cubes_33(const ArrayView& volume, double iso, const MarchingCubesOptions& options) {
  return detail::extract_cells(volume, iso, options, cells_for(volume.geometry, options));
}

}  // namespace isomesh
