// Grid geometry that strains precision: anisotropic spacing, large origins,
// values that differ in the last float digits. For every method:
//
//  - Mesh positions are origin + (index + t along the edge) * spacing, so a
//    volume meshed with another spacing or origin gives the same triangles,
//    with positions scaled per axis and shifted (to the float rounding of
//    the stored positions: 2^-24 of a coordinate, relative).
//  - With spacing (0.3, 1, 2.5) a sphere of radius 25 keeps its area and
//    volume within the bounds below of 4 pi R^2 and 4/3 pi R^3.
//  - At a scanner's origin, (-180.5, 240.25, 1350) mm, the mesh is that at
//    origin 0 shifted, to a float step of the largest coordinate (1.2e-4 mm,
//    1.7e-4 voxel), closed, with the same triangles; area and volume agree to
//    1e-5 relative. (Positions are float32, as in VTK's and OpenVDB's meshes:
//    at an origin of 1e6 a float step is 0.06, an eighth of these voxels.)
//  - Integer samples at integer thresholds (ties everywhere) at a scanner's
//    origin, axis-aligned and rotated: the float positions keep the vertices
//    either side of a sample at iso apart (closed, no coincident vertex, no
//    degenerate triangle), where 1e-6 of an edge is below a float step.
//  - Samples 9.99946 +- 1e-5 (about 10 float steps apart) at iso 9.99946 or
//    at a sample's exact value: closed, no degenerate triangle.
#include "stability_support.h"

#include <glm/gtc/matrix_transform.hpp>

#include <iomanip>
#include <numbers>
#include <random>

namespace isomesh::stability {
namespace {

class Geometry : public PerMethod {};
ISOMESH_FOR_EVERY_METHOD(Geometry);

// A smooth, non-symmetric field of the sample index, inside a border below 0.
DenseVolume wavy(const GridGeometry& g) {
  return make_volume(g, [&](Index i, Index j, Index k) {
    if (on_border(g, i, j, k)) return -1.0;
    const double x = double(i), y = double(j), z = double(k);
    return std::sin(0.41 * x + 0.3) * std::cos(0.27 * y - 0.2) + std::sin(0.33 * z + 0.13 * x) + 0.2;
  });
}

TEST_P(Geometry, AnisotropicSpacingKeepsASphere) {
  const double r = 25.0;
  const Vec3 s(0.3, 1.0, 2.5);
  GridGeometry g;
  for (int a = 0; a < 3; ++a) {
    g.dims[std::size_t(a)] = Index(std::floor(2.0 * (r + 2.0 * s[a]) / s[a])) + 1;
    g.origin[a] = -0.5 * double(g.dims[std::size_t(a)] - 1) * s[a];
  }
  g.spacing = s;
  const DenseVolume v = make_volume(g, [&](Index i, Index j, Index k) { return r - glm::length(g.world(double(i), double(j), double(k))); });
  const MeshMeasures m = measure(v, 0.0);
  EXPECT_TRUE(clean_closed(m));
  EXPECT_EQ(m.components, 1u);
  EXPECT_EQ(m.euler, 2);
  const double area = 4.0 * std::numbers::pi * r * r, volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  // Measured (mc and mc33 alike): area -0.113%, volume -0.211%; the coarse z
  // spacing of 0.1 R dominates. Bound: 0.5%.
  EXPECT_NEAR(m.area, area, 0.005 * area);
  EXPECT_NEAR(m.volume, volume, 0.005 * volume);
  EXPECT_LT(m.volume, volume);  // marching cubes cuts chords inside a convex surface
}

TEST_P(Geometry, SpacingScalesPositionsPerAxis) {
  const GridGeometry unit = cube_grid(23, 19, 17);
  GridGeometry aniso = unit;
  aniso.spacing = Vec3(0.3, 1.0, 2.5);
  DenseVolume a = wavy(unit);
  DenseVolume b(aniso);
  std::copy(a.data(), a.data() + a.size(), b.data());
  for (double iso : {0.0, 0.35, -0.4}) {
    SCOPED_TRACE(iso);
    const IndexedMesh ma = mesh(a, iso), mb = mesh(b, iso);
    ASSERT_EQ(ma.triangle_count(), mb.triangle_count());
    ASSERT_EQ(ma.vertex_count(), mb.vertex_count());
    EXPECT_TRUE(std::equal(ma.triangles.begin(), ma.triangles.end(), mb.triangles.begin()));
    double worst = 0.0;
    for (std::size_t n = 0; n < ma.vertex_count(); ++n)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(double(mb.positions[n][c]) - double(ma.positions[n][c]) * aniso.spacing[c]) / aniso.spacing[c]);
    EXPECT_LE(worst, 4e-6);  // two float steps at 23 voxels
    const MeshMeasures ra = measure_mesh(ma), rb = measure_mesh(mb);
    EXPECT_TRUE(clean_closed(ra));
    EXPECT_TRUE(clean_closed(rb));
    expect_same_topology(ra, rb);
    EXPECT_NEAR(rb.volume, 0.75 * ra.volume, 1e-6 * ra.volume);
  }
}

TEST_P(Geometry, LargeOriginShiftsTheSameMesh) {
  const GridGeometry near = cube_grid(21, 18, 16, Vec3(0.5, 0.5, 0.7));
  GridGeometry far = near;
  far.origin = Vec3(-180.5, 240.25, 1350.0);
  const DenseVolume a = wavy(near);
  DenseVolume b(far);
  std::copy(a.data(), a.data() + a.size(), b.data());
  for (double iso : {0.0, 0.5, -0.3}) {
    SCOPED_TRACE(iso);
    const IndexedMesh ma = mesh(a, iso), mb = mesh(b, iso);
    ASSERT_EQ(ma.vertex_count(), mb.vertex_count());
    ASSERT_EQ(ma.triangle_count(), mb.triangle_count());
    EXPECT_TRUE(std::equal(ma.triangles.begin(), ma.triangles.end(), mb.triangles.begin()));
    double worst = 0.0;
    for (std::size_t n = 0; n < ma.vertex_count(); ++n)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(double(mb.positions[n][c]) - far.origin[c] - double(ma.positions[n][c])) / far.spacing[c]);
    EXPECT_LE(worst, std::ldexp(1400.0, -23) / 0.5);  // a float step at the largest coordinate
    const MeshMeasures ra = measure_mesh(ma), rb = measure_mesh(mb);
    EXPECT_TRUE(clean_closed(rb));
    expect_same_topology(ra, rb);
    EXPECT_NEAR(rb.area, ra.area, 1e-5 * ra.area);
    EXPECT_NEAR(rb.volume, ra.volume, 1e-5 * ra.volume);
  }
}

