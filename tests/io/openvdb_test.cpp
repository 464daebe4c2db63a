// OpenVDB reader and writer: round trips of volumes made in code, grids made
// with OpenVDB (sparse, with inactive voxels and tiles, level sets, several
// grids and types, rotated and sheared transforms), and bad files.
#include "isomesh/io/openvdb_volume.h"

#include "isomesh/core/error.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"
#include "heavy_tests.h"
#include "scratch_folder.h"

#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/LevelSetSphere.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace isomesh {
namespace {

// Under AddressSanitizer the reading child may end by ASan's own exit (code
// 1) on the damaged count's allocations before it reaches the end of the
// file; the error is then the child's early end, still one InputError line.
#if defined(__SANITIZE_ADDRESS__)
constexpr const char* kVdbPastEnd = "OpenVDB cannot read it (";
#else
constexpr const char* kVdbPastEnd = "OpenVDB cannot read it (a count or size in the file reaches past its end";
#endif

namespace fs = std::filesystem;
using test::Bytes;
using test::expect_input_error;

DenseVolume sample_volume(const GridGeometry& g) {
  DenseVolume v(g);
  for (Index k = 0; k < g.dims[2]; ++k)
    for (Index j = 0; j < g.dims[1]; ++j)
      for (Index i = 0; i < g.dims[0]; ++i) v.at(i, j, k) = float(i * 100 + j * 10 + k) * 0.37f - 50.0f;
  v.at(1, 1, 1) = std::numeric_limits<float>::quiet_NaN();
  v.at(2, 1, 1) = -std::numeric_limits<float>::infinity();
  v.at(3, 1, 1) = std::numeric_limits<float>::denorm_min();
  return v;
}

void expect_same_samples(const DenseVolume& a, const DenseVolume& b) {
  ASSERT_EQ(a.dims(), b.dims());
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
}

class OpenVdb : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { openvdb::initialize(); }
  test::ScratchFolder dir_{"openvdb-test"};

  fs::path write(const std::string& name, const openvdb::GridPtrVec& grids) const {
    const fs::path p = dir_.path(name);
    openvdb::io::File file(p.string());
    file.write(grids);
    file.close();
    return p;
  }
  static void expect_error(const fs::path& p, const std::string& problem, const std::string& grid = "") {
    expect_input_error([&] { (void)read_openvdb(p, grid); }, p, problem);
  }
};

TEST_F(OpenVdb, RoundTripAxisAligned) {
  GridGeometry g;
  g.dims = {7, 5, 3};
  g.spacing = Vec3(0.5, 1.25, 3e-3);
  g.origin = Vec3(-12.5, 1e6 + 0.1, 0.1);
  const DenseVolume v = sample_volume(g);
  const fs::path p = dir_.path("volume.vdb");
  write_openvdb(p, v, "density");

  VolumeInfo info;
  const DenseVolume back = read_openvdb(p, "", &info);
  expect_same_samples(v, back);
  EXPECT_EQ(back.geometry().spacing, g.spacing);
  EXPECT_EQ(back.geometry().origin, g.origin);
  EXPECT_TRUE(back.geometry().axis_aligned());
  EXPECT_EQ(info.format, "OpenVDB");
  EXPECT_EQ(info.sample_type, "float32");
  ASSERT_EQ(info.files.size(), 1u);
  EXPECT_EQ(info.files[0], p);
  ASSERT_EQ(info.notes.size(), 1u);
  EXPECT_NE(info.notes[0].find("grid 'density'"), std::string::npos) << info.notes[0];
  EXPECT_NE(info.notes[0].find("105 active voxels in index box [0, 0, 0] .. [6, 4, 2]"), std::string::npos)
      << info.notes[0];
  // By name too; no file is left under a temporary name.
  expect_same_samples(v, read_openvdb(p, "density"));
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir_.dir())) files += e.is_regular_file();
  EXPECT_EQ(files, 1u);
}

// Rotated, mirrored, unevenly scaled axes: kept in GridGeometry::axes.
TEST_F(OpenVdb, RoundTripRotatedAndMirroredAxes) {
  const double c = std::cos(0.3), s = std::sin(0.3);
  const glm::dmat3 rotation(Vec3(c, s, 0.0), Vec3(-s, c, 0.0), Vec3(0.0, 0.0, 1.0));
  glm::dmat3 mirrored = rotation;
  mirrored[2] = -mirrored[2];
  for (const glm::dmat3& axes : {rotation, mirrored}) {
    GridGeometry g;
    g.dims = {4, 6, 5};
    g.spacing = Vec3(0.7, 1.1, 2.3);
    g.origin = Vec3(10.0, -20.0, 30.0);
    g.axes = axes;
    const DenseVolume v = sample_volume(g);
    const fs::path p = dir_.path("rotated.vdb");
    write_openvdb(p, v);
    const DenseVolume back = read_openvdb(p);
    expect_same_samples(v, back);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(back.geometry().spacing[a], g.spacing[a], 1e-14);
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(back.geometry().axes[a][r], axes[a][r], 1e-14);
    }
    EXPECT_EQ(back.geometry().origin, g.origin);
    EXPECT_NEAR(glm::determinant(back.geometry().axes), glm::determinant(axes), 1e-14);
    // World positions of the corners agree.
    const Vec3 far = back.geometry().world(3, 5, 4), expected = g.world(3, 5, 4);
    EXPECT_NEAR(glm::length(far - expected), 0.0, 1e-12);
  }
}

