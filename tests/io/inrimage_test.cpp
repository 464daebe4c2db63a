// INRIMAGE reader: files written by hand in the test (every word type, both
// byte orders, gzip) and by CGAL's own writer, bad files of every kind, and
// the real CT skull_2.9.inr from CGAL's demo data (the data cache; missing fails).
#include "isomesh/io/inrimage.h"

#include "isomesh/core/error.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesh/tri_mesh.h"
#include "isomesh/mesher/method.h"
#include "cgal_checks.h"
#include "scratch_folder.h"
#include "test_data.h"
#include "vtk_agreement.h"

#include <CGAL/ImageIO.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace isomesh {
namespace {

namespace fs = std::filesystem;
using test::Bytes;
using test::bytes_of;
using test::expect_input_error;
using test::gzip;

// "#INRIMAGE-4#{\n" + fields (lines ending in \n) + blank padding + "##}\n",
// a whole number (at least `blocks`) of 256-byte blocks.
Bytes inr_header(const std::string& fields, std::size_t blocks = 1) {
  Bytes h = "#INRIMAGE-4#{\n" + fields;
  std::size_t total = std::max<std::size_t>(blocks, (h.size() + 4 + 255) / 256) * 256;
  h.append(total - 4 - h.size(), '\n');
  return h + "##}\n";
}

std::string dims_fields(int nx, int ny, int nz) {
  return "XDIM=" + std::to_string(nx) + "\nYDIM=" + std::to_string(ny) + "\nZDIM=" + std::to_string(nz) + "\nVDIM=1\n";
}

const std::string kFloat32 = "TYPE=float\nPIXSIZE=32 bits\nCPU=decm\n";

class Inrimage : public ::testing::Test {
 protected:
  test::ScratchFolder dir_{"inrimage-test"};

  static void expect_error(const fs::path& p, const std::string& problem) {
    expect_input_error([&] { (void)read_inrimage(p); }, p, problem);
  }
  // A header (fields given) with `data_bytes` zero bytes after it.
  fs::path with_fields(const std::string& name, const std::string& fields, std::size_t data_bytes = 0) {
    return dir_.file(name, inr_header(fields) + Bytes(data_bytes, '\0'));
  }
};

// One word type in one byte order: the values as stored, exactly converted.
template <class T>
void check_word_type(const test::ScratchFolder& dir, const std::string& type, int bits, const std::string& cpu,
                     std::endian order, const std::vector<T>& values, const std::string& sample_type) {
  SCOPED_TRACE(type + " " + std::to_string(bits) + " " + cpu);
  ASSERT_EQ(values.size(), 12u);
  const std::string fields = dims_fields(3, 2, 2) + "TYPE=" + type + "\nPIXSIZE=" + std::to_string(bits) +
                             " bits\nSCALE=2**0\nCPU=" + cpu + "\nVX=0.25\nVY=1.5\nVZ=3\nTX=-12.5\nTY=100.125\nTZ=0.5\n";
  const fs::path p = dir.file(sample_type + "-" + cpu + ".inr", inr_header(fields) + bytes_of(values, order));
  VolumeInfo info;
  const DenseVolume v = read_inrimage(p, &info);
  ASSERT_EQ(v.dims(), (Index3{3, 2, 2}));
  EXPECT_EQ(v.geometry().spacing, Vec3(0.25, 1.5, 3.0));
  EXPECT_EQ(v.geometry().origin, Vec3(-12.5, 100.125, 0.5));
  EXPECT_TRUE(v.geometry().axis_aligned());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float expected = static_cast<float>(values[i]);
    if (std::isnan(expected)) EXPECT_TRUE(std::isnan(v.data()[i])) << i;
    else EXPECT_EQ(v.data()[i], expected) << i;
  }
  EXPECT_EQ(info.format, "INRIMAGE");
  EXPECT_EQ(info.sample_type, sample_type);
  ASSERT_EQ(info.files.size(), 1u);
  EXPECT_EQ(info.files[0], p);
}