TEST_P(Geometry, TiesAtAScannerOriginStayApartInFloat) {
  GridGeometry aligned = cube_grid(26, 24, 22, Vec3(1.0), Vec3(-90.0, -126.0, -72.0));
  GridGeometry rotated = aligned;
  rotated.origin = Vec3(-250.0, 310.0, 1200.0);
  rotated.spacing = Vec3(0.7, 0.7, 1.5);
  rotated.axes = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, Vec3(1.0, -2.0, 0.5)));
  for (const GridGeometry* g : {&aligned, &rotated}) {
    // The float step at these coordinates is 30 to 60 times 1e-6 of an edge.
    ASSERT_GT(std::ldexp(std::abs(g->origin.z), -24), 1e-6 * g->spacing.z);
    std::mt19937 rng(7);
    std::uniform_int_distribution<int> value(0, 3);
    const DenseVolume v = make_volume(*g, [&](Index i, Index j, Index k) { return on_border(*g, i, j, k) ? -1.0 : double(value(rng)); });
    for (double iso : {0.0, 1.0, 2.0, 3.0}) {
      SCOPED_TRACE(testing::Message() << (g == &aligned ? "aligned" : "rotated") << " iso " << iso);
      const MeshMeasures m = measure(v, iso);
      EXPECT_GT(m.triangles, 100u);
      EXPECT_TRUE(clean_closed(m));
    }
  }
}

TEST_P(Geometry, ValuesCloseInFloatPrecision) {
  const double base = 9.99946, step = 1e-5;
  const GridGeometry g = cube_grid(16, 15, 14);
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> level(-2, 2);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // Five levels base + {-2, -1, 0, 1, 2} * step / 2 (many exact ties), and
    // a continuum base + u * step; the border at base - step is outside.
    const DenseVolume levels = make_volume(g, [&](Index i, Index j, Index k) {
      return on_border(g, i, j, k) ? base - step : base + 0.5 * step * double(level(rng));
    });
    const DenseVolume continuum = make_volume(g, [&](Index i, Index j, Index k) {
      return on_border(g, i, j, k) ? base - step : base + step * u(rng);
    });
    const float at = float(base);
    for (const DenseVolume* v : {&levels, &continuum}) {
      for (double iso : {base, double(at), double(std::nextafter(at, 0.0f)), double(std::nextafter(at, 20.0f)), base - 0.5 * step,
                         double(float(base + 0.5 * step))}) {
        SCOPED_TRACE(testing::Message() << "seed " << seed << (v == &levels ? " levels" : " continuum") << " iso "
                                        << std::setprecision(10) << iso);
        const MeshMeasures m = measure(*v, iso);
        EXPECT_TRUE(clean_closed(m));
        EXPECT_GT(m.triangles, 0u);
        // Raising the samples at iso by one float step (9.5e-7 here) is no
        // longer infinitesimal against a spread of 1e-5: the interpolant's
        // saddles can move across iso. Only classic mc, which sees signs
        // alone, must agree with that stand-in; mc33 takes the exact limit
        // from below (raising every sample alike), checked against the
        // trilinear reference in equal_to_iso_test.cpp and topology/ties_test.cpp.
        if (count_equal(*v, iso) > 0 && method() == MeshMethod::mc) expect_same_topology(m, measure(raise_samples_at(*v, iso), iso));
      }
    }
  }
  // The case as stated: one sample at 9.99946 with its six neighbours at
  // 9.99946 + 1e-5 (x), - 1e-5 (y, z), in a block at base - 1e-5.
  DenseVolume one(cube_grid(5, 5, 5), float(base - step));
  one.at(2, 2, 2) = float(base);
  one.at(1, 2, 2) = one.at(3, 2, 2) = float(base + step);
  for (double iso : {base, double(float(base))}) {
    const MeshMeasures m = measure(one, iso);
    EXPECT_TRUE(clean_closed(m));
    EXPECT_EQ(m.components, 1u);
    EXPECT_EQ(m.euler, 2);
  }
}

}  // namespace
}  // namespace isomesh::stability
