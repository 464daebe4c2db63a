// The viewer's label mode on the virtual X server: a label map of three
// touching boxes written here (uint8 NRRD, a names table beside it), each
// label in its colour; hiding, isolating and showing labels as the keys do;
// picking a label by its pixel; the triangle counts against isomesh labels;
// the command opening label maps with and without --labels; the AAL atlas.
#include "cli_runner.h"

#include "background_mesher.h"
#include "viewer.h"

#include "isomesh/io/image_writer.h"
#include "isomesh/io/label_names.h"
#include "isomesh/io/volume_reader.h"
#include "test_data.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <map>
#include <set>

namespace isomesh::test {
namespace {

using viewer::LabelMeshes;
using viewer::LabelRequest;
using viewer::Viewer;
using viewer::ViewerOptions;

constexpr int kNx = 36, kNy = 20, kNz = 20;

// Labels 1, 2, 3 in three boxes side by side along x, touching: [3,13), [13,23), [23,33) x [3,17)^2.
int box_label(int i, int j, int k) {
  if (j < 3 || j >= 17 || k < 3 || k >= 17 || i < 3 || i >= 33) return 0;
  return 1 + (i - 3) / 10;
}

// Which of the three names-table colours a pixel is (shaded: one channel well
// above the others), 0 for anything else (background, grey, white text).
int colour_class(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  if (r > 70 && r - std::max(g, b) > 50) return 1;
  if (g > 70 && g - std::max(r, b) > 50) return 2;
  if (b > 70 && b - std::max(r, g) > 50) return 3;
  return 0;
}

// Pixels of each class in the columns [x0, x1) and rows [y0, y1) (y down).
std::map<int, std::size_t> colour_counts(const Rgba8Image& img, int x0, int x1, int y0, int y1) {
  std::map<int, std::size_t> n{{1, 0}, {2, 0}, {3, 0}};
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const int c = colour_class(&img.rgba[4 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x))]);
      if (c) ++n[c];
    }
  return n;
}

// A pixel of class c whose 7x7 neighbourhood is all of class c (nothing if none).
std::optional<std::pair<int, int>> pixel_inside(const Rgba8Image& img, int c, int x0, int x1) {
  for (int y = 3; y < img.height - 3; ++y)
    for (int x = x0 + 3; x < x1 - 3; ++x) {
      bool all = true;
      for (int dy = -3; dy <= 3 && all; ++dy)
        for (int dx = -3; dx <= 3 && all; ++dx)
          all = colour_class(&img.rgba[4 * (std::size_t(y + dy) * std::size_t(img.width) + std::size_t(x + dx))]) == c;
      if (all) return std::pair(x, y);
    }
  return std::nullopt;
}

std::size_t distinct_colours(const Rgba8Image& img, int x0, int x1) {
  std::set<std::uint32_t> c;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = &img.rgba[4 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x))];
      c.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
    }
  return c.size();
}

class LabelView : public CliTest {
 protected:
  // boxes.nrrd (uint8) and, with names, boxes.txt beside it: red, green, blue.
  std::filesystem::path write_boxes(const std::string& stem = "boxes", bool names = true) const {
    const std::filesystem::path p = dir_ / (stem + ".nrrd");
    std::ofstream f(p, std::ios::binary);
    f << "NRRD0004\ntype: uint8\ndimension: 3\nsizes: " << kNx << " " << kNy << " " << kNz << "\nencoding: raw\n\n";
    for (int k = 0; k < kNz; ++k)
      for (int j = 0; j < kNy; ++j)
        for (int i = 0; i < kNx; ++i) f.put(char(box_label(i, j, k)));
    if (names) std::ofstream(dir_ / (stem + ".txt")) << "# value name r g b\n1 red_box 230 40 40\n2 green_box 40 210 40\n3 blue_box 50 70 240\n";
    return p;
  }

  // The triangles of each label as `isomesh labels ... --stats` counts them.
  std::map<int, std::size_t> labels_stats(const std::filesystem::path& input, const std::string& options = "") const {
    const CliResult r = run("labels " + input.string() + " " + options + " -o " + path("l.ply") + " --stats " + path("l.json") + " -q");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    std::map<int, std::size_t> out;
    const nlohmann::json stats = nlohmann::json::parse(slurp(dir_ / "l.json"));
    for (const auto& row : stats["labels"])
      out[row["label"].get<int>()] = row["triangles"].get<std::size_t>();
    std::filesystem::remove(dir_ / "l.ply");
    std::filesystem::remove(dir_ / "l.json");
    return out;
  }

