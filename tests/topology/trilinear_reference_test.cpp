// Validation of the trilinear reference itself (trilinear_reference.h) against
// what the literature states for single cells: the 15 classic configurations
// and the ambiguous subcases of Chernyaev (1995), Lewiner et al. (2003) and
// Custodio et al. (2013), built by hand, in all 48 orientations and as
// complements; against the asymptotic decider and the case-4 interior test
// on random cells; and against itself at other resolutions.
#include "topology_support.h"
#include "trilinear_reference.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

using namespace isomesh;
using namespace isomesh::test;

using Point = std::array<double, 3>;

// Face numbering of cell_faces().
enum Face { kX0, kX1, kY0, kY1, kZ0, kZ1 };
const char* const kFaceNames[] = {"x=0", "x=1", "y=0", "y=1", "z=0", "z=1"};

// An independent witness of how the inside and outside connect through the
// cell, checked by sampling f (margin 0.01, the values are O(0.1)):
//  - a polyline along which f stays >= iso (inside path) or < iso (outside
//    path) joins two groups of corners: they are connected;
//  - a plane section of the cube on which f stays on one side separates the
//    corners on its two sides (their regions of the other side cannot meet).
struct Witness {
  enum Kind { inside_path, outside_path, inside_plane, outside_plane } kind;
  std::vector<Point> path;  // for paths
  Point normal{};           // for planes: normal . p = offset
  double offset = 0.0;
};

struct HandCell {
  const char* name;
  CellValues f;  // iso = 0; corner c at (c & 1, c >> 1 & 1, c >> 2 & 1)
  Topology expected;
  std::vector<std::pair<Face, bool>> faces;  // ambiguous faces: true = decider joins the inside corners
  std::vector<Witness> witnesses;
};

constexpr Point kCenter{0.5, 0.5, 0.5};
Point corner(int c) { return {double(c & 1), double(c >> 1 & 1), double(c >> 2 & 1)}; }

std::array<double, 8> as_double(const CellValues& f) {
  std::array<double, 8> d{};
  for (int c = 0; c < 8; ++c) d[std::size_t(c)] = f[std::size_t(c)];
  return d;
}

// min (inside) or max (outside) of f along the polyline.
double path_extreme(const std::array<double, 8>& f, const std::vector<Point>& path, bool inside) {
  double e = inside ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s + 1 < path.size(); ++s)
    for (int i = 0; i <= 1000; ++i) {
      const double t = i / 1000.0;
      const double v = trilinear(f, path[s][0] + t * (path[s + 1][0] - path[s][0]), path[s][1] + t * (path[s + 1][1] - path[s][1]),
                                 path[s][2] + t * (path[s + 1][2] - path[s][2]));
      e = inside ? std::min(e, v) : std::max(e, v);
    }
  return e;
}

// min or max of f on the plane's section of the unit cube.
double plane_extreme(const std::array<double, 8>& f, Point n, double offset, bool inside) {
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (double& x : n) x /= len;
  offset /= len;
  // An orthonormal basis (u, w) of the plane and its point nearest the centre.
  Point u = std::abs(n[0]) < 0.9 ? Point{0, n[2], -n[1]} : Point{-n[2], 0, n[0]};
  const double ul = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& x : u) x /= ul;
  const Point w{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]};
  const double d = n[0] * 0.5 + n[1] * 0.5 + n[2] * 0.5 - offset;
  const Point p0{0.5 - d * n[0], 0.5 - d * n[1], 0.5 - d * n[2]};
  double e = inside ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  const int steps = 300;
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j) {
      const double a = -0.9 + 1.8 * i / steps, b = -0.9 + 1.8 * j / steps;
      const Point p{p0[0] + a * u[0] + b * w[0], p0[1] + a * u[1] + b * w[1], p0[2] + a * u[2] + b * w[2]};
      if (p[0] < 0 || p[0] > 1 || p[1] < 0 || p[1] > 1 || p[2] < 0 || p[2] > 1) continue;
      const double v = trilinear(f, p[0], p[1], p[2]);
      e = inside ? std::min(e, v) : std::max(e, v);
    }
  return e;
}