TEST_F(Inrimage, EveryWordTypeInBothByteOrders) {
  const std::vector<std::pair<std::string, std::endian>> cpus = {
      {"decm", std::endian::little}, {"pc", std::endian::little},  {"alpha", std::endian::little},
      {"sun", std::endian::big},     {"sgi", std::endian::big}};
  for (const auto& [cpu, order] : cpus) {
    check_word_type<std::uint8_t>(dir_, "unsigned fixed", 8, cpu, order, {0, 1, 2, 127, 128, 200, 254, 255, 7, 8, 9, 10},
                                  "uint8");
    check_word_type<std::int8_t>(dir_, "signed fixed", 8, cpu, order, {-128, -127, -1, 0, 1, 126, 127, 5, 6, 7, 8, 9},
                                 "int8");
    check_word_type<std::uint16_t>(dir_, "unsigned fixed", 16, cpu, order,
                                   {0, 1, 255, 256, 258, 32767, 32768, 65534, 65535, 1000, 4095, 4096}, "uint16");
    check_word_type<std::int16_t>(dir_, "signed fixed", 16, cpu, order,
                                  {-32768, -32767, -1024, -1, 0, 1, 255, 256, 3071, 32766, 32767, -2}, "int16");
    check_word_type<std::uint32_t>(dir_, "unsigned fixed", 32, cpu, order,
                                   {0, 1, 65536, 16777216, 16777217, 4294967295u, 2147483648u, 3, 4, 5, 6, 7}, "uint32");
    check_word_type<std::int32_t>(dir_, "signed fixed", 32, cpu, order,
                                  {std::numeric_limits<std::int32_t>::min(), -16777217, -1, 0, 1, 16777216,
                                   std::numeric_limits<std::int32_t>::max(), -5, 6, -7, 8, -9},
                                  "int32");
    check_word_type<std::int64_t>(dir_, "signed fixed", 64, cpu, order,
                                  {std::numeric_limits<std::int64_t>::min(), -1, 0, 1, std::int64_t(1) << 40,
                                   std::numeric_limits<std::int64_t>::max(), 2, 3, 4, 5, 6, 7},
                                  "int64");
    check_word_type<std::uint64_t>(dir_, "unsigned fixed", 64, cpu, order,
                                   {0, 1, std::uint64_t(1) << 63, std::numeric_limits<std::uint64_t>::max(), 2, 3, 4, 5,
                                    6, 7, 8, 9},
                                   "uint64");
    check_word_type<float>(dir_, "float", 32, cpu, order,
                           {-1.5f, 0.0f, -0.0f, 1e-40f, 3.4e38f, -3.4e38f, std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(), 2.9f, 0.1f, 1e-7f, 123456.789f},
                           "float32");
    check_word_type<double>(dir_, "float", 64, cpu, order,
                            {-1.5, 0.0, 0.1, 1e300, -1e300, 1e-300, std::numeric_limits<double>::quiet_NaN(),
                             -std::numeric_limits<double>::infinity(), 2.9, 16777217.0, 1.0 / 3.0, -7.25},
                            "float64");
  }
}

TEST_F(Inrimage, DoubleBeyondFloatRangeBecomesInfinity) {
  const fs::path p = dir_.file("big.inr", inr_header(dims_fields(2, 1, 1) + "TYPE=float\nPIXSIZE=64 bits\nCPU=decm\n") +
                                              bytes_of(std::vector<double>{1e300, -1e300}, std::endian::little));
  const DenseVolume v = read_inrimage(p);
  EXPECT_EQ(v.data()[0], std::numeric_limits<float>::infinity());
  EXPECT_EQ(v.data()[1], -std::numeric_limits<float>::infinity());
}

// As CGAL's demo files are laid out: zero-padded dims, SCALE, a comment line.
TEST_F(Inrimage, DemoFileLayoutWithCommentsAndPaddedNumbers) {
  const std::vector<float> values = {1, 2, 3, 4, 5, 6, 7, 8};
  const std::string fields =
      "XDIM=002\nYDIM=002\nZDIM=02\nVDIM=1\nTYPE=float\nPIXSIZE=32 bits\nSCALE=2**0\nCPU=decm\nVX=100\nVY=100\nVZ=100\n"
      "#GEOMETRY=CARTESIAN\n";
  const fs::path p = dir_.file("small-scalar.inr", inr_header(fields) + bytes_of(values, std::endian::little));
  const DenseVolume v = read_inrimage(p);
  ASSERT_EQ(v.dims(), (Index3{2, 2, 2}));
  EXPECT_EQ(v.geometry().spacing, Vec3(100.0));
  EXPECT_EQ(v.geometry().origin, Vec3(0.0));
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(v.data()[i], values[i]);
}