// A sparse grid made with OpenVDB: the active voxels' box is densified, with
// inactive voxels and tiles keeping their values and the background elsewhere.
TEST_F(OpenVdb, SparseGridDensifiesTheActiveBox) {
  auto grid = openvdb::FloatGrid::create(0.5f);
  grid->setName("fog");
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  m(0, 0) = 0.25;
  m(1, 1) = 0.5;
  m(2, 2) = 2.0;
  m(3, 0) = 1.0;
  m(3, 1) = -2.0;
  m(3, 2) = 3.0;
  grid->setTransform(openvdb::math::Transform::createLinearTransform(m));
  auto& tree = grid->tree();
  tree.setValueOn(openvdb::Coord(-3, 2, -20), 7.0f);
  tree.setValueOn(openvdb::Coord(20, 9, 20), 8.0f);
  tree.setValueOff(openvdb::Coord(0, 5, 0), 9.0f);      // inactive voxel in a leaf
  tree.addTile(1, openvdb::Coord(8, 0, 8), -2.0f, false);  // inactive 8^3 tile: [8,15] x [0,7] x [8,15]
  const fs::path p = write("sparse.vdb", {grid});

  const DenseVolume v = read_openvdb(p);
  ASSERT_EQ(v.dims(), (Index3{24, 8, 41}));
  EXPECT_EQ(v.geometry().spacing, Vec3(0.25, 0.5, 2.0));
  EXPECT_EQ(v.geometry().origin, Vec3(1.0 - 3 * 0.25, -2.0 + 2 * 0.5, 3.0 - 20 * 2.0));
  auto at = [&](int x, int y, int z) { return v.at(x + 3, y - 2, z + 20); };
  EXPECT_EQ(at(-3, 2, -20), 7.0f);
  EXPECT_EQ(at(20, 9, 20), 8.0f);
  EXPECT_EQ(at(0, 5, 0), 9.0f);
  for (int z = 8; z <= 15; ++z)
    for (int y = 2; y <= 7; ++y)
      for (int x = 8; x <= 15; ++x) ASSERT_EQ(at(x, y, z), -2.0f) << x << " " << y << " " << z;
  // Everything else is the background.
  std::size_t background = 0;
  for (std::size_t i = 0; i < v.size(); ++i) background += v.data()[i] == 0.5f;
  EXPECT_EQ(background, v.size() - 3 - 8 * 6 * 8);
}

TEST_F(OpenVdb, GridChoiceByTypeAndName) {
  auto labels = openvdb::Int32Grid::create(0);
  labels->setName("labels");
  labels->tree().setValueOn(openvdb::Coord(0), 1);
  auto vel = openvdb::Vec3SGrid::create();
  vel->setName("vel");
  vel->tree().setValueOn(openvdb::Coord(0), openvdb::Vec3s(1, 2, 3));
  auto temperature = openvdb::DoubleGrid::create(0.0);
  temperature->setName("temperature");
  temperature->tree().setValueOn(openvdb::Coord(1, 2, 3), 1e300);
  temperature->tree().setValueOn(openvdb::Coord(2, 2, 3), 0.1);
  auto density = openvdb::FloatGrid::create(0.0f);
  density->setName("density");
  density->tree().setValueOn(openvdb::Coord(5, 5, 5), 4.5f);

  auto zeta = openvdb::FloatGrid::create(0.0f);
  zeta->setName("zeta");
  zeta->tree().setValueOn(openvdb::Coord(0), 1.0f);
  // The first float grid (in OpenVDB's order: by name) by default, even after
  // a double grid.
  const fs::path all = write("all.vdb", {labels, zeta, vel, temperature, density});
  VolumeInfo info;
  DenseVolume v = read_openvdb(all, "", &info);
  ASSERT_EQ(v.dims(), (Index3{1, 1, 1}));
  EXPECT_EQ(v.data()[0], 4.5f);
  EXPECT_EQ(v.geometry().origin, Vec3(5.0));
  EXPECT_EQ(info.sample_type, "float32");

  v = read_openvdb(all, "temperature", &info);
  ASSERT_EQ(v.dims(), (Index3{2, 1, 1}));
  EXPECT_EQ(v.data()[0], std::numeric_limits<float>::infinity());  // beyond float's range
  EXPECT_EQ(v.data()[1], 0.1f);
  EXPECT_EQ(info.sample_type, "float64");

  // Without a float grid, the first double grid.
  const fs::path doubles = write("doubles.vdb", {labels, temperature});
  v = read_openvdb(doubles);
  ASSERT_EQ(v.dims(), (Index3{2, 1, 1}));
  EXPECT_EQ(v.data()[1], 0.1f);

  // (OpenVDB lists a file's grids sorted by name.)
  expect_error(all, "no grid named 'pressure'; the file holds 'density' (float), 'labels' (int32), 'temperature' (double), 'vel' (vec3s), 'zeta' (float)",
               "pressure");
  expect_error(all, "grid 'vel' holds vec3s values, not float or double", "vel");
  expect_error(all, "grid 'labels' holds int32 values", "labels");
  expect_error(write("nofloat.vdb", {labels, vel}), "no float or double grid; the file holds 'labels' (int32), 'vel' (vec3s)");
  expect_error(write("nogrids.vdb", {}), "no float or double grid; the file holds no grids");
}

