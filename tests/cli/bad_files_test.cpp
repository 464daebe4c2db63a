// Bad files through the command, for every reader: each kind of damage that
// the format can have (missing, empty, truncated, header and data sizes
// that disagree, unknown sample type, zero or overflowing dims, a wrong
// byte-order tag, corrupt compressed data; for DICOM also two series and a
// missing slice; and the damage that once read as if valid: geometry that
// is not finite or has the wrong count, singular axes, text samples out of
// their type's range, data that starts inside the header or does not fill
// it exactly, a damaged count) makes `isomesh extract` exit with code 2
// within a time limit, print one line naming the file and the problem, and
// write neither the mesh nor the stats nor a temporary file. Every file is
// made here.
// (The readers' own tests check more messages per format; this table checks
// that each reaches the user as the conventions say.)
#include "../io/dicom_test_writer.h"
#include "isomesh/io/openvdb_volume.h"

#include <gtest/gtest.h>
#include <openvdb/io/File.h>
#include <openvdb/openvdb.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>
#include <zlib.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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
using Text = std::string;

// The kinds of bad input of the issue; not every format can have each (the
// table below says which do not, and why).
const std::vector<std::string> kKinds = {"missing", "empty",        "truncated", "sizes disagree", "unknown type",
                                         "zero dims", "overflowing dims", "wrong endian tag", "corrupt compressed data"};

struct Case {
  std::string format;
  std::string kind;
  std::string input;     // path, relative to the input folder
  std::string options;   // more arguments (raw layouts, --grid)
  std::string names;     // what the line must name (default: the input path)
  std::string problem;   // a part of the message
};

template <class T>
Text bytes_of(const std::vector<T>& values, bool big_endian = false) {
  Text out;
  for (T v : values) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big_endian) std::reverse(b, b + sizeof(T));
    out.append(reinterpret_cast<const char*>(b), sizeof(T));
  }
  return out;
}

// windowBits 15 + 16: gzip; 15: zlib.
Text deflated(const Text& data, int window_bits) {
  z_stream zs{};
  EXPECT_EQ(deflateInit2(&zs, 6, Z_DEFLATED, window_bits, 8, Z_DEFAULT_STRATEGY), Z_OK);
  Text out(deflateBound(&zs, uLong(data.size())) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = uInt(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}
Text gzip(const Text& data) { return deflated(data, 15 + 16); }
Text zlib(const Text& data) { return deflated(data, 15); }

// Every byte after the stream's first `keep` inverted.
Text corrupted(Text packed, std::size_t keep, std::size_t tail = 0) {
  for (std::size_t n = keep; n + tail < packed.size(); ++n) packed[n] = char(~packed[n]);
  return packed;
}

Text replaced(Text s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, Text::npos) << from;
  if (at != Text::npos) s.replace(at, from.size(), to);
  return s;
}

// ---- files of each format ----------------------------------------------------------

const Text kNrrdHead = "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: little\n";

Text metaimage(const std::string& extra, const std::string& type = "MET_SHORT", const std::string& data = "LOCAL",
               const std::string& dims = "3 2 2") {
  return "ObjectType = Image\nNDims = 3\nBinaryData = True\nDimSize = " + dims + "\nElementSpacing = 0.5 0.75 2\n" + extra +
         "ElementType = " + type + "\nElementDataFile = " + data + "\n";
}

const Text kLegacyHead = "# vtk DataFile Version 3.0\nmade by hand\nBINARY\nDATASET STRUCTURED_POINTS\n";
Text legacy(const std::string& dims, const std::string& points, const std::string& type = "float") {
  return kLegacyHead + "DIMENSIONS " + dims + "\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA " + points + "\nSCALARS s " + type +
         "\nLOOKUP_TABLE default\n";
}

// A NIfTI-1 header of int16 samples, 4 x 3 x 2 unless changed.
struct Nifti {
  std::int16_t dim[8] = {3, 4, 3, 2, 1, 1, 1, 1};
  std::int16_t datatype = 4, bitpix = 16;
  bool big_endian = false;
  Text bytes() const {
    Text h(352, '\0');
    auto put = [&](std::size_t at, auto v) {
      const Text b = bytes_of(std::vector<decltype(v)>{v}, big_endian);
      h.replace(at, b.size(), b);
    };
    put(0, std::int32_t(348));
    for (int n = 0; n < 8; ++n) put(std::size_t(40 + 2 * n), dim[n]);
    put(70, datatype);
    put(72, bitpix);
    const float pixdim[8] = {1, 0.5f, 0.75f, 2.0f, 1, 1, 1, 1};
    for (int n = 0; n < 8; ++n) put(std::size_t(76 + 4 * n), pixdim[n]);
    put(108, 352.0f);
    h.replace(344, 4, std::string("n+1\0", 4));
    return h;
  }
};
const Text kNiftiData(48, '\x01');  // 4 x 3 x 2 int16

// "#INRIMAGE-4#{\n" + fields + padding + "##}\n": 256 bytes.
Text inrimage(const std::string& fields) {
  Text h = "#INRIMAGE-4#{\n" + fields;
  h.append(256 - 4 - h.size(), '\n');
  return h + "##}\n";
}
const Text kInrFields = "XDIM=4\nYDIM=3\nZDIM=2\nVDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n";

// A VTK XML image of 5 x 4 x 3 float32 (240 bytes), as vtkXMLImageDataWriter
// writes it: raw appended (compressed false) or zlib-compressed base64.
Text vti(bool compressed, const fs::path& scratch) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetExtent(0, 4, 0, 3, 0, 2);
  img->AllocateScalars(VTK_FLOAT, 1);
  for (vtkIdType n = 0; n < 60; ++n) img->GetPointData()->GetScalars()->SetComponent(n, 0, double(n));
  auto w = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  w->SetInputData(img);
  w->SetFileName(scratch.c_str());
  if (!compressed) {
    w->SetDataModeToAppended();
    w->EncodeAppendedDataOff();
    w->SetCompressorTypeToNone();
  }
  EXPECT_EQ(w->Write(), 1);
  std::ifstream in(scratch, std::ios::binary);
  Text t((std::istreambuf_iterator<char>(in)), {});
  fs::remove(scratch);
  return t;
}
Text vti_extent(Text b, const std::string& to) {
  for (std::size_t at = b.find("\"0 4 0 3 0 2\""); at != Text::npos; at = b.find("\"0 4 0 3 0 2\"", at + 1))
    b.replace(at, 13, "\"" + to + "\"");
  return b;
}

