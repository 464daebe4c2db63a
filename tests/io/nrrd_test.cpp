#include "isomesh/io/nrrd.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace isomesh {
namespace {

namespace fs = std::filesystem;
using Bytes = std::string;

// ---- helpers ---------------------------------------------------------------

template <class T>
Bytes bytes_of(const std::vector<T>& values, std::endian order) {
  Bytes out;
  for (T v : values) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (order != std::endian::native) std::reverse(b, b + sizeof(T));
    out.append(reinterpret_cast<const char*>(b), sizeof(T));
  }
  return out;
}

Bytes gzip(const Bytes& data) {
  z_stream zs{};
  EXPECT_EQ(deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY), Z_OK);
  Bytes out(deflateBound(&zs, uLong(data.size())) + 64, '\0');
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
  zs.avail_in = uInt(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&zs, Z_FINISH), Z_STREAM_END);
  out.resize(zs.total_out);
  deflateEnd(&zs);
  return out;
}

GridGeometry geometry(Index nx, Index ny, Index nz, Vec3 spacing = Vec3(1.0), Vec3 origin = Vec3(0.0)) {
  GridGeometry g;
  g.dims = {nx, ny, nz};
  g.spacing = spacing;
  g.origin = origin;
  return g;
}

// Bitwise equality of samples (NaN payloads included) and exact geometry.
void expect_identical(const DenseVolume& a, const DenseVolume& b) {
  ASSERT_EQ(a.dims(), b.dims());
  EXPECT_EQ(a.geometry().spacing, b.geometry().spacing);
  EXPECT_EQ(a.geometry().origin, b.geometry().origin);
  EXPECT_EQ(a.geometry().axes, b.geometry().axes);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0);
}

class Nrrd : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() /
           ("isomesh-nrrd-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  fs::path file(const std::string& name, const Bytes& content) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary).write(content.data(), std::streamsize(content.size()));
    return p;
  }
  fs::path path(const std::string& name) const { return dir_ / name; }

  // Expects read_nrrd(p) to throw InputError whose one-line message starts
  // with the path and contains `problem`.
  static void expect_error(const fs::path& p, const std::string& problem) {
    SCOPED_TRACE(p.string() + " / " + problem);
    try {
      (void)read_nrrd(p);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(p.string() + ": ", 0), 0u) << m;
      EXPECT_NE(m.find(problem), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }

  fs::path dir_;
};

DenseVolume sample_volume() {
  DenseVolume v(geometry(7, 5, 3, Vec3(0.5, 1.25, 3e-3), Vec3(-12.5, 1e6 + 0.1, 0.1)));
  for (Index k = 0; k < 3; ++k) {
    for (Index j = 0; j < 5; ++j) {
      for (Index i = 0; i < 7; ++i) v.at(i, j, k) = float(i * 100 + j * 10 + k) * 0.37f - 50.0f;
    }
  }
  v.at(1, 1, 1) = std::numeric_limits<float>::quiet_NaN();
  v.at(2, 1, 1) = -std::numeric_limits<float>::infinity();
  v.at(3, 1, 1) = std::numeric_limits<float>::denorm_min();
  v.at(4, 1, 1) = -0.0f;
  return v;
}

// ---- round trips ---------------------------------------------------------------

TEST_F(Nrrd, RoundTripRaw) {
  const DenseVolume v = sample_volume();
  write_nrrd(path("v.nrrd"), v, NrrdEncoding::raw);
  NrrdInfo info;
  const DenseVolume r = read_nrrd(path("v.nrrd"), &info);
  expect_identical(v, r);
  EXPECT_EQ(info.type, "float");
  EXPECT_EQ(info.encoding, "raw");
  EXPECT_EQ(info.endian, "little");
  EXPECT_FALSE(info.orientation_dropped);
  EXPECT_EQ(info.data_bytes, 7u * 5 * 3 * 4);
  EXPECT_GT(fs::file_size(path("v.nrrd")), info.data_bytes);
  // No temporary file left beside it.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1u);
}

TEST_F(Nrrd, RoundTripGzip) {
  const DenseVolume v = sample_volume();
  write_nrrd(path("v.nrrd"), v, NrrdEncoding::gzip);
  NrrdInfo info;
  const DenseVolume r = read_nrrd(path("v.nrrd"), &info);
  expect_identical(v, r);
  EXPECT_EQ(info.encoding, "gzip");
}