  Rgba8Image screenshot(Viewer& v) const {
    const std::filesystem::path p = dir_ / "shot.png";
    v.save_screenshot(p);
    Rgba8Image img = read_png(p);
    std::filesystem::remove(p);
    return img;
  }

  static ViewerOptions offscreen(int w, int h, bool volume) {
    ViewerOptions o;
    o.width = w;
    o.height = h;
    o.offscreen = true;
    o.show_volume = volume;
    return o;
  }
};

TEST_F(LabelView, EachLabelInItsColourHiddenAsTheKeysDoWithItsTrianglesCounted) {
  const std::filesystem::path input = write_boxes();
  const SampleVolume map = read_volume_samples(input);
  ASSERT_EQ(map.type(), StoredType::uint8);
  const LabelNames names = names_beside(input);
  Viewer v(map, viewer::mesh_labels(map, {}), names, offscreen(480, 360, false));
  ASSERT_TRUE(v.label_mode());
  ASSERT_EQ(v.labels().size(), 3u);
  EXPECT_EQ(v.labels()[1].name, "green_box");
  EXPECT_EQ(v.labels()[1].color, (std::array<std::uint8_t, 3>{40, 210, 40}));

  // The counts are isomesh labels' own, label by label.
  const std::map<int, std::size_t> stats = labels_stats(input);
  ASSERT_EQ(stats.size(), 3u);
  std::size_t all = 0;
  for (const viewer::ShownLabel& l : v.labels()) {
    EXPECT_EQ(l.triangles, stats.at(l.label)) << l.label;
    all += l.triangles;
  }
  EXPECT_EQ(v.shown_triangles(), all);
  EXPECT_NE(v.overlay_text().find("3 labels, 3 shown: " + std::to_string(all) + " of " + std::to_string(all) + " triangles"),
            std::string::npos)
      << v.overlay_text();

  // Rows between the list (top) and the overlay (bottom): the surfaces alone.
  Rgba8Image img = screenshot(v);
  ASSERT_EQ(img.width, 480);
  std::map<int, std::size_t> n = colour_counts(img, 0, 480, 90, 270);
  for (int l : {1, 2, 3}) EXPECT_GT(n[l], 1500u) << "label " << l;

  // Hide label 2 as the keys do: the cursor to it, space.
  ASSERT_TRUE(v.select_label(2));
  EXPECT_EQ(v.cursor(), 1u);
  v.press_key(' ');
  EXPECT_FALSE(v.labels()[1].shown);
  EXPECT_EQ(v.shown_triangles(), all - stats.at(2));
  EXPECT_NE(v.overlay_text().find("2 shown: " + std::to_string(all - stats.at(2)) + " of " + std::to_string(all) + " triangles"),
            std::string::npos)
      << v.overlay_text();
  const std::vector<std::string> lines = v.list_lines();
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[2].find("green_box"), std::string::npos);
  EXPECT_NE(lines[2].find("hidden"), std::string::npos);
  EXPECT_EQ(lines[2][0], '>');
  EXPECT_EQ(lines[1].find("hidden"), std::string::npos);
  img = screenshot(v);
  n = colour_counts(img, 0, 480, 0, 360);  // the whole window: its row in the list is grey now too
  EXPECT_LT(n[2], 20u);
  EXPECT_GT(n[1], 1500u);
  EXPECT_GT(n[3], 1500u);

  // 'a' shows all again; 'i' isolates the current label.
  v.press_key('a');
  EXPECT_EQ(v.shown_triangles(), all);
  EXPECT_GT(colour_counts(screenshot(v), 0, 480, 90, 270)[2], 1500u);
  EXPECT_TRUE(v.press_key("Down"));
  EXPECT_EQ(v.labels()[v.cursor()].label, 3);
  v.press_key('i');
  EXPECT_EQ(v.shown_triangles(), stats.at(3));
  n = colour_counts(screenshot(v), 0, 480, 0, 360);
  EXPECT_LT(n[1], 20u);
  EXPECT_LT(n[2], 20u);
  EXPECT_GT(n[3], 1500u);
}

