// `isomesh view` as a user runs it, on the virtual X server.
#include "cli_runner.h"

#include "isomesh/io/image_writer.h"

#include <gtest/gtest.h>

namespace {

using isomesh::test::expect_bad_input;
using ViewCli = isomesh::test::CliTest;

TEST_F(ViewCli, ScreenshotRendersOnceAndExits) {
  const auto r = run("view torus -r 32 --size 320x200 --screenshot " + path("t.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const isomesh::Rgba8Image img = isomesh::read_png(path("t.png"));
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 200);
  EXPECT_NE(r.out.find("triangles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Euler 0, closed"), std::string::npos) << r.out;
  EXPECT_EQ(file_count(), 1u);
}

TEST_F(ViewCli, KeepLargestShowsOnePiece) {
  const auto r = run("view gyroid -r 48 --iso 0.225 --keep-largest 1 --size 320x200 --screenshot " + path("g.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 component,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kept 1 of "), std::string::npos) << r.out;
}

// The camera options of render and compare: looking down z onto the torus
// (around z) shows its hole; seen edge-on along x it is a band with none.
TEST_F(ViewCli, CameraOptionsAsInRender) {
  auto hole_is_empty = [&](const std::string& options) {
    const auto r = run("view torus -r 32 --size 320x200 --no-volume " + options + " --screenshot " + path("c.png"));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const isomesh::Rgba8Image img = isomesh::read_png(path("c.png"));
    // The centre of the mesh viewport (the left half, or all of it without the volume).
    const std::size_t x = std::size_t(img.width) / 2, y = std::size_t(img.height) / 2;
    const auto* p = &img.rgba[4 * (y * std::size_t(img.width) + x)];
    return p[0] < 60 && p[1] < 60 && p[2] < 60;  // the dark background
  };
  EXPECT_TRUE(hole_is_empty("--camera-from 0,0,1 --up 0,1,0"));
  EXPECT_FALSE(hole_is_empty("--camera-from 1,0,0 --up 0,0,1"));
}

TEST_F(ViewCli, BadOptionsExitWith2AndWriteNothing) {
  expect_bad_input(run("view torus --size 0x5 --screenshot " + path("a.png")), "--size");
  expect_bad_input(run("view torus --size 300 --screenshot " + path("a.png")), "--size");
  expect_bad_input(run("view torus --screenshot " + path("a.jpg")), "must be a .png");
  expect_bad_input(run("view no-such-scene --screenshot " + path("a.png")), "unknown scene");
  expect_bad_input(run("view torus --keep-largest 0 --screenshot " + path("a.png")), "--keep-largest");
  expect_bad_input(run("view torus --camera-from 1,0,0 --eye 1,2,3 --screenshot " + path("a.png")), "--camera-from and --eye");
  expect_bad_input(run("view torus --camera-from 0,0,1 --up 0,0,2 --screenshot " + path("a.png")), "--up");
  expect_bad_input(run("view torus --min-component 5mm --screenshot " + path("a.png")), "--min-component");
  expect_bad_input(run("view torus --screenshot /no/such/folder/a.png"), "does not exist");
  EXPECT_EQ(file_count(), 0u);
}

// A screenshot that cannot be written (a file size limit on isomesh alone,
// its stderr through a pipe that the limit does not touch): exit code 1, one
// line naming the screenshot and the reason, the old file kept, no temporary.
TEST_F(ViewCli, AScreenshotThatCannotBeWrittenIsOneLineAndLeavesTheOldFile) {
  { std::ofstream(path("t.png")) << "old"; }
  const std::string cmd = "bash -c 'set -o pipefail; prlimit --fsize=3 -- " + std::string(ISOMESH_EXE) +
                          " view torus -r 16 --size 64x48 --screenshot " + path("t.png") + " 2>&1 >/dev/null | cat > " +
                          path("err.txt") + "'";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(path("err.txt"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find(path("t.png") + ": cannot write (File too large)"), std::string::npos) << err;
  EXPECT_EQ(slurp(path("t.png")), "old");
  EXPECT_EQ(file_count(), 2u);  // t.png and err.txt, no temporary
}

TEST_F(ViewCli, WithoutAnXServerItSaysSoInsteadOfCrashing) {
  expect_bad_input(run("view torus --screenshot " + path("a.png"), "-u DISPLAY"), "no X display");
  EXPECT_EQ(file_count(), 0u);
}

TEST_F(ViewCli, HelpListsTheKeys) {
  const auto r = run("view --help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* part : {"--screenshot", "--size", "--no-volume", "switch mc / mc33", "save a screenshot", "xvfb-run"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part;
}

// The viewer is its own executable, isomesh-view, beside isomesh: isomesh
// itself loads none of VTK's rendering or OpenGL libraries (they cost start-up
// time and memory to every other command), and `isomesh view` (global flags
// before it too) runs isomesh-view with the same arguments.
TEST_F(ViewCli, OnlyIsomeshViewLoadsTheRenderingLibraries) {
  const std::filesystem::path exe(ISOMESH_EXE), viewer = exe.parent_path() / "isomesh-view";
  ASSERT_TRUE(std::filesystem::exists(viewer));
  const auto libraries = [&](const std::filesystem::path& p) {
    const std::filesystem::path out = path("ldd.txt");
    EXPECT_EQ(std::system(("ldd " + p.string() + " > " + out.string()).c_str()), 0);
    const std::string text = slurp(out);
    std::filesystem::remove(out);
    return text;
  };
  const std::string main = libraries(exe), view = libraries(viewer);
  for (const char* lib : {"libvtkRendering", "libvtkInteraction", "libGL", "libX11"}) {
    EXPECT_EQ(main.find(lib), std::string::npos) << lib << " in isomesh:\n" << main;
    EXPECT_NE(view.find(lib), std::string::npos) << lib << " not in isomesh-view";
  }
  const auto listed = run("--help");
  EXPECT_EQ(listed.exit_code, 0);
  EXPECT_NE(listed.out.find("view "), std::string::npos) << listed.out;
  expect_bad_input(run("--no-sync view no-such-scene --screenshot " + path("a.png")), "unknown scene");
}

// Without isomesh-view beside it, `isomesh view` says so in one line, exit 1.
TEST_F(ViewCli, WithoutIsomeshViewBesideItViewSaysSo) {
  const std::filesystem::path alone = path("isomesh");
  std::filesystem::copy_file(ISOMESH_EXE, alone);
  const std::string cmd = alone.string() + " view torus --screenshot " + path("a.png") + " > " + path("out.txt") + " 2> " + path("err.txt");
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = slurp(path("err.txt"));
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("isomesh-view"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(path("a.png")));
}

}  // namespace