TEST_F(Nrrd, RoundTripLargeGzipAcrossChunks) {
  DenseVolume v(geometry(130, 70, 50, Vec3(0.1), Vec3(-1.0)));
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> d(-1000.0f, 1000.0f);
  for (std::size_t i = 0; i < v.size(); ++i) v.data()[i] = d(rng);
  for (NrrdEncoding e : {NrrdEncoding::raw, NrrdEncoding::gzip}) {
    write_nrrd(path("big.nrrd"), v, e);
    expect_identical(v, read_nrrd(path("big.nrrd")));
  }
}

TEST_F(Nrrd, RoundTripInMemory) {
  const DenseVolume v = sample_volume();
  for (NrrdEncoding e : {NrrdEncoding::raw, NrrdEncoding::gzip}) {
    std::stringstream s;
    write_nrrd(s, v, e);
    expect_identical(v, read_nrrd(s, "memory.nrrd"));
  }
}

TEST_F(Nrrd, WriteToMissingFolderIsAnOutputError) {
  EXPECT_THROW(write_nrrd(path("no/such/dir/v.nrrd"), sample_volume()), OutputError);
  EXPECT_THROW(write_nrrd(path("empty.nrrd"), DenseVolume()), std::invalid_argument);
}

// ---- hand-written headers -----------------------------------------------------

TEST_F(Nrrd, Int16BigEndian) {
  const std::vector<std::int16_t> values = {-32768, -1, 0, 1, 300, 32767, -1234, 4321};
  const fs::path p = file("s.nrrd", "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nendian: big\nencoding: raw\n\n" +
                                        bytes_of(values, std::endian::big));
  NrrdInfo info;
  const DenseVolume v = read_nrrd(p, &info);
  ASSERT_EQ(v.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) EXPECT_EQ(v.data()[i], float(values[i]));
  EXPECT_EQ(v.at(1, 0, 1), 32767.0f);  // i + 2 (j + 2 k) = 5
  EXPECT_EQ(info.type, "int16");
  EXPECT_EQ(info.endian, "big");
}

TEST_F(Nrrd, Uint8WithCommentsKeyValuesUnknownFieldsAndCrLf) {
  const std::vector<std::uint8_t> values = {0, 1, 127, 128, 200, 255};
  const fs::path p = file("u.nrrd",
                          "NRRD0005\r\n# a comment\r\ntype: unsigned char\r\ncontent: test: with colon\r\n"
                          "dimension: 3\r\nmodality:=CT\r\nkinds: space space space\r\nsizes: 3 2 1\r\n"
                          "centers: cell cell cell\r\nencoding: raw\r\nsome future field: 42\r\n\r\n" +
                              bytes_of(values, std::endian::little));
  const DenseVolume v = read_nrrd(p);
  ASSERT_EQ(v.dims(), (Index3{3, 2, 1}));
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(v.data()[i], float(values[i]));
}

TEST_F(Nrrd, DoubleLittleEndianOutOfFloatRange) {
  const std::vector<double> values = {0.1, -2.5e-300, 1e300, -1e300, 123456.789, std::nan("")};
  const fs::path p = file("d.nrrd", "NRRD0004\ntype: double\ndimension: 3\nsizes: 1 2 3\nendian: little\n"
                                    "encoding: raw\n\n" + bytes_of(values, std::endian::little));
  const DenseVolume v = read_nrrd(p);
  EXPECT_EQ(v.data()[0], 0.1f);
  EXPECT_EQ(v.data()[1], -0.0f);
  EXPECT_EQ(v.data()[2], std::numeric_limits<float>::infinity());
  EXPECT_EQ(v.data()[3], -std::numeric_limits<float>::infinity());
  EXPECT_EQ(v.data()[4], float(123456.789));
  EXPECT_TRUE(std::isnan(v.data()[5]));
}

