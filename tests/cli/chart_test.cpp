// The charts of sweep and bench stand alone (issue 17), judged by their
// pixels: the image's size, plot frames that hold data, every series in a
// colour of its own, the legend in a band below the frames (off the data),
// and the text drawn as given (no enhanced-text subscripts).
#include "../../apps/isomesh/chart_palette.h"

#include "isomesh/io/image_writer.h"
#include "isomesh/io/nrrd.h"
#include "isomesh/volume/dense_volume.h"

#include "cli_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using isomesh::test::expect_bad_input;
using Charts = isomesh::test::CliTest;
using isomesh::cli::kChartColours;

struct Frame {
  int left, top, right, bottom;  // the plot border's pixels
};

struct Pixels {
  isomesh::Rgba8Image im;
  const std::uint8_t* at(int x, int y) const { return &im.rgba[4 * (std::size_t(y) * std::size_t(im.width) + std::size_t(x))]; }
  bool dark(int x, int y) const {
    const std::uint8_t* p = at(x, y);
    return p[0] < 110 && p[1] < 110 && p[2] < 110;
  }
  // Within 12 of palette colour k in every channel (the lines' and markers' inner pixels).
  bool colour(int x, int y, std::size_t k) const {
    const std::uint8_t* p = at(x, y);
    const auto c = kChartColours[k];
    return std::abs(p[0] - c.r) <= 12 && std::abs(p[1] - c.g) <= 12 && std::abs(p[2] - c.b) <= 12;
  }
  // Pixels of colour k in [x0, x1) x [y0, y1).
  int count(std::size_t k, int x0, int y0, int x1, int y1) const {
    int n = 0;
    for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
      for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) n += colour(x, y, k);
    return n;
  }
};

// The plot frames: rectangles whose four sides are dark lines at least
// `min_side` pixels long (text, tick marks and the legend's short samples are not).
std::vector<Frame> frames_of(const Pixels& px, int min_side) {
  struct Run {
    int y, x0, x1;
  };
  std::vector<Run> runs;
  for (int y = 0; y < px.im.height; ++y)
    for (int x = 0; x < px.im.width;) {
      if (!px.dark(x, y)) {
        ++x;
        continue;
      }
      int e = x;
      while (e < px.im.width && px.dark(e, y)) ++e;
      if (e - x >= min_side) runs.push_back({y, x, e - 1});
      x = e;
    }
  auto vertical = [&](int x, int y0, int y1) {
    int dark = 0;
    for (int y = y0; y <= y1; ++y) dark += px.dark(x, y) || (x + 1 < px.im.width && px.dark(x + 1, y)) || (x > 0 && px.dark(x - 1, y));
    return dark >= (y1 - y0 + 1) * 95 / 100;
  };
  std::vector<Frame> frames;
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = i + 1; j < runs.size(); ++j) {
      const Run &t = runs[i], &b = runs[j];
      if (b.y - t.y < min_side / 2 || std::abs(t.x0 - b.x0) > 2 || std::abs(t.x1 - b.x1) > 2) continue;
      if (!vertical(t.x0, t.y, b.y) || !vertical(t.x1, t.y, b.y)) continue;
      const Frame f{t.x0, t.y, t.x1, b.y};
      // One frame per rectangle (a line drawn two pixels thick gives two runs).
      const bool known = std::any_of(frames.begin(), frames.end(), [&](const Frame& o) {
        return std::abs(o.left - f.left) <= 3 && std::abs(o.top - f.top) <= 3 && std::abs(o.right - f.right) <= 3 &&
               std::abs(o.bottom - f.bottom) <= 3;
      });
      if (!known) frames.push_back(f);
    }
  return frames;
}

bool inside_a_frame(const std::vector<Frame>& frames, int x, int y) {
  return std::any_of(frames.begin(), frames.end(), [&](const Frame& f) { return x > f.left && x < f.right && y > f.top && y < f.bottom; });
}

