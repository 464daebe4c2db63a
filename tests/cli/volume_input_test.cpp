// `isomesh extract` and `isomesh sweep` on every volume format: the same
// volume written as NRRD, MetaImage, NIfTI, VTK image data and raw meshes to
// the same figures; an oriented scan lands at the same world positions from
// NRRD and NIfTI; bad files and bad raw options exit with code 2, one line
// naming the file or option, and no output.
#include <OpenMesh/Core/IO/MeshIO.hh>

#include "isomesh/io/nrrd.h"
#include "isomesh/io/openvdb_volume.h"
#include "isomesh/mesh/tri_mesh.h"
#include "isomesh/volume/dense_volume.h"

#include "cli_runner.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <vtkDataSetWriter.h>
#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using isomesh::Index;
using isomesh::Vec3;

using Result = isomesh::test::CliResult;

class VolumeInput : public isomesh::test::CliTest {
 protected:
  void write(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
  nlohmann::json stats(const std::string& input_and_options) const {
    fs::remove(path("s.json"));
    const Result r = run("extract " + input_and_options + " -o " + path("m.off") + " --stats " + path("s.json"));
    EXPECT_EQ(r.exit_code, 0) << input_and_options << ": " << r.err;
    std::ifstream f(path("s.json"));
    return f ? nlohmann::json::parse(f) : nlohmann::json();
  }
  // Exit code 2, one line on stderr naming `names` and `problem`, and no mesh written.
  void expect_rejected(const std::string& args, const std::string& names, const std::string& problem) const {
    SCOPED_TRACE(args);
    const Result r = run("extract " + args + " -o " + path("out.ply"));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out.ply")));
    for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }

};

// A ball of int16 values (1000 at the centre, falling by 100 per mm) on a
// grid whose spacing and origin are exact in float32 (NIfTI stores them so).
isomesh::DenseVolume ball(const isomesh::GridGeometry& g) {
  isomesh::DenseVolume v(g);
  const Vec3 c = g.bounds().center();
  for (Index k = 0; k < g.nz(); ++k)
    for (Index j = 0; j < g.ny(); ++j)
      for (Index i = 0; i < g.nx(); ++i)
        v.at(i, j, k) = std::round(float(1000.0 - 100.0 * glm::length(g.world(double(i), double(j), double(k)) - c)));
  return v;
}

isomesh::GridGeometry ball_grid() {
  isomesh::GridGeometry g;
  g.dims = {20, 24, 18};
  g.spacing = Vec3(0.5, 0.75, 1.25);
  g.origin = Vec3(100.0, -20.0, 3.0);
  return g;
}

vtkSmartPointer<vtkImageData> to_vtk(const isomesh::DenseVolume& v) {
  const isomesh::GridGeometry& g = v.geometry();
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(int(g.nx()), int(g.ny()), int(g.nz()));
  img->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
  img->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
  img->AllocateScalars(VTK_SHORT, 1);
  auto* p = static_cast<short*>(img->GetScalarPointer());
  for (std::size_t n = 0; n < v.size(); ++n) p[n] = short(v.data()[n]);
  return img;
}

std::string int16_bytes(const isomesh::DenseVolume& v, std::endian order) {
  std::string out;
  for (std::size_t n = 0; n < v.size(); ++n) {
    const auto s = std::int16_t(v.data()[n]);
    unsigned char b[2];
    std::memcpy(b, &s, 2);
    if (order != std::endian::native) std::swap(b[0], b[1]);
    out.append(reinterpret_cast<const char*>(b), 2);
  }
  return out;
}

TEST_F(VolumeInput, EveryFormatMeshesLikeTheNrrdOfTheSameVolume) {
  const isomesh::DenseVolume v = ball(ball_grid());
  isomesh::write_nrrd(path("ball.nrrd"), v);
  auto img = to_vtk(v);
  auto mha = vtkSmartPointer<vtkMetaImageWriter>::New();
  mha->SetInputData(img);
  mha->SetFileName(path("ball.mha").c_str());
  mha->SetCompression(false);
  mha->Write();
  mha->SetFileName(path("ball.mhd").c_str());
  mha->SetRAWFileName(path("ball.zraw").c_str());
  mha->SetCompression(true);
  mha->Write();
  for (const char* name : {"ball.nii", "ball.nii.gz"}) {
    auto nii = vtkSmartPointer<vtkNIFTIImageWriter>::New();
    nii->SetInputData(img);
    nii->SetFileName(path(name).c_str());
    nii->Write();
  }
  auto vti = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  vti->SetInputData(img);
  vti->SetFileName(path("ball.vti").c_str());
  vti->Write();
  auto legacy = vtkSmartPointer<vtkDataSetWriter>::New();
  legacy->SetInputData(img);
  legacy->SetFileName(path("ball.vtk").c_str());
  legacy->SetFileTypeToBinary();
  legacy->Write();
  write("ball.raw", int16_bytes(v, std::endian::big));
  write("ball.dat", "HDR!" + int16_bytes(v, std::endian::little));

  const nlohmann::json reference = stats(path("ball.nrrd") + " --iso 600");
  ASSERT_GT(reference["triangles"].get<int>(), 1000);
  EXPECT_EQ(reference["closed"], true);
  const std::string raw = " --raw-dims 20,24,18 --raw-type int16 --spacing 0.5,0.75,1.25";
  struct Case {
    std::string input, format;
  };
  for (const Case& c : {Case{path("ball.mha"), "MetaImage"}, Case{path("ball.mhd"), "MetaImage"},
                        Case{path("ball.nii"), "NIfTI-1"}, Case{path("ball.nii.gz"), "NIfTI-1"},
                        Case{path("ball.vti"), "VTK image data"}, Case{path("ball.vtk"), "VTK legacy"}}) {
    SCOPED_TRACE(c.input);
    const nlohmann::json j = stats(c.input + " --iso 600");
    for (const char* key : {"triangles", "vertices", "area", "volume", "euler", "closed", "grid", "value_range"}) {
      EXPECT_EQ(j[key], reference[key]) << key;
    }
  }
  // Raw: the origin is not in the file; the mesh is the same up to that shift
  // (and the float rounding of its positions at the other origin).
  for (const std::string& input : {path("ball.raw") + raw + " --raw-endian big", path("ball.dat") + raw + " --raw-header 4"}) {
    SCOPED_TRACE(input);
    const nlohmann::json j = stats(input + " --iso 600");
    for (const char* key : {"triangles", "vertices", "euler", "closed", "value_range"}) EXPECT_EQ(j[key], reference[key]) << key;
    EXPECT_NEAR(j["area"].get<double>(), reference["area"].get<double>(), 1e-6 * reference["area"].get<double>());
  }
}

// 8- and 16-bit integer scans are meshed at their stored type: the output is
// byte for byte the mesh of the same values stored as float32, for NIfTI
// (plain and gzip, with and without scaling), both methods, every format.
TEST_F(VolumeInput, IntegerScansWriteTheMeshOfTheirFloatCopy) {
  const isomesh::DenseVolume v = ball(ball_grid());
  struct Case {
    int vtk_type;
    double scale, shift;  // stored = round(ball * scale + shift), clamped to the type
    double slope, intercept;  // the file's scaling
    const char* iso;
  };
  int compared = 0;
  for (const Case& c : {Case{VTK_UNSIGNED_CHAR, 0.125, 125.0, 1.0, 0.0, "200"}, Case{VTK_SHORT, 1.0, 0.0, 1.0, 0.0, "600"},
                        Case{VTK_SHORT, 1.0, 0.0, 0.5, -10.0, "290"}}) {
    const double lo = c.vtk_type == VTK_UNSIGNED_CHAR ? 0.0 : -30000.0, hi = c.vtk_type == VTK_UNSIGNED_CHAR ? 255.0 : 30000.0;
    for (bool as_float : {false, true}) {
      auto img = to_vtk(v);
      auto out = vtkSmartPointer<vtkImageData>::New();
      out->CopyStructure(img);
      out->AllocateScalars(as_float ? VTK_FLOAT : c.vtk_type, 1);
      for (std::size_t n = 0; n < v.size(); ++n) {
        const double stored = std::clamp(std::round(v.data()[n] * c.scale + c.shift), lo, hi);
        out->GetPointData()->GetScalars()->SetComponent(vtkIdType(n), 0, as_float ? c.slope * stored + c.intercept : stored);
      }
      for (const char* ext : {".nii", ".nii.gz"}) {
        auto nii = vtkSmartPointer<vtkNIFTIImageWriter>::New();
        nii->SetInputData(out);
        if (!as_float) {
          nii->SetRescaleSlope(c.slope);
          nii->SetRescaleIntercept(c.intercept);
        }
        nii->SetFileName(path(std::string(as_float ? "f" : "i") + ext).c_str());
        nii->Write();
      }
    }
    for (const char* method : {"mc", "mc33"})
      for (const char* ext : {".nii", ".nii.gz"})
        for (const char* out : {".ply", ".stl", ".obj", ".off", ".vtp"}) {
          if (std::string(method) == "mc33" && std::string(out) != ".ply") continue;
          SCOPED_TRACE(std::string(method) + " " + ext + " " + out + " iso " + c.iso);
          for (const char* which : {"i", "f"}) {
            const Result r = run(std::string("extract ") + path(std::string(which) + ext) + " --iso " + c.iso + " --method " + method +
                                 " -q -o " + path(std::string(which) + out));
            ASSERT_EQ(r.exit_code, 0) << r.err;
          }
          std::ifstream a(path(std::string("i") + out), std::ios::binary), b(path(std::string("f") + out), std::ios::binary);
          const std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
          EXPECT_GT(sa.size(), 10000u);
          EXPECT_TRUE(sa == sb);
          ++compared;
        }
  }
  EXPECT_EQ(compared, 36);
}

TEST_F(VolumeInput, ReportsTheFormatAndOrientation) {
  isomesh::GridGeometry g = ball_grid();
  g.axes = glm::dmat3(Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0));
  isomesh::write_nrrd(path("lps.nrrd"), ball(g));
  const nlohmann::json j = stats(path("lps.nrrd") + " --iso 600");
  EXPECT_EQ(j["volume_file"]["format"], "NRRD");
  EXPECT_EQ(j["volume_file"]["sample_type"], "float32");
  EXPECT_EQ(j["grid"]["axes"], nlohmann::json::parse("[[0,-1,0],[0,0,1],[-1,0,0]]"));
  const Result r = run("extract " + path("lps.nrrd") + " --iso 600 -o " + path("m.off"));
  EXPECT_NE(r.out.find("axes (0 -1 0) (0 0 1) (-1 0 0)"), std::string::npos) << r.out;
}

