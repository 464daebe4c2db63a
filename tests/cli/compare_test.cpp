// `isomesh compare`: the three-panel PNG, the figures in --stats, the
// threshold's default, and bad input (exit code 2, one line, no file).
#include "cli_runner.h"

#include "isomesh/io/image_writer.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace {

using Compare = isomesh::test::CliTest;
using isomesh::test::expect_bad_input;

nlohmann::json read_json(const std::string& path) {
  std::ifstream f(path);
  return nlohmann::json::parse(f);
}

TEST_F(Compare, SphereGivesThreePanelsAndSubVoxelAgreement) {
  const auto r = run("compare sphere --iso 0 -r 64 --size 96x80 -o " + path("out.png") + " --stats " + path("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const isomesh::Rgba8Image png = isomesh::read_png(path("out.png"));
  const nlohmann::json j = read_json(path("s.json"));
  ASSERT_EQ(png.width, 3 * 96);
  ASSERT_EQ(png.height, j["picture"]["height"].get<int>());  // the panels' 80 rows between a title strip and a legend
  const int top = j["picture"]["panels_top"].get<int>();
  ASSERT_GT(png.height, top + 80);
  // The centre of each panel shows the sphere: lit grey in the two renders,
  // near-white (no difference) in the heat map; the corners the background.
  auto px = [&](int x, int y, int c) { return int(png.rgba[4 * (std::size_t(y) * std::size_t(png.width) + std::size_t(x)) + std::size_t(c)]); };
  for (int panel = 0; panel < 3; ++panel) {
    const int cx = panel * 96 + 48;
    EXPECT_GT(px(cx, top + 40, 0), 100) << panel;
    EXPECT_EQ(px(cx, top + 40, 3), 255);
    EXPECT_EQ(px(panel * 96 + 1, top + 1, 0), px(1, 1, 0)) << panel;
  }
  EXPECT_GT(px(2 * 96 + 48, top + 40, 1), 200);  // heat map: white, not red or blue
  EXPECT_GT(px(2 * 96 + 48, top + 40, 2), 200);
  EXPECT_EQ(j["method"], "mc");
  EXPECT_EQ(j["iso"], 0.0);
  EXPECT_EQ(j["image"]["width"], 96);
  EXPECT_EQ(j["image"]["height"], 80);
  EXPECT_GT(j["triangles"].get<long>(), 10000);
  EXPECT_LT(j["depth_rmse_voxels"].get<double>(), 0.25);
  EXPECT_LT(j["depth_max_voxels"].get<double>(), 0.5);
  EXPECT_LT(j["normal_angle_mean_degrees"].get<double>(), 2.0);
  const long both = j["pixels"]["both"].get<long>();
  EXPECT_GT(both, 1000);
  EXPECT_EQ(j["depth_beyond_scale_pixels"], 0);
  EXPECT_LT(j["mesh_only_pixels"].get<long>() + j["marched_only_pixels"].get<long>(), both / 50);
  // The printed summary holds the same figures.
  EXPECT_NE(r.out.find("depth_rmse_voxels"), std::string::npos);
  EXPECT_EQ(file_count(), 2u);
}

TEST_F(Compare, ThresholdDefaultsToTheScenesAndMethodIsHonoured) {
  const auto r = run("compare torus -r 32 --size 40x30 --method mc33 -q -o " + path("t.png") + " --stats " + path("t.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const nlohmann::json j = read_json(path("t.json"));
  EXPECT_EQ(j["iso"], 0.0);
  EXPECT_EQ(j["method"], "mc33");
  EXPECT_EQ(j["image"]["width"], 40);
  EXPECT_EQ(isomesh::read_png(path("t.png")).width, 120);
}

TEST_F(Compare, BadInputFailsWithExitCode2AndWritesNothing) {
  const std::string outs = " -o " + path("x.png") + " --stats " + path("x.json");
  expect_bad_input(run("compare sphere -r 16 --size 0x10" + outs), "--size");
  expect_bad_input(run("compare sphere -r 16 --size 64" + outs), "--size");
  expect_bad_input(run("compare sphere -r 16 --size 64xabc" + outs), "--size");
  expect_bad_input(run("compare sphere -r 16 --step 0" + outs), "--step");
  expect_bad_input(run("compare sphere -r 16 --iso nan" + outs), "--iso");
  expect_bad_input(run("compare sphere -r 16 --iso 5" + outs), "no surface");
  expect_bad_input(run("compare sphere -r 16 --method nope" + outs), "method");
  expect_bad_input(run("compare no-such-scene" + outs), "unknown scene");
  expect_bad_input(run("compare sphere -r 16 -o " + path("x.jpg")), ".png");
  expect_bad_input(run("compare sphere -r 16 -o /no/such/folder/x.png"), "does not exist");
  expect_bad_input(run("compare sphere -r 16 -o " + path("x.png") + " --stats /no/such/folder/x.json"), "does not exist");
  expect_bad_input(run("compare sphere"), "output");
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(Compare, HelpExplainsEveryOption) {
  const auto r = run("compare --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* word : {"--iso", "--method", "--size", "--step", "--stats", "--resolution", "--threads", "--nan-as", "--raw-dims",
                           "RMSE", "heat", "0.5 voxel", "green", "yellow", "more than 0.5", "--camera-from", "--up", "--eye",
                           "--target", "--fov", "colour bar"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

}  // namespace