TEST_F(Inrimage, HeaderOfSeveralBlocksAndDefaults) {
  // No VDIM, VX.. or TX..: 1, 1 and 0; comments pushing the header to 3 blocks.
  std::string fields = "XDIM=2\nYDIM=1\nZDIM=1\nTYPE=unsigned fixed\nPIXSIZE=16 bits\nCPU=sun\n";
  for (int i = 0; i < 6; ++i) fields += "#" + std::string(100, char('a' + i)) + "\n";
  const Bytes header = inr_header(fields);
  ASSERT_EQ(header.size(), 768u);
  const fs::path p = dir_.file("blocks.inr", header + bytes_of(std::vector<std::uint16_t>{513, 65000}, std::endian::big));
  const DenseVolume v = read_inrimage(p);
  ASSERT_EQ(v.dims(), (Index3{2, 1, 1}));
  EXPECT_EQ(v.geometry().spacing, Vec3(1.0));
  EXPECT_EQ(v.geometry().origin, Vec3(0.0));
  EXPECT_EQ(v.data()[0], 513.0f);
  EXPECT_EQ(v.data()[1], 65000.0f);
}

TEST_F(Inrimage, RotationCentreAndTrailingBytesAreNoted) {
  const fs::path p = dir_.file(
      "noted.inr", inr_header(dims_fields(1, 1, 1) + kFloat32 + "XO=3\nRX=0.5\nRY=0\nRZ=0\nSOMETHING=else\n") +
                       bytes_of(std::vector<float>{2.5f}, std::endian::little) + Bytes(7, 'x'));
  VolumeInfo info;
  const DenseVolume v = read_inrimage(p, &info);
  EXPECT_EQ(v.data()[0], 2.5f);
  ASSERT_EQ(info.notes.size(), 3u);
  EXPECT_NE(info.notes[0].find("RX RY RZ"), std::string::npos) << info.notes[0];
  EXPECT_NE(info.notes[1].find("XO YO ZO"), std::string::npos) << info.notes[1];
  EXPECT_EQ(info.notes[2], "7 bytes after the data ignored");
}

TEST_F(Inrimage, GzipSingleAndConcatenatedMembersAndTrailingBytes) {
  std::vector<float> values(40 * 30 * 20);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = float(i) * 0.5f - 100.0f;
  const Bytes file = inr_header(dims_fields(40, 30, 20) + kFloat32 + "VX=0.5\nVY=0.5\nVZ=2\nTX=1\nTY=2\nTZ=3\n") +
                     bytes_of(values, std::endian::little);
  const Bytes gz = gzip(file);
  const std::size_t half = file.size() / 2;
  for (const auto& [name, bytes] : std::vector<std::pair<std::string, Bytes>>{
           {"one.inr.gz", gz},
           {"two.inr.gz", gzip(file.substr(0, half)) + gzip(file.substr(half))},
           {"trailing.inr.gz", gz + "garbage after the member"}}) {
    SCOPED_TRACE(name);
    VolumeInfo info;
    const DenseVolume v = read_inrimage(dir_.file(name, bytes), &info);
    ASSERT_EQ(v.dims(), (Index3{40, 30, 20}));
    EXPECT_EQ(v.geometry().spacing, Vec3(0.5, 0.5, 2.0));
    EXPECT_EQ(v.geometry().origin, Vec3(1.0, 2.0, 3.0));
    ASSERT_EQ(v.size(), values.size());
    EXPECT_EQ(std::memcmp(v.data(), values.data(), values.size() * sizeof(float)), 0);
    EXPECT_NE(std::find(info.notes.begin(), info.notes.end(), "gzip-compressed"), info.notes.end());
  }
}