// What a chart with `series` series on `panels` panels must show.
void expect_standalone_chart(const std::string& png, int width, int height, std::size_t panels, std::size_t series) {
  Pixels px{isomesh::read_png(png)};
  ASSERT_EQ(px.im.width, width);
  ASSERT_EQ(px.im.height, height);
  std::vector<Frame> frames = frames_of(px, 150);
  ASSERT_EQ(frames.size(), panels);
  int lowest = 0;
  for (const Frame& f : frames) lowest = std::max(lowest, f.bottom);
  // Every frame holds data: pixels of some series colour, well beyond a marker's.
  for (const Frame& f : frames) {
    int data = 0;
    for (std::size_t k = 0; k < series; ++k) data += px.count(k, f.left + 1, f.top + 1, f.right, f.bottom);
    EXPECT_GT(data, 200) << "frame at " << f.left << "," << f.top;
  }
  // Every series has its own colour, seen in the frames and again in the legend below them.
  for (std::size_t k = 0; k < series; ++k) {
    int in_frames = 0;
    for (const Frame& f : frames) in_frames += px.count(k, f.left + 1, f.top + 1, f.right, f.bottom);
    EXPECT_GT(in_frames, 100) << "series " << k;
    EXPECT_GT(px.count(k, 0, lowest + 1, width, height), 20) << "series " << k << " in the legend";
  }
  // No colour of a series beyond the chart's: the legend names no other.
  for (std::size_t k = series; k < kChartColours.size(); ++k) EXPECT_LT(px.count(k, 0, 0, width, height), 20) << "colour " << k;
  // Outside the frames, series colours only in the legend's band: the
  // margins between panels (titles, tick labels) hold none.
  int strays = 0;
  for (int y = 0; y <= lowest; ++y)
    for (int x = 0; x < width; ++x) {
      if (inside_a_frame(frames, x, y)) continue;
      for (std::size_t k = 0; k < series; ++k) strays += px.colour(x, y, k);
    }
  EXPECT_LT(strays, 40);
}

// A ball of radius 6 voxels in distance values (0 at the centre), so every threshold has a mesh.
void write_ball(const std::string& file) {
  isomesh::GridGeometry g;
  g.dims = {16, 16, 16};
  isomesh::DenseVolume v(g, 0.0f);
  for (int z = 0; z < 16; ++z)
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) v.at(x, y, z) = float(8.0 - std::sqrt((x - 7.5) * (x - 7.5) + (y - 7.5) * (y - 7.5) + (z - 7.5) * (z - 7.5)));
  isomesh::write_nrrd(file, v);
}

// gnuplot as the command runs it, with the script it was given kept in `script`.
std::string recording_gnuplot(const std::string& dir, const std::string& script) {
  const std::string wrapper = dir + "/gnuplot";
  std::ofstream(wrapper) << "#!/bin/sh\ntee " << script << " | exec gnuplot \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  return wrapper;
}

TEST_F(Charts, SweepChartStandsAlone) {
  const std::filesystem::path work = dir_ / "in";
  std::filesystem::create_directories(work);
  write_ball((work / "ball_2.nrrd").string());
  const std::string wrapper = recording_gnuplot(work.string(), (work / "script.gp").string());
  const auto r = run("sweep " + (work / "ball_2.nrrd").string() + " --from 0.5 --to 7 --count 9 --chart " + path("s.png") + " -q",
                     "ISOMESH_GNUPLOT=" + wrapper);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_standalone_chart(path("s.png"), 900, 1200, 3, 2);  // area, components, Euler; mc and mc33
  // The title names the input as given, drawn as plain text (no subscript for "_2").
  const std::string script = slurp(work / "script.gp");
  EXPECT_NE(script.find("noenhanced"), std::string::npos);
  EXPECT_NE(script.find("'isomesh sweep " + (work / "ball_2.nrrd").string()), std::string::npos);
  // Area and components are never negative: their axes start at 0 (the Euler characteristic's may not).
  std::size_t from_zero = 0;
  for (std::size_t at = script.find("set yrange [0:"); at != std::string::npos; at = script.find("set yrange [0:", at + 1)) ++from_zero;
  EXPECT_GE(from_zero, 2u);
}