// The same oriented scan from NRRD (space directions) and from NIfTI (sform,
// written by hand): identical meshes at identical world positions.
TEST_F(VolumeInput, OrientedNiftiAndNrrdGiveTheSameWorldMesh) {
  isomesh::GridGeometry g = ball_grid();
  g.axes = glm::dmat3(Vec3(0, -1, 0), Vec3(0, 0, 1), Vec3(-1, 0, 0));
  const isomesh::DenseVolume v = ball(g);
  isomesh::write_nrrd(path("o.nrrd"), v);

  std::string h(352, '\0');
  auto put = [&](std::size_t at, auto value) { std::memcpy(h.data() + at, &value, sizeof value); };
  put(0, std::int32_t(348));
  const std::int16_t dim[8] = {3, 20, 24, 18, 1, 1, 1, 1};
  for (int n = 0; n < 8; ++n) put(std::size_t(40 + 2 * n), dim[n]);
  put(70, std::int16_t(4));
  put(72, std::int16_t(16));
  const float pixdim[8] = {1, 0.5f, 0.75f, 1.25f, 1, 1, 1, 1};
  for (int n = 0; n < 8; ++n) put(std::size_t(76 + 4 * n), pixdim[n]);
  put(108, 352.0f);
  h[123] = 2;
  put(254, std::int16_t(1));
  // srow: columns are axes * spacing, then the origin.
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) put(std::size_t(280 + 16 * r + 4 * c), float(g.axes[c][r] * g.spacing[c]));
    put(std::size_t(280 + 16 * r + 12), float(g.origin[r]));
  }
  h.replace(344, 4, std::string("n+1\0", 4));
  if constexpr (std::endian::native == std::endian::big) GTEST_SKIP() << "hand-written header is little-endian";
  write("o.nii", h + int16_bytes(v, std::endian::native));

  const nlohmann::json a = stats(path("o.nrrd") + " --iso 600");
  fs::rename(path("m.off"), path("a.off"));
  const nlohmann::json b = stats(path("o.nii") + " --iso 600");
  for (const char* key : {"triangles", "vertices", "area", "volume", "euler", "closed", "grid"}) EXPECT_EQ(a[key], b[key]) << key;
  isomesh::TriMesh ma, mb;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(ma, path("a.off")));
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mb, path("m.off")));
  ASSERT_EQ(ma.n_vertices(), mb.n_vertices());
  double worst = 0.0;
  for (std::size_t n = 0; n < ma.n_vertices(); ++n) {
    const auto pa = ma.point(OpenMesh::VertexHandle(int(n))), pb = mb.point(OpenMesh::VertexHandle(int(n)));
    for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(pa[c] - pb[c])));
  }
  EXPECT_LT(worst, 1e-6);
  // World positions: the mesh lies inside the scan's world box, which the
  // axes turned (x from the k axis, reversed).
  const isomesh::Box3 box = g.bounds();
  for (std::size_t n = 0; n < mb.n_vertices(); ++n) {
    const auto p = mb.point(OpenMesh::VertexHandle(int(n)));
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(double(p[c]), box.lo[c] - 1e-6);
      EXPECT_LE(double(p[c]), box.hi[c] + 1e-6);
    }
  }
  EXPECT_NEAR(box.lo.x, 100.0 - 17 * 1.25, 1e-12);
}