Witness inside_path(std::vector<Point> p) { return {Witness::inside_path, std::move(p), {}, 0.0}; }
Witness outside_path(std::vector<Point> p) { return {Witness::outside_path, std::move(p), {}, 0.0}; }
Witness inside_plane(Point n, double o) { return {Witness::inside_plane, {}, n, o}; }
Witness outside_plane(Point n, double o) { return {Witness::outside_plane, {}, n, o}; }

// Expected figures. A single cell's surface is a union of disks and annuli
// (no closed parts: a trilinear function has no interior extremum), so
// euler = 2 components - boundary loops. The loops follow from the faces:
// with I groups of inside and O groups of outside corners on the cube's
// surface (corners joined along edges, and across ambiguous faces as the
// decider says), there are I + O - 1 loops. A tunnel joins two loops into one
// annulus.
const Topology kEmpty{0, 0, 0}, kDisk{1, 1, 1}, kTwoDisks{2, 2, 2}, kThreeDisks{3, 3, 3}, kFourDisks{4, 4, 4};
const Topology kTunnel{1, 0, 2};            // one annulus
const Topology kTunnelAndDisk{2, 1, 3};     // 13.5.2: an annulus and a disk

// Inside corners per case (the standard representatives used below):
//  3: {0,3} (face z=0)      4: {0,7}           6: {0,1,6} (face x=0 ambiguous)
//  7: {1,2,4} (faces x=0, y=0, z=0)            10: {0,3,4,7} (faces z=0, z=1)
// 12: {0,1,2,7} (faces x=1, y=1)               13: {0,3,5,6} (all six faces)
// Values are multiples of 0.05 (0.01 for 13.5.2, whose window is narrow),
// found by a search and kept when the witnesses hold with a margin and no
// critical value lies within 0.7% of iso.
std::vector<HandCell> hand_cells() {
  const Point c = kCenter;
  return {
      {"0: no corner inside", {-0.15f, -0.90f, -0.50f, -0.15f, -0.75f, -0.75f, -0.70f, -0.15f}, kEmpty, {}, {}},
      {"1: one corner", {0.10f, -0.50f, -0.85f, -0.20f, -0.45f, -0.05f, -0.45f, -0.40f}, kDisk, {}, {}},
      {"2: one edge", {0.65f, 0.25f, -0.05f, -0.10f, -0.30f, -0.10f, -0.75f, -0.20f}, kDisk, {}, {}},
      // Case 3: the face saddle below iso keeps the two corners apart (3.1),
      // above iso joins them in a band (3.2).
      {"3.1: face separates", {0.25f, -0.35f, -0.10f, 0.05f, -0.25f, -0.10f, -0.25f, -0.10f}, kTwoDisks, {{kZ0, false}}, {}},
      {"3.2: face joins", {0.05f, -0.10f, -0.05f, 0.80f, -0.80f, -0.70f, -0.25f, -0.25f}, kDisk, {{kZ0, true}}, {}},
      // Case 4: no ambiguous face; the interior decides. 4.1.1: two corner
      // caps, a plane between them stays outside. 4.1.2: the body diagonal
      // stays inside, a tunnel (annulus) joins the two corners.
      {"4.1.1: corners apart", {0.10f, -0.25f, -0.10f, -0.65f, -0.35f, -0.15f, -0.05f, 0.30f}, kTwoDisks, {},
       {outside_plane({1, 1, 1}, 1.5)}},
      {"4.1.2: tunnel", {1.00f, -0.10f, -0.15f, -0.25f, -0.10f, -0.20f, -0.40f, 0.70f}, kTunnel, {}, {inside_path({corner(0), corner(7)})}},
      {"5: three corners of a face", {0.25f, 0.15f, 0.05f, -0.85f, -0.20f, -0.85f, -0.30f, -0.60f}, kDisk, {}, {}},
      // Case 6: edge 0-1 plus corner 6, face x=0 ambiguous.
      {"6.1.1: separate", {0.10f, 0.20f, -0.45f, -0.15f, -0.20f, -0.25f, 0.05f, -0.75f}, kTwoDisks, {{kX0, false}},
       {outside_plane({0, 1, 1}, 1.0)}},
      {"6.1.2: tunnel", {0.05f, 0.95f, -0.25f, -0.05f, -0.40f, -0.05f, 0.80f, -0.40f}, kTunnel, {{kX0, false}},
       {inside_path({corner(6), c, {0.5, 0, 0}})}},
      {"6.2: face joins", {0.60f, 0.40f, -0.35f, -0.55f, -0.05f, -0.25f, 0.10f, -0.90f}, kDisk, {{kX0, true}}, {}},
      // Case 7: corners 1, 2, 4, pairwise diagonal on faces z=0, y=0, x=0.
      {"7.1: no face joins", {-0.25f, 0.45f, 0.05f, -0.15f, 0.05f, -0.20f, -0.20f, -0.30f}, kThreeDisks,
       {{kX0, false}, {kY0, false}, {kZ0, false}}, {}},
      {"7.2: one face joins", {-0.60f, 0.15f, 0.40f, -0.05f, 0.10f, -0.75f, -0.15f, -0.30f}, kTwoDisks,
       {{kX0, false}, {kY0, false}, {kZ0, true}}, {}},
      {"7.3: two faces join", {-0.70f, 0.95f, 0.10f, -0.05f, 0.75f, -0.80f, -0.70f, -0.50f}, kDisk, {{kX0, false}, {kY0, true}, {kZ0, true}}, {}},
      // 7.4: all three join; the inside ring isolates outside corner 0 on the
      // cube's surface. 7.4.1: the triangle 1-2-4 stays inside, corner 0 gets
      // its own cap. 7.4.2: the body diagonal stays outside, a tunnel.
      {"7.4.1: three faces join, cap", {-0.05f, 0.20f, 0.45f, -0.15f, 0.80f, -0.05f, -0.15f, -1.00f}, kTwoDisks,
       {{kX0, true}, {kY0, true}, {kZ0, true}}, {inside_plane({1, 1, 1}, 1.0)}},
      {"7.4.2: three faces join, tunnel", {-0.70f, 0.70f, 0.55f, -0.45f, 0.35f, -0.25f, -0.15f, -0.65f}, kTunnel,
       {{kX0, true}, {kY0, true}, {kZ0, true}}, {outside_path({corner(0), corner(7)})}},
      {"8: a face", {0.30f, 0.45f, 0.70f, 0.10f, -0.15f, -0.25f, -0.25f, -0.05f}, kDisk, {}, {}},
      {"9: corner and its three neighbours", {0.15f, 0.25f, 0.10f, -0.15f, 0.05f, -0.10f, -0.55f, -0.65f}, kDisk, {}, {}},
      // Case 10: edges 0-4 and 3-7, faces z=0 and z=1 ambiguous.
      {"10.1.1: separate", {0.80f, -1.00f, -0.45f, 0.10f, 0.10f, -0.10f, -0.40f, 0.15f}, kTwoDisks, {{kZ0, false}, {kZ1, false}},
       {outside_plane({1, 1, 0}, 1.0)}},
      {"10.1.2: tunnel", {0.65f, -0.20f, -0.30f, 0.05f, 0.10f, -0.35f, -0.35f, 0.70f}, kTunnel, {{kZ0, false}, {kZ1, false}},
       {inside_path({{0, 0, 0.5}, c, {1, 1, 0.5}})}},
      {"10.2: one face joins", {0.90f, -0.10f, -0.05f, 0.10f, 0.30f, -0.50f, -0.90f, 0.30f}, kDisk, {{kZ0, true}, {kZ1, false}}, {}},
      // Both faces joining is 10.1 of the complement: the plane x = y stays
      // inside (outside edges apart), or a path between the outside edges
      // stays outside (tunnel).
      {"10.1.1 of the complement", {0.75f, -0.10f, -0.10f, 0.20f, 0.20f, -0.35f, -0.25f, 0.90f}, kTwoDisks, {{kZ0, true}, {kZ1, true}},
       {inside_plane({1, -1, 0}, 0.0)}},
      {"10.1.2 of the complement", {0.20f, -0.05f, -1.00f, 0.85f, 0.40f, -0.90f, -0.05f, 0.35f}, kTunnel, {{kZ0, true}, {kZ1, true}},
       {outside_path({{1, 0, 0.5}, c, {0, 1, 0.5}})}},
      {"11: zigzag 1-0-2-6", {0.30f, 0.10f, 0.05f, -0.25f, -0.30f, -0.35f, 0.55f, -0.10f}, kDisk, {}, {}},
      // Case 12: corners 0, 1, 2 and 7, faces x=1 and y=1 ambiguous.
      {"12.1.1: separate", {0.10f, 0.35f, 0.35f, -0.55f, -0.45f, -0.15f, -0.15f, 0.10f}, kTwoDisks, {{kX1, false}, {kY1, false}},
       {outside_plane({1, 1, 1}, 2.0)}},
      {"12.1.2: tunnel", {0.55f, 0.20f, 0.10f, -0.65f, -0.10f, -0.35f, -0.35f, 0.85f}, kTunnel, {{kX1, false}, {kY1, false}},
       {inside_path({corner(7), c, corner(0)})}},
      {"12.2: one face joins", {0.75f, 0.15f, 0.05f, -0.20f, -0.35f, -0.10f, -0.40f, 0.65f}, kDisk, {{kX1, true}, {kY1, false}}, {}},
      // Both faces joining: the complement {3,4,5,6} is again case 12 with
      // both faces separating, so both interiors occur: the triangle 1-2-7
      // stays inside (outside corner 3 capped off), or a path from corner 3
      // to corner 4 stays outside (tunnel).
      {"12, both faces join: 12.1.1 of the complement", {0.65f, 0.80f, 0.15f, -0.40f, -0.15f, -0.05f, -0.10f, 0.60f}, kTwoDisks,
       {{kX1, true}, {kY1, true}}, {inside_plane({1, 1, -1}, 1.0)}},
      {"12, both faces join: 12.1.2 of the complement", {0.10f, 0.15f, 0.20f, -0.45f, -0.85f, -0.05f, -0.15f, 0.55f}, kTunnel,
       {{kX1, true}, {kY1, true}}, {outside_path({corner(3), c, corner(4)})}},
      // Case 13: corners 0, 3, 5, 6; every face ambiguous.
      {"13.1: no face joins", {0.80f, -0.40f, -0.55f, 0.15f, -0.40f, 0.10f, 0.20f, -0.65f}, kFourDisks,
       {{kX0, false}, {kX1, false}, {kY0, false}, {kY1, false}, {kZ0, false}, {kZ1, false}}, {}},
      {"13.1 of the complement: every face joins", {0.35f, -0.05f, -0.10f, 0.80f, -0.20f, 0.50f, 0.60f, -0.10f}, kFourDisks,
       {{kX0, true}, {kX1, true}, {kY0, true}, {kY1, true}, {kZ0, true}, {kZ1, true}}, {}},
      {"13.2: one face joins", {0.75f, -0.35f, -0.30f, 0.50f, -0.55f, 0.10f, 0.05f, -0.50f}, kThreeDisks,
       {{kX0, false}, {kX1, false}, {kY0, false}, {kY1, false}, {kZ0, true}, {kZ1, false}}, {}},
      // 13.3: two adjacent faces join 0-3-5; corner 6 keeps its own cap (the
      // triangle 2-4-7 that cuts it off stays outside).
      {"13.3: two adjacent faces join", {0.40f, -0.30f, -0.70f, 0.70f, -0.80f, 0.20f, 0.05f, -0.30f}, kTwoDisks,
       {{kX0, false}, {kX1, true}, {kY0, false}, {kY1, false}, {kZ0, true}, {kZ1, false}}, {outside_plane({1, -1, -1}, -1.0)}},
      // 13.4: the three faces at inside corner 0 join: one 12-sided disk.
      {"13.4: the faces at an inside corner join", {0.70f, -0.15f, -0.30f, 0.20f, -0.20f, 0.10f, 0.65f, -0.60f}, kDisk,
       {{kX0, true}, {kX1, false}, {kY0, true}, {kY1, false}, {kZ0, true}, {kZ1, false}}, {}},
      // 13.5: the three faces at outside corner 1 join 0-3-5 in a ring; loops
      // around corner 6, around corner 1 and between. 13.5.1: triangle 0-3-5
      // stays inside and triangle 2-4-7 outside, three disks. 13.5.2: a
      // tunnel, inside from 6 to 0 or outside from 1 to 7 (Custodio et al.
      // 2013 on the test that tells them apart).
      {"13.5.1: three disks", {0.35f, -0.05f, -0.30f, 0.15f, -0.65f, 0.60f, 0.15f, -0.35f}, kThreeDisks,
       {{kX0, false}, {kX1, true}, {kY0, true}, {kY1, false}, {kZ0, true}, {kZ1, false}},
       {inside_plane({1, -1, -1}, 0.0), outside_plane({1, -1, -1}, -1.0)}},
      {"13.5.2: inside tunnel", {0.42f, -0.13f, -0.63f, 0.69f, -0.49f, 0.51f, 0.67f, -0.76f}, kTunnelAndDisk,
       {{kX0, false}, {kX1, true}, {kY0, true}, {kY1, false}, {kZ0, true}, {kZ1, false}}, {inside_path({corner(6), c, corner(0)})}},
      {"13.5.2: outside tunnel", {0.78f, -0.62f, -0.76f, 0.64f, -0.86f, 0.79f, 0.18f, -0.76f}, kTunnelAndDisk,
       {{kX0, false}, {kX1, true}, {kY0, true}, {kY1, false}, {kZ0, true}, {kZ1, false}}, {outside_path({corner(1), c, corner(7)})}},
      {"14: zigzag 5-1-0-2", {0.35f, 0.45f, 0.80f, -0.75f, -0.20f, 0.20f, -0.45f, -0.30f}, kDisk, {}, {}},
  };
}