// CGAL's own writer (and its gzip output), read back.
TEST_F(Inrimage, WrittenByCgal) {
  for (const std::string name : {"cgal.inr", "cgal.inr.gz"}) {
    SCOPED_TRACE(name);
    _image* im = _createImage(5, 4, 3, 1, 0.75, 1.25, 2.5, 2, WK_FIXED, SGN_SIGNED);
    ASSERT_NE(im, nullptr);
    auto* data = static_cast<std::int16_t*>(im->data);
    for (int i = 0; i < 60; ++i) data[i] = std::int16_t(i * 97 - 3000);
    im->tx = -4.5f;
    im->ty = 8.25f;
    im->tz = 1000.0f;
    const fs::path p = dir_.path(name);
    ASSERT_GE(_writeImage(im, p.c_str()), 0);
    _freeImage(im);
    // (CGAL 5.5 with zlib writes gzip data under a .inr name as well: the
    // reader goes by the bytes, not the name.)
    if (name == "cgal.inr.gz") {
      ASSERT_EQ(test::read_bytes(p).substr(0, 2), "\x1f\x8b");
    }

    VolumeInfo info;
    const DenseVolume v = read_inrimage(p, &info);
    ASSERT_EQ(v.dims(), (Index3{5, 4, 3}));
    EXPECT_EQ(v.geometry().spacing, Vec3(0.75, 1.25, 2.5));
    EXPECT_EQ(v.geometry().origin, Vec3(-4.5, 8.25, 1000.0));
    for (int i = 0; i < 60; ++i) EXPECT_EQ(v.data()[i], float(i * 97 - 3000)) << i;
    EXPECT_EQ(info.sample_type, "int16");
  }
}

TEST_F(Inrimage, FileErrors) {
  expect_error(dir_.path("missing.inr"), "no such file");
  expect_error(dir_.file("empty.inr", ""), "empty file");
  expect_error(dir_.dir(), "is a directory");
  expect_error(dir_.file("text.inr", "hello world\n"), "not an INRIMAGE file");
  expect_error(dir_.file("magic.inr", inr_header("").replace(0, 14, "#INRIMAGE-5#{\n")), "not an INRIMAGE-4 file");
}

TEST_F(Inrimage, HeaderLayoutErrors) {
  const std::string ok = dims_fields(1, 1, 1) + kFloat32;
  expect_error(dir_.file("noend.inr", "#INRIMAGE-4#{\n" + ok + "\n\n"), "truncated header");
  expect_error(dir_.file("cut.inr", inr_header(ok).substr(0, 100)), "truncated header");
  // "##}" not at the end of a 256-byte block.
  expect_error(dir_.file("short.inr", "#INRIMAGE-4#{\n" + ok + "##}\n" + Bytes(4, '\0')), "not at a multiple of 256");
  expect_error(dir_.file("long-line.inr", inr_header(ok + "#" + std::string(300, 'c') + "\n")), "longer than 255");
  Bytes nul = inr_header(ok + "#ab\n");
  nul[nul.find("#ab") + 1] = '\0';
  expect_error(dir_.file("nul2.inr", nul + Bytes(4, '\0')), "not text");
  expect_error(dir_.file("after.inr", inr_header(dims_fields(1, 1, 1) + "#comment\n" + kFloat32)), "after the comments");
  expect_error(dir_.file("noeq.inr", inr_header(ok + "XDIM\n")), "expected KEY=VALUE");
  expect_error(dir_.file("space.inr", inr_header(ok + " VX=2\n")), "space around the field name");
  expect_error(dir_.file("twice.inr", inr_header(ok + "XDIM=1\n")), "XDIM given twice");
  Bytes bad_end = inr_header(ok);
  bad_end.replace(bad_end.size() - 4, 4, "##}x");
  expect_error(dir_.file("badend.inr", bad_end + "\n" + Bytes(255, '\n')), "header end line");
  expect_error(dir_.file("huge.inr", "#INRIMAGE-4#{\n" + Bytes(detail::kInrMaxHeaderBytes + 10, '\n')),
               "header longer than 1 MiB");
}