TEST_F(VolumeInput, SweepReadsVolumeFiles) {
  const isomesh::DenseVolume v = ball(ball_grid());
  write("ball.raw", int16_bytes(v, std::endian::little));
  const Result r = run("sweep " + path("ball.raw") + " --raw-dims 20,24,18 --raw-type int16 --from 300 --to 900 --count 3 --method mc --csv " +
                       path("s.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream f(path("s.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(f, line)) rows += line.empty() ? 0 : 1;
  EXPECT_EQ(rows, 4);  // header and three thresholds
  const Result bad = run("sweep " + path("ball.raw") + " --raw-dims 20,24,19 --raw-type int16");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("ball.raw: file is 17280 bytes, expected 18240"), std::string::npos) << bad.err;
}

// An OpenVDB file of two float grids: the first (by name) unless --grid
// names the other; the mesh of each is at its own grid's world positions.
TEST_F(VolumeInput, OpenVdbFirstFloatGridOrTheGridNamed) {
  openvdb::initialize();
  auto grid = [](const std::string& name, int n, double voxel, double offset) {
    auto g = openvdb::FloatGrid::create(-1.0f);
    g->setName(name);
    g->setTransform(openvdb::math::Transform::createLinearTransform(voxel));
    g->transform().postTranslate(openvdb::Vec3d(offset));
    const double c = 0.5 * (n - 1);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
          g->tree().setValueOn(openvdb::Coord(i, j, k), float(0.3 * c - std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c))));
    return g;
  };
  {
    openvdb::io::File f(path("two.vdb"));
    f.write({grid("b_small", 12, 0.5, -3.0), grid("a_big", 20, 0.25, 7.0)});
    f.close();
  }
  const nlohmann::json first = stats(path("two.vdb") + " --iso 0");
  EXPECT_EQ(first["grid"]["dims"], nlohmann::json({20, 20, 20}));
  EXPECT_EQ(first["grid"]["spacing"], nlohmann::json({0.25, 0.25, 0.25}));
  EXPECT_EQ(first["grid"]["origin"], nlohmann::json({7.0, 7.0, 7.0}));
  EXPECT_EQ(first["volume_file"]["format"], "OpenVDB");
  EXPECT_NE(first["volume_file"]["notes"][0].get<std::string>().find("grid 'a_big'"), std::string::npos) << first["volume_file"];
  EXPECT_EQ(first["closed"], true);
  const nlohmann::json named = stats(path("two.vdb") + " --iso 0 --grid b_small");
  EXPECT_EQ(named["grid"]["dims"], nlohmann::json({12, 12, 12}));
  EXPECT_EQ(named["grid"]["spacing"], nlohmann::json({0.5, 0.5, 0.5}));
  EXPECT_EQ(named["grid"]["origin"], nlohmann::json({-3.0, -3.0, -3.0}));
  EXPECT_NE(named["volume_file"]["notes"][0].get<std::string>().find("grid 'b_small'"), std::string::npos);
  EXPECT_EQ(named["closed"], true);
  EXPECT_NE(named["triangles"], first["triangles"]);
  expect_rejected(path("two.vdb") + " --grid c", "two.vdb", "no grid named 'c'; the file holds 'a_big' (float), 'b_small' (float)");
}