// The hand-built cells are what they claim to be: ambiguous faces resolved
// as stated by the asymptotic decider, the witnesses hold, the expected
// loops are those the faces give, and no critical value is near iso.
TEST(TrilinearReference, HandBuiltCellsAreTheStatedConfigurations) {
  const auto& faces = cell_faces();
  for (const HandCell& h : hand_cells()) {
    SCOPED_TRACE(h.name);
    const std::array<double, 8> f = as_double(h.f);
    int ambiguous = 0;
    for (std::size_t q = 0; q < 6; ++q) {
      const auto& fc = faces[q];
      const double a = f[std::size_t(fc[0])], b = f[std::size_t(fc[1])], c = f[std::size_t(fc[2])], d = f[std::size_t(fc[3])];
      if (face_ambiguous(a, b, c, d, 0.0)) ++ambiguous;
      for (const auto& [face, joins] : h.faces)
        if (std::size_t(face) == q) {
          EXPECT_TRUE(face_ambiguous(a, b, c, d, 0.0)) << kFaceNames[q];
          EXPECT_EQ(face_joins_inside(a, b, c, d, 0.0), joins) << kFaceNames[q];
        }
    }
    EXPECT_EQ(std::size_t(ambiguous), h.faces.size()) << "every ambiguous face is listed";
    EXPECT_EQ(decider_boundary_loops(f, 0.0), h.expected.boundary_loops);
    EXPECT_EQ(h.expected.euler, 2 * (long long)h.expected.components - (long long)h.expected.boundary_loops);
    for (const Witness& w : h.witnesses) {
      switch (w.kind) {
        case Witness::inside_path: EXPECT_GT(path_extreme(f, w.path, true), 0.01); break;
        case Witness::outside_path: EXPECT_LT(path_extreme(f, w.path, false), -0.01); break;
        case Witness::inside_plane: EXPECT_GT(plane_extreme(f, w.normal, w.offset, true), 0.01); break;
        case Witness::outside_plane: EXPECT_LT(plane_extreme(f, w.normal, w.offset, false), -0.01); break;
      }
    }
    EXPECT_GT(critical_gap(f, 0.0), 0.007);
  }
}