TEST_F(Nrrd, EveryTypeSpelling) {
  struct Case {
    const char* spelling;
    std::size_t bytes;
    bool is_signed, is_float;
  };
  const Case cases[] = {
      {"signed char", 1, true, false},      {"int8", 1, true, false},
      {"int8_t", 1, true, false},           {"uchar", 1, false, false},
      {"unsigned char", 1, false, false},   {"uint8", 1, false, false},
      {"uint8_t", 1, false, false},         {"short", 2, true, false},
      {"short int", 2, true, false},        {"signed short", 2, true, false},
      {"signed short int", 2, true, false}, {"int16", 2, true, false},
      {"int16_t", 2, true, false},          {"ushort", 2, false, false},
      {"unsigned short", 2, false, false},  {"unsigned short int", 2, false, false},
      {"uint16", 2, false, false},          {"uint16_t", 2, false, false},
      {"int", 4, true, false},              {"signed int", 4, true, false},
      {"int32", 4, true, false},            {"int32_t", 4, true, false},
      {"uint", 4, false, false},            {"unsigned int", 4, false, false},
      {"uint32", 4, false, false},          {"uint32_t", 4, false, false},
      {"longlong", 8, true, false},         {"long long", 8, true, false},
      {"long long int", 8, true, false},    {"signed long long", 8, true, false},
      {"signed long long int", 8, true, false}, {"int64", 8, true, false},
      {"int64_t", 8, true, false},          {"ulonglong", 8, false, false},
      {"unsigned long long", 8, false, false}, {"unsigned long long int", 8, false, false},
      {"uint64", 8, false, false},          {"uint64_t", 8, false, false},
      {"float", 4, true, true},             {"double", 8, true, true},
      {"Unsigned  Short", 2, false, false},  // case and spaces as teem allows
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.spelling);
    // Values 0, 1, 100, and -3 (signed) or the type's maximum (unsigned), big endian.
    Bytes data;
    auto put = [&](std::int64_t v) {
      for (std::size_t b = 0; b < c.bytes; ++b) data += char((std::uint64_t(v) >> (8 * (c.bytes - 1 - b))) & 0xff);
    };
    std::vector<float> expected = {0.0f, 1.0f, 100.0f};
    if (c.is_float) {
      data = c.bytes == 4 ? bytes_of(std::vector<float>{0.0f, 1.0f, 100.0f, -3.0f}, std::endian::big)
                          : bytes_of(std::vector<double>{0.0, 1.0, 100.0, -3.0}, std::endian::big);
      expected.push_back(-3.0f);
    } else {
      put(0);
      put(1);
      put(100);
      if (c.is_signed) {
        put(-3);
        expected.push_back(-3.0f);
      } else {
        put(-1);  // all bits set: the maximum
        expected.push_back(float(c.bytes == 8 ? 18446744073709551615.0 : std::ldexp(1.0, int(8 * c.bytes)) - 1.0));
      }
    }
    std::stringstream s("NRRD0004\ntype: " + std::string(c.spelling) +
                        "\ndimension: 3\nsizes: 4 1 1\nendian: big\nencoding: raw\n\n" + data);
    const std::string text = s.str();
    const DenseVolume v = read_nrrd(s, "types.nrrd");
    ASSERT_EQ(v.size(), 4u);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(v.data()[i], expected[i]) << i;
    // At the stored type, raw and gzip: 8- and 16-bit integers kept, each
    // sample reading as the same float.
    const std::size_t blank = text.find("\n\n") + 2;
    const std::string gz_text = text.substr(0, blank - 5) + "gzip\n\n" + gzip(text.substr(blank));
    for (const std::string& file_text : {text, gz_text}) {
      std::stringstream in(file_text);
      const SampleVolume t = read_nrrd_samples(in, "types.nrrd");
      EXPECT_EQ(t.is_float(), c.is_float || c.bytes > 2);
      ASSERT_EQ(t.size(), 4u);
      for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(t.value(Index(i), 0, 0), expected[i]) << i;
    }
  }
}

TEST_F(Nrrd, SpaceDirectionsAndOrigin) {
  const fs::path p = file("g.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nspace: left-posterior-superior\n"
                                    "sizes: 2 3 4\nspace directions: (0.5,0,0) ( 0, 0.75, 0 ) (0,0,2.5)\n"
                                    "space origin: (-10.25,20,1e3)\nencoding: raw\n\n" + Bytes(24, '\x07'));
  NrrdInfo info;
  const DenseVolume v = read_nrrd(p, &info);
  EXPECT_EQ(v.dims(), (Index3{2, 3, 4}));
  EXPECT_EQ(v.geometry().spacing, Vec3(0.5, 0.75, 2.5));
  EXPECT_EQ(v.geometry().origin, Vec3(-10.25, 20.0, 1000.0));
  EXPECT_FALSE(info.orientation_dropped);
  EXPECT_EQ(info.space, "left-posterior-superior");
  EXPECT_EQ(v.at(1, 2, 3), 7.0f);
}

