// `isomesh extract --memory-limit` / `--slab-height`: the volume read in
// slabs and the mesh written as it is made give the very bytes of the
// in-core run, for raw files (8-bit, 16-bit big-endian, float32), NRRD
// files (raw and gzip data, attached and detached, an oblique LPS frame),
// NIfTI-1 files (.nii and .nii.gz, scaled int16 with an sform) and MetaImage
// files (attached, detached big-endian, zlib-compressed; scaled, rotated), mc
// and mc33, slab heights 1 to 100, 1 and 2 threads, binary and text PLY; the
// figures counted on the fly equal the whole mesh's; OBJ and STL (binary and
// text) are the in-core bytes too; options it cannot
// honour, inputs it cannot stream and damaged data are one-line errors that
// leave no file.
#include "cli_runner.h"
#include "gzip_bytes.h"

#include <zlib.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

using Result = isomesh::test::CliResult;
using isomesh::test::expect_bad_input;

constexpr int kNx = 23, kNy = 19, kNz = 26;

// A noisy ball: value 0..250 falling off from off-centre, with random ties.
double ball(int i, int j, int k, std::mt19937& rng) {
  const double r = std::sqrt(std::pow(i - 11.3, 2) + std::pow(j - 9.1, 2) + std::pow(k - 12.7, 2));
  return std::clamp(230.0 - 18.0 * r + double(rng() % 30), 0.0, 250.0);
}

template <typename T>
std::string samples(bool big_endian) {
  std::mt19937 rng(5);
  std::string out;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const T v = T(std::is_floating_point_v<T> ? ball(i, j, k, rng) / 100.0 : std::round(ball(i, j, k, rng)));
        char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        if (big_endian) std::reverse(b, b + sizeof(T));
        out.append(b, sizeof(T));
      }
  return out;
}

using isomesh::test::gzip_bytes;

class StreamedCli : public isomesh::test::CliTest {
 protected:
  void put(const std::string& name, const std::string& bytes) const {
    std::ofstream(path(name), std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }
  // The inputs: a name, the arguments that read it, a threshold.
  struct Input {
    std::string args;
    double iso;
  };
  std::vector<Input> inputs() const {
    const std::string dims = " --raw-dims " + std::to_string(kNx) + "," + std::to_string(kNy) + "," + std::to_string(kNz);
    put("u8.raw", samples<std::uint8_t>(false));
    put("i16be.raw", samples<std::int16_t>(true));
    put("f32.raw", samples<float>(false));
    const std::string sizes = "sizes: " + std::to_string(kNx) + " " + std::to_string(kNy) + " " + std::to_string(kNz) + "\n";
    // An oblique LPS frame: space directions that rotate and scale the axes.
    const std::string oblique = "space: left-posterior-superior\n"
                                "space directions: (0.6,0.6,0) (-0.7,0.7,0.1) (0,-0.1,1.3)\nspace origin: (-10.5,20.25,30)\n";
    put("u16.nrrd", "NRRD0004\ntype: uint16\ndimension: 3\n" + sizes + oblique + "encoding: raw\nendian: little\n\n" +
                        samples<std::uint16_t>(false));
    put("f32gz.nrrd", "NRRD0004\ntype: float\ndimension: 3\n" + sizes + "spacings: 0.5 0.75 1.25\nencoding: gzip\n\n" +
                          gzip_bytes(samples<float>(false)));
    put("detached.raw", std::string(100, 'x') + samples<std::int16_t>(true));
    put("detached.nhdr", "NRRD0004\ntype: short\ndimension: 3\n" + sizes + oblique +
                             "encoding: raw\nendian: big\nbyte skip: -1\ndata file: detached.raw\n\n");
    // NIfTI-1: int16 with a scaling and a qform-free sform (RAS), as .nii and .nii.gz.
    std::string nifti(352, '\0');
    const auto put32 = [&](std::size_t at, std::int32_t v) { std::memcpy(&nifti[at], &v, 4); };
    const auto put16 = [&](std::size_t at, std::int16_t v) { std::memcpy(&nifti[at], &v, 2); };
    const auto putf = [&](std::size_t at, float v) { std::memcpy(&nifti[at], &v, 4); };
    put32(0, 348);
    const std::int16_t dim[8] = {3, kNx, kNy, kNz, 1, 1, 1, 1};
    for (int d = 0; d < 8; ++d) put16(40 + 2 * std::size_t(d), dim[d]);
    put16(70, 4);  // DT_SIGNED_SHORT
    put16(72, 16);
    for (int d = 0; d < 8; ++d) putf(76 + 4 * std::size_t(d), 1.0f);
    putf(108, 352.0f);  // vox_offset
    putf(112, 0.5f);    // scl_slope
    putf(116, -3.0f);   // scl_inter
    nifti[123] = 2;     // mm
    put16(254, 1);      // sform_code
    const float srow[12] = {0.8f, 0.1f, 0, -20, 0, 0.9f, 0, 10, 0, 0, 1.1f, 5};
    for (int n = 0; n < 12; ++n) putf(280 + 4 * std::size_t(n), srow[n]);
    std::memcpy(&nifti[344], "n+1\0", 4);
    put("i16.nii", nifti + samples<std::int16_t>(false));
    put("i16.nii.gz", gzip_bytes(nifti + samples<std::int16_t>(false)));
    // MetaImage: attached uint16 with an LPS orientation and a scaling, a
    // detached big-endian int16 .mhd, and zlib-compressed float data.
    const std::string mdims = "DimSize = " + std::to_string(kNx) + " " + std::to_string(kNy) + " " + std::to_string(kNz) + "\n";
    put("u16.mha", "ObjectType = Image\nNDims = 3\n" + mdims +
                       "ElementSpacing = 0.7 0.8 1.2\nOffset = -5 3 10\nTransformMatrix = 0 1 0 -1 0 0 0 0 1\n"
                       "AnatomicalOrientation = RAI\nElementToIntensityFunctionSlope = 0.25\n"
                       "ElementToIntensityFunctionOffset = 7\nElementType = MET_USHORT\nElementDataFile = LOCAL\n" +
                       samples<std::uint16_t>(false));
    put("i16be.data", samples<std::int16_t>(true));
    put("i16be.mhd", "ObjectType = Image\nNDims = 3\n" + mdims +
                         "BinaryDataByteOrderMSB = True\nElementType = MET_SHORT\nElementDataFile = i16be.data\n");
    {
      const std::string raw = samples<float>(false);
      uLongf size = compressBound(uLong(raw.size()));
      std::string z(size, '\0');
      EXPECT_EQ(compress(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size())),
                Z_OK);
      z.resize(size);
      put("f32z.mha", "ObjectType = Image\nNDims = 3\n" + mdims + "CompressedData = True\nCompressedDataSize = " +
                          std::to_string(z.size()) + "\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n" + z);
    }
    return {{path("u8.raw") + dims + " --raw-type uint8", 120.0},
            {path("u16.mha"), 40.0},
            {path("i16be.mhd"), 97.0},
            {path("f32z.mha"), 1.2},
            {path("i16.nii"), 45.0},
            {path("i16.nii.gz"), 45.0},
            {path("i16be.raw") + dims + " --raw-type int16 --raw-endian big", 97.0},
            {path("f32.raw") + dims + " --raw-type float32", 1.2},
            {path("u16.nrrd"), 140.0},
            {path("f32gz.nrrd"), 0.8},
            {path("detached.nhdr"), 100.0}};
  }
};