TEST_F(LabelView, TheCursorKeysWalkTheList) {
  const std::filesystem::path input = write_boxes();
  const SampleVolume map = read_volume_samples(input);
  Viewer v(map, viewer::mesh_labels(map, {}), names_beside(input), offscreen(320, 240, false));
  EXPECT_EQ(v.cursor(), 0u);
  EXPECT_TRUE(v.press_key("Up"));  // stays at the first
  EXPECT_EQ(v.cursor(), 0u);
  EXPECT_TRUE(v.press_key("End"));
  EXPECT_EQ(v.cursor(), 2u);
  EXPECT_TRUE(v.press_key("Down"));
  EXPECT_EQ(v.cursor(), 2u);
  EXPECT_TRUE(v.press_key("Prior"));
  EXPECT_EQ(v.cursor(), 0u);
  EXPECT_FALSE(v.press_key("F7"));
  EXPECT_FALSE(v.select_label(9));
  EXPECT_EQ(v.cursor(), 0u);
  // No slider in label mode: moving it does nothing.
  v.move_slider(2.5);
  v.wait_for_mesh();
  EXPECT_EQ(v.shown_triangles(), v.labels()[0].triangles + v.labels()[1].triangles + v.labels()[2].triangles);
}

// A click at a pixel that shows label 2 (in the surfaces' viewport, and in
// the volume's) picks label 2; the background picks nothing.
TEST_F(LabelView, PickingAPixelOfALabelSelectsIt) {
  const std::filesystem::path input = write_boxes();
  const SampleVolume map = read_volume_samples(input);
  Viewer v(map, viewer::mesh_labels(map, {}), names_beside(input), offscreen(640, 320, true));
  const Rgba8Image img = screenshot(v);
  // Both viewports show all three labels.
  for (int half : {0, 1}) {
    const std::map<int, std::size_t> n = colour_counts(img, 320 * half, 320 * half + 320, 90, 230);
    for (int l : {1, 2, 3}) EXPECT_GT(n.at(l), 500u) << "label " << l << " in viewport " << half;
  }
  for (int half : {0, 1}) {
    const auto at = pixel_inside(img, 2, 320 * half, 320 * half + 320);
    ASSERT_TRUE(at) << "no pixel of label 2 in viewport " << half;
    v.select_label(1);
    EXPECT_EQ(v.pick(at->first, at->second), std::optional<Label>(2)) << at->first << "," << at->second;
    EXPECT_EQ(v.labels()[v.cursor()].label, 2);
    EXPECT_NE(v.overlay_text().find("picked 2 green_box: " + std::to_string(v.labels()[1].triangles) + " triangles"), std::string::npos)
        << v.overlay_text();
  }
  const auto red = pixel_inside(img, 1, 0, 320);
  ASSERT_TRUE(red);
  EXPECT_EQ(v.pick(red->first, red->second), std::optional<Label>(1));
  // The top right corner of the surfaces' viewport is background.
  const std::uint8_t* corner = &img.rgba[4 * (5 * 640 + 310)];
  EXPECT_LT(int(corner[0]) + corner[1] + corner[2], 150);
  EXPECT_EQ(v.pick(310, 5), std::nullopt);
  EXPECT_NE(v.overlay_text().find("no label there"), std::string::npos);
  EXPECT_EQ(v.labels()[v.cursor()].label, 1);  // the cursor stays

  // A hidden label is not picked: its pixel shows what is behind it (nothing).
  const auto green = pixel_inside(img, 2, 0, 320);
  v.select_label(2);
  v.press_key(' ');
  EXPECT_NE(v.pick(green->first, green->second), std::optional<Label>(2));
}