TEST_F(VolumeInput, BadFilesExitWithCode2AndOneLine) {
  write("empty.mha", "");
  write("trunc.mha", "NDims = 3\nDimSize = 4 4 4\nElementType = MET_SHORT\nElementDataFile = LOCAL\n" + std::string(10, '\0'));
  write("type.mha", "NDims = 3\nDimSize = 4 4 4\nElementType = MET_COMPLEX\nElementDataFile = LOCAL\n");
  write("huge.mha", "NDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  write("text.nii", std::string(400, 'x'));
  write("short.nii.gz", std::string("\x1f\x8b\x08\x00", 4) + std::string(30, 'z'));
  write("cut.vti", "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\">\n<ImageData WholeExtent=\"0 3 0 3 0 3\"");
  write("poly.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\n");
  write("v.raw", std::string(64, '\1'));
  expect_rejected(path("missing.mha"), "missing.mha", "no such file");
  expect_rejected(path("empty.mha"), "empty.mha", "empty file");
  expect_rejected(path("trunc.mha"), "trunc.mha", "expected 128 bytes of data");
  expect_rejected(path("type.mha"), "type.mha", "unknown element type 'MET_COMPLEX'");
  expect_rejected(path("huge.mha"), "huge.mha", "more than 2^36 samples");
  expect_rejected(path("text.nii"), "text.nii", "not a NIfTI-1 file");
  expect_rejected(path("short.nii.gz"), "short.nii.gz", "truncated header: 23 bytes (the gzip data is cut short)");
  expect_rejected(path("cut.vti"), "cut.vti", "cut short");
  expect_rejected(path("poly.vtk"), "poly.vtk", "not STRUCTURED_POINTS");
  expect_rejected(path("v.raw"), "v.raw", "a raw volume needs its layout");
  expect_rejected(path("v.raw") + " --raw-dims 4,4,8 --raw-type uint8", "v.raw", "file is 64 bytes, expected 128");
  expect_rejected(path("v.raw") + " --raw-dims 4,4,1 --raw-type int16 --raw-header 1", "v.raw", "31 bytes too many");
  write("skull.inr", "#INRIMAGE-4#{\n");
  expect_rejected(path("skull.inr"), "skull.inr", "truncated header");
}

TEST_F(VolumeInput, BadRawOptionsExitWithCode2AndOneLine) {
  write("v.raw", std::string(64, '\1'));
  const std::string in = path("v.raw");
  expect_rejected(in + " --raw-dims 0,4,4 --raw-type uint8", "--raw-dims", "expected three sizes of at least 1");
  expect_rejected(in + " --raw-dims 4,4 --raw-type uint8", "--raw-dims", "got '4,4'");
  expect_rejected(in + " --raw-dims 4,x,4 --raw-type uint8", "--raw-dims", "got '4,x,4'");
  expect_rejected(in + " --raw-dims 4,4,4", "--raw-dims", "requires --raw-type");
  expect_rejected(in + " --raw-type uint8", "--raw-type", "requires --raw-dims");
  expect_rejected(in + " --raw-dims 4,4,4 --raw-type int64", "--raw-type", "unknown sample type 'int64'");
  expect_rejected(in + " --raw-dims 4,4,4 --raw-type uint8 --raw-endian middle", "--raw-endian", "expected little or big");
  expect_rejected(in + " --raw-dims 4,4,4 --raw-type uint8 --spacing 1,0,1", "--spacing", "expected three positive numbers");
  expect_rejected(in + " --raw-dims 4,4,4 --raw-type uint8 --spacing 1,1", "--spacing", "got '1,1'");
  expect_rejected(in + " --raw-dims 4,4,4 --raw-type uint8 --raw-header -5", "--raw-header", "expected a byte count");
  expect_rejected(in + " --spacing 1,1,1", "--spacing", "requires --raw-dims");
  expect_rejected("sphere --grid density", "--grid density", "sphere is not an OpenVDB file");
}

}  // namespace