nlohmann::json stats(const std::string& file) {
  std::ifstream f(file);
  return nlohmann::json::parse(f);
}

TEST_F(StreamedCli, SlabsGiveTheInCoreBytes) {
  for (const Input& in : inputs())
    for (const std::string method : {"mc", "mc33"}) {
      SCOPED_TRACE(in.args + " " + method);
      const std::string common = "extract " + in.args + " --iso " + std::to_string(in.iso) + " --method " + method + " -q";
      const Result whole = run(common + " -o " + path("whole.ply") + " --stats " + path("whole.json"));
      ASSERT_EQ(whole.exit_code, 0) << whole.err;
      const std::string expected = slurp(path("whole.ply"));
      const nlohmann::json w = stats(path("whole.json"));
      ASSERT_GT(w["triangles"].get<std::size_t>(), 100u);
      for (const std::string slabs : {"--slab-height 1", "--slab-height 2", "--slab-height 7", "--slab-height 100",
                                      "--memory-limit 200K --threads 1", "--memory-limit 1G --threads 2"}) {
        SCOPED_TRACE(slabs);
        const Result r = run(common + " " + slabs + " -o " + path("slabs.ply") + " --stats " + path("slabs.json"));
        ASSERT_EQ(r.exit_code, 0) << r.err;
        EXPECT_EQ(slurp(path("slabs.ply")), expected);
        const nlohmann::json s = stats(path("slabs.json"));
        for (const char* key : {"vertices", "triangles", "euler", "boundary_edges", "non_manifold_edges", "closed", "components"})
          EXPECT_EQ(s[key], w[key]) << key;
        EXPECT_NEAR(s["area"].get<double>(), w["area"].get<double>(), 1e-9 * w["area"].get<double>());
        EXPECT_NEAR(s["signed_volume"].get<double>(), w["signed_volume"].get<double>(),
                    1e-9 * std::abs(w["signed_volume"].get<double>()) + 1e-9);
        EXPECT_GE(s["streamed"]["slabs"].get<int>(), 1);
      }
    }
}