// Case 4 by the interior test: the two corners are joined exactly when a
// critical point of the trilinear inside the cell lies on their side of iso.
TEST(TrilinearReference, HandBuiltCase4FollowsTheBodySaddle) {
  for (const HandCell& h : hand_cells()) {
    if (std::string(h.name).rfind("4.1", 0) != 0) continue;
    SCOPED_TRACE(h.name);
    bool joined = false;
    for (const CriticalPoint& p : interior_critical_points(as_double(h.f))) joined = joined || p.value >= 0.0;
    EXPECT_EQ(joined, h.expected == kTunnel);
  }
}

// The reference gives the literature's topology for every hand-built cell,
// in each of the 48 orientations of the cube, and for the complement (f and
// 2 iso - f have the same isosurface).
TEST(TrilinearReference, GivesTheLiteratureTopologyInEveryOrientation) {
  std::size_t runs = 0;
  for (const HandCell& h : hand_cells()) {
    SCOPED_TRACE(h.name);
    for (const auto& perm : cube_symmetries()) {
      for (bool complement : {false, true}) {
        CellValues g = apply_symmetry(h.f, perm);
        if (complement)
          for (float& v : g) v = -v;
        const TrilinearTopology t = trilinear_topology(g, 0.0);
        ++runs;
        ASSERT_TRUE(t.certified) << describe(cell_volume(g));
        ASSERT_EQ(topology_of(t), h.expected) << to_string(topology_of(t)) << " for " << describe(cell_volume(g));
      }
    }
  }
  EXPECT_EQ(runs, hand_cells().size() * 96);
}