TEST_F(Inrimage, FieldErrors) {
  const std::string type = kFloat32;
  expect_error(with_fields("noxdim.inr", "YDIM=1\nZDIM=1\n" + type), "no XDIM= field");
  expect_error(with_fields("nozdim.inr", "XDIM=1\nYDIM=1\n" + type), "no ZDIM= field");
  expect_error(with_fields("zero.inr", dims_fields(0, 1, 1) + type), "XDIM='0': expected a positive whole number");
  expect_error(with_fields("negative.inr", dims_fields(-1, 1, 1) + type), "XDIM='-1': expected a positive");
  expect_error(with_fields("word.inr", "XDIM=abc\nYDIM=1\nZDIM=1\n" + type), "XDIM='abc'");
  expect_error(with_fields("overflow.inr", "XDIM=4294967296\nYDIM=4294967296\nZDIM=4294967296\n" + type),
               "exceeds 2^36 samples");
  expect_error(with_fields("overflow2.inr", "XDIM=99999999999999999999999\nYDIM=1\nZDIM=1\n" + type), "XDIM=");
  expect_error(with_fields("vdim.inr", "XDIM=1\nYDIM=1\nZDIM=1\nVDIM=3\n" + type), "VDIM=3: vector images are not supported");
  expect_error(with_fields("vdim0.inr", "XDIM=1\nYDIM=1\nZDIM=1\nVDIM=0\n" + type), "VDIM='0'");
  expect_error(with_fields("notype.inr", dims_fields(1, 1, 1) + "PIXSIZE=32 bits\nCPU=decm\n"), "no TYPE= field");
  expect_error(with_fields("type.inr", dims_fields(1, 1, 1) + "TYPE=complex\nPIXSIZE=32 bits\nCPU=decm\n"),
               "unknown TYPE 'complex'");
  expect_error(with_fields("type2.inr", dims_fields(1, 1, 1) + "TYPE= float\nPIXSIZE=32 bits\nCPU=decm\n"),
               "unknown TYPE ' float'");
  expect_error(with_fields("nopix.inr", dims_fields(1, 1, 1) + "TYPE=float\nCPU=decm\n"), "no PIXSIZE= field");
  expect_error(with_fields("pix.inr", dims_fields(1, 1, 1) + "TYPE=float\nPIXSIZE=24 bits\nCPU=decm\n"),
               "PIXSIZE='24 bits': expected 8 bits, 16 bits, 32 bits or 64 bits");
  expect_error(with_fields("pix0.inr", dims_fields(1, 1, 1) + "TYPE=unsigned fixed\nPIXSIZE=08 bits\nCPU=decm\n"),
               "PIXSIZE='08 bits'");
  expect_error(with_fields("half.inr", dims_fields(1, 1, 1) + "TYPE=float\nPIXSIZE=16 bits\nCPU=decm\n"),
               "float samples are 32 or 64 bits");
  expect_error(with_fields("scale.inr", dims_fields(1, 1, 1) + "TYPE=signed fixed\nPIXSIZE=16 bits\nSCALE=2**3\nCPU=decm\n"),
               "fixed-point scaling is not supported");
  expect_error(with_fields("nocpu.inr", dims_fields(1, 1, 1) + "TYPE=float\nPIXSIZE=32 bits\n"), "no CPU= field");
  expect_error(with_fields("cpu.inr", dims_fields(1, 1, 1) + "TYPE=float\nPIXSIZE=32 bits\nCPU=vax\n"),
               "unknown CPU 'vax' (byte order)");
  expect_error(with_fields("cpu2.inr", dims_fields(1, 1, 1) + "TYPE=float\nPIXSIZE=32 bits\nCPU=decmx\n"),
               "unknown CPU 'decmx'");
  for (const char* vx : {"0", "-1", "nan", "inf", "1e-320", "1e400", "1,5", "0x10", ""}) {
    expect_error(with_fields("vx.inr", dims_fields(1, 1, 1) + type + "VX=" + vx + "\n"), "VX='" + std::string(vx) + "': expected a positive voxel size");
  }
  expect_error(with_fields("tx.inr", dims_fields(1, 1, 1) + type + "TX=1e39\n"), "TX='1e39': expected a number in float range");
  expect_error(with_fields("rx.inr", dims_fields(1, 1, 1) + type + "RX=abc\n"), "RX='abc'");
  expect_error(with_fields("xo.inr", dims_fields(1, 1, 1) + type + "XO=3000000000\n"), "XO='3000000000': expected a whole number");
}