TEST_F(StreamedCli, ObjAndStlGiveTheInCoreBytesToo) {
  const std::vector<Input> all = inputs();
  for (const Input& in : {all[0], all[8]})
    for (const std::string out : {"m.obj", "m.stl", "m.stl --ascii", "m.obj --ascii"})
      for (const std::string method : {"mc", "mc33"}) {
        SCOPED_TRACE(in.args + " " + out + " " + method);
        const std::string common = "extract " + in.args + " --iso " + std::to_string(in.iso) + " --method " + method + " -q -o " +
                                   path(out);
        ASSERT_EQ(run(common).exit_code, 0);
        const std::string whole = slurp(path(out.substr(0, 5)));
        for (const std::string slabs : {"--slab-height 1", "--slab-height 4", "--memory-limit 300K"}) {
          const Result r = run(common + " " + slabs);
          ASSERT_EQ(r.exit_code, 0) << r.err;
          EXPECT_EQ(slurp(path(out.substr(0, 5))), whole) << slabs;
        }
      }
}

TEST_F(StreamedCli, TextPlyAndTheReport) {
  const Input in = inputs()[8];  // u16.nrrd, oblique LPS: written in RAS
  const std::string common = "extract " + in.args + " --iso 140 --ascii";
  ASSERT_EQ(run(common + " -q -o " + path("whole.ply")).exit_code, 0);
  const Result r = run(common + " --slab-height 3 -o " + path("slabs.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(path("slabs.ply")), slurp(path("whole.ply")));
  EXPECT_NE(r.out.find("read in slabs"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("9 slabs of 3 cell layers"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("components          "), std::string::npos) << r.out;
}

// A volume larger than the memory free (ISOMESH_MEMORY_AVAILABLE stands in a
// small machine) is streamed without being asked, and says so; where the
// run needs the whole mesh it is read whole with a warning that says why.
TEST_F(StreamedCli, ChosenByItselfWhenTheVolumeWouldNotFit) {
  const Input in = inputs()[0];
  const std::string common = "extract " + in.args + " --iso 120 -o " + path("m.ply");
  ASSERT_EQ(run(common + " -q").exit_code, 0);
  const std::string whole = slurp(path("m.ply"));
  const Result small = run(common, "ISOMESH_MEMORY_AVAILABLE=20K");
  ASSERT_EQ(small.exit_code, 0) << small.err;
  EXPECT_NE(small.out.find("automatically (the volume would not fit in the memory free)"), std::string::npos) << small.out;
  EXPECT_EQ(slurp(path("m.ply")), whole);
  const Result big = run(common, "ISOMESH_MEMORY_AVAILABLE=16G");
  EXPECT_EQ(big.out.find("streamed"), std::string::npos) << big.out;  // it fits: read whole
  const Result smooth = run(common + " --smooth 2", "ISOMESH_MEMORY_AVAILABLE=20K");
  ASSERT_EQ(smooth.exit_code, 0) << smooth.err;
  EXPECT_NE(smooth.err.find("warning: the volume"), std::string::npos) << smooth.err;
  EXPECT_NE(smooth.err.find("it is read whole, since streaming it (--memory-limit) cannot have --smooth"), std::string::npos)
      << smooth.err;
}

TEST_F(StreamedCli, WhatItCannotDoIsOneLineAndNoFile) {
  const std::vector<Input> in = inputs();
  const std::size_t files = file_count();
  const std::string u8 = "extract " + in[0].args;
  expect_bad_input(run(u8 + " --memory-limit 1M -o " + path("x.ply")), "a streamed mesh cannot have no --iso");
  expect_bad_input(run(u8 + " --iso 100 --memory-limit 1M -o " + path("x.off")), "a .off output (PLY, OBJ and STL are written as made)");
  expect_bad_input(run(u8 + " --iso 100 --memory-limit 1M --smooth 3 -o " + path("x.ply")), "cannot have --smooth");
  expect_bad_input(run(u8 + " --iso 100 --memory-limit 2X -o " + path("x.ply")), "--memory-limit: '2X' is not a size");
  expect_bad_input(run("extract sphere --iso 0 --memory-limit 1M -o " + path("x.ply")), "is not a volume file");
  // NaN among float samples: refused, as the in-core run refuses it without --nan-as.
  std::string f32 = samples<float>(false);
  const float nan = std::nanf("");
  std::memcpy(f32.data() + 4 * (kNx * kNy * 20 + 5), &nan, 4);
  put("nan.raw", f32);
  const std::string dims = " --raw-dims " + std::to_string(kNx) + "," + std::to_string(kNy) + "," + std::to_string(kNz);
  expect_bad_input(run("extract " + path("nan.raw") + dims + " --raw-type float32 --iso 1 --slab-height 4 -o " + path("x.ply")),
                   "a non-finite sample (nan) at (5, 0, 20)");
  // gzip data cut short: the slab that needs it fails.
  const std::string whole = slurp(path("f32gz.nrrd"));
  put("cut.nrrd", whole.substr(0, whole.size() * 2 / 3));
  expect_bad_input(run("extract " + path("cut.nrrd") + " --iso 0.8 --slab-height 4 -o " + path("x.ply")), "cut.nrrd: ");
  EXPECT_EQ(file_count(), files + 2);  // nan.raw and cut.nrrd; no output, no temporaries
}

}  // namespace
