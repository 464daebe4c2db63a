// The ray marcher against closed forms: homogeneous slab and sphere
// transmittance, uniform fog, convergence with the step, and the rendering's
// invariants (skipping empty space, thread count).
#include "isomesh/render/volume_marcher.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/field/hypertexture.h"
#include "isomesh/render/fog.h"
#include "isomesh/volume/volume_field.h"

#include "render_test_fields.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

using namespace isomesh;
using namespace isomesh::test;

namespace {

// density = value, no colour: the marcher measures transmittance only.
TransferFunction identity_transfer() {
  return TransferFunction("identity", {{0.0, 0.0, Vec3(1.0)}, {1.0, 1.0, Vec3(1.0)}}, 0.0, 0.0, 1.0);
}

// The default step: half a voxel of a 128-voxel grid across the bounds' longest side.
double default_step(const Box3& b) {
  const Vec3 s = b.size();
  return 0.5 * std::max({s.x, s.y, s.z}) / 128.0;
}

TEST(VolumeMarcher, HomogeneousSlabTransmittanceIsExpOfMinusSigmaLength) {
  // The slab is the field's bounds: the march covers exactly the chord in it.
  const Box3 slab{Vec3(-1.0, -1.0, -0.15), Vec3(1.0, 1.0, 0.25)};  // 0.4 thick in z
  const double sigma = 1.5;
  const SlabField field(slab, slab, 1.0);
  const TransferFunction tf = identity_transfer();
  VolumeRenderOptions o;
  o.step = default_step(slab);
  o.extinction = sigma;
  o.opacity_epsilon = 0.0;
  const VolumeMarcher m(field, tf, o);
  double worst = 0.0;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  for (int n = 0; n < 200; ++n) {
    // Rays from above through the slab at up to ~35 degrees from its normal.
    const Vec3 origin(0.3 * u(rng), 0.3 * u(rng), 1.5);  // stays inside the slab's sides
    const Vec3 dir = glm::normalize(Vec3(u(rng), u(rng), -1.0));
    const double length = 0.4 / std::abs(dir.z);
    const RayResult r = m.march({origin, dir});
    ASSERT_TRUE(r.hit);
    worst = std::max(worst, std::abs(r.transmittance - std::exp(-sigma * length)));
  }
  EXPECT_LT(worst, 1e-3);
}

// Midpoint sampling puts each surface of a discontinuous density up to half a
// step off, so |T − exp(−σL)| <= T·σ·step: with the default step (1/256 here)
// that stays below 1e-3 for σ up to 0.25 on every chord, grazing ones included.
TEST(VolumeMarcher, HomogeneousSphereTransmittanceIsExpOfMinusSigmaChord) {
  const double radius = 0.5, sigma = 0.25;
  const BallField field(Vec3(0.1, -0.2, 0.05), radius, 1.0);
  const TransferFunction tf = identity_transfer();
  VolumeRenderOptions o;
  o.step = default_step(field.bounds());
  o.extinction = sigma;
  o.opacity_epsilon = 0.0;
  const VolumeMarcher m(field, tf, o);
  double worst = 0.0;
  for (int n = 0; n < 100; ++n) {
    const double b = radius * n / 100.0;  // impact parameter
    const Vec3 dir = glm::normalize(Vec3(1.0, 0.3, -0.2));
    Vec3 side = glm::normalize(glm::cross(dir, Vec3(0.0, 0.0, 1.0)));
    const Vec3 origin = Vec3(0.1, -0.2, 0.05) - 3.0 * dir + b * side;
    const double chord = 2.0 * std::sqrt(radius * radius - b * b);
    const RayResult r = m.march({origin, dir});
    worst = std::max(worst, std::abs(r.transmittance - std::exp(-sigma * chord)));
  }
  EXPECT_LT(worst, 1e-3);
  // A ray that misses the bounds passes everything.
  EXPECT_EQ(m.march({Vec3(5.0), Vec3(0.0, 0.0, 1.0)}).transmittance, 1.0);
}

TEST(VolumeMarcher, UniformFogEqualsTheClosedForm) {
  const Vec3 fog_color(0.6, 0.7, 0.8), object(0.9, 0.2, 0.1);
  for (double h : {0.1, 0.5, 0.9}) {
    const SlabField field(Box3::cube(1.0), Box3::cube(1.0), 1.0);
    const TransferFunction fog("fog", {{0.0, 1.0, fog_color}}, 0.0, 1.0, 1.0);
    VolumeRenderOptions o;
    o.step = default_step(field.bounds());
    o.extinction = fog_extinction(h);
    o.opacity_epsilon = 0.0;
    o.background = object;
    const VolumeMarcher m(field, fog, o);
    for (const Vec3 dir : {Vec3(0.0, 0.0, -1.0), glm::normalize(Vec3(0.1, -0.15, -1.0))}) {
      const Ray ray{Vec3(0.0, 0.0, 4.0), dir};
      double t0 = 0.0, t1 = 0.0;
      ASSERT_TRUE(clip_ray(ray, field.bounds(), t0, t1));
      const RayResult r = m.march(ray);
      const Vec3 marched = r.color + r.transmittance * object;
      const Vec3 closed = fog_blend(object, fog_color, h, t1 - t0);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(marched[c], closed[c], 1e-3) << "h " << h;
      EXPECT_NEAR(r.transmittance, fog_fraction(h, t1 - t0), 1e-6);
    }
  }
  // f = 2^(log2(1 − h)·z): half the light passes a unit of fog of density 0.5.
  EXPECT_DOUBLE_EQ(fog_fraction(0.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(fog_fraction(0.5, 2.0), 0.25);
}

TEST(VolumeMarcher, FogImageBlendsMediumAndBackgroundByDepth) {
  VolumeImage objects{ColorImage(2, 1), FloatImage(2, 1)};
  objects.color.at(0, 0) = glm::vec4(0.4f, 0.2f, 0.0f, 1.0f);  // opaque medium at depth 1
  objects.depth.at(0, 0) = 1.0f;
  objects.color.at(1, 0) = glm::vec4(0.0f);                     // nothing: background at 3
  const ColorImage out = fog_image(objects, 0.5, Vec3(1.0), Vec3(0.0, 0.0, 0.8), 3.0);
  EXPECT_NEAR(out.at(0, 0).r, 0.5 * 0.4 + 0.5, 1e-6);
  EXPECT_NEAR(out.at(0, 0).g, 0.5 * 0.2 + 0.5, 1e-6);
  EXPECT_NEAR(out.at(1, 0).b, 0.125 * 0.8 + 0.875, 1e-6);
  EXPECT_NEAR(out.at(1, 0).r, 0.875, 1e-6);
  EXPECT_EQ(out.at(1, 0).a, 1.0f);
}

// Shadowed single scattering through a smooth bump lit from the side: the
// error against a fine reference falls with the step squared (midpoint rule).
TEST(VolumeMarcher, HalvingTheStepReducesTheError) {
  const BumpField field(Vec3(0.0), 0.8, Box3::cube(1.0));
  const TransferFunction tf("white", {{0.0, 0.0, Vec3(1.0)}, {1.0, 1.0, Vec3(1.0)}}, 1.0, 0.0, 1.0);
  auto colors = [&](double step) {
    VolumeRenderOptions o;
    o.step = step;
    o.shadow_step = step;
    o.extinction = 3.0;
    o.opacity_epsilon = 0.0;
    o.shadow_epsilon = 0.0;
    o.lights = {Light{Light::Kind::directional, Vec3(-1.0, -0.3, 0.2)}};
    o.phase = PhaseFunction(PhaseFunction::Kind::henyey_greenstein, 0.3);
    const VolumeMarcher m(field, tf, o);
    std::vector<double> v;
    for (int n = 0; n < 6; ++n) {
      const RayResult r = m.march({Vec3(-0.5 + 0.17 * n, 0.1 * n - 0.2, 3.0), glm::normalize(Vec3(0.05, -0.02, -1.0))});
      v.push_back(r.color.r);
      v.push_back(r.transmittance);
    }
    return v;
  };
  const double coarse = 0.04;
  const std::vector<double> ref = colors(coarse / 32.0), a = colors(coarse), b = colors(coarse / 2.0);
  double ea = 0.0, eb = 0.0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    ea += std::abs(a[i] - ref[i]);
    eb += std::abs(b[i] - ref[i]);
  }
  std::printf("[render] step %g: error %.3e, step %g: %.3e, ratio %.2f\n", coarse, ea, coarse / 2.0, eb, ea / eb);
  EXPECT_GT(ea, 1e-6);  // the coarse step is measurably off
  EXPECT_GE(ea / eb, 1.8) << "error " << ea << " at step " << coarse << ", " << eb << " at half";
}

Camera test_camera(const Box3& b, int size) { return frame_bounds(b, size, size, Vec3(1.0, 0.7, 1.4)); }

TEST(VolumeMarcher, SkippingEmptySpaceKeepsTheImageOfASparseScene) {
  // A small glowing fire and a small scattering cloud in a box eight times wider.
  const FireField fire(Vec3(0.35, 0.2, -0.3), 0.35, 7);
  const ReboundedField sparse_fire(fire, Box3::cube(1.0));
  const HypertextureField cloud(Vec3(-0.4, -0.3, 0.3), 0.12, 0.35, NoiseField(NoiseKind::fbm, 3, 6.0, 4), 0.8, 0.5, 0.75);
  const ReboundedField sparse_cloud(cloud, Box3::cube(1.0));
  struct Case { const Field* field; TransferFunction tf; };
  for (const Case& c : {Case{&sparse_fire, fire_transfer()}, Case{&sparse_cloud, cloud_transfer()}}) {
    const OccupancyGrid grid = OccupancyGrid::from_field(*c.field, c.field->bounds(), c.tf);
    EXPECT_LT(grid.occupied_fraction(), 0.3) << c.tf.name();
    VolumeRenderOptions o;
    o.step = default_step(c.field->bounds());
    o.extinction = 15.0;
    o.ambient = Vec3(0.1);
    const Camera cam = test_camera(c.field->bounds(), 48);
    const VolumeImage off = render_volume(*c.field, c.tf, cam, o);
    o.skip = &grid;
    const VolumeImage on = render_volume(*c.field, c.tf, cam, o);
    EXPECT_LE(max_channel_difference(off.color, on.color), 1.0f / 255.0f) << c.tf.name();
    // Not a black image: the medium is seen.
    float brightest = 0.0f;
    for (std::size_t i = 0; i < on.color.size(); ++i) brightest = std::max(brightest, on.color.data()[i].r);
    EXPECT_GT(brightest, 0.2f) << c.tf.name();
  }
}

// Two scattering bumps one behind the other: camera rays cross two occupied
// runs, and each sample's shadow rays are skipped too, without disturbing them.
class TwoBumps final : public Field {
 public:
  double value(const Vec3& p) const override { return std::max(a_.value(p), b_.value(p)); }
  Box3 bounds() const override { return Box3::cube(1.0); }

 private:
  BumpField a_{Vec3(0.55), 0.3, Box3::cube(1.0)}, b_{Vec3(-0.55), 0.3, Box3::cube(1.0)};
};

TEST(VolumeMarcher, SkippingKeepsTheImageWhenRaysCrossSeveralOccupiedRuns) {
  const TwoBumps field;
  // Density from value 0.1 up: above the skip grid's margin (5% of the value range), so the space between is empty.
  const TransferFunction tf("white", {{0.1, 0.0, Vec3(1.0)}, {0.3, 1.0, Vec3(1.0)}}, 1.0, 0.0, 1.0);
  const OccupancyGrid grid = OccupancyGrid::from_field(field, field.bounds(), tf);
  EXPECT_LT(grid.occupied_fraction(), 0.2);
  VolumeRenderOptions o;
  o.step = default_step(field.bounds());
  o.extinction = 4.0;
  // Lit from behind the far bump: shadow rays from the near one cross two occupied runs as well.
  o.lights = {Light{Light::Kind::directional, Vec3(1.0, 1.0, 1.05)}};
  o.phase = PhaseFunction(PhaseFunction::Kind::henyey_greenstein, 0.5);
  const Camera cam = frame_bounds(field.bounds(), 40, 40, Vec3(1.0, 1.0, 1.05));
  const VolumeImage off = render_volume(field, tf, cam, o);
  o.skip = &grid;
  const VolumeImage on = render_volume(field, tf, cam, o);
  EXPECT_LE(max_channel_difference(off.color, on.color), 1.0f / 255.0f);
  // The centre ray sees the far bump through the near one.
  std::vector<RayInterval> iv;
  const Ray centre = cam.pixel_ray(20, 20);
  double t0 = 0.0, t1 = 0.0;
  ASSERT_TRUE(clip_ray(centre, field.bounds(), t0, t1));
  grid.occupied_intervals(centre, t0, t1, iv);
  EXPECT_EQ(iv.size(), 2u);
}

// A scan-like volume on a rotated, mirrored, anisotropic grid: two blobs.
DenseVolume blob_volume() {
  GridGeometry g;
  g.dims = {40, 34, 28};
  g.spacing = Vec3(1.0, 1.2, 1.5);
  g.origin = Vec3(-20.0, -18.0, -20.0);
  const glm::dmat3 rot = glm::dmat3(glm::rotate(glm::dmat4(1.0), 0.4, glm::normalize(Vec3(1.0, 2.0, 0.5))));
  g.axes = rot * glm::dmat3(1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0);
  DenseVolume v(g);
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) {
        const Vec3 q{double(i), double(j), double(k)};
        const double a = glm::length(q - Vec3(12.0, 10.0, 9.0)), b = glm::length(q - Vec3(28.0, 22.0, 18.0));
        v.at(i, j, k) = float(1000.0 * std::exp(-a * a / 20.0) + 800.0 * std::exp(-b * b / 12.0) - 200.0);
      }
  return v;
}

TEST(VolumeMarcher, SkippingEmptySpaceKeepsTheImageOfAVolume) {
  const DenseVolume volume = blob_volume();
  const VolumeField field(volume);
  const TransferFunction tf = bone_transfer();
  const OccupancyGrid grid(BlockRange(volume, 4), tf);
  EXPECT_LT(grid.occupied_fraction(), 0.3);
  EXPECT_GT(grid.occupied_fraction(), 0.0);
  VolumeRenderOptions o;
  o.step = 0.5;
  o.extinction = 0.5;
  o.ambient = Vec3(0.1);
  const Camera cam = test_camera(field.bounds(), 48);
  const VolumeImage off = render_volume(field, tf, cam, o);
  o.skip = &grid;
  const VolumeImage on = render_volume(field, tf, cam, o);
  EXPECT_LE(max_channel_difference(off.color, on.color), 1.0f / 255.0f);
  float opaque = 0.0f;
  for (std::size_t i = 0; i < on.color.size(); ++i) opaque = std::max(opaque, on.color.data()[i].a);
  EXPECT_GT(opaque, 0.5f);
}

// Every point along random rays where the volume gives density lies in one of
// the grid's occupied intervals.
TEST(OccupancyGrid, IntervalsCoverEveryPointWithDensity) {
  const DenseVolume volume = blob_volume();
  const VolumeField field(volume);
  const TransferFunction tf = bone_transfer();
  const OccupancyGrid grid(BlockRange(volume, 4), tf);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RayInterval> iv;
  int dense_points = 0;
  double skipped = 0.0, total = 0.0;
  for (int n = 0; n < 300; ++n) {
    const Vec3 target = field.bounds().center() + 15.0 * Vec3(u(rng), u(rng), u(rng));
    const Vec3 origin = target + 80.0 * glm::normalize(Vec3(u(rng), u(rng), u(rng)));
    const Ray ray{origin, glm::normalize(target - origin)};
    double t0 = 0.0, t1 = 0.0;
    if (!clip_ray(ray, field.bounds(), t0, t1)) continue;
    grid.occupied_intervals(ray, t0, t1, iv);
    double covered = 0.0;
    for (std::size_t i = 0; i < iv.size(); ++i) {
      ASSERT_LE(iv[i].t0, iv[i].t1);
      if (i) {
        ASSERT_GT(iv[i].t0, iv[i - 1].t1);
      }
      covered += iv[i].t1 - iv[i].t0;
    }
    skipped += (t1 - t0) - covered;
    total += t1 - t0;
    for (int s = 0; s <= 2000; ++s) {
      const double t = t0 + (t1 - t0) * s / 2000.0;
      if (tf.density(field.value(ray.at(t))) <= 0.0) continue;
      ++dense_points;
      bool inside = false;
      for (const RayInterval& r : iv) inside |= t >= r.t0 && t <= r.t1;
      ASSERT_TRUE(inside) << "ray " << n << " t " << t;
    }
  }
  EXPECT_GT(dense_points, 1000);
  EXPECT_GT(skipped / total, 0.3);  // and much of the way is skipped
}

TEST(VolumeMarcher, ThreadCountDoesNotChangeTheImage) {
  const FireField fire(Vec3(0.0), 1.0, 7);
  const TransferFunction tf = cloud_transfer();  // scattering: shadow rays too
  VolumeRenderOptions o;
  o.step = 0.02;
  o.extinction = 10.0;
  o.tile = 8;
  const Camera cam = test_camera(fire.bounds(), 40);
  ColorImage one, two;
  {
    ThreadLimit limit(1);
    one = render_volume(fire, tf, cam, o).color;
  }
  {
    ThreadLimit limit(2);
    two = render_volume(fire, tf, cam, o).color;
  }
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(glm::vec4)), 0);
}

