// `isomesh bench`: the rows it measures, its CSV and chart, its errors.
#include "cli_runner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace {

using isomesh::test::expect_bad_input;
using BenchCli = isomesh::test::CliTest;

std::vector<std::map<std::string, std::string>> read_csv(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::stringstream ss(s);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!s.empty() && s.back() == ',') cells.emplace_back();
    return cells;
  };
  if (std::getline(f, line)) header = split(line);
  while (std::getline(f, line)) {
    const auto cells = split(line);
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < cells.size(); ++c) row[header[c]] = cells[c];
    rows.push_back(row);
  }
  return rows;
}

TEST_F(BenchCli, MeasuresEveryMethodOnTheSameVolume) {
  const auto r = run("bench --scene sphere --scene torus --resolutions 16,32 --method mc,mc33,vtk-flying-edges,openvdb,cgal-surface-mesher --repeats 2 --csv " +
                     path("b.csv") + " --chart " + path("b.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(path("b.csv"));
  ASSERT_EQ(rows.size(), 2u * 2u * 5u);
  std::map<std::string, std::map<std::string, std::map<std::string, std::string>>> by;  // scene+res, method
  for (const auto& row : rows) by[row.at("scene") + row.at("resolution")][row.at("method")] = row;
  for (const std::string key : {"sphere16", "sphere32", "torus16", "torus32"}) {
    auto& m = by[key];
    ASSERT_EQ(m.size(), 5u) << key;
    // Classic marching cubes: the same triangles as VTK's flying edges.
    EXPECT_EQ(m["mc"]["triangles"], m["vtk-flying-edges"]["triangles"]) << key;
    for (const std::string method : {"mc", "mc33", "openvdb", "cgal-surface-mesher"}) {
      const double voxel = std::stod(m[method]["voxel"]);
      const double mean = std::stod(m[method]["mean_distance"]), max = std::stod(m[method]["max_distance"]);
      // CGAL sizes facets to a voxel: about half mc's count, and its refinement order
      // varies with the build (986 and 1132 triangles on the torus at 16).
      EXPECT_GT(std::stoul(m[method]["triangles"]), method == "cgal-surface-mesher" ? 400u : 1000u) << key << method;
      EXPECT_GT(mean, 0.0) << key << method;
      EXPECT_LT(mean, 0.2 * voxel) << key << method;  // all within a fraction of a voxel on average
      EXPECT_LT(max, voxel) << key << method;
      EXPECT_LT(std::stod(m[method]["mean_normal_degrees"]), 10.0) << key << method;  // wound outwards
      EXPECT_LT(std::abs(std::stod(m[method]["area_error"])), 0.05) << key << method;
      EXPECT_GE(std::stod(m[method]["peak_mb"]), 0.0);
      // At these sizes page granularity dominates the overhead; only its presence is checked.
      EXPECT_TRUE(std::isfinite(std::stod(m[method]["memory_overhead"]))) << key << method;
      EXPECT_GT(std::stod(m[method]["median_ms"]), 0.0);
    }
  }
  // Second-order convergence of the distance for mc: 4x in the limit.
  for (const std::string scene : {"sphere", "torus"})
    EXPECT_GT(std::stod(by[scene + "16"]["mc"]["mean_distance"]) / std::stod(by[scene + "32"]["mc"]["mean_distance"]), 2.5) << scene;
  EXPECT_GT(std::filesystem::file_size(path("b.png")), 10000u);
  EXPECT_NE(r.out.find("mean dist/h"), std::string::npos);
}

// raymarch-iso: a row per step on the meshers' volume, its hits measured
// against the sphere; the mesh columns empty in its rows, its own in the mesh's.
TEST_F(BenchCli, RaymarchIsoRowsPerStep) {
  const auto r = run("bench --scene sphere --resolutions 32 --method mc,raymarch-iso --raymarch-steps 2,1,0.5,0.25 --raymarch-size 96x80 "
                     "--repeats 1 --threads 2 --csv " + path("r.csv") + " --chart " + path("r.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(path("r.csv"));
  ASSERT_EQ(rows.size(), 5u);
  const auto& mc = rows[0];
  ASSERT_EQ(mc.at("method"), "mc");
  for (const char* column : {"step_voxels", "image_pixels", "hit_pixels", "hit_miss_disagreement"}) EXPECT_EQ(mc.at(column), "") << column;
  const std::vector<std::string> steps = {"2", "1", "0.5", "0.25"};
  std::size_t previous_hits = 0;
  double coarsest = 0.0, previous = 0.0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const auto& row = rows[k + 1];
    ASSERT_EQ(row.at("method"), "raymarch-iso");
    ASSERT_EQ(row.at("step_voxels"), steps[k]);
    // The same volume and thread count as the mesh row.
    EXPECT_EQ(row.at("voxel"), mc.at("voxel"));
    EXPECT_EQ(row.at("threads"), "2");
    for (const char* column : {"memory_overhead", "vertices", "triangles", "triangles_sampled", "area", "volume", "area_error", "volume_error"})
      EXPECT_EQ(row.at(column), "") << column;
    EXPECT_EQ(row.at("image_pixels"), "7680");
    const double voxel = std::stod(row.at("voxel"));
    const double mean = std::stod(row.at("mean_distance")) / voxel, max = std::stod(row.at("max_distance")) / voxel;
    const std::size_t hits = std::stoul(row.at("hit_pixels"));
    EXPECT_GT(hits, 1200u);
    EXPECT_GT(mean, 0.0);
    EXPECT_LT(max, 0.05);
    EXPECT_LT(std::stod(row.at("mean_normal_degrees")), 1.0);  // the trilinear gradient's normal
    // Hit/miss as the true sphere's at >= 99% of the pixels either covers.
    EXPECT_LE(std::stod(row.at("hit_miss_disagreement")), 0.01) << steps[k];
    // A step's samples include the coarser step's (both count from the bounds' entry): a hit stays a hit.
    EXPECT_GE(hits, previous_hits) << steps[k];
    // Halving the step does not increase the depth error beyond the refinement's 1e-4 voxel.
    if (k == 0) coarsest = mean;
    else EXPECT_LE(mean, previous + 1e-4) << steps[k];
    previous = mean;
    previous_hits = hits;
  }
  EXPECT_LT(previous, 0.05);
  EXPECT_LE(previous, coarsest + 1e-4);
  EXPECT_GT(std::filesystem::file_size(path("r.png")), 10000u);
  EXPECT_NE(r.out.find("raymarch-iso 0.25"), std::string::npos);
}

TEST_F(BenchCli, BadOptionsExitWith2AndWriteNothing) {
  expect_bad_input(run("bench --scene nope --csv " + path("x.csv")), "unknown scene");
  expect_bad_input(run("bench --method mc,nope --csv " + path("x.csv")), "unknown method");
  expect_bad_input(run("bench --resolutions 2 --csv " + path("x.csv")), "--resolutions");
  expect_bad_input(run("bench --repeats 0 --csv " + path("x.csv")), "--repeats");
  expect_bad_input(run("bench --chart " + path("x.svg")), ".png");
  expect_bad_input(run("bench --method raymarch-iso --raymarch-steps 0 --csv " + path("x.csv")), "--raymarch-steps");
  expect_bad_input(run("bench --method raymarch-iso --raymarch-size 0x5 --csv " + path("x.csv")), "--raymarch-size");
  // CGAL only up to --cgal-max-resolution: no row above it.
  ASSERT_EQ(run("bench --scene sphere --resolutions 16,24 --method cgal-surface-mesher --cgal-max-resolution 16 --repeats 1 --csv " +
                path("c.csv")).exit_code, 0);
  EXPECT_EQ(read_csv(path("c.csv")).size(), 1u);
  std::filesystem::remove(path("c.csv"));
  expect_bad_input(run("bench --csv /no/such/folder/x.csv"), "does not exist");
  EXPECT_EQ(file_count(), 0u);
}

}  // namespace