TEST_F(Inrimage, DataSizeErrors) {
  const std::string fields = dims_fields(4, 3, 2) + kFloat32;
  expect_error(with_fields("nodata.inr", fields), "truncated: the header says 96 data bytes (4x3x2 float32) after its 256 bytes; the file has 0");
  expect_error(with_fields("short.inr", fields, 95), "the file has 95 after it");
  // A huge claim fails on the size check, allocating nothing.
  expect_error(with_fields("claim.inr", dims_fields(4096, 4096, 4096) + kFloat32, 10), "truncated");

  Bytes data(96, '\0');
  std::mt19937 rng(1);
  for (char& c : data) c = char(rng());
  const Bytes file = inr_header(fields) + data;
  const Bytes gz = gzip(file);
  expect_error(dir_.file("gz-short.inr.gz", gzip(file.substr(0, file.size() - 1))),
               "gzip data too short: it decodes to 95 data bytes after the header; the header says 96");
  expect_error(dir_.file("gz-cut.inr.gz", gz.substr(0, gz.size() / 2)), "truncated gzip data");
  expect_error(dir_.file("gz-magic.inr.gz", Bytes("\x1f\x8b", 2)), "truncated gzip data");
  Bytes corrupt = gz;
  for (std::size_t i = 12; i < 30 && i < corrupt.size(); ++i) corrupt[i] = char(0xff);
  expect_error(dir_.file("gz-corrupt.inr.gz", corrupt), "corrupt gzip data");
  expect_error(dir_.file("gz-header.inr.gz", gzip("#INRIMAGE-4#{\nXDIM=1\n")), "truncated header");
  expect_error(dir_.file("gz-text.inr.gz", gzip("not an image")), "not an INRIMAGE file");
}

// Damaged copies of good files (bytes changed, cut short): a volume or one
// InputError line, never another exception, a crash or a hang.
TEST_F(Inrimage, DamagedFilesOnlyEverThrowInputError) {
  std::vector<std::int16_t> values(6 * 5 * 4);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = std::int16_t(i * 31);
  const Bytes raw = inr_header(dims_fields(6, 5, 4) + "TYPE=signed fixed\nPIXSIZE=16 bits\nSCALE=2**0\nCPU=sun\nVX=2\nTX=1\n") +
                    bytes_of(values, std::endian::big);
  const Bytes gz = gzip(raw);
  std::mt19937 rng(4);
  int read = 0, failed = 0;
  for (int trial = 0; trial < 600; ++trial) {
    Bytes b = (trial % 2) ? gz : raw;
    const int kind = trial % 3;
    if (kind == 0) {
      b.resize(std::uniform_int_distribution<std::size_t>(0, b.size() - 1)(rng));
    } else {
      // Damage the header region more often: that is where the parser works.
      const std::size_t span = (trial % 4 < 2) ? std::min<std::size_t>(b.size(), 300) : b.size();
      for (int n = 0; n < 1 + trial % 4; ++n)
        b[std::uniform_int_distribution<std::size_t>(0, span - 1)(rng)] = char(rng());
    }
    const fs::path p = dir_.file("damaged" + std::string((trial % 2) ? ".inr.gz" : ".inr"), b);
    try {
      const DenseVolume v = read_inrimage(p);
      EXPECT_EQ(v.size(), std::size_t(v.dims()[0] * v.dims()[1] * v.dims()[2]));
      ++read;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(p.string() + ": ", 0), 0u) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
      ++failed;
    }
  }
  EXPECT_GT(read, 0);
  EXPECT_GT(failed, 0);
}