// A shifted threshold and a scale change leave the answer alone.
TEST(TrilinearReference, IndependentOfThresholdOffsetAndScale) {
  for (const HandCell& h : hand_cells()) {
    SCOPED_TRACE(h.name);
    for (double iso : {-3.5, 100.25}) {
      for (double scale : {1e-3, 40.0}) {
        CellValues g{};
        for (int c = 0; c < 8; ++c) g[std::size_t(c)] = float(iso + scale * double(h.f[std::size_t(c)]));
        const TrilinearTopology t = trilinear_topology(g, iso);
        ASSERT_TRUE(t.certified);
        EXPECT_EQ(topology_of(t), h.expected);
      }
    }
  }
}

// On random cells of all 256 sign patterns: the boundary loops are those the
// asymptotic decider gives, every cell has euler = 2 components - loops
// (disks and annuli only), and in case 4 the tunnel appears exactly when an
// interior critical point is on the corners' side of iso.
TEST(TrilinearReference, AgreesWithTheDeciderAndTheInteriorTestOnRandomCells) {
  struct Row {
    bool certified = false, loops_ok = false, euler_ok = false, case4 = false, tunnel = false, saddle_joins = false;
  };
  const std::size_t n = 256 * 40;
  const auto rows = parallel_map<Row>(n, [](std::size_t i) {
    Random r(101, i);
    // Every fifth cell is case 4 (two inside or two outside corners on a
    // body diagonal), where the interior decides.
    int pattern = int(i % 256);
    const bool case4 = i % 5 == 0;
    if (case4) {
      const int c = int(r.bits() % 4);
      pattern = (1 << c) | (1 << (7 - c));
      if (r.coin()) pattern ^= 255;
    }
    const CellValues f = random_cell(pattern, 0.0, r);
    const TrilinearTopology t = trilinear_topology(f, 0.0);
    Row row;
    row.certified = t.certified;
    row.loops_ok = t.boundary_loops == decider_boundary_loops(as_double(f), 0.0);
    row.euler_ok = t.euler == 2 * (long long)t.components - (long long)t.boundary_loops;
    row.case4 = case4;
    row.tunnel = t.components == 1 && t.boundary_loops == 2;
    const bool two_inside = std::popcount(unsigned(pattern)) == 2;
    for (const CriticalPoint& p : interior_critical_points(as_double(f))) row.saddle_joins = row.saddle_joins || ((p.value >= 0.0) == two_inside);
    return row;
  });
  std::size_t certified = 0, case4 = 0, tunnels = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Row& row = rows[i];
    if (!row.certified) continue;
    ++certified;
    EXPECT_TRUE(row.loops_ok) << "cell " << i;
    EXPECT_TRUE(row.euler_ok) << "cell " << i;
    if (row.case4) {
      ++case4;
      tunnels += row.tunnel;
      EXPECT_EQ(row.tunnel, row.saddle_joins) << "cell " << i;
    }
  }
  std::printf("[topology] reference vs decider: %zu of %zu random cells certified; %zu case-4 cells, %zu with a tunnel\n", certified, n,
              case4, tunnels);
  EXPECT_GE(certified, n - n / 1000);
  EXPECT_GT(tunnels, case4 / 50);           // both outcomes occur
  EXPECT_LT(tunnels, case4 - case4 / 50);
}

