// isomesh render as a user runs it: image size, content, determinism across
// thread counts, and one-line errors that leave no file.
#include "isomesh/io/image_writer.h"
#include "isomesh/io/nrrd.h"
#include "isomesh/volume/dense_volume.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>
#include <set>
#include <string>

namespace {

using Result = isomesh::test::CliResult;
using isomesh::test::expect_bad_input;
using RenderCli = isomesh::test::CliTest;

std::size_t distinct_colours(const isomesh::Rgba8Image& im) {
  std::set<std::uint32_t> seen;
  for (std::size_t i = 0; i + 3 < im.rgba.size(); i += 4)
    seen.insert(std::uint32_t(im.rgba[i]) | std::uint32_t(im.rgba[i + 1]) << 8 | std::uint32_t(im.rgba[i + 2]) << 16);
  return seen.size();
}

TEST_F(RenderCli, BuiltinSceneGivesAnImageOfTheRequestedSize) {
  const Result r = run("render fire --size 64x40 -o " + path("fire.png") + " --pfm " + path("fire.pfm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("transfer    fire"), std::string::npos) << r.out;
  const isomesh::Rgba8Image im = isomesh::read_png(path("fire.png"));
  EXPECT_EQ(im.width, 64);
  EXPECT_EQ(im.height, 40);
  EXPECT_GT(distinct_colours(im), 50u);
  // The centre glows (red above green above blue), the corner is the black background.
  const std::size_t centre = 4 * (20 * 64 + 32), corner = 0;
  EXPECT_GT(im.rgba[centre], 150);
  EXPECT_GE(im.rgba[centre], im.rgba[centre + 1]);
  EXPECT_GT(im.rgba[centre + 1], im.rgba[centre + 2]);
  EXPECT_EQ(im.rgba[corner], 0);
  EXPECT_EQ(im.rgba[centre + 3], 255);
  const std::string pfm = slurp(path("fire.pfm"));
  EXPECT_EQ(pfm.rfind("PF\n64 40\n-", 0), 0u);  // RGB, little-endian
  const std::size_t header = pfm.find('\n', std::string("PF\n64 40\n").size()) + 1;
  EXPECT_EQ(pfm.size() - header, 64u * 40u * 12u);
}

TEST_F(RenderCli, FogModeAndOptionsAreHonoured) {
  const Result r = run("render sphere --mode fog --fog 0.2 --fog-color 1,1,1 --background 0,0,0.2 --size 32x32 --phase hg:0.5 "
                       "--light point:2,2,2 --light dir:0,-1,0 --camera-from 0,0,1 -o " + path("fog.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const isomesh::Rgba8Image im = isomesh::read_png(path("fog.png"));
  ASSERT_EQ(im.width, 32);
  // The background corner: white fog over the dark blue background, f = 0.8^z at z ~ 4.
  EXPECT_GT(im.rgba[0], 150);
  EXPECT_LT(im.rgba[0], 240);
  EXPECT_GT(im.rgba[2], im.rgba[0]);
  EXPECT_GT(distinct_colours(im), 5u);
}

TEST_F(RenderCli, VolumeFileRendersThroughItsInterpolant) {
  isomesh::GridGeometry g;
  g.dims = {20, 20, 20};
  g.spacing = isomesh::Vec3(2.0);
  isomesh::DenseVolume v(g);
  for (isomesh::Index k = 0; k < 20; ++k)
    for (isomesh::Index j = 0; j < 20; ++j)
      for (isomesh::Index i = 0; i < 20; ++i)
        v.at(i, j, k) = float(1000.0 - 100.0 * std::hypot(double(i) - 9.5, double(j) - 9.5, double(k) - 9.5));
  isomesh::write_nrrd(path("ball.nrrd"), v);
  for (const std::string skip : {"", " --no-skip"}) {
    const Result r = run("render " + path("ball.nrrd") + " --transfer ramp:300:500 --size 32x32 -o " + path("ball.png") + skip);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const isomesh::Rgba8Image im = isomesh::read_png(path("ball.png"));
    EXPECT_GT(im.rgba[4 * (16 * 32 + 16)], 100);  // the ball in the middle
    EXPECT_EQ(im.rgba[0], 0);
  }
}

TEST_F(RenderCli, SameImageWhateverTheThreadCountOrSkipping) {
  ASSERT_EQ(run("render cloud --size 40x40 --threads 1 -o " + path("a.png")).exit_code, 0);
  ASSERT_EQ(run("render cloud --size 40x40 --threads 2 -o " + path("b.png")).exit_code, 0);
  EXPECT_TRUE(slurp(path("a.png")) == slurp(path("b.png")));
  ASSERT_EQ(run("render cloud --size 40x40 --no-skip -o " + path("c.png")).exit_code, 0);
  const isomesh::Rgba8Image a = isomesh::read_png(path("a.png")), c = isomesh::read_png(path("c.png"));
  ASSERT_EQ(a.rgba.size(), c.rgba.size());
  int worst = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) worst = std::max(worst, std::abs(int(a.rgba[i]) - int(c.rgba[i])));
  EXPECT_LE(worst, 1);
}

// A PFM written by isomesh (header "Pf"/"PF", width height, -1.0; rows bottom-up).
std::vector<float> read_pfm(const std::string& path, int& width, int& height, int& channels) {
  std::ifstream f(path, std::ios::binary);
  std::string magic;
  double scale = 0.0;
  f >> magic >> width >> height >> scale;
  f.get();
  channels = magic == "PF" ? 3 : 1;
  std::vector<float> v(std::size_t(width) * std::size_t(height) * std::size_t(channels));
  f.read(reinterpret_cast<char*>(v.data()), std::streamsize(v.size() * sizeof(float)));
  return v;
}

TEST_F(RenderCli, IsoModeFindsTheSphereAtItsDistance) {
  const Result r = run("render sphere --mode iso --size 65x65 -o " + path("s.png") + " --depth " + path("d.pfm") + " --normals " +
                       path("n.pfm") + " --camera-from 0,0,1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("iso         0"), std::string::npos) << r.out;  // the scene's threshold
  int w = 0, h = 0, c = 0;
  const std::vector<float> depth = read_pfm(path("d.pfm"), w, h, c);
  ASSERT_EQ(w, 65);
  ASSERT_EQ(h, 65);
  ASSERT_EQ(c, 1);
  // Framing puts the eye on +z at the distance that fits the bounds' sphere
  // (radius 0.6 sqrt 3) in the view, 1.05 of it: the centre ray meets the sphere 0.6 before the centre.
  const double eye = 1.05 * 0.6 * std::sqrt(3.0) / std::sin(0.5 * 35.0 * M_PI / 180.0);
  EXPECT_NEAR(depth[std::size_t(32 * 65 + 32)], eye - 0.6, 1e-4);
  EXPECT_TRUE(std::isinf(depth[0]));  // the corner misses
  const std::vector<float> normals = read_pfm(path("n.pfm"), w, h, c);
  ASSERT_EQ(c, 3);
  EXPECT_NEAR(normals[3 * std::size_t(32 * 65 + 32) + 2], 1.0, 1e-6);  // facing the camera
  const isomesh::Rgba8Image im = isomesh::read_png(path("s.png"));
  EXPECT_EQ(im.width, 65);
  EXPECT_GT(distinct_colours(im), 20u);
  EXPECT_EQ(file_count(), 3u);
}

TEST_F(RenderCli, LookAtCameraAndFieldOfView) {
  // From (0, 0, 3) at the origin: the sphere's centre pixel is 3 - 0.6 away;
  // a 20 degree view makes the sphere (half-angle asin(0.6/3) = 11.5 degrees) fill the width.
  const Result r = run("render sphere --mode iso --size 41x41 --eye 0,0,3 --target 0,0,0 --fov 20 -o " + path("s.png") + " --depth " +
                       path("d.pfm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int w = 0, h = 0, c = 0;
  const std::vector<float> depth = read_pfm(path("d.pfm"), w, h, c);
  EXPECT_NEAR(depth[std::size_t(20 * 41 + 20)], 2.4, 1e-4);
  EXPECT_FALSE(std::isinf(depth[std::size_t(20 * 41)]));  // the middle row's ends still hit (10 < 11.5 degrees)
  EXPECT_TRUE(std::isinf(depth[0]));                       // the corner (14 degrees off) misses
  expect_bad_input(run("render sphere --fov 0 -o " + path("x.png")), "--fov");
  expect_bad_input(run("render sphere --target 1,2,3 --eye 1,2,3 -o " + path("x.png")), "--eye");
  expect_bad_input(run("render sphere --eye 0,0,0 --target 0,0,0 -o " + path("x.png")), "--eye");
}

TEST_F(RenderCli, BadOptionsExitTwoWithOneLineAndWriteNothing) {
  expect_bad_input(run("render sphere --iso 0.1 -o " + path("x.png")), "--mode iso only");
  expect_bad_input(run("render sphere --mode volume --depth " + path("d.pfm") + " -o " + path("x.png")), "--mode iso only");
  expect_bad_input(run("render sphere --mode iso --depth " + path("d.png") + " -o " + path("x.png")), ".pfm");
  expect_bad_input(run("render sphere --mode iso --iso nan -o " + path("x.png")), "--iso");
  const std::string out = " -o " + path("x.png");
  expect_bad_input(run("render fire --size 0x5" + out), "--size");
  expect_bad_input(run("render fire --phase fuzzy" + out), "unknown phase function 'fuzzy'");
  expect_bad_input(run("render fire --step 0" + out), "--step: must lie in 0.01..100");
  expect_bad_input(run("render fire --transfer smoke" + out), "unknown transfer function");
  expect_bad_input(run("render fire --mode iso-surface" + out), "unknown mode");
  expect_bad_input(run("render fire --fog 0.5" + out), "--mode fog only");
  expect_bad_input(run("render fire --light sun:1,2,3" + out), "--light sun:1,2,3");
  expect_bad_input(run("render fire --background 1,2" + out), "--background");
  expect_bad_input(run("render fire -o " + path("x.jpg")), "must be a .png");
  expect_bad_input(run("render nonsense-scene" + out), "nonsense-scene");
  expect_bad_input(run("render fire -o " + path("missing/x.png")), "x.png");
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(RenderCli, HelpExplainsEveryOption) {
  const Result r = run("render --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--mode", "--size", "--step", "--phase", "--transfer", "--fog", "--light", "--camera-from", "--background",
                          "--pfm", "--no-skip", "--threads", "mie-murky", "cornette-shanks", "ramp:LO:HI", "--exposure", "--tone-map",
                          "filmic", "reinhard", "--up", "--eye", "--target", "across the bounds' diagonal", "anterior", "superior"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

}  // namespace