TEST_F(Nrrd, RotatedDirectionsBecomeAxes) {
  const double c = std::sqrt(0.5);
  std::ostringstream h;
  h.precision(17);
  h << "NRRD0004\ntype: uint8\ndimension: 3\nspace: RAS\nsizes: 2 2 2\nspace directions: (" << 2 * c << "," << 2 * c
    << ",0) (" << -c << "," << c << ",0) (0,0,-3)\nspace origin: (1,2,3)\nencoding: raw\n\n" << Bytes(8, '\0');
  NrrdInfo info;
  std::istringstream in(h.str());
  const DenseVolume v = read_nrrd(in, "rot.nrrd", &info);
  const GridGeometry& g = v.geometry();
  EXPECT_NEAR(g.spacing.x, 2.0, 1e-15);
  EXPECT_NEAR(g.spacing.y, 1.0, 1e-15);
  EXPECT_EQ(g.spacing.z, 3.0);
  EXPECT_EQ(g.origin, Vec3(1, 2, 3));
  EXPECT_FALSE(info.orientation_dropped);
  EXPECT_EQ(info.directions[2], Vec3(0, 0, -3));
  // Every sample lands where the directions put it: origin + i d0 + j d1 + k d2.
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 2; ++i) {
        const Vec3 expected = Vec3(1, 2, 3) + double(i) * Vec3(2 * c, 2 * c, 0) + double(j) * Vec3(-c, c, 0) + double(k) * Vec3(0, 0, -3);
        const Vec3 got = g.world(i, j, k);
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(got[a], expected[a], 1e-14) << i << j << k;
      }
    }
  }
  EXPECT_EQ(g.axes[2], Vec3(0, 0, -1));  // exact: an axis-aligned direction stays exact
  EXPECT_NEAR(glm::determinant(g.axes), -1.0, 1e-15);
}

TEST_F(Nrrd, LpsPermutedAndMirroredDirectionsAreExactAxes) {
  // An LPS scan stored with k along x: directions (0,0,-2.5) (-0.5,0,0) (0,0.75,0).
  const fs::path p = file("lps.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nspace: left-posterior-superior\n"
                                      "sizes: 2 3 4\nspace directions: (0,0,-2.5) (-0.5,0,0) (0,0.75,0)\n"
                                      "space origin: (10,-20,30)\nencoding: raw\n\n" + Bytes(24, '\x07'));
  NrrdInfo info;
  const DenseVolume v = read_nrrd(p, &info);
  const GridGeometry& g = v.geometry();
  EXPECT_FALSE(info.orientation_dropped);
  EXPECT_EQ(g.spacing, Vec3(2.5, 0.5, 0.75));
  EXPECT_EQ(g.axes, glm::dmat3(Vec3(0, 0, -1), Vec3(-1, 0, 0), Vec3(0, 1, 0)));
  EXPECT_EQ(g.world(1, 2, 3), Vec3(10 - 2 * 0.5, -20 + 3 * 0.75, 30 - 2.5));
}

TEST_F(Nrrd, ShearedDirectionsDropTheOrientation) {
  std::istringstream in("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\n"
                        "space directions: (1,0,0) (1,1,0) (0,0,1)\nspace origin: (1,2,3)\nencoding: raw\n\n" +
                        Bytes(8, '\0'));
  NrrdInfo info;
  const DenseVolume v = read_nrrd(in, "shear.nrrd", &info);
  EXPECT_TRUE(info.orientation_dropped);
  EXPECT_TRUE(v.geometry().axis_aligned());
  EXPECT_EQ(v.geometry().spacing, Vec3(1.0, std::sqrt(2.0), 1.0));
  EXPECT_EQ(v.geometry().origin, Vec3(1, 2, 3));
}

TEST_F(Nrrd, OrientedVolumesRoundTripThroughTheWriter) {
  const double c = std::sqrt(0.5);
  const glm::dmat3 frames[] = {
      glm::dmat3(Vec3(0, 0, -1), Vec3(-1, 0, 0), Vec3(0, 1, 0)),  // permuted and mirrored: exact
      glm::dmat3(Vec3(-1, 0, 0), Vec3(0, -1, 0), Vec3(0, 0, 1)),  // LPS-like
      glm::dmat3(Vec3(c, c, 0), Vec3(-c, c, 0), Vec3(0, 0, 1)),   // rotated 45 degrees about z
  };
  for (std::size_t f = 0; f < 3; ++f) {
    SCOPED_TRACE(f);
    GridGeometry g = geometry(4, 3, 2, Vec3(0.5, 1.25, 3.0), Vec3(-12.5, 7.0, 0.1));
    g.axes = frames[f];
    DenseVolume v(g);
    for (std::size_t n = 0; n < v.size(); ++n) v.data()[n] = float(n) * 0.5f;
    write_nrrd(path("o.nrrd"), v);
    const DenseVolume r = read_nrrd(path("o.nrrd"));
    if (f < 2) {
      expect_identical(v, r);
    } else {
      EXPECT_EQ(std::memcmp(v.data(), r.data(), v.size() * sizeof(float)), 0);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(r.geometry().spacing[a], g.spacing[a], 1e-15);
        for (int b = 0; b < 3; ++b) EXPECT_NEAR(r.geometry().axes[a][b], g.axes[a][b], 1e-15);
      }
      EXPECT_EQ(r.geometry().origin, g.origin);
    }
  }
}