// A DICOM slice of 3 rows x 4 columns at z = k along +z.
isomesh::test::TestSlice dicom_slice(int k) {
  isomesh::test::TestSlice s;
  s.orientation = std::array<double, 6>{1, 0, 0, 0, 1, 0};
  s.position = std::array<double, 3>{0, 0, 2.0 * k};
  s.values.assign(12, k);
  return s;
}

class BadFiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { openvdb::initialize(); }
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("isomesh-cli-bad-files-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    fs::create_directories(dir_ / "in");
    fs::create_directories(dir_ / "out");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path in(const std::string& name) const { return dir_ / "in" / name; }
  void file(const std::string& name, const Text& bytes) const {
    fs::create_directories(in(name).parent_path());
    std::ofstream(in(name), std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
  void dicom(const std::string& name, const isomesh::test::Bytes& bytes) const {
    fs::create_directories(in(name).parent_path());
    std::ofstream(in(name), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }
  fs::path vdb(const std::string& name, const openvdb::GridPtrVec& grids) const {
    openvdb::io::File f(in(name).string());
    f.write(grids);
    f.close();
    return in(name);
  }

  struct Run {
    int exit_code = -1;
    double seconds = 0;
    std::string err;
  };
  // `isomesh extract ARGS -o out/m.ply --stats out/s.json` under a 60 s limit.
  Run extract(const std::string& args) const {
    const fs::path err = dir_ / "stderr.txt";
    const std::string cmd = "timeout 60 " + std::string(ISOMESH_EXE) + " extract " + args + " -o " + (dir_ / "out" / "m.ply").string() +
                            " --stats " + (dir_ / "out" / "s.json").string() + " >/dev/null 2>" + err.string();
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(cmd.c_str());
    Run r;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::ifstream f(err);
    r.err.assign(std::istreambuf_iterator<char>(f), {});
    fs::remove(err);
    return r;
  }

  fs::path dir_;
};

TEST_F(BadFiles, EveryReaderExitsWithCode2AndOneLineAndWritesNothing) {
  std::vector<Case> cases;
  auto add = [&](const std::string& format, const std::string& kind, const std::string& input, const std::string& problem,
                 const std::string& options = "", const std::string& names = "") {
    cases.push_back({format, kind, input, options, names, problem});
  };

  // NRRD (.nrrd, .nhdr)
  file("empty.nrrd", "");
  file("cut.nrrd", kNrrdHead + "encoding: raw\n\n" + Text(10, '\0'));
  file("small.raw", Text(8, '\0'));
  file("small.nhdr", kNrrdHead + "encoding: raw\ndata file: small.raw\n");
  file("type.nrrd", "NRRD0004\ntype: complex\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n");
  file("zero.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 0 4\nencoding: raw\n\n");
  file("huge.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4294967296 4294967296 4294967296\nencoding: raw\n\n");
  file("endian.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: middle\nencoding: raw\n\n" + Text(32, '\0'));
  file("corrupt.nrrd", kNrrdHead + "encoding: gzip\n\n" + corrupted(gzip(Text(32, '\x11')), 10, 8));
  file("corrupt.raw.gz", corrupted(gzip(Text(32, '\x11')), 10, 8));
  file("corrupt.nhdr", kNrrdHead + "encoding: gzip\ndata file: corrupt.raw.gz\n");
  add("NRRD", "missing", "missing.nrrd", "no such file");
  add("NRRD", "empty", "empty.nrrd", "empty file");
  add("NRRD", "truncated", "cut.nrrd", "expected 32 bytes of data, found 10");
  add("NRRD", "sizes disagree", "small.nhdr", "expected 32 bytes of data, found 8");
  add("NRRD", "unknown type", "type.nrrd", "unknown type 'complex'");
  add("NRRD", "zero dims", "zero.nrrd", "axis 1 has size 0");
  add("NRRD", "overflowing dims", "huge.nrrd", "more than 2^36 samples");
  add("NRRD", "wrong endian tag", "endian.nrrd", "unknown endian 'middle'");
  add("NRRD", "corrupt compressed data", "corrupt.nrrd", "corrupt gzip data");
  add("NRRD", "corrupt compressed data", "corrupt.nhdr", "corrupt gzip data");
  const Text nrrd_float8 = bytes_of(std::vector<float>(8, 1.0f));
  file("colinear.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nspace dimension: 3\n"
                        "space directions: (1,0,0) (2,0,0) (0,0,1)\nendian: little\nencoding: raw\n\n" + nrrd_float8);
  file("coplanar.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nspace dimension: 3\n"
                        "space directions: (1,0,0) (0,1,0) (1,1,0)\nendian: little\nencoding: raw\n\n" + nrrd_float8);
  add("NRRD", "singular axes", "colinear.nrrd", "space directions: singular axes (axes 0 and 1 are (nearly) parallel)");
  add("NRRD", "singular axes", "coplanar.nrrd", "space directions: singular axes (the three axes are (nearly) coplanar)");

  // MetaImage (.mha, .mhd)
  const Text twelve = bytes_of(std::vector<std::int16_t>(12, 7));
  file("empty.mha", "");
  file("cut.mha", metaimage("") + twelve.substr(0, 10));
  file("small.mhd", metaimage("", "MET_SHORT", "half.raw"));
  file("half.raw", twelve.substr(0, 12));
  file("type.mha", metaimage("", "MET_QUATERNION") + twelve);
  file("zero.mha", metaimage("", "MET_SHORT", "LOCAL", "3 0 2"));
  file("huge.mha", metaimage("", "MET_UCHAR", "LOCAL", "100000 100000 100000"));
  file("endian.mha", metaimage("BinaryDataByteOrderMSB = Maybe\n") + twelve);
  const Text packed = zlib(twelve);
  file("corrupt.mha", metaimage("CompressedData = True\nCompressedDataSize = " + std::to_string(packed.size()) + "\n") + corrupted(packed, 2));
  add("MetaImage", "missing", "missing.mha", "no such file");
  add("MetaImage", "empty", "empty.mha", "empty file");
  add("MetaImage", "truncated", "cut.mha", "expected 24 bytes of data (3 x 2 x 2 MET_SHORT), found 10");
  add("MetaImage", "sizes disagree", "small.mhd", "expected 24 bytes of data");
  add("MetaImage", "unknown type", "type.mha", "unknown element type 'MET_QUATERNION'");
  add("MetaImage", "zero dims", "zero.mha", "DimSize: axis 1 has size 0");
  add("MetaImage", "overflowing dims", "huge.mha", "is more than 2^36 samples");
  add("MetaImage", "wrong endian tag", "endian.mha", "BinaryDataByteOrderMSB: expected True or False, found 'Maybe'");
  add("MetaImage", "corrupt compressed data", "corrupt.mha", "corrupt zlib data");
  file("colinear.mha", metaimage("TransformMatrix = 1 0 0 1 0 0 0 0 1\n") + twelve);
  file("zero-matrix.mha", metaimage("TransformMatrix = 0 0 0 0 0 0 0 0 0\n") + twelve);
  file("after-local.mha", metaimage("") + "AnatomicalOrientation = RAI\n" + twelve);
  file("spacing-nan.mha", metaimage("ElementSpacing = 1 nan 1\n") + twelve);
  add("MetaImage", "singular axes", "colinear.mha", "TransformMatrix: singular axes (axes 0 and 1 are (nearly) parallel)");
  add("MetaImage", "singular axes", "zero-matrix.mha", "TransformMatrix: the direction of axis 0 is zero");
  add("MetaImage", "header line in the data", "after-local.mha",
      "found 52; it starts with a header line after ElementDataFile, which must be the last: 'AnatomicalOrientation = RAI' (28 bytes too many)");
  add("MetaImage", "bad geometry", "spacing-nan.mha", "ElementSpacing: 'nan' is not finite");

  // VTK image data (.vti)
  const Text raw_vti = vti(false, in("scratch.vti")), zlib_vti = vti(true, in("scratch.vti"));
  file("empty.vti", "");
  file("cut.vti", raw_vti.substr(0, raw_vti.size() - 100));
  file("count.vti", vti_extent(raw_vti, "0 4 0 3 0 1"));
  file("type.vti", replaced(raw_vti, "type=\"Float32\"", "type=\"String\""));
  file("zero.vti", replaced(raw_vti, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 4 3 0 0 2\""));
  file("huge.vti", replaced(raw_vti, "WholeExtent=\"0 4 0 3 0 2\"", "WholeExtent=\"0 99999 0 99999 0 99999\""));
  file("endian.vti", replaced(raw_vti, "LittleEndian", "MiddleEndian"));
  Text damaged = zlib_vti;
  const std::size_t start = damaged.find('_', damaged.find("<AppendedData")) + 40;
  for (std::size_t n = start; n < start + 40 && n + 20 < damaged.size(); ++n) damaged[n] = 'A';
  file("corrupt.vti", damaged);
  add("VTK image data", "missing", "missing.vti", "no such file");
  add("VTK image data", "empty", "empty.vti", "empty file");
  add("VTK image data", "truncated", "cut.vti", "expected 240 bytes of data, found");
  add("VTK image data", "sizes disagree", "count.vti", "its data header says 240 bytes, the extent and type 160");
  add("VTK image data", "unknown type", "type.vti", "type 'String' is not supported");
  add("VTK image data", "zero dims", "zero.vti", "axis 1 is empty");
  add("VTK image data", "overflowing dims", "huge.vti", "is more than 2^36 samples");
  add("VTK image data", "wrong endian tag", "endian.vti", "unknown byte_order 'MiddleEndian'");
  add("VTK image data", "corrupt compressed data", "corrupt.vti", "Zlib error while uncompressing data");
  // Geometry VTK's parser would replace by its defaults (1 1 1, 0 0 0, the identity).
  ASSERT_NE(raw_vti.find("Spacing=\"1 1 1\""), Text::npos);
  ASSERT_NE(raw_vti.find("Origin=\"0 0 0\""), Text::npos);
  ASSERT_NE(raw_vti.find("Direction=\"1 0 0 0 1 0 0 0 1\""), Text::npos);
  const std::vector<std::array<std::string, 3>> vti_geometry = {
      // attribute = value, file, problem
      {"Spacing=\"nan 1 1\"", "spacing-nan.vti", "ImageData Spacing: 'nan' is not finite"},
      {"Spacing=\"1 inf 1\"", "spacing-inf.vti", "ImageData Spacing: 'inf' is not finite"},
      {"Spacing=\"1 1\"", "spacing-two.vti", "ImageData Spacing: expected 3 numbers, found 2"},
      {"Spacing=\"\"", "spacing-empty.vti", "ImageData Spacing: expected 3 numbers, found none"},
      {"Origin=\"0 0 nan\"", "origin-nan.vti", "ImageData Origin: 'nan' is not finite"},
      {"Origin=\"-inf 0 0\"", "origin-inf.vti", "ImageData Origin: '-inf' is not finite"},
      {"Origin=\"0 0\"", "origin-two.vti", "ImageData Origin: expected 3 numbers, found 2"},
      {"Origin=\"\"", "origin-empty.vti", "ImageData Origin: expected 3 numbers, found none"},
      {"Direction=\"1 0 0 0 nan 0 0 0 1\"", "direction-nan.vti", "ImageData Direction: 'nan' is not finite"},
      {"Direction=\"1 0 0 0 1 0\"", "direction-six.vti", "ImageData Direction: expected 9 numbers, found 6"},
      {"Direction=\"0 0 0 0 0 0 0 0 0\"", "direction-zero.vti", "ImageData Direction: the direction of axis 0 is zero"},
      {"Direction=\"1 1 0 0 0 0 0 0 1\"", "direction-colinear.vti",
       "ImageData Direction: singular axes (axes 0 and 1 are (nearly) parallel)"},
  };
  for (const auto& [attribute, name, problem] : vti_geometry) {
    const std::string key = attribute.substr(0, attribute.find('='));
    const std::string original = key == "Spacing" ? "Spacing=\"1 1 1\"" : key == "Origin" ? "Origin=\"0 0 0\"" : "Direction=\"1 0 0 0 1 0 0 0 1\"";
    file(name, replaced(raw_vti, original, attribute));
    add("VTK image data", key == "Direction" && name != "direction-nan.vti" && name != "direction-six.vti" ? "singular axes"
                                                                                                         : "bad geometry",
        name, problem);
  }
  auto ascii_vti = [](const std::string& type, const std::string& values) {
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" "
           "header_type=\"UInt32\">\n  <ImageData WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
           "    <Piece Extent=\"0 1 0 1 0 1\">\n      <PointData Scalars=\"s\">\n        <DataArray type=\"" +
           type + "\" Name=\"s\" format=\"ascii\">\n          " + values +
           "\n        </DataArray>\n      </PointData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n";
  };
  file("negative-uint16.vti", ascii_vti("UInt16", "0 1 2 -5 4 5 6 7"));
  file("big-uint8.vti", ascii_vti("UInt8", "0 1 2 3 4 300 6 7"));
  add("VTK image data", "sample out of range", "negative-uint16.vti",
      "point data array 's': value 3 '-5' is out of range for UInt16 (0 to 65535)");
  add("VTK image data", "sample out of range", "big-uint8.vti", "point data array 's': value 5 '300' is out of range for UInt8 (0 to 255)");

  // Legacy VTK (.vtk). Its binary data is big-endian by definition (no tag)
  // and never compressed.
  const Text eight = bytes_of(std::vector<float>(8, 1.5f), true);
  file("empty.vtk", "");
  file("cut.vtk", legacy("2 2 2", "8") + eight.substr(0, 20));
  file("count.vtk", legacy("2 2 2", "9") + eight);
  file("type.vtk", legacy("2 2 2", "8", "bit") + eight);
  file("zero.vtk", legacy("2 0 2", "0"));
  file("huge.vtk", legacy("100000 100000 100000", "1000000000000000"));
  add("VTK legacy", "missing", "missing.vtk", "no such file");
  add("VTK legacy", "empty", "empty.vtk", "empty file");
  add("VTK legacy", "truncated", "cut.vtk", "expected 32 bytes of data (2 x 2 x 2 float), found 20");
  add("VTK legacy", "sizes disagree", "count.vtk", "POINT_DATA 9 does not match DIMENSIONS (8 points)");
  add("VTK legacy", "unknown type", "type.vtk", "SCALARS type 'bit' is not supported");
  add("VTK legacy", "zero dims", "zero.vtk", "DIMENSIONS: axis 1 has size 0");
  add("VTK legacy", "overflowing dims", "huge.vtk", "is more than 2^36 samples");
  auto ascii_legacy = [](const std::string& type, const std::string& values) {
    return "# vtk DataFile Version 3.0\nmade by hand\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nSPACING 1 1 1\n"
           "ORIGIN 0 0 0\nPOINT_DATA 8\nSCALARS s " + type + "\nLOOKUP_TABLE default\n" + values + "\n";
  };
  file("big-uchar.vtk", ascii_legacy("unsigned_char", "0 1 2 300 4 5 6 7"));
  file("negative-ushort.vtk", ascii_legacy("unsigned_short", "0 1 2 3 4 5 6 -5"));
  file("spacing-two.vtk", kLegacyHead + "DIMENSIONS 2 2 2\nSPACING 1 1\nORIGIN 0 0 0\nPOINT_DATA 8\nSCALARS s float\nLOOKUP_TABLE default\n" + eight);
  add("VTK legacy", "sample out of range", "big-uchar.vtk", "value 3 '300' is out of range for unsigned_char (0 to 255)");
  add("VTK legacy", "sample out of range", "negative-ushort.vtk", "value 7 '-5' is out of range for unsigned_short (0 to 65535)");
  add("VTK legacy", "bad geometry", "spacing-two.vtk", "line 6: SPACING: expected 3 numbers, found 2");

  // NIfTI-1 (.nii, .nii.gz)
  const Nifti ok;
  Nifti claim, type, zero, huge, wrong_order;
  claim.dim[1] = claim.dim[2] = claim.dim[3] = 2048;
  type.datatype = 99;
  zero.dim[2] = 0;
  huge.dim[1] = huge.dim[2] = huge.dim[3] = 32767;
  wrong_order.big_endian = true;
  Text mixed = wrong_order.bytes();
  mixed.replace(0, 4, bytes_of(std::vector<std::int32_t>{348}));  // sizeof_hdr little-endian, the rest big
  file("empty.nii", "");
  file("cut.nii", ok.bytes() + kNiftiData.substr(0, 30));
  file("claim.nii", claim.bytes() + kNiftiData);
  file("type.nii", type.bytes() + kNiftiData);
  file("zero.nii", zero.bytes() + kNiftiData);
  file("huge.nii", huge.bytes() + kNiftiData);
  file("endian.nii", mixed + kNiftiData);
  file("corrupt.nii.gz", corrupted(gzip(ok.bytes() + kNiftiData), 12, 8));
  add("NIfTI-1", "missing", "missing.nii", "no such file");
  add("NIfTI-1", "empty", "empty.nii", "empty file");
  add("NIfTI-1", "truncated", "cut.nii", "expected 48 bytes of data after offset 352, found 30");
  add("NIfTI-1", "sizes disagree", "claim.nii", "expected 17179869184 bytes of data after offset 352, found 48");
  add("NIfTI-1", "unknown type", "type.nii", "unknown datatype 99");
  add("NIfTI-1", "zero dims", "zero.nii", "dim[2] = 0 (sizes must be at least 1)");
  add("NIfTI-1", "overflowing dims", "huge.nii", "is more than 2^36 samples");
  add("NIfTI-1", "wrong endian tag", "endian.nii", "(a wrong byte order?)");
  add("NIfTI-1", "corrupt compressed data", "corrupt.nii.gz", "corrupt gzip data");
  for (const float offset : {348.0f, 351.0f}) {
    Text inside = ok.bytes();
    inside.replace(108, 4, bytes_of(std::vector<float>{offset}));
    const std::string name = "offset-" + std::to_string(int(offset)) + ".nii";
    file(name, inside + kNiftiData);
    add("NIfTI-1", "data offset in the header", name,
        "vox_offset " + std::to_string(int(offset)) + " (a single-file NIfTI-1's data starts at a whole byte at or after 352");
  }

  // DICOM series (a folder). Rows and Columns are 16-bit: they cannot
  // overflow; the byte order is the transfer syntax.
  using isomesh::test::encode_slice;
  fs::create_directories(in("dicom-empty"));
  const isomesh::test::Bytes whole = encode_slice(dicom_slice(1));
  for (int k = 0; k < 3; ++k) dicom("dicom-cut/s" + std::to_string(k), encode_slice(dicom_slice(k)));
  dicom("dicom-cut/s1", isomesh::test::Bytes(whole.begin(), whole.end() - 1));
  isomesh::test::TestSlice half = dicom_slice(0);
  half.values.resize(6);
  dicom("dicom-short/s0", encode_slice(half));
  isomesh::test::TestSlice bits = dicom_slice(0);
  bits.bits_allocated = bits.bits_stored = 12;
  bits.high_bit = 11;
  dicom("dicom-bits/s0", encode_slice(bits));
  isomesh::test::TestSlice rows = dicom_slice(0);
  rows.rows = 0;
  rows.values.clear();
  dicom("dicom-rows/s0", encode_slice(rows));
  isomesh::test::TestSlice syntax = dicom_slice(0);
  syntax.transfer_syntax_override = "1.9.9.9";
  dicom("dicom-syntax/s0", encode_slice(syntax));
  isomesh::test::TestSlice deflate = dicom_slice(0);
  deflate.transfer_syntax_override = "1.2.840.10008.1.2.1.99";
  dicom("dicom-deflate/s0", encode_slice(deflate));
  for (int k = 0; k < 4; ++k) {
    isomesh::test::TestSlice s = dicom_slice(k);
    s.series_uid = k < 2 ? "1.2.3.100" : "1.2.3.200";
    dicom("dicom-two/s" + std::to_string(k), encode_slice(s));
  }
  for (int k : {0, 1, 2, 4, 5}) dicom("dicom-gap/s" + std::to_string(k), encode_slice(dicom_slice(k)));
  add("DICOM", "missing", "dicom-missing", "no such file or folder");
  add("DICOM", "empty", "dicom-empty", "empty folder");
  add("DICOM", "truncated", "dicom-cut", "more than the 23 bytes left in the file (truncated file?)", "", "dicom-cut/s1");
  add("DICOM", "sizes disagree", "dicom-short", "pixel data holds 12 bytes; 3 x 4 samples of 16 bits need 24", "", "dicom-short/s0");
  add("DICOM", "unknown type", "dicom-bits", "bits allocated is 12; only 8, 16 or 32 are supported", "", "dicom-bits/s0");
  add("DICOM", "zero dims", "dicom-rows", "must be positive", "", "dicom-rows/s0");
  add("DICOM", "wrong endian tag", "dicom-syntax", "unsupported transfer syntax '1.9.9.9'", "", "dicom-syntax/s0");
  add("DICOM", "corrupt compressed data", "dicom-deflate", "the deflated data set cannot be inflated", "",
      "dicom-deflate/s0");
  isomesh::test::TestSlice fewer_rows = dicom_slice(0);
  fewer_rows.rows = 2;  // the pixel data still holds 3 rows
  dicom("dicom-fewer-rows/s0", encode_slice(fewer_rows));
  isomesh::test::TestSlice no_bits = dicom_slice(0);
  no_bits.bits_stored = 0;
  dicom("dicom-no-bits/s0", encode_slice(no_bits));
  isomesh::test::TestSlice many_bits = dicom_slice(0);
  many_bits.bits_stored = 17;
  dicom("dicom-many-bits/s0", encode_slice(many_bits));
  add("DICOM", "sizes disagree", "dicom-fewer-rows", "pixel data holds 24 bytes; 2 x 4 samples of 16 bits need 16 (8 bytes too many)",
      "", "dicom-fewer-rows/s0");
  add("DICOM", "bad sample layout", "dicom-no-bits", "bits stored is 0", "", "dicom-no-bits/s0");
  add("DICOM", "bad sample layout", "dicom-many-bits", "bits stored 17 exceeds bits allocated 16", "", "dicom-many-bits/s0");
  add("DICOM", "two series", "dicom-two", "2 series in one folder: 1.2.3.100 (2 files");
  add("DICOM", "missing slice", "dicom-gap", "missing slice: a gap of 4 mm between s2 and s4 where the spacing is 2 mm");

  // INRIMAGE (.inr, .inr.gz)
  file("empty.inr", "");
  file("cut.inr", inrimage(kInrFields).substr(0, 100));
  file("short.inr", inrimage(kInrFields) + Text(95, '\0'));
  file("type.inr", inrimage("XDIM=1\nYDIM=1\nZDIM=1\nTYPE=complex\nPIXSIZE=32 bits\nCPU=decm\n") + Text(4, '\0'));
  file("zero.inr", inrimage("XDIM=0\nYDIM=1\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n"));
  file("huge.inr", inrimage("XDIM=4294967296\nYDIM=4294967296\nZDIM=4294967296\nTYPE=float\nPIXSIZE=32 bits\nCPU=decm\n"));
  file("endian.inr", inrimage("XDIM=1\nYDIM=1\nZDIM=1\nTYPE=float\nPIXSIZE=32 bits\nCPU=vax\n") + Text(4, '\0'));
  Text inr_gz = gzip(inrimage(kInrFields) + Text(96, '\x05'));
  for (std::size_t n = 12; n < 30 && n < inr_gz.size(); ++n) inr_gz[n] = char(0xff);
  file("corrupt.inr.gz", inr_gz);
  add("INRIMAGE", "missing", "missing.inr", "no such file");
  add("INRIMAGE", "empty", "empty.inr", "empty file");
  add("INRIMAGE", "truncated", "cut.inr", "truncated header");
  add("INRIMAGE", "sizes disagree", "short.inr", "the header says 96 data bytes (4x3x2 float32) after its 256 bytes; the file has 95");
  add("INRIMAGE", "unknown type", "type.inr", "unknown TYPE 'complex'");
  add("INRIMAGE", "zero dims", "zero.inr", "XDIM='0': expected a positive whole number");
  add("INRIMAGE", "overflowing dims", "huge.inr", "exceeds 2^36 samples");
  add("INRIMAGE", "wrong endian tag", "endian.inr", "unknown CPU 'vax' (byte order)");
  add("INRIMAGE", "corrupt compressed data", "corrupt.inr.gz", "corrupt gzip data");

  // OpenVDB (.vdb). The format's sizes and byte order are OpenVDB's own
  // (a damaged file is OpenVDB's error); "zero dims" is a grid without
  // active voxels, "unknown type" a file without float or double grid.
  isomesh::GridGeometry g;
  g.dims = {6, 5, 4};
  isomesh::DenseVolume v(g);
  for (std::size_t n = 0; n < v.size(); ++n) v.data()[n] = float(n);
  isomesh::write_openvdb(in("good.vdb"), v, "density");
  std::ifstream good_in(in("good.vdb"), std::ios::binary);
  const Text good((std::istreambuf_iterator<char>(good_in)), {});
  file("empty.vdb", "");
  file("cut.vdb", good.substr(0, good.size() * 3 / 4));
  auto labels = openvdb::Int32Grid::create(0);
  labels->setName("labels");
  labels->tree().setValueOn(openvdb::Coord(0), 1);
  vdb("labels.vdb", {labels});
  auto none = openvdb::FloatGrid::create(0.0f);
  none->setName("none");
  vdb("inactive.vdb", {none});
  auto wide = openvdb::FloatGrid::create(0.0f);
  wide->setName("wide");
  wide->tree().setValueOn(openvdb::Coord(0, 0, 0), 1.0f);
  wide->tree().setValueOn(openvdb::Coord(4096, 4095, 1024), 1.0f);
  vdb("wide.vdb", {wide});
  add("OpenVDB", "missing", "missing.vdb", "no such file");
  add("OpenVDB", "empty", "empty.vdb", "empty file");
  add("OpenVDB", "truncated", "cut.vdb", "OpenVDB cannot read it");
  add("OpenVDB", "unknown type", "labels.vdb", "no float or double grid; the file holds 'labels' (int32)");
  add("OpenVDB", "unknown type", "good.vdb", "no grid named 'pressure'; the file holds 'density' (float)", "--grid pressure");
  add("OpenVDB", "zero dims", "inactive.vdb", "grid 'none' has no active voxels");
  add("OpenVDB", "overflowing dims", "wide.vdb", "span 4097 x 4096 x 1025 = 17200844800 samples, more than 2^33");
  // The root's tile count set to 0xFFFFFFFF (OpenVDB once read such a file
  // for a minute). The root's topology is its background value, its tile
  // count and its child count: a background that occurs nowhere else finds it.
  auto tiles = openvdb::FloatGrid::create(1234.5f);
  tiles->setName("tiles");
  tiles->tree().setValueOn(openvdb::Coord(0), 1.0f);
  vdb("tiles.vdb", {tiles});
  std::ifstream tiles_in(in("tiles.vdb"), std::ios::binary);
  Text damaged_tiles((std::istreambuf_iterator<char>(tiles_in)), {});
  const Text root = bytes_of(std::vector<float>{1234.5f}) + bytes_of(std::vector<std::uint32_t>{0, 1});
  const std::size_t root_at = damaged_tiles.find(root);
  ASSERT_NE(root_at, Text::npos) << "no root topology (background, 0 tiles, 1 child) in the file";
  ASSERT_EQ(damaged_tiles.find(root, root_at + 1), Text::npos);
  damaged_tiles.replace(root_at + 4, 4, bytes_of(std::vector<std::uint32_t>{0xFFFFFFFFu}));
  file("tiles.vdb", damaged_tiles);
  add("OpenVDB", "sizes disagree", "tiles.vdb", kVdbPastEnd);

  // Raw: the layout is given by options, so a bad type, dims or byte
  // order is an option's error (the line names the option).
  file("v.raw", Text(64, '\1'));
  file("empty.raw", "");
  const std::string layout = "--raw-dims 4,4,2 --raw-type uint16";
  add("raw", "missing", "missing.raw", "no such file", layout);
  add("raw", "empty", "empty.raw", "empty file, expected 64", layout);
  add("raw", "truncated", "v.raw", "file is 64 bytes, expected 128 (header 0 + 4 x 4 x 4 uint16 samples of 2 bytes): 64 bytes short",
      "--raw-dims 4,4,4 --raw-type uint16");
  add("raw", "sizes disagree", "v.raw", "1 bytes too many", "--raw-dims 3,3,7 --raw-type uint8");
  add("raw", "unknown type", "v.raw", "unknown sample type 'int64'", "--raw-dims 4,4,4 --raw-type int64", "--raw-type");
  add("raw", "zero dims", "v.raw", "expected three sizes of at least 1", "--raw-dims 0,4,4 --raw-type uint8", "--raw-dims");
  add("raw", "overflowing dims", "v.raw", "is more than 2^36 samples", "--raw-dims 100000,100000,100000 --raw-type uint8");
  add("raw", "wrong endian tag", "v.raw", "expected little or big", layout + " --raw-endian middle", "--raw-endian");

  // Which kinds each format can have: all of them except these.
  const std::map<std::string, std::set<std::string>> not_applicable = {
      {"VTK legacy", {"wrong endian tag", "corrupt compressed data"}},
      {"OpenVDB", {"wrong endian tag", "corrupt compressed data"}},
      {"DICOM", {"overflowing dims"}},
      {"raw", {"corrupt compressed data"}},
  };
  std::map<std::string, std::set<std::string>> covered;
  for (const Case& c : cases) covered[c.format].insert(c.kind);
  ASSERT_EQ(covered.size(), 9u);
  for (const auto& [format, kinds] : covered) {
    for (const std::string& kind : kKinds) {
      const auto na = not_applicable.find(format);
      const bool applies = na == not_applicable.end() || !na->second.count(kind);
      EXPECT_EQ(kinds.count(kind) == 1, applies) << format << ": " << kind;
    }
  }
  EXPECT_TRUE(covered["DICOM"].count("two series") && covered["DICOM"].count("missing slice"));

  for (const Case& c : cases) {
    SCOPED_TRACE(c.format + " / " + c.kind + ": " + c.input + " " + c.options);
    const std::string input = in(c.input).string();
    const Run r = extract(input + (c.options.empty() ? "" : " " + c.options));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_LT(r.seconds, 30.0);
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    const std::string named = c.names.empty() ? input : c.names.rfind("--", 0) == 0 ? c.names : in(c.names).string();
    // "isomesh: <path>: <problem>" (or the option for raw layouts).
    if (c.names.rfind("--", 0) == 0) EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    else EXPECT_EQ(r.err.rfind("isomesh: " + named + ": ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.problem), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(dir_ / "out")) << "a failed run left a file";
  }
}

}  // namespace