// A level set is negative inside: negated, it meshes as a closed sphere.
TEST_F(OpenVdb, LevelSetIsNegated) {
  auto sphere = openvdb::tools::createLevelSetSphere<openvdb::FloatGrid>(1.0f, openvdb::Vec3f(0.5f, 0.0f, -0.25f), 0.05f);
  sphere->setName("sphere");
  const fs::path p = write("sphere.vdb", {sphere});
  VolumeInfo info;
  const DenseVolume v = read_openvdb(p, "", &info);
  EXPECT_EQ(info.rescale_slope, -1.0);
  ASSERT_EQ(info.notes.size(), 2u);
  EXPECT_EQ(info.notes[1], "level set: values negated (positive inside)");
  // The centre is deep inside (the interior tiles' -background, negated).
  const Vec3 c = v.geometry().grid_coords(Vec3(0.5, 0.0, -0.25));
  EXPECT_GT(v.at(Index(std::lround(c.x)), Index(std::lround(c.y)), Index(std::lround(c.z))), 0.1f);
  EXPECT_LT(v.at(0, 0, 0), 0.0f);

  const MeshMeasures m = measure_mesh(extract_isosurface(v, 0.0, MeshMethod::mc));
  EXPECT_TRUE(m.closed());
  EXPECT_EQ(m.components, 1u);
  EXPECT_EQ(m.euler, 2);
  EXPECT_NEAR(m.volume, 4.0 / 3.0 * std::numbers::pi, 0.01 * 4.0);
}

TEST_F(OpenVdb, TransformsThatDoNotFitAGrid) {
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("g");
  grid->tree().setValueOn(openvdb::Coord(1, 2, 3), 1.0f);
  openvdb::Mat4d shear = openvdb::Mat4d::identity();
  shear(1, 0) = 0.5;  // j's step leans along x
  grid->setTransform(openvdb::math::Transform::createLinearTransform(shear));
  expect_error(write("shear.vdb", {grid}), "grid 'g''s transform shears the index axes");

  grid->setTransform(openvdb::math::Transform::createFrustumTransform(
      openvdb::BBoxd(openvdb::Vec3d(0.0), openvdb::Vec3d(10.0)), 0.5, 2.0, 1.0));
  expect_error(write("frustum.vdb", {grid}), "grid 'g' has a non-linear transform (NonlinearFrustumMap)");
}

TEST_F(OpenVdb, EmptyAndHugeActiveBoxes) {
  auto grid = openvdb::FloatGrid::create(0.0f);
  grid->setName("g");
  expect_error(write("empty-grid.vdb", {grid}), "grid 'g' has no active voxels");
  grid->tree().setValueOn(openvdb::Coord(0, 0, 0), 1.0f);
  grid->tree().setValueOn(openvdb::Coord(4096, 4095, 1024), 1.0f);
  expect_error(write("huge.vdb", {grid}),
               "grid 'g''s active voxels span 4097 x 4096 x 1025 = 17200844800 samples, more than 2^33");
}