TEST_F(Nrrd, SpacingsAndAxisMinsWithoutSpaceFields) {
  std::istringstream s("NRRD0001\ntype: float\ndimension: 3\nsizes: 1 1 2\nspacings: 0.25 NaN -2\n"
                       "axis mins: 5 6 7\nendian: little\nencoding: raw\n\n" +
                       bytes_of(std::vector<float>{1.5f, -2.5f}, std::endian::little));
  NrrdInfo info;
  const DenseVolume v = read_nrrd(s, "spacings.nrrd", &info);
  EXPECT_EQ(v.geometry().spacing, Vec3(0.25, 1.0, 2.0));  // NaN: unknown, 1
  EXPECT_EQ(v.geometry().axes, glm::dmat3(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1)));  // -2 mirrors k
  EXPECT_EQ(v.geometry().origin, Vec3(5, 6, 7));
  EXPECT_FALSE(info.orientation_dropped);
  EXPECT_EQ(v.at(0, 0, 1), -2.5f);
}

TEST_F(Nrrd, TwoDimensionalIsOneSlice) {
  const std::vector<std::uint16_t> values = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  const fs::path p = file("2d.nrrd", "NRRD0004\ntype: uint16\ndimension: 2\nsizes: 4 3\nspacings: 0.5 0.25\n"
                                     "endian: little\nencoding: raw\n\n" + bytes_of(values, std::endian::little));
  const DenseVolume v = read_nrrd(p);
  EXPECT_EQ(v.dims(), (Index3{4, 3, 1}));
  EXPECT_EQ(v.geometry().spacing, Vec3(0.5, 0.25, 1.0));
  EXPECT_EQ(v.at(3, 2, 0), 12.0f);
  EXPECT_EQ(v.at(1, 2, 0), 10.0f);
}

TEST_F(Nrrd, FourDimensionalWithASizeOneAxis) {
  const std::vector<float> values = {1, 2, 3, 4, 5, 6};
  for (const char* sizes : {"1 3 2 1", "3 2 1 1"}) {
    SCOPED_TRACE(sizes);
    std::istringstream s(std::string("NRRD0004\ntype: float\ndimension: 4\nsizes: ") + sizes +
                         "\nspace directions: none (2,0,0) (0,3,0) (0,0,4)\nendian: little\nencoding: raw\n\n" +
                         bytes_of(values, std::endian::little));
    const DenseVolume v = read_nrrd(s, "4d.nrrd");
    EXPECT_EQ(v.size(), 6u);
    EXPECT_EQ(v.data()[5], 6.0f);
  }
  std::istringstream lead("NRRD0004\ntype: float\ndimension: 4\nsizes: 1 3 2 1\n"
                          "space directions: none (2,0,0) (0,3,0) (0,0,4)\nendian: little\nencoding: raw\n\n" +
                          bytes_of(values, std::endian::little));
  const DenseVolume v = read_nrrd(lead, "4d.nrrd");
  EXPECT_EQ(v.dims(), (Index3{3, 2, 1}));
  EXPECT_EQ(v.geometry().spacing, Vec3(2, 3, 4));
}

TEST_F(Nrrd, DetachedHeaderWithLineAndByteSkip) {
  const std::vector<std::int32_t> values = {-5, 6, -7, 8000000};
  file("data.raw", "a text preamble\nsecond line\nXYZ" + bytes_of(values, std::endian::little));
  const fs::path h = file("vol.nhdr", "NRRD0004\ntype: int32\ndimension: 3\nsizes: 2 2 1\nendian: little\n"
                                      "encoding: raw\ndata file: ./data.raw\nline skip: 2\nbyte skip: 3\n");
  NrrdInfo info;
  const DenseVolume v = read_nrrd(h, &info);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(v.data()[i], float(values[i]));
  EXPECT_EQ(info.data_file, dir_ / "./data.raw");

  // The same from another working directory, through the stream overload.
  std::ifstream in(h, std::ios::binary);
  const DenseVolume w = read_nrrd(in, h);
  EXPECT_EQ(w.data()[3], 8000000.0f);
}