namespace {

// A dark ball (60) in a background of 0, with one bright speck (1000): the
// middle of the value range (500) holds only the speck, Otsu's threshold
// splits background from ball.
isomesh::DenseVolume ball_with_speck() {
  isomesh::GridGeometry g;
  g.dims = {24, 24, 24};
  isomesh::DenseVolume v(g);
  for (Index k = 0; k < 24; ++k)
    for (Index j = 0; j < 24; ++j)
      for (Index i = 0; i < 24; ++i) v.at(i, j, k) = glm::length(Vec3(i, j, k) - Vec3(11.5)) < 8.0 ? 60.0f : 0.0f;
  v.at(2, 2, 2) = 1000.0f;
  return v;
}

}  // namespace

TEST_F(VolumeInput, TheDefaultThresholdIsOtsusAsInfoSuggestsIt) {
  isomesh::write_nrrd(path("speck.nrrd"), ball_with_speck());
  ASSERT_EQ(run("info " + path("speck.nrrd") + " --stats " + path("info.json")).exit_code, 0);
  std::ifstream f(path("info.json"));
  const nlohmann::json info = nlohmann::json::parse(f);
  double otsu = -1.0;
  for (const auto& s : info["suggested_thresholds"])
    if (s["name"] == "otsu") otsu = s["value"].get<double>();
  ASSERT_GT(otsu, 0.0);
  ASSERT_LT(otsu, 60.0);

  const nlohmann::json chosen = stats(path("speck.nrrd"));
  EXPECT_EQ(chosen["iso"].get<double>(), otsu);
  char exact[32];
  std::snprintf(exact, sizeof exact, "%.17g", otsu);
  const nlohmann::json given = stats(path("speck.nrrd") + " --iso " + exact);
  EXPECT_EQ(chosen["triangles"], given["triangles"]);
  // The ball and the speck (touching no border): two closed pieces.
  EXPECT_EQ(chosen["components"], 2);
  EXPECT_EQ(chosen["closed"], true);
  const Result r = run("extract " + path("speck.nrrd") + " -o " + path("m.ply"));
  EXPECT_NE(r.out.find("Otsu's threshold of the samples"), std::string::npos) << r.out;

  // A scene keeps its own threshold.
  const nlohmann::json scene = stats("sphere -r 16");
  EXPECT_EQ(scene["iso"].get<double>(), 0.0);
}

