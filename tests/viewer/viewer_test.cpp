// The viewer on a virtual X server (ctest runs this binary under xvfb-run):
// screenshots of the requested size that show the mesh, the slider and the
// keys driven from code, a real scan.
#include "viewer.h"

#include "isomesh/field/scene.h"
#include "isomesh/io/image_writer.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/voxelizer.h"
#include "test_data.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <unistd.h>

using namespace isomesh;
using viewer::Viewer;
using viewer::ViewerOptions;

namespace {

DenseVolume scene_volume(const std::string& name, Index resolution) {
  const Scene s = builtin_scene(name);
  return voxelize(*s.field, s.bounds, {resolution, 0.0});
}

std::filesystem::path temp_png(const std::string& tag) {
  return std::filesystem::temp_directory_path() / ("isomesh-viewer-" + tag + "-" + std::to_string(::getpid()) + ".png");
}

// Pixels in columns [x0, x1) of the mesh's colour: warm (red over blue), not
// the grey-blue background, not the white text and slider.
double mesh_share(const Rgba8Image& img, int x0, int x1) {
  std::size_t hits = 0, all = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x, ++all) {
      const std::uint8_t* p = img.rgba.data() + 4 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
      if (p[0] > 60 && int(p[0]) - int(p[2]) > 25) ++hits;
    }
  return double(hits) / double(all);
}

std::size_t distinct_colours(const Rgba8Image& img, int x0, int x1) {
  std::set<std::uint32_t> c;
  for (int y = 0; y < img.height; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = img.rgba.data() + 4 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
      c.insert(std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2]);
    }
  return c.size();
}

ViewerOptions offscreen(double iso, int w, int h) {
  ViewerOptions o;
  o.iso = iso;
  o.width = w;
  o.height = h;
  o.offscreen = true;
  return o;
}

}  // namespace

TEST(Viewer, ScreenshotHasTheRequestedSizeAndShowsTheMeshAndTheVolume) {
  const DenseVolume vol = scene_volume("sphere", 40);
  Viewer v(vol, offscreen(0.0, 480, 240));
  const auto path = temp_png("both");
  v.save_screenshot(path);
  const Rgba8Image img = read_png(path);
  std::filesystem::remove(path);
  ASSERT_EQ(img.width, 480);
  ASSERT_EQ(img.height, 240);
  // Left half: the shaded sphere covers a plausible share and is shaded (many colours).
  const double left = mesh_share(img, 0, 240);
  EXPECT_GT(left, 0.10);
  EXPECT_LT(left, 0.80);
  EXPECT_GT(distinct_colours(img, 0, 240), 200u);
  // Right half: the volume rendering is not blank.
  EXPECT_GT(distinct_colours(img, 240, 480), 50u);
  EXPECT_GT(mesh_share(img, 240, 480), 0.02);

  // 'v' hides the volume: the mesh fills the window, the right half shows it.
  v.press_key('v');
  EXPECT_FALSE(v.volume_visible());
  v.save_screenshot(path);
  const Rgba8Image alone = read_png(path);
  std::filesystem::remove(path);
  EXPECT_GT(mesh_share(alone, 0, 480), 0.10);
  EXPECT_GT(mesh_share(alone, 180, 300), mesh_share(img, 180, 300) * 0.9);
}

TEST(Viewer, MovingTheSliderReMeshesAndTheOverlayShowsIt) {
  const DenseVolume vol = scene_volume("sphere", 40);
  Viewer v(vol, offscreen(0.0, 200, 120));
  const std::size_t at0 = extract_isosurface(vol, 0.0, MeshMethod::mc).triangles.size();
  EXPECT_EQ(v.shown().triangles, at0);
  EXPECT_NE(v.overlay_text().find(std::to_string(at0) + " triangles"), std::string::npos) << v.overlay_text();
  // Values are 0.6 - |p|: at 0.3 a sphere of radius 0.3, a quarter of the triangles.
  v.move_slider(0.3);
  v.wait_for_mesh();
  const std::size_t at03 = extract_isosurface(vol, 0.3, MeshMethod::mc).triangles.size();
  EXPECT_LT(at03, at0 / 2);
  EXPECT_EQ(v.shown().triangles, at03);
  EXPECT_DOUBLE_EQ(v.shown().iso, 0.3);
  EXPECT_NE(v.overlay_text().find(std::to_string(at03) + " triangles"), std::string::npos) << v.overlay_text();
  EXPECT_NE(v.overlay_text().find("Euler 2, closed"), std::string::npos) << v.overlay_text();
  // 'm' switches to mc33 at the same threshold.
  v.press_key('m');
  v.wait_for_mesh();
  EXPECT_EQ(v.shown().method, MeshMethod::mc33);
  EXPECT_EQ(v.shown().triangles, extract_isosurface(vol, 0.3, MeshMethod::mc33).triangles.size());
  EXPECT_NE(v.overlay_text().find("mc33 at 0.3"), std::string::npos) << v.overlay_text();
}

TEST(Viewer, ManySliderMovesEndOnTheLastOne) {
  const DenseVolume vol = scene_volume("torus", 48);
  Viewer v(vol, offscreen(0.0, 160, 100));
  for (int n = 0; n < 20; ++n) v.move_slider(-0.1 + 0.01 * n);
  v.wait_for_mesh();
  EXPECT_NEAR(v.shown().iso, -0.1 + 0.01 * 19, 1e-12);
  EXPECT_EQ(v.shown().triangles, extract_isosurface(vol, v.shown().iso, MeshMethod::mc).triangles.size());
}

TEST(Viewer, OpensARealScan) {
  ISOMESH_REQUIRE_DATA(skull, "skull_2.9.inr");
  const DenseVolume vol = read_volume(skull);
  Viewer v(vol, offscreen(2.9, 320, 160));
  EXPECT_EQ(v.shown().triangles, extract_isosurface(vol, 2.9, MeshMethod::mc).triangles.size());
  EXPECT_TRUE(v.shown().closed);
  const auto path = temp_png("skull");
  v.save_screenshot(path);
  const Rgba8Image img = read_png(path);
  std::filesystem::remove(path);
  EXPECT_GT(mesh_share(img, 0, 160), 0.05);
  EXPECT_GT(distinct_colours(img, 160, 320), 50u);
}