TEST_F(Nrrd, DetachedGzipWithDatafileSpellingAndSkipAfterInflate) {
  const std::vector<float> values = {0.5f, 1.5f, 2.5f, 3.5f};
  file("data.raw.gz", gzip("SKIP" + bytes_of(values, std::endian::big)));
  const fs::path h = file("vol.nhdr", "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 1 1\nendian: big\n"
                                      "encoding: gz\ndatafile: data.raw.gz\nbyteskip: 4\n\n");
  const DenseVolume v = read_nrrd(h);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(v.data()[i], values[i]);
}

TEST_F(Nrrd, ByteSkipMinusOneReadsTheEndOfTheFile) {
  const std::vector<std::uint16_t> values = {10, 20, 30};
  file("tail.raw", "some header of another format of any length" + bytes_of(values, std::endian::little));
  const fs::path h = file("tail.nhdr", "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 3 1 1\nendian: little\n"
                                       "encoding: raw\ndata file: tail.raw\nbyte skip: -1\n");
  const DenseVolume v = read_nrrd(h);
  EXPECT_EQ(v.data()[0], 10.0f);
  EXPECT_EQ(v.data()[2], 30.0f);

  // Attached: byte skip -1 also counts from the end.
  const fs::path a = file("tail.nrrd", "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 3 1 1\nendian: little\n"
                                       "encoding: raw\nbyte skip: -1\n\njunk" + bytes_of(values, std::endian::little));
  EXPECT_EQ(read_nrrd(a).data()[1], 20.0f);
}

TEST_F(Nrrd, AttachedGzipConcatenatedMembersAndTrailingBytes) {
  const std::vector<std::int16_t> values = {1, -2, 3, -4, 5, -6};
  const Bytes all = bytes_of(values, std::endian::little);
  const fs::path p = file("m.nrrd", "NRRD0004\ntype: int16\ndimension: 3\nsizes: 3 2 1\nendian: little\n"
                                    "encoding: gzip\n\n" + gzip(all.substr(0, 5)) + gzip(all.substr(5)) + "\n");
  const DenseVolume v = read_nrrd(p);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(v.data()[i], float(values[i]));
}

TEST_F(Nrrd, ExtraDataIsIgnored) {
  const fs::path p = file("x.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 1 1\nencoding: raw\n\n\x01\x02\x03\x04");
  const DenseVolume v = read_nrrd(p);
  EXPECT_EQ(v.data()[1], 2.0f);
}

// ---- errors ------------------------------------------------------------------

const std::string kHead = "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: little\n";

TEST_F(Nrrd, FileErrors) {
  expect_error(path("missing.nrrd"), "no such file");
  fs::create_directories(path("folder.nrrd"));
  expect_error(path("folder.nrrd"), "is a directory");
  expect_error(file("empty.nrrd", ""), "empty file");
  expect_error(file("text.nrrd", "this is not a volume\n"), "not an NRRD file");
  expect_error(file("binary.nrrd", Bytes(5000, '\x01')), "not an NRRD file");
  expect_error(file("v9.nrrd", "NRRD0009\n"), "unsupported NRRD version");
}

TEST_F(Nrrd, MissingFields) {
  expect_error(file("a.nrrd", "NRRD0004\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n\x01"), "missing field 'type'");
  expect_error(file("b.nrrd", "NRRD0004\ntype: uint8\nsizes: 1 1 1\nencoding: raw\n\n\x01"), "missing field 'dimension'");
  expect_error(file("c.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nencoding: raw\n\n\x01"), "missing field 'sizes'");
  expect_error(file("d.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1 1 1\n\n\x01"), "missing field 'encoding'");
}