// A critical value at iso is a tie: the topology is the limit from below,
// certified when raising every sample by 2^-24 and by 2^-28 agree. Case 3
// with the face saddle exactly at iso: ((1)(1) - (-1)(-1)) / 4 = 0, so the
// face joins (a disk), as with every sample raised by 1%; lowered by 1% it
// separates.
TEST(TrilinearReference, CriticalValueAtIsoIsTheLimitFromBelow) {
  const CellValues f{1.0f, -1.0f, -1.0f, 1.0f, -2.0f, -2.0f, -2.0f, -2.0f};
  const auto s = face_saddle(1.0, -1.0, 1.0, -1.0);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->value, 0.0);
  const TrilinearTopology t = trilinear_topology(f, 0.0);
  EXPECT_TRUE(t.certified);
  EXPECT_TRUE(t.tied);
  EXPECT_TRUE(t.raises_agree);
  EXPECT_EQ(topology_of(t), kDisk);
  for (float shift : {0.01f, -0.01f}) {
    CellValues g = f;
    for (float& v : g) v += shift;
    const TrilinearTopology u = trilinear_topology(g, 0.0);
    EXPECT_TRUE(u.certified);
    EXPECT_FALSE(u.tied);
    EXPECT_EQ(topology_of(u), shift > 0 ? kDisk : kTwoDisks);
  }
}

