// Samples exactly equal to the threshold: integer scans at integer
// thresholds, plateaus, checkerboards. The rule, for every method:
//
//  - A sample equal to iso is inside (inside is f >= iso).
//  - The mesh has the topology of the same volume with every such sample
//    raised by an infinitesimal amount: same vertices, triangles, edges,
//    components, Euler characteristic and boundary.
//  - By default every vertex is kept at least min_edge_fraction = 1e-6 of its
//    edge from both samples, so the vertices of the edges that leave a sample
//    at iso do not coincide: no coincident vertices and no zero-area
//    triangles, and the surface moves by at most 1e-6 of a voxel.
//  - With min_edge_fraction = 0 (--vertex-rule raw) those vertices sit on the sample:
//    coincident vertices and zero-area triangles, as the cases below show.
//  - Where the border samples are outside the surface stays inside the
//    volume and is closed and manifold; where inside samples reach the border
//    it is cut open there, with boundary loops along the border.
#include "heavy_tests.h"
#include "stability_support.h"

#include <random>

namespace isomesh::stability {
namespace {

constexpr double kIso = 3.0;

class EqualToIso : public PerMethod {};
ISOMESH_FOR_EVERY_METHOD(EqualToIso);

// One sample at iso among samples at iso - 1: an octahedron around it, its six
// vertices 1e-6 of an edge from it.
TEST_P(EqualToIso, SingleSampleGivesATinyOctahedron) {
  const DenseVolume v = make_volume(cube_grid(5, 5, 5), [](Index i, Index j, Index k) {
    return i == 2 && j == 2 && k == 2 ? kIso : kIso - 1.0;
  });
  const MeshMeasures m = measure(v, kIso);
  EXPECT_TRUE(clean_closed(m));
  EXPECT_EQ(m.vertices, 6u);
  EXPECT_EQ(m.triangles, 8u);
  EXPECT_EQ(m.components, 1u);
  EXPECT_EQ(m.euler, 2);
  // An octahedron with vertices r from its centre: area 4 sqrt(3) r^2, volume
  // 4 r^3 / 3, where r is 1e-6 as the float positions round it at 2 (2^-20,
  // the same on both sides of the sample).
  const double r = double(float(2.0 + 1e-6)) - 2.0;
  ASSERT_EQ(2.0 - double(float(2.0 - 1e-6)), r);
  EXPECT_NEAR(m.area, 4.0 * std::sqrt(3.0) * r * r, 1e-18);
  EXPECT_NEAR(m.volume, 4.0 / 3.0 * r * r * r, 1e-24);

  // Raw: all six vertices on the sample; all eight triangles have zero area.
  const MeshMeasures raw = measure(v, kIso, 0.0);
  EXPECT_EQ(raw.vertices, 6u);
  EXPECT_EQ(raw.triangles, 8u);
  EXPECT_EQ(raw.coincident_vertices, 5u);
  EXPECT_EQ(raw.degenerate_triangles, 8u);
  EXPECT_EQ(raw.area, 0.0);
  // Topology is that of the indices, the same as by default.
  EXPECT_EQ(raw.euler, 2);
  EXPECT_EQ(raw.boundary_edges, 0u);
}

// A plateau: a 4x4x4 block of samples at iso in samples at iso - 1. The
// surface wraps the block 1e-6 outside its sample planes: a sphere with
// V = 6 m^2 vertices (one per edge leaving the block), hence F = 2V - 4.
TEST_P(EqualToIso, PlateauBlockIsClosedAndHugsTheBlock) {
  constexpr Index m = 4;
  const DenseVolume v = make_volume(cube_grid(m + 4, m + 4, m + 4), [](Index i, Index j, Index k) {
    const bool in = i >= 2 && i < 2 + m && j >= 2 && j < 2 + m && k >= 2 && k < 2 + m;
    return in ? kIso : kIso - 1.0;
  });
  const MeshMeasures me = measure(v, kIso);
  EXPECT_TRUE(clean_closed(me));
  EXPECT_EQ(me.vertices, std::size_t(6 * m * m));
  EXPECT_EQ(me.triangles, std::size_t(12 * m * m - 4));
  EXPECT_EQ(me.components, 1u);
  EXPECT_EQ(me.euler, 2);
  // The block spans (m - 1)^3 = 27 of volume and 6 (m - 1)^2 = 54 of area;
  // the corner and edge cells cut off a little, the 1e-6 offset adds a little.
  EXPECT_NEAR(me.volume, 27.0, 2.0);
  EXPECT_LT(me.volume, 27.0 + 1e-4);
  EXPECT_NEAR(me.area, 54.0, 4.0);
  expect_same_topology(me, measure(raise_samples_at(v, kIso), kIso));

  // Raw: a sample on an edge of the block has 2 outward edges, one at a corner
  // 3: 12 (m - 2) + 8 * 2 coincident vertices.
  const MeshMeasures raw = measure(v, kIso, 0.0);
  EXPECT_EQ(raw.coincident_vertices, std::size_t(12 * (m - 2) + 16));
  EXPECT_GT(raw.degenerate_triangles, 0u);
}

// Checkerboard of iso and iso - 1 inside a border at iso - 1: every inside
// sample has only outside neighbours along the axes, and on every face and
// inside every cell the trilinear interpolant separates them (its values there
// are below iso), so each inside sample gets its own octahedron.
TEST_P(EqualToIso, CheckerboardOfIsoAndBelowIsolatesEverySample) {
  constexpr Index n = 8;
  const GridGeometry g = cube_grid(n, n, n);
  const DenseVolume v = make_volume(g, [&](Index i, Index j, Index k) {
    return !on_border(g, i, j, k) && (i + j + k) % 2 == 0 ? kIso : kIso - 1.0;
  });
  const std::size_t inside = count_equal(v, kIso);
  ASSERT_EQ(inside, 108u);  // half of the 6^3 interior samples
  const MeshMeasures m = measure(v, kIso);
  EXPECT_TRUE(clean_closed(m));
  EXPECT_EQ(m.vertices, 6 * inside);
  EXPECT_EQ(m.triangles, 8 * inside);
  EXPECT_EQ(m.components, inside);
  EXPECT_EQ(m.euler, static_cast<long long>(2 * inside));
  expect_same_topology(m, measure(raise_samples_at(v, kIso), kIso));

  const MeshMeasures raw = measure(v, kIso, 0.0);
  EXPECT_EQ(raw.coincident_vertices, 5 * inside);
  EXPECT_EQ(raw.degenerate_triangles, 8 * inside);
}

// Checkerboard of iso and iso + 1 inside a border at iso - 1: all interior
// samples are inside, so the surface is one box around the 6^3 interior.
TEST_P(EqualToIso, CheckerboardOfIsoAndAboveIsOneBox) {
  constexpr Index n = 8, m = n - 2;
  const GridGeometry g = cube_grid(n, n, n);
  const DenseVolume v = make_volume(g, [&](Index i, Index j, Index k) {
    return on_border(g, i, j, k) ? kIso - 1.0 : (i + j + k) % 2 == 0 ? kIso : kIso + 1.0;
  });
  const MeshMeasures me = measure(v, kIso);
  EXPECT_TRUE(clean_closed(me));
  EXPECT_EQ(me.vertices, std::size_t(6 * m * m));
  EXPECT_EQ(me.triangles, std::size_t(12 * m * m - 4));
  EXPECT_EQ(me.components, 1u);
  EXPECT_EQ(me.euler, 2);
  expect_same_topology(me, measure(raise_samples_at(v, kIso), kIso));
}

// Three values in a diagonal pattern, (i + j + k) mod 3 -> iso - 1, iso,
// iso + 1: many ambiguous faces with corners at iso.
TEST_P(EqualToIso, ThreeValuePatternIsClosedAndFollowsTheRule) {
  constexpr Index n = 11;
  const GridGeometry g = cube_grid(n, n, n);
  const DenseVolume v = make_volume(g, [&](Index i, Index j, Index k) {
    return on_border(g, i, j, k) ? kIso - 1.0 : kIso - 1.0 + double((i + j + k) % 3);
  });
  const MeshMeasures m = measure(v, kIso);
  EXPECT_TRUE(clean_closed(m));
  EXPECT_GT(m.triangles, 0u);
  expect_same_topology(m, measure(raise_samples_at(v, kIso), kIso));
  EXPECT_TRUE(expect_trilinear_topology(method(), v, kIso, m));
  // The same pattern shifted so that iso falls on the other values.
  for (double iso : {kIso - 1.0, kIso + 1.0, kIso - 0.5, kIso + 0.5}) {
    SCOPED_TRACE(iso);
    const MeshMeasures mi = measure(v, iso);
    EXPECT_TRUE(clean_closed(mi));
    // At iso - 1, the lowest value, every sample is inside: no surface.
    if (iso == kIso - 1.0) EXPECT_EQ(mi.triangles, 0u);
    else EXPECT_GT(mi.triangles, 0u);
    expect_same_topology(mi, measure(raise_samples_at(v, iso), iso));
    EXPECT_TRUE(expect_trilinear_topology(method(), v, iso, mi));
  }
}

// A plane through a layer of samples: f = i, iso = 3. The surface reaches
// the border, so it is an open disk: N^2 vertices, 2 (N - 1)^2 triangles, one
// boundary loop of 4 (N - 1) edges, Euler characteristic 1.
TEST_P(EqualToIso, PlaneThroughSamplesIsAnOpenDisk) {
  constexpr Index n = 8;
  const DenseVolume v = make_volume(cube_grid(n, n, n), [](Index i, Index, Index) { return double(i); });
  const MeshMeasures m = measure(v, kIso);
  EXPECT_TRUE(clean_open(m));
  EXPECT_EQ(m.vertices, std::size_t(n * n));
  EXPECT_EQ(m.triangles, std::size_t(2 * (n - 1) * (n - 1)));
  EXPECT_EQ(m.components, 1u);
  EXPECT_EQ(m.euler, 1);
  EXPECT_EQ(m.boundary_loops, 1u);
  EXPECT_EQ(m.boundary_edges, std::size_t(4 * (n - 1)));
  EXPECT_NEAR(m.area, double((n - 1) * (n - 1)), 1e-9);
  // Raw: the plane lies exactly on the samples at i = 3 and is still clean:
  // each of them ends only one crossed edge (from i = 2), so no two vertices meet.
  const MeshMeasures raw = measure(v, kIso, 0.0);
  EXPECT_EQ(raw.coincident_vertices, 0u);
  EXPECT_EQ(raw.degenerate_triangles, 0u);
}

// Integer-valued "scan" of a ball: round(10 (R - |x - c|)), threshold 0 and
// others: many samples equal to the threshold, on a curved surface.
TEST_P(EqualToIso, IntegerBallAtIntegerThresholds) {
  constexpr Index n = 24;
  const DenseVolume v = make_volume(cube_grid(n, n, n), [](Index i, Index j, Index k) {
    const double d = std::sqrt(double((i - 11) * (i - 11) + (j - 12) * (j - 12) + (k - 11) * (k - 11)));
    return std::round(10.0 * (9.0 - d));
  });
  for (double iso : {-10.0, -5.0, 0.0, 7.0, 30.0, 60.0}) {
    SCOPED_TRACE(iso);
    ASSERT_GT(count_equal(v, iso), 0u);
    const MeshMeasures m = measure(v, iso);
    EXPECT_TRUE(clean_closed(m));
    EXPECT_EQ(m.components, 1u);
    EXPECT_EQ(m.euler, 2);
    expect_same_topology(m, measure(raise_samples_at(v, iso), iso));
    EXPECT_TRUE(expect_trilinear_topology(method(), v, iso, m));
  }
}

// Random integer volumes in {-2, ..., 2} inside a border of -3, at every
// integer threshold in the range and between them (fixed seeds): closed and
// clean for every method. Integer values also put face and cell saddles of
// the trilinear interpolant exactly at iso without any sample there (faces
// with corners 1, 1, -1, -1 about iso). Raising only the samples at iso by
// a float step is then no stand-in for the limit from below (it moves those
// saddles), so that comparison is made for classic marching cubes only
// (which sees signs alone); mc33 is checked against the trilinear reference,
// which raises every sample alike (issue 14: these volumes gave mc33 extra
// handles and wrongly merged pieces before ties were decided exactly).
TEST_P(EqualToIso, RandomIntegerVolumes) {
  int volumes = 0, certified = 0;
  const std::size_t stride = test::heavy_stride();  // every seed but under the sanitizers
  for (unsigned seed : {1u, 2u, 3u, 4u}) {
    if ((seed - 1) % stride != 0) continue;
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> value(-2, 2);
    const GridGeometry g = cube_grid(14, 13, 12);
    const DenseVolume v = make_volume(g, [&](Index i, Index j, Index k) { return on_border(g, i, j, k) ? -3.0 : double(value(rng)); });
    for (double iso : {-2.0, -1.5, -1.0, 0.0, 0.5, 1.0, 2.0}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " iso " << iso);
      const MeshMeasures m = measure(v, iso);
      EXPECT_TRUE(clean_closed(m));
      EXPECT_GT(m.triangles, 0u);
      if (method() == MeshMethod::mc) expect_same_topology(m, measure(raise_samples_at(v, iso), iso));
      ++volumes;
      certified += expect_trilinear_topology(method(), v, iso, m);
    }
  }
  // Measured: the reference settles 27 of the 28 (seed 3 at iso 0.5 runs out of attempts).
  EXPECT_GE(certified, volumes - 2);
}

// Generic random values with a quarter of the samples set exactly to iso:
// closed, clean, and the topology of the volume with those samples raised.
TEST_P(EqualToIso, GenericValuesWithSamplesSnappedToIso) {
  for (unsigned seed : {5u, 6u, 7u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> snap(0, 3);
    const GridGeometry g = cube_grid(15, 14, 13);
    const DenseVolume v = make_volume(g, [&](Index i, Index j, Index k) {
      return on_border(g, i, j, k) ? kIso - 2.0 : snap(rng) == 0 ? kIso : kIso + u(rng);
    });
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    ASSERT_GT(count_equal(v, kIso), 400u);
    const MeshMeasures m = measure(v, kIso);
    EXPECT_TRUE(clean_closed(m));
    expect_same_topology(m, measure(raise_samples_at(v, kIso), kIso));
    EXPECT_TRUE(expect_trilinear_topology(method(), v, kIso, m));
  }
}

}  // namespace
}  // namespace isomesh::stability