TEST_F(VolumeInput, KeepLargestAndMinComponentDropTheSpeck) {
  isomesh::write_nrrd(path("speck.nrrd"), ball_with_speck());
  const nlohmann::json all = stats(path("speck.nrrd") + " --iso 30");
  ASSERT_EQ(all["components"], 2);
  EXPECT_FALSE(all.contains("pieces"));
  // The speck is one sample above the threshold: 8 triangles around it.
  const nlohmann::json ball = stats(path("speck.nrrd") + " --iso 30 --keep-largest 1");
  EXPECT_EQ(ball["components"], 1);
  EXPECT_EQ(ball["closed"], true);
  EXPECT_EQ(ball["pieces"]["before"], 2);
  EXPECT_EQ(ball["pieces"]["dropped"], 1);
  EXPECT_EQ(ball["pieces"]["dropped_triangles"], 8);
  EXPECT_EQ(ball["triangles"].get<int>() + 8, all["triangles"].get<int>());
  EXPECT_NEAR(ball["area"].get<double>() + ball["pieces"]["dropped_area"].get<double>(), all["area"].get<double>(),
              1e-9 * all["area"].get<double>());
  EXPECT_EQ(stats(path("speck.nrrd") + " --iso 30 --min-component 8")["components"], 2);
  EXPECT_EQ(stats(path("speck.nrrd") + " --iso 30 --min-component 9")["triangles"], ball["triangles"]);
  const double speck_area = ball["pieces"]["dropped_area"].get<double>();
  ASSERT_GT(speck_area, 0.0);
  ASSERT_LT(speck_area, 8.0);  // the octahedron reaching 0.97 of the way to the neighbours
  EXPECT_EQ(stats(path("speck.nrrd") + " --iso 30 --min-component 8mm2")["triangles"], ball["triangles"]);
  EXPECT_EQ(stats(path("speck.nrrd") + " --iso 30 --min-component 1mm2")["components"], 2);
  // Nothing left: an empty mesh, still written.
  const nlohmann::json none = stats(path("speck.nrrd") + " --iso 30 --min-component 1000000");
  EXPECT_EQ(none["triangles"], 0);
  EXPECT_EQ(none["pieces"]["dropped"], 2);

  expect_rejected(path("speck.nrrd") + " --keep-largest 0", "--keep-largest", "");
  expect_rejected(path("speck.nrrd") + " --min-component 5mm", "--min-component", "a triangle count (500) or an area in mm2");
  expect_rejected(path("speck.nrrd") + " --min-component -3", "--min-component", "");
  expect_rejected(path("speck.nrrd") + " --min-component nanmm2", "--min-component", "");
}