// The same through VTK's interactor, as the window's events arrive: the
// keys, a click that picks, a drag that turns the camera and picks nothing.
TEST_F(LabelView, KeysAndClicksThroughTheInteractor) {
  const std::filesystem::path input = write_boxes();
  const SampleVolume map = read_volume_samples(input);
  Viewer v(map, viewer::mesh_labels(map, {}), names_beside(input), offscreen(480, 360, false));
  v.send_key("Down");
  EXPECT_EQ(v.cursor(), 1u);
  v.send_key("space", ' ');
  EXPECT_FALSE(v.labels()[1].shown);
  v.send_key("a", 'a');
  EXPECT_TRUE(v.labels()[1].shown);
  v.send_key("Home");
  EXPECT_EQ(v.cursor(), 0u);
  const Rgba8Image img = screenshot(v);
  const auto green = pixel_inside(img, 2, 0, 480);
  ASSERT_TRUE(green);
  v.send_click(green->first, green->second, 20);  // a drag: no pick
  EXPECT_EQ(v.cursor(), 0u);
  EXPECT_EQ(v.overlay_text().find("picked"), std::string::npos) << v.overlay_text();
  // The drag turned the camera: find label 2 again.
  const Rgba8Image turned = screenshot(v);
  EXPECT_NE(turned.rgba, img.rgba);
  const auto at = pixel_inside(turned, 2, 0, 480);
  ASSERT_TRUE(at);
  v.send_click(at->first, at->second);
  EXPECT_EQ(v.cursor(), 1u);
  EXPECT_NE(v.overlay_text().find("picked 2 green_box"), std::string::npos) << v.overlay_text();
}

// Smoothed (--smooth N): each label's surface from the smoothed interfaces,
// with isomesh labels --smooth N's counts; a selection shows those labels alone.
TEST_F(LabelView, SmoothedSurfacesAndASelectionCountAsIsomeshLabels) {
  const std::filesystem::path input = write_boxes();
  const SampleVolume map = read_volume_samples(input);
  LabelRequest r;
  r.labels = std::vector<Label>{1, 3};
  r.smooth = 5;
  const LabelMeshes m = viewer::mesh_labels(map, r);
  const std::map<int, std::size_t> stats = labels_stats(input, "--labels 1,3 --smooth 5");
  ASSERT_EQ(m.surfaces.size(), 2u);
  ASSERT_EQ(stats.size(), 2u);
  for (const viewer::LabelSurface& s : m.surfaces) {
    EXPECT_EQ(s.mesh.triangles.size(), stats.at(s.label)) << s.label;
    ASSERT_EQ(s.mesh.normals.size(), s.mesh.positions.size());
    // Outward: the normals of the box's +x face point along +x.
    double sum_x = 0.0;
    for (std::size_t i = 0; i < s.mesh.positions.size(); ++i)
      if (s.mesh.positions[i].x > (s.label == 1 ? 12.0f : 32.0f)) sum_x += s.mesh.normals[i].x;
    EXPECT_GT(sum_x, 0.0) << s.label;
  }
  Viewer v(map, LabelMeshes(m), names_beside(input), offscreen(320, 240, false));
  ASSERT_EQ(v.labels().size(), 2u);
  EXPECT_EQ(v.labels()[1].label, 3);
  EXPECT_NE(v.overlay_text().find("smoothed interfaces (5 iterations)"), std::string::npos) << v.overlay_text();
  const std::map<int, std::size_t> n = colour_counts(screenshot(v), 0, 320, 80, 170);
  EXPECT_LT(n.at(2), 20u);
  EXPECT_GT(n.at(1), 300u);
  EXPECT_GT(n.at(3), 300u);
}

// Vertex normals: area-weighted, unit, outward on a closed label.
TEST(LabelNormals, AreaWeightedUnitAndOutward) {
  IndexedMesh m;
  m.positions = {Vec3f(0, 0, 0), Vec3f(1, 0, 0), Vec3f(0, 1, 0), Vec3f(0, 0, 1), Vec3f(5, 5, 5)};
  m.triangles = {Triangle{0, 2, 1}, Triangle{0, 1, 3}, Triangle{0, 3, 2}, Triangle{1, 2, 3}};  // a tetrahedron, outward
  viewer::add_vertex_normals(m);
  ASSERT_EQ(m.normals.size(), 5u);
  EXPECT_NEAR(glm::length(m.normals[0]), 1.0f, 1e-6f);
  EXPECT_NEAR(m.normals[0].x, -1.0f / std::sqrt(3.0f), 1e-6f);  // -(1,1,1)/sqrt 3 at the right-angled corner
  EXPECT_NEAR(m.normals[0].y, m.normals[0].x, 1e-6f);
  EXPECT_GT(m.normals[1].x, 0.5f);
  EXPECT_EQ(m.normals[4], Vec3f(0, 0, 1));  // of no triangle
}