// Near iso but not at it (the saddle 2e-10 of the scale above iso): no nearby
// threshold settles it in double, so the reference refuses at once.
TEST(TrilinearReference, RefusesCellsWithACriticalValueNearIso) {
  const CellValues f{1.0f, -1.0f, -1.0f, 1.0f, -2.0f, -2.0f, -2.0f, -2.0f};
  const TrilinearTopology t = trilinear_topology(f, -4e-10);
  EXPECT_FALSE(t.certified);
  EXPECT_FALSE(t.tied);
  EXPECT_EQ(t.attempts, 1);
  EXPECT_LE(t.critical_gap, 1e-9);
}

// A sample equal to iso counts as inside, as in the meshers.
TEST(TrilinearReference, SamplesAtIsoCountAsInside) {
  const CellValues f{0.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f, -1.0f};
  const TrilinearTopology t = trilinear_topology(f, 0.0);
  EXPECT_TRUE(t.certified);
  EXPECT_EQ(topology_of(t), kDisk);
  EXPECT_EQ(topology_of(measure_mesh(extract_isosurface(cell_volume(f), 0.0, MeshMethod::mc))), kDisk);
}

// interior_critical_points() returns points where the gradient vanishes,
// with and without an xyz term.
TEST(TrilinearReference, InteriorCriticalPointsAreCritical) {
  std::size_t found = 0;
  for (std::uint64_t i = 0; i < 4000; ++i) {
    Random r(404, i);
    std::array<double, 8> f{};
    for (double& v : f) v = 2.0 * r.uniform() - 1.0;
    if (i % 2 == 1) f[7] = f[3] + f[5] + f[6] - f[1] - f[2] - f[4] + f[0];  // no xyz term
    for (const CriticalPoint& p : interior_critical_points(f)) {
      ++found;
      const double h = 1e-6;
      const double gx = (trilinear(f, p.x + h, p.y, p.z) - trilinear(f, p.x - h, p.y, p.z)) / (2 * h);
      const double gy = (trilinear(f, p.x, p.y + h, p.z) - trilinear(f, p.x, p.y - h, p.z)) / (2 * h);
      const double gz = (trilinear(f, p.x, p.y, p.z + h) - trilinear(f, p.x, p.y, p.z - h)) / (2 * h);
      EXPECT_NEAR(gx, 0.0, 1e-7);
      EXPECT_NEAR(gy, 0.0, 1e-7);
      EXPECT_NEAR(gz, 0.0, 1e-7);
      EXPECT_NEAR(p.value, trilinear(f, p.x, p.y, p.z), 1e-12);
    }
  }
  EXPECT_GT(found, 400u);
}