namespace {

// A NRRD of the ball's samples in a patient frame: `space`, origin and axis
// directions as given (x fastest, float, little endian).
std::string nrrd_in_space(const isomesh::DenseVolume& v, const std::string& space, const std::string& origin,
                          const std::string& directions) {
  const isomesh::Index3 d = v.dims();
  std::string out = "NRRD0004\ntype: float\ndimension: 3\nspace: " + space + "\nsizes: " + std::to_string(d[0]) + " " +
                    std::to_string(d[1]) + " " + std::to_string(d[2]) + "\nspace directions: " + directions +
                    "\nspace origin: " + origin + "\nendian: little\nencoding: raw\n\n";
  out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float));
  return out;
}

}  // namespace

TEST_F(VolumeInput, OnePatientInTwoFramesGivesOneMeshInRas) {
  const isomesh::DenseVolume v = ball(ball_grid());
  // The same physical grid said in LPS and in RAS (x and y negated).
  write("lps.nrrd", nrrd_in_space(v, "left-posterior-superior", "(100,-20,3)", "(0.5,0,0) (0,0.75,0) (0,0,1.25)"));
  write("ras.nrrd", nrrd_in_space(v, "right-anterior-superior", "(-100,20,3)", "(-0.5,0,0) (0,-0.75,0) (0,0,1.25)"));
  for (const char* frame : {"", " --frame ras", " --frame lps"}) {
    SCOPED_TRACE(frame);
    ASSERT_EQ(run("extract " + path("lps.nrrd") + " --iso 600" + frame + " -o " + path("a.ply")).exit_code, 0);
    ASSERT_EQ(run("extract " + path("ras.nrrd") + " --iso 600" + frame + " -o " + path("b.ply")).exit_code, 0);
    EXPECT_EQ(slurp(path("a.ply")), slurp(path("b.ply")));
  }
  const nlohmann::json ras = stats(path("lps.nrrd") + " --iso 600");
  const nlohmann::json lps = stats(path("lps.nrrd") + " --iso 600 --frame lps");
  EXPECT_EQ(ras["frame"]["positions"], "RAS");
  EXPECT_EQ(lps["frame"]["positions"], "LPS");
  EXPECT_EQ(ras["grid"]["origin"], nlohmann::json({-100.0, 20.0, 3.0}));
  EXPECT_EQ(lps["grid"]["origin"], nlohmann::json({100.0, -20.0, 3.0}));
  for (const char* key : {"triangles", "area", "volume", "closed"}) EXPECT_EQ(ras[key], lps[key]) << key;
  // Scans are in millimetres: area and volume say so; a scene's have no unit.
  const Result shown = run("extract " + path("lps.nrrd") + " --iso 600 -o " + path("a.ply"));
  EXPECT_NE(shown.out.find(" mm²\n"), std::string::npos) << shown.out;
  EXPECT_NE(shown.out.find(" mm³\n"), std::string::npos) << shown.out;
  EXPECT_EQ(run("extract sphere -r 16 -o " + path("s.ply")).out.find("mm"), std::string::npos);
  // Cut open by a box of samples: no volume, only the triangles' signed volume.
  const nlohmann::json open = stats(path("lps.nrrd") + " --iso 600 --roi 0,0,0,19,11,17");
  EXPECT_EQ(open["closed"], false);
  EXPECT_TRUE(open["volume"].is_null());
  EXPECT_TRUE(open["signed_volume"].is_number());
  EXPECT_TRUE(ras["signed_volume"] == ras["volume"]);
  const Result cut = run("extract " + path("lps.nrrd") + " --iso 600 --roi 0,0,0,19,11,17 -o " + path("c.ply"));
  EXPECT_NE(cut.out.find("not defined: the mesh is open ("), std::string::npos) << cut.out;
  // Index coordinates: the grid without spacing or origin.
  const nlohmann::json index = stats(path("lps.nrrd") + " --iso 600 --frame index");
  EXPECT_EQ(index["grid"]["spacing"], nlohmann::json({1.0, 1.0, 1.0}));
  EXPECT_EQ(index["frame"]["positions"], "index");
  EXPECT_EQ(index["closed"], true);
  EXPECT_NEAR(index["volume"].get<double>(), ras["volume"].get<double>() / (0.5 * 0.75 * 1.25), 1e-6 * index["volume"].get<double>());
  // A file with no patient frame: as stored, and RAS or LPS refused.
  isomesh::write_nrrd(path("plain.nrrd"), v);
  EXPECT_EQ(stats(path("plain.nrrd") + " --iso 600")["frame"]["positions"], "");
  expect_rejected(path("plain.nrrd") + " --iso 600 --frame ras", "--frame ras", "names no patient frame");
  expect_rejected(path("plain.nrrd") + " --frame xyz", "--frame", "");
  expect_rejected("sphere --frame lps", "--frame", "is a scene");
}