TEST_F(Charts, BenchChartStandsAlone) {
  const std::string wrapper = recording_gnuplot(dir_.string(), path("script.gp"));
  const auto r = run("bench --scene sphere --scene torus --resolutions 12,16,24 --method mc,mc33,vtk-flying-edges,raymarch-iso "
                     "--raymarch-steps 2,0.5 --raymarch-size 48x40 --repeats 1 --threads 1 --chart " + path("b.png"),
                     "ISOMESH_GNUPLOT=" + wrapper);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Four rows (error against time and resolution, triangles, hit/miss) for two
  // scenes; mc, mc33, vtk-flying-edges and raymarch-iso at two steps.
  expect_standalone_chart(path("b.png"), 1040, 1800, 8, 5);
  const std::string script = slurp(path("script.gp"));
  EXPECT_NE(script.find("(1 thread)"), std::string::npos);
  EXPECT_NE(script.find("mean distance to the surface (voxels)"), std::string::npos);  // the table's unit
  EXPECT_NE(script.find("set label '16'"), std::string::npos);  // points labelled by resolution, where they fit
  // No two labels of a panel overlap (boxes of 6.5 pixels a character by 12,
  // the estimate the chart places them by; "unset label" starts each panel).
  struct Box {
    double x0, y0, x1, y1;
  };
  std::vector<std::vector<Box>> panels;
  std::istringstream lines(script);
  std::string line;
  while (std::getline(lines, line)) {
    if (line == "unset label") panels.emplace_back();
    double x = 0, y = 0;
    char text[64];
    if (std::sscanf(line.c_str(), "set label '%63[^']' at screen %lf,%lf", text, &x, &y) != 3) continue;
    ASSERT_FALSE(panels.empty());
    const double left = x * 1040.0 - 2.0, mid = (1.0 - y) * 1800.0, w = 6.5 * double(std::strlen(text)) + 4.0;
    panels.back().push_back({left, mid - 6.0, left + w, mid + 6.0});
  }
  std::size_t labels = 0;
  for (const auto& boxes : panels) {
    labels += boxes.size();
    for (std::size_t i = 0; i < boxes.size(); ++i)
      for (std::size_t j = i + 1; j < boxes.size(); ++j) {
        const Box &a = boxes[i], &b = boxes[j];
        EXPECT_FALSE(a.x0 < b.x1 - 0.01 && b.x0 < a.x1 - 0.01 && a.y0 < b.y1 - 0.01 && b.y0 < a.y1 - 0.01)
            << "labels at " << a.x0 << "," << a.y0 << " and " << b.x0 << "," << b.y0;
      }
  }
  EXPECT_GE(labels, 6u);  // some labels in each error-against-time panel
}

TEST_F(Charts, BenchDefaultsToAllCoresAndSaysHowMany) {
  const auto r = run("bench --scene sphere --resolutions 8 --method mc --repeats 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::size_t at = r.out.find("# threads ");
  ASSERT_NE(at, std::string::npos) << r.out;
  const int threads = std::atoi(r.out.c_str() + at + 10);
  EXPECT_GE(threads, 1);
  EXPECT_NE(r.out.find("(all cores; --threads 1 for one-thread figures)"), std::string::npos) << r.out;
  const auto one = run("bench --scene sphere --resolutions 8 --method mc --repeats 1 --threads 1");
  EXPECT_NE(one.out.find("# threads 1 (--threads)"), std::string::npos) << one.out;
  // The jargon of the columns, a line each.
  for (const char* word : {"# mem+:", "# h: the voxel size", "# hit/miss"}) EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

TEST_F(Charts, MethodsIsRenamedMethodEverywhere) {
  expect_bad_input(run("bench --methods mc --csv " + path("x.csv")), "--methods: renamed --method (a comma-separated list");
  expect_bad_input(run("sweep sphere -r 8 --methods mc --csv " + path("x.csv")), "--methods: renamed --method (a comma-separated list");
  expect_bad_input(run("bench --methods --csv " + path("x.csv")), "--methods: renamed --method");  // with no value too
  EXPECT_EQ(file_count(), 0u);
  const auto help = run("bench --help");
  EXPECT_NE(help.out.find("--method "), std::string::npos);
  EXPECT_EQ(help.out.find("--methods"), std::string::npos);
}

}  // namespace