// Certified answers do not depend on the resolution: cells and blocks at
// m = 3, 5 and 8 (one attempt each) agree wherever both are certified.
TEST(TrilinearReference, CertifiedAnswersDoNotDependOnResolution) {
  struct Row {
    int certified = 0;  // bit per resolution
    std::array<Topology, 3> t{};
  };
  const std::array<int, 3> ms{3, 5, 8};
  const std::size_t n = 3000;
  const auto rows = parallel_map<Row>(n, [&](std::size_t i) {
    Random r(202, i);
    const DenseVolume v = i % 3 == 0 ? random_block(3, 3, 3, 0.0, r) : cell_volume(random_cell(int(i % 256), 0.0, r));
    Row row;
    for (std::size_t k = 0; k < ms.size(); ++k) {
      TrilinearReferenceOptions o;
      o.subdivisions = ms[k];
      o.attempts = 1;
      const TrilinearTopology t = trilinear_topology(v, 0.0, o);
      row.certified |= int(t.certified) << k;
      row.t[k] = topology_of(t);
    }
    return row;
  });
  std::size_t compared = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = a + 1; b < 3; ++b)
        if ((rows[i].certified >> a & 1) && (rows[i].certified >> b & 1)) {
          ++compared;
          EXPECT_EQ(rows[i].t[a], rows[i].t[b]) << "item " << i << " m " << ms[a] << " vs " << ms[b];
        }
  EXPECT_GT(compared, 2 * n);
}

// Blocks: the reference of a block whose cells are separated by a plane of
// outside samples is the sum of the references of the two halves (each half
// with its own outside plane as a face).
TEST(TrilinearReference, AddsUpOverSeparatedHalves) {
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    Random r(303, seed);
    DenseVolume block = random_block(5, 3, 3, 0.0, r);
    for (Index k = 0; k < 3; ++k)
      for (Index j = 0; j < 3; ++j) block.at(2, j, k) = -0.5f;
    DenseVolume left = make_volume(3, 3, 3), right = make_volume(3, 3, 3);
    for (Index k = 0; k < 3; ++k)
      for (Index j = 0; j < 3; ++j)
        for (Index i = 0; i < 3; ++i) {
          left.at(i, j, k) = block.at(i, j, k);
          right.at(i, j, k) = block.at(i + 2, j, k);
        }
    const TrilinearTopology whole = trilinear_topology(block, 0.0), l = trilinear_topology(left, 0.0), rt = trilinear_topology(right, 0.0);
    if (!whole.certified || !l.certified || !rt.certified) continue;
    EXPECT_EQ(whole.components, l.components + rt.components) << describe(block);
    EXPECT_EQ(whole.euler, l.euler + rt.euler) << describe(block);
    EXPECT_EQ(whole.boundary_loops, l.boundary_loops + rt.boundary_loops) << describe(block);
  }
}

// Every method on the hand-built cells, in all 48 orientations and as
// complements: the literature's topology, named by configuration when not.
// Classic mc is counted: its table separates the inside corners on every
// ambiguous face and never makes a tunnel.
TEST(LiteratureCells, EveryMethodGivesTheStatedTopology) {
  for (MeshMethod method : all_mesh_methods()) {
    SCOPED_TRACE(to_string(method));
    std::size_t wrong = 0;
    std::string wrong_names;
    for (const HandCell& h : hand_cells()) {
      std::size_t wrong_here = 0;
      for (const auto& perm : cube_symmetries())
        for (bool complement : {false, true}) {
          CellValues g = apply_symmetry(h.f, perm);
          if (complement)
            for (float& v : g) v = -v;
          const Topology t = topology_of(measure_mesh(extract_isosurface(cell_volume(g), 0.0, method)));
          if (t == h.expected) continue;
          ++wrong_here;
          if (method != MeshMethod::mc && wrong_here == 1)
            ADD_FAILURE() << h.name << ": " << to_string(t) << " instead of " << to_string(h.expected) << " for " << describe(cell_volume(g));
        }
      wrong += wrong_here;
      if (wrong_here > 0) wrong_names += std::string(wrong_names.empty() ? "" : ", ") + h.name + " (" + std::to_string(wrong_here) + "/96)";
    }
    std::printf("[topology] hand-built cells: %s differs on %zu of %zu: %s\n", to_string(method).c_str(), wrong, hand_cells().size() * 96,
                wrong_names.empty() ? "none" : wrong_names.c_str());
    if (method == MeshMethod::mc) {
      EXPECT_EQ(wrong, 1872u) << "mc's count changed";
    } else {
      EXPECT_EQ(wrong, 0u);
    }
  }
}

}  // namespace