TEST_F(Nrrd, BadFieldValues) {
  expect_error(file("t.nrrd", "NRRD0004\ntype: complex\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n"),
               "unknown type 'complex'");
  expect_error(file("blk.nrrd", "NRRD0004\ntype: block\ndimension: 3\nsizes: 1 1 1\nencoding: raw\n\n"),
               "'block' is not supported");
  expect_error(file("mismatch.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 4\nencoding: raw\n\n"),
               "2 sizes for dimension 3");
  expect_error(file("zero.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 0 4\nencoding: raw\n\n"),
               "axis 1 has size 0");
  expect_error(file("neg.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 -4 4\nencoding: raw\n\n"),
               "bad size '-4'");
  expect_error(file("word.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 four 4\nencoding: raw\n\n"),
               "bad size 'four'");
  expect_error(file("overflow.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4294967296 4294967296 4294967296\n"
                                     "encoding: raw\n\n"),
               "more than 2^36 samples");
  expect_error(file("huge.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 18446744073709551615 2 1\n"
                                 "encoding: raw\n\n"),
               "more than 2^36 samples");
  expect_error(file("bigger.nrrd", "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 99999999999999999999 2 1\n"
                                   "encoding: raw\n\n"),
               "bad size");
  expect_error(file("dim1.nrrd", "NRRD0004\ntype: uint8\ndimension: 1\nsizes: 4\nencoding: raw\n\n"),
               "1 is not supported");
  expect_error(file("dim4.nrrd", "NRRD0004\ntype: uint8\ndimension: 4\nsizes: 2 2 2 2\nencoding: raw\n\n"),
               "4 is not supported");
  expect_error(file("dimx.nrrd", "NRRD0004\ntype: uint8\ndimension: three\nsizes: 2 2 2\nencoding: raw\n\n"),
               "dimension: bad value 'three'");
  expect_error(file("bz.nrrd", kHead + "encoding: bzip2\n\n"), "'bzip2' is not supported");
  expect_error(file("txt.nrrd", kHead + "encoding: ascii\n\n"), "'ascii' is not supported");
  expect_error(file("enc.nrrd", kHead + "encoding: rot13\n\n"), "unknown encoding 'rot13'");
  expect_error(file("endian.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 2 2 2\nendian: middle\n"
                                   "encoding: raw\n\n"),
               "unknown endian 'middle'");
  expect_error(file("line.nrrd", kHead + "this line has no colon\nencoding: raw\n\n"), "is not a field");
  expect_error(file("skip.nrrd", kHead + "encoding: raw\nbyte skip: -2\n\n"), "byte skip: bad value");
  expect_error(file("gzskip.nrrd", kHead + "encoding: gzip\nbyte skip: -1\n\n"), "-1 needs raw encoding");
  expect_error(file("dirs.nrrd", kHead + "encoding: raw\nspace directions: (1,0,0) (0,1,0)\n\n"),
               "expected 3 vectors");
  expect_error(file("dirv.nrrd", kHead + "encoding: raw\nspace directions: (1,0,0) (0,1) (0,0,1)\n\n"),
               "has 2 components, expected 3");
  expect_error(file("dir0.nrrd", kHead + "encoding: raw\nspace directions: (1,0,0) (0,0,0) (0,0,1)\n\n"),
               "axis 1 has a zero vector");
  expect_error(file("org.nrrd", kHead + "encoding: raw\nspace origin: 1,2,3\n\n"), "space origin: bad vector");
  expect_error(file("spc.nrrd", kHead + "encoding: raw\nspacings: 1 0 1\n\n"), "axis 1 has spacing 0");
  expect_error(file("list.nrrd", kHead + "encoding: raw\ndata file: LIST\na.raw\n"), "multi-file data");
  expect_error(file("fmt.nrrd", kHead + "encoding: raw\ndata file: slice%03d.raw 0 9 1\n"), "multi-file data");
}

TEST_F(Nrrd, TruncatedRaw) {
  expect_error(file("short.nrrd", kHead + "encoding: raw\n\n" + Bytes(10, '\0')), "expected 32 bytes of data, found 10");
  expect_error(file("none.nrrd", kHead + "encoding: raw\n"), "expected 32 bytes of data, found 0");
  expect_error(file("skip.nrrd", kHead + "encoding: raw\nbyte skip: 100\n\n" + Bytes(40, '\0')),
               "byte skip 100 runs past the end of the data (40 bytes)");
  expect_error(file("skip-1.nrrd", kHead + "encoding: raw\nbyte skip: -1\n\n" + Bytes(31, '\0')),
               "expected 32 bytes of data, found 31");
}