// The command: names beside the input open label mode without --labels, and
// say so; --labels opens it without names (the palette); else a threshold.
TEST_F(LabelView, TheCommandOpensLabelModeWithNamesBesideOrWithLabels) {
  const std::filesystem::path input = write_boxes();
  CliResult r = run("view " + input.string() + " --size 480x360 --no-volume --screenshot " + path("a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("has label names beside it (boxes.txt): opening it in label mode"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3 labels, 3 shown"), std::string::npos) << r.out;
  std::map<int, std::size_t> n = colour_counts(read_png(path("a.png")), 0, 480, 90, 270);
  for (int l : {1, 2, 3}) EXPECT_GT(n[l], 1500u) << "label " << l;

  // --iso views the threshold instead.
  r = run("view " + input.string() + " --iso 1.5 --size 320x200 --screenshot " + path("b.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("label mode"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mc at 1.5"), std::string::npos) << r.out;

  // Without names: a threshold, unless --labels asks for label mode (then the palette's colours).
  const std::filesystem::path bare = write_boxes("bare", false);
  r = run("view " + bare.string() + " --size 320x200 --screenshot " + path("c.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.find("label mode"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mc at "), std::string::npos) << r.out;
  r = run("view " + bare.string() + " --labels --size 320x200 --screenshot " + path("d.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 labels, 3 shown"), std::string::npos) << r.out;
  r = run("view " + bare.string() + " --labels 2-3 --names " + (dir_ / "boxes.txt").string() + " --size 480x360 --no-volume --screenshot " + path("e.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 labels, 2 shown"), std::string::npos) << r.out;
  n = colour_counts(read_png(path("e.png")), 0, 480, 90, 270);
  EXPECT_LT(n[1], 20u);
  EXPECT_GT(n[2], 1000u);
  EXPECT_GT(n[3], 1000u);
  EXPECT_NE(r.out.find("names from " + (dir_ / "boxes.txt").string()), std::string::npos) << r.out;
}

TEST_F(LabelView, TheCommandRefusesWhatLabelModeCannotDo) {
  const std::filesystem::path input = write_boxes();
  const std::string in = input.string(), shot = " --screenshot " + path("x.png");
  expect_bad_input(run("view " + in + " --labels --iso 1" + shot), "--iso");
  expect_bad_input(run("view " + in + " --labels --method mc33" + shot), "--method");
  expect_bad_input(run("view " + in + " --labels --keep-largest 1" + shot), "--keep-largest");
  expect_bad_input(run("view " + in + " --labels 5-3" + shot), "ends before it starts");
  expect_bad_input(run("view --labels " + in + shot), "write INPUT before --labels");
  expect_bad_input(run("view " + in + " --background x" + shot), "--background");
  expect_bad_input(run("view " + in + " --labels 7,8" + shot), "no label to show among --labels 7,8");
  expect_bad_input(run("view " + in + " --names " + path("none.txt") + shot), "none.txt");
  expect_bad_input(run("view torus --labels" + shot), "not a procedural scene");
  expect_bad_input(run("view " + in + " --smooth -1" + shot), "--smooth");
  expect_bad_input(run("view " + in + " --labels --downsample 2" + shot), "labels cannot be averaged");
  // Floats that are not labels.
  {
    std::ofstream f(dir_ / "half.nrrd", std::ios::binary);
    f << "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4 4\nendian: little\nencoding: raw\n\n";
    const float half = 0.5f;
    for (int n = 0; n < 64; ++n) f.write(reinterpret_cast<const char*>(&half), sizeof half);
  }
  expect_bad_input(run("view " + path("half.nrrd") + " --labels" + shot), "not an integer label");
  EXPECT_EQ(file_count(), 3u);  // boxes.nrrd, boxes.txt and half.nrrd
}