TEST(InrimageHeader, ParsedFieldsAndSizes) {
  const Bytes h = inr_header(dims_fields(7, 8, 9) + "TYPE=unsigned fixed\nPIXSIZE=16 bits\nCPU=sgi\nVZ=0.125\nTZ=-3\n", 2);
  const detail::InrHeader header = detail::parse_inr_header(h + "data", "x.inr");
  EXPECT_EQ(header.dims, (Index3{7, 8, 9}));
  EXPECT_EQ(header.kind, detail::InrHeader::Kind::unsigned_fixed);
  EXPECT_EQ(header.word_bytes, 2);
  EXPECT_EQ(header.byte_order, ByteOrder::big);
  EXPECT_EQ(header.spacing, Vec3(1.0, 1.0, 0.125));
  EXPECT_EQ(header.origin, Vec3(0.0, 0.0, -3.0));
  EXPECT_EQ(header.header_bytes, 512u);
  EXPECT_EQ(header.sample_count(), 504u);
  EXPECT_EQ(header.data_bytes(), 1008u);
  EXPECT_EQ(header.sample_type(), "uint16");
}

// ---- the real CT: skull_2.9.inr from CGAL's demo data ---------------------

TEST(InrimageRealData, SkullCt) {
  ISOMESH_REQUIRE_DATA(p, "skull_2.9.inr");  // the data cache of scripts/fetch_data.sh (test_data.h)

  VolumeInfo info;
  const DenseVolume v = read_inrimage(p, &info);
  // As its header states: 64^3 float32, little endian, voxel 3.94305 x 3.94305 x 3.65079, no origin.
  ASSERT_EQ(v.dims(), (Index3{64, 64, 64}));
  EXPECT_EQ(info.sample_type, "float32");
  EXPECT_EQ(v.geometry().spacing, Vec3(3.943050, 3.943050, 3.650790));
  EXPECT_EQ(v.geometry().origin, Vec3(0.0));
  // Every sample equals the file's bytes after the 256-byte header.
  const Bytes bytes = test::read_bytes(p);
  ASSERT_EQ(bytes.size(), 256u + 64u * 64u * 64u * 4u);
  ASSERT_EQ(bytes.compare(0, 14, "#INRIMAGE-4#{\n"), 0);
  ASSERT_EQ(std::endian::native, std::endian::little);
  EXPECT_EQ(std::memcmp(v.data(), bytes.data() + 256, v.size() * sizeof(float)), 0);
  const ValueRange range = v.range();
  EXPECT_EQ(range.nan_count + range.inf_count, 0);
  EXPECT_LT(range.min, 2.9f);
  EXPECT_GT(range.max, 2.9f);

  // Meshed at 2.9 (the threshold CGAL's demo meshes it at) by both methods.
  const Box3 extent = v.geometry().bounds();
  for (MeshMethod method : all_mesh_methods()) {
    SCOPED_TRACE(to_string(method));
    const IndexedMesh mesh = extract_isosurface(v, 2.9, method);
    ASSERT_GT(mesh.triangle_count(), 1000u);
    for (const Vec3& q : mesh.positions) ASSERT_TRUE(extent.contains(q)) << q.x << " " << q.y << " " << q.z;
    const MeshMeasures m = measure_mesh(mesh);
    std::printf("skull_2.9.inr %s at 2.9: %zu vertices, %zu triangles, %zu components, euler %lld, %zu boundary edges, "
                "closed %s, manifold %s\n",
                to_string(method).c_str(), m.vertices, m.triangles, m.components, m.euler, m.boundary_edges,
                m.closed() ? "yes" : "no", m.manifold() ? "yes" : "no");
    // The skull stays inside the scan: closed (as CGAL's Mesh_3 demo finds).
    EXPECT_TRUE(m.closed());
    EXPECT_TRUE(m.manifold());
    EXPECT_TRUE(m.oriented());
    EXPECT_EQ(m.degenerate_triangles, 0u);
    EXPECT_GT(m.volume, 0.0);
    const test::CgalChecks cgal = test::cgal_check(to_trimesh(mesh));
    EXPECT_TRUE(cgal.closed);
    EXPECT_TRUE(cgal.outward_oriented);
    EXPECT_FALSE(cgal.self_intersects);
    std::printf("  CGAL: closed %s, outward %s, self-intersecting %s\n", cgal.closed ? "yes" : "no",
                cgal.outward_oriented ? "yes" : "no", cgal.self_intersects ? "yes" : "no");
  }
  // mc: the same triangles as VTK's vtkFlyingEdges3D (counts and vertices).
  test::expect_same_as_vtk(v, 2.9);
}

}  // namespace
}  // namespace isomesh