TEST_F(OpenVdb, FileErrors) {
  expect_error(dir_.path("missing.vdb"), "no such file");
  expect_error(dir_.file("empty.vdb", ""), "empty file");
  expect_error(dir_.dir(), "is a directory");
  expect_error(dir_.file("text.vdb", "this is not a VDB file at all\n"), "OpenVDB cannot read it (IoError: not a VDB file)");
  // Cut short in the grid's data, and in its header.
  GridGeometry g;
  g.dims = {6, 5, 4};
  const fs::path good = dir_.path("good.vdb");
  write_openvdb(good, sample_volume(g));
  const Bytes bytes = test::read_bytes(good);
  expect_error(dir_.file("cut.vdb", bytes.substr(0, bytes.size() * 3 / 4)), "OpenVDB cannot read it");
  expect_error(dir_.file("cut-header.vdb", bytes.substr(0, 40)),
               "OpenVDB cannot read it (a count or size in the file reaches past its end: a damaged or truncated file)");
}

// A root whose tile count says 0xFFFFFFFF: OpenVDB loops over the count
// without looking at the stream, which took a minute of failed reads before
// the time limit. Reads past the end now fail, so the count ends at the
// file's end. (The error is asserted, not the time: the machine is shared.)
TEST_F(OpenVdb, ADamagedCountFailsAtTheEndOfTheFile) {
  auto grid = openvdb::FloatGrid::create(1234.5f);  // a background found nowhere else
  grid->setName("tiles");
  grid->tree().setValueOn(openvdb::Coord(3, 4, 5), 2.0f);
  const fs::path good = write("good.vdb", {grid});
  EXPECT_EQ(read_openvdb(good).at(0, 0, 0), 2.0f);
  Bytes bytes = test::read_bytes(good);
  // The root's topology: background, tile count, child count.
  Bytes root(12, '\0');
  const float background = 1234.5f;
  const std::uint32_t no_tiles = 0, one_child = 1, all_ones = 0xFFFFFFFFu;
  std::memcpy(root.data(), &background, 4);
  std::memcpy(root.data() + 4, &no_tiles, 4);
  std::memcpy(root.data() + 8, &one_child, 4);
  const std::size_t at = bytes.find(root);
  ASSERT_NE(at, Bytes::npos);
  ASSERT_EQ(bytes.find(root, at + 1), Bytes::npos);
  for (std::size_t field : {std::size_t(4), std::size_t(8)}) {  // the tile count, then the child count
    Bytes damaged = bytes;
    std::memcpy(damaged.data() + at + field, &all_ones, 4);
    SCOPED_TRACE(field);
    expect_error(dir_.file("damaged.vdb", damaged), kVdbPastEnd);
  }
}

// Cut short at every length and with bytes changed: a volume or one
// InputError line, never another exception, a crash or a hang.
TEST_F(OpenVdb, DamagedFilesOnlyEverThrowInputError) {
  GridGeometry g;
  g.dims = {9, 8, 7};
  g.spacing = Vec3(0.5);
  const fs::path good = dir_.path("good.vdb");
  write_openvdb(good, sample_volume(g), "density");
  const Bytes bytes = test::read_bytes(good);
  ASSERT_GT(bytes.size(), 200u);

  std::vector<Bytes> damaged;
  for (std::size_t n = 1; n < bytes.size(); n += std::max<std::size_t>(1, bytes.size() / 100)) damaged.push_back(bytes.substr(0, n));
  std::mt19937 rng(9);
  for (int trial = 0; trial < 120; ++trial) {
    Bytes b = bytes;
    // The grid descriptors and metadata come first: damage them more often.
    const std::size_t span = (trial % 2) ? std::min<std::size_t>(b.size(), 400) : b.size();
    for (int n = 0; n < 1 + trial % 3; ++n) b[std::uniform_int_distribution<std::size_t>(0, span - 1)(rng)] = char(rng());
    damaged.push_back(b);
  }
  int read = 0, failed = 0;
  // Labelled heavy: a bounded subset under the sanitizers.
  for (std::size_t i = 0; i < damaged.size(); i += test::heavy_stride()) {
    const fs::path p = dir_.file("damaged.vdb", damaged[i]);
    try {
      const DenseVolume v = read_openvdb(p);
      EXPECT_EQ(v.size(), std::size_t(v.dims()[0] * v.dims()[1] * v.dims()[2]));
      ++read;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(p.string() + ": ", 0), 0u) << i << ": " << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      ++failed;
    }
  }
  EXPECT_GT(failed, 0);
}

TEST_F(OpenVdb, WriteErrorsLeaveNoFile) {
  GridGeometry g;
  g.dims = {2, 2, 2};
  EXPECT_THROW(write_openvdb(dir_.path("no-such-folder") / "x.vdb", DenseVolume(g)), OutputError);
  EXPECT_FALSE(fs::exists(dir_.path("no-such-folder")));
  EXPECT_THROW(write_openvdb(dir_.path("empty.vdb"), DenseVolume()), std::invalid_argument);
  EXPECT_FALSE(fs::exists(dir_.path("empty.vdb")));
}

}  // namespace
}  // namespace isomesh