TEST_F(LabelView, HelpDescribesLabelMode) {
  const CliResult r = run("view --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* part : {"--labels", "--background", "--smooth", "--names", "Label mode", "isolate", "pick its label", "Up / Down"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part;
}

// The AAL atlas (116 labels, names and colours beside it) opens in label
// mode by itself, every label listed with its name and isomesh labels' count;
// its screenshot is not blank.
TEST_F(LabelView, AtlasOpensInLabelModeWith116Labels) {
  ISOMESH_REQUIRE_DATA(atlas, "aal.nii.gz");
  const CliResult r = run("view " + atlas.string() + " --size 800x400 --screenshot " + path("aal.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("opening it in label mode"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("116 labels, 1357012 triangles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("116 labels, 116 shown: 1357012 of 1357012 triangles"), std::string::npos) << r.out;
  const Rgba8Image img = read_png(path("aal.png"));
  EXPECT_GT(distinct_colours(img, 0, 400), 500u);
  EXPECT_GT(distinct_colours(img, 400, 800), 300u);

  const SampleVolume map = read_volume_samples(atlas);
  const LabelNames names = names_beside(atlas);
  Viewer v(map, viewer::mesh_labels(map, {}), names, offscreen(800, 400, true));
  ASSERT_EQ(v.labels().size(), 116u);
  EXPECT_EQ(v.labels()[0].name, "Precentral_L");
  EXPECT_EQ(v.labels()[115].label, 116);
  EXPECT_EQ(v.shown_triangles(), 1357012u);
  const std::map<int, std::size_t> stats = labels_stats(atlas);
  ASSERT_EQ(stats.size(), 116u);
  for (const viewer::ShownLabel& l : v.labels()) EXPECT_EQ(l.triangles, stats.at(l.label)) << l.label;
  const std::vector<std::string> lines = v.list_lines();
  EXPECT_NE(lines.front().find("of 116"), std::string::npos) << lines.front();
  EXPECT_NE(lines[1].find("Precentral_L"), std::string::npos) << lines[1];
  // The table's colours, but none too dark to see (the lut's black labels take the palette's).
  EXPECT_EQ(v.labels()[0].color, *names.at(1).color);
  EXPECT_EQ(*names.at(21).color, (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(v.labels()[20].color, palette_color(21));
  for (const viewer::ShownLabel& l : v.labels()) EXPECT_GE(std::max({l.color[0], l.color[1], l.color[2]}), 32) << l.label;
  // Isolating one label leaves its count alone; End reaches the last.
  v.select_label(2);
  v.press_key('i');
  EXPECT_EQ(v.shown_triangles(), v.labels()[1].triangles);
  v.press_key('a');
  v.press_key("End");
  EXPECT_NE(v.list_lines().back().find("Vermis_10"), std::string::npos) << v.list_lines().back();
}

// Heavy (ctest -L viewer-heavy): the atlas's times, printed, not asserted.
TEST_F(LabelView, AtlasTimings) {
  ISOMESH_REQUIRE_DATA(atlas, "aal.nii.gz");
  using clock = std::chrono::steady_clock;
  const auto since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  const auto t0 = clock::now();
  const SampleVolume map = read_volume_samples(atlas);
  const LabelNames names = names_beside(atlas);
  const double read = since(t0);
  auto t = clock::now();
  LabelMeshes meshes = viewer::mesh_labels(map, {});
  const double meshed = since(t);
  t = clock::now();
  Viewer v(map, std::move(meshes), names, offscreen(1200, 600, true));
  const double built = since(t);
  t = clock::now();
  v.render();
  const double first = since(t);
  std::printf("[ timing ] atlas at 1200x600: read %.2f s, meshed %.2f s, actors built %.2f s, first frame %.2f s: %.2f s in all\n", read,
              meshed, built, first, since(t0));
  auto frame = [&] {
    v.render();  // warm
    t = clock::now();
    constexpr int frames = 3;
    for (int f = 0; f < frames; ++f) v.render();
    return 1000.0 * since(t) / frames;
  };
  std::printf("[ timing ] atlas frame, surfaces and volume: %.0f ms\n", frame());
  v.press_key('v');
  std::printf("[ timing ] atlas frame, surfaces alone: %.0f ms\n", frame());
  v.select_label(1);
  v.press_key('i');
  std::printf("[ timing ] atlas frame, one label (%zu triangles): %.0f ms\n", v.shown_triangles(), frame());
  v.press_key('a');
  v.press_key('v');
  v.render();
  t = clock::now();
  const std::optional<Label> picked = v.pick(300, 300);
  std::printf("[ timing ] atlas pick at the surfaces' centre: %.0f ms (label %d)\n", 1000.0 * since(t), picked ? *picked : -1);
}

}  // namespace
}  // namespace isomesh::test