TEST(VolumeMarcher, ProgressReachesOneAndRisesMonotonically) {
  const BallField field(Vec3(0.0), 0.5, 1.0);
  const TransferFunction tf = identity_transfer();
  VolumeRenderOptions o;
  o.step = 0.05;
  std::vector<double> seen;
  o.progress = [&seen](double f) { seen.push_back(f); };
  o.tile = 8;
  render_volume(field, tf, test_camera(field.bounds(), 32), o);
  ASSERT_EQ(seen.size(), 16u);  // 4 x 4 tiles
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GT(seen[i], seen[i - 1]);
  EXPECT_DOUBLE_EQ(seen.back(), 1.0);
}

TEST(VolumeMarcher, RejectsUnboundedFieldsAndBadSteps) {
  const BallField field(Vec3(0.0), 0.5, 1.0);
  const TransferFunction tf = identity_transfer();
  VolumeRenderOptions o;
  o.step = 0.0;
  EXPECT_THROW(VolumeMarcher(field, tf, o), std::invalid_argument);
  o.step = 0.1;
  o.bounds = unbounded_box();
  EXPECT_THROW(VolumeMarcher(field, tf, o), InputError);
}

}  // namespace

namespace {

// The box around the occupied blocks holds every sample that gives density
// (what a camera framing "what is visible" must keep in view) and is smaller
// than the volume's bounds when most of the volume is empty.
TEST(OccupancyGrid, OccupiedBoxHoldsEverySampleWithDensity) {
  const DenseVolume volume = blob_volume();
  const TransferFunction tf = bone_transfer();
  const OccupancyGrid grid(BlockRange(volume, 4), tf);
  const Box3 box = grid.occupied_box();
  ASSERT_FALSE(box.empty());
  const GridGeometry& g = volume.geometry();
  int dense = 0;
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i) {
        if (tf.density(volume.at(i, j, k)) <= 0.0) continue;
        ++dense;
        EXPECT_TRUE(box.contains(g.world(double(i), double(j), double(k)))) << i << " " << j << " " << k;
      }
  EXPECT_GT(dense, 10);
  const Vec3 whole = g.bounds().size(), part = box.size();
  EXPECT_LT(part.x * part.y * part.z, 0.5 * whole.x * whole.y * whole.z);
  // Nothing occupied: an empty box.
  const OccupancyGrid none(BlockRange(volume, 4), ramp_transfer(1e6, 2e6));
  EXPECT_TRUE(none.occupied_box().empty());
  EXPECT_TRUE(OccupancyGrid().occupied_box().empty());
}

// Fog given as the fraction lost across a length loses exactly that over it.
TEST(Fog, DensityPerUnitFromTheFractionLostAcrossALength) {
  for (const double length : {1.0, 2.08, 330.0})
    for (const double lost : {0.0, 0.3, 0.9}) {
      const double h = fog_density_per_unit(lost, length);
      EXPECT_NEAR(1.0 - fog_fraction(h, length), lost, 1e-12) << lost << " over " << length;
    }
}

}  // namespace