TEST_F(Nrrd, HugeClaimsFailWithoutAllocating) {
  // 2048^3 floats would be 32 GiB: the data is checked before allocating.
  const std::string head = "NRRD0004\ntype: float\ndimension: 3\nsizes: 2048 2048 2048\nendian: little\n";
  expect_error(file("huge-raw.nrrd", head + "encoding: raw\n\n" + Bytes(10, '\0')),
               "expected 34359738368 bytes of data, found 10");
  expect_error(file("huge-gz.nrrd", head + "encoding: gzip\n\n" + gzip(Bytes(1000, '\0'))),
               "expected 34359738368 bytes of data, found 1000");
}

TEST_F(Nrrd, GzipErrors) {
  const Bytes data(32, '\x11');
  const Bytes gz = gzip(data);
  expect_error(file("cut.nrrd", kHead + "encoding: gzip\n\n" + gz.substr(0, gz.size() / 2)), "expected 32 bytes of data");
  expect_error(file("shortgz.nrrd", kHead + "encoding: gzip\n\n" + gzip(Bytes(20, '\x11'))),
               "expected 32 bytes of data, found 20");
  Bytes corrupt = gz;
  for (std::size_t i = 10; i < corrupt.size() - 8; ++i) corrupt[i] = char(~corrupt[i]);
  expect_error(file("corrupt.nrrd", kHead + "encoding: gzip\n\n" + corrupt), "corrupt gzip data");
  expect_error(file("notgz.nrrd", kHead + "encoding: gzip\n\n" + Bytes(64, 'x')), "corrupt gzip data");
}

TEST_F(Nrrd, DetachedDataErrors) {
  const fs::path h = file("lost.nhdr", kHead + "encoding: raw\ndata file: nowhere.raw\n");
  expect_error(h, "data file " + (dir_ / "nowhere.raw").string() + ": no such file");
  file("small.raw", Bytes(8, '\0'));
  const fs::path s = file("small.nhdr", kHead + "encoding: raw\ndata file: small.raw\n");
  expect_error(s, "data file " + (dir_ / "small.raw").string() + ": expected 32 bytes of data, found 8");
  file("lines.raw", "one line only\n");
  expect_error(file("lines.nhdr", kHead + "encoding: raw\ndata file: lines.raw\nline skip: 5\n"),
               "line skip 5 runs past the end of the data");
}

TEST_F(Nrrd, OverlongHeaderAndLines) {
  expect_error(file("long-line.nrrd", "NRRD0004\ncontent: " + Bytes(70000, 'a') + "\n"), "longer than 64 KiB");
  std::string many = "NRRD0004\n";
  while (many.size() < (1u << 20) + 100) many += "# comment line without end of header\n";
  expect_error(file("long-header.nrrd", many), "header longer than 1 MiB");
}

// Random damage to valid files: reading either succeeds or throws InputError;
// never anything else, never a crash or a hang.
TEST_F(Nrrd, DamagedFilesOnlyEverThrowInputError) {
  std::vector<Bytes> seeds;
  for (NrrdEncoding e : {NrrdEncoding::raw, NrrdEncoding::gzip}) {
    std::stringstream s;
    write_nrrd(s, sample_volume(), e);
    seeds.push_back(s.str());
  }
  seeds.push_back("NRRD0004\ntype: short\ndimension: 2\nsizes: 3 2\nspace directions: (1,0) (0,2)\nspace origin: (4,5)\n"
                  "endian: big\nencoding: raw\nbyte skip: 2\n\nxx" + Bytes(12, '\x05'));
  std::mt19937 rng(42);
  std::size_t ok = 0, errors = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    Bytes b = seeds[std::size_t(iteration) % seeds.size()];
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = rng() % b.size();
      switch (rng() % 4) {
        case 0: b[at] = char(rng()); break;  // flip a byte
        case 1: b.resize(at); break;          // truncate
        case 2:                               // insert header-ish text
          b = b.substr(0, at) + "0123456789 -:\n(),"[rng() % 17] + b.substr(at);
          break;
        case 3: b = b.substr(0, at) + b.substr(std::min(b.size(), at + 1 + rng() % 8)); break;  // delete a few bytes
      }
      if (b.empty()) b.push_back('N');
    }
    std::istringstream in(b);
    try {
      (void)read_nrrd(in, "fuzz.nrrd");
      ++ok;
    } catch (const InputError& e) {
      ++errors;
      ASSERT_EQ(std::string(e.what()).rfind("fuzz.nrrd: ", 0), 0u) << e.what();
    }
  }
  EXPECT_GT(ok, 0u);
  EXPECT_GT(errors, 0u);
}

}  // namespace
}  // namespace isomesh
