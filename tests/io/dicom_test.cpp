// The DICOM series reader on hand-built files: slice order along an oblique
// normal, axes, origin and sample positions as DICOM defines them, rescale,
// bit layouts, the three transfer syntaxes, sequences skipped, fallbacks, and
// one error per kind of bad input; the parser on every prefix of a file and
// on corrupted bytes.
#include "dicom_frames.h"
#include "dicom_parser.h"
#include "dicom_test_writer.h"
#include "isomesh/core/error.h"
#include "isomesh/io/dicom.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace isomesh;
using test::Bytes;
using test::TestSlice;

fs::path write(const fs::path& path, const Bytes& bytes) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  return path;
}

class Dicom : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("isomesh-dicom-test-" + std::to_string(::getpid()) + "-" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // A fresh subfolder of the test's folder.
  fs::path folder(const std::string& name) const {
    const fs::path p = dir_ / name;
    fs::create_directories(p);
    return p;
  }

  // Expects read_dicom_series(where) to throw one line "<named>: ...problem...".
  static void expect_error(const fs::path& where, const fs::path& named, const std::string& problem) {
    SCOPED_TRACE(where.string() + " / " + problem);
    try {
      (void)read_dicom_series(where);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(named.string() + ": ", 0), 0u) << m;
      EXPECT_NE(m.find(problem), std::string::npos) << m;
      EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
  }

  fs::path dir_;
};

// An oblique frame: row and column direction cosines whose normal r x c
// points down in z, so ordering by z alone would reverse the slices.
const Vec3 kRow = glm::normalize(Vec3(1, 1, 0));
const Vec3 kCol = glm::normalize(Vec3(1, -1, -1));
const Vec3 kNormal = glm::cross(kRow, kCol);  // (-1, 1, -2) / sqrt(6)
const Vec3 kFirst(10.5, -20.25, 30.0);
constexpr double kSliceStep = 2.5;
constexpr double kRowSpacing = 0.75, kColumnSpacing = 0.5;  // PixelSpacing: between rows, between columns

std::array<double, 6> oblique_orientation() { return {kRow.x, kRow.y, kRow.z, kCol.x, kCol.y, kCol.z}; }
std::array<double, 3> array3(const Vec3& v) { return {v.x, v.y, v.z}; }

// Stored value at column i, row j of slice k.
std::int64_t stored(Index i, Index j, Index k) { return std::int64_t(i + 10 * j + 100 * k); }

TestSlice oblique_slice(Index k, const std::string& syntax = test::kExplicitLittleUid) {
  TestSlice s;
  s.transfer_syntax = syntax;
  s.rows = 3;
  s.columns = 4;
  s.pixel_spacing = std::array<double, 2>{kRowSpacing, kColumnSpacing};
  s.orientation = oblique_orientation();
  s.position = array3(kFirst + double(k) * kSliceStep * kNormal);
  s.instance_number = 1 + k;
  for (Index j = 0; j < s.rows; ++j)
    for (Index i = 0; i < s.columns; ++i) s.values.push_back(stored(i, j, k));
  return s;
}

// Five oblique slices under names whose order is not the slice order.
fs::path write_oblique_series(const fs::path& dir, const std::string& syntax, bool with_sequences = false) {
  const char* names[5] = {"c.dcm", "e.dcm", "a.dcm", "d.dcm", "b.dcm"};
  for (Index k = 0; k < 5; ++k) {
    TestSlice s = oblique_slice(k, syntax);
    s.with_sequences = with_sequences;
    write(dir / names[k], test::encode_slice(s));
  }
  return dir;
}

// `files`: what info.files must list (default: the five files of write_oblique_series in slice order).
void expect_oblique_volume(const DenseVolume& v, const VolumeInfo& info, const fs::path& dir, std::vector<fs::path> files = {}) {
  const GridGeometry& g = v.geometry();
  ASSERT_EQ(g.dims, (Index3{4, 3, 5}));
  EXPECT_DOUBLE_EQ(g.spacing.x, kColumnSpacing);
  EXPECT_DOUBLE_EQ(g.spacing.y, kRowSpacing);
  EXPECT_NEAR(g.spacing.z, kSliceStep, 1e-12);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(g.axes[0][c], kRow[c], 1e-15);
    EXPECT_NEAR(g.axes[1][c], kCol[c], 1e-15);
    EXPECT_NEAR(g.axes[2][c], kNormal[c], 1e-15);
    EXPECT_NEAR(g.origin[c], kFirst[c], 1e-12);
  }
  // Every sample where DICOM puts it: position + i * column spacing * row
  // cosines + j * row spacing * column cosines, slice k along the normal.
  for (Index k = 0; k < 5; ++k)
    for (Index j = 0; j < 3; ++j)
      for (Index i = 0; i < 4; ++i) {
        EXPECT_EQ(v.at(i, j, k), float(stored(i, j, k)));
        const Vec3 want = kFirst + double(k) * kSliceStep * kNormal + double(i) * kColumnSpacing * kRow +
                          double(j) * kRowSpacing * kCol;
        EXPECT_LT(glm::length(g.world(double(i), double(j), double(k)) - want), 1e-12);
      }
  if (files.empty()) files = {dir / "c.dcm", dir / "e.dcm", dir / "a.dcm", dir / "d.dcm", dir / "b.dcm"};
  EXPECT_EQ(info.files, files);
  EXPECT_EQ(info.format, "DICOM");
  EXPECT_EQ(info.modality, "MR");
  EXPECT_FALSE(info.hounsfield);
  EXPECT_EQ(info.sample_type, "uint16");
}

// ---- geometry --------------------------------------------------------------------

TEST_F(Dicom, OrdersObliqueSlicesAlongTheNormal) {
  for (const char* syntax : {test::kImplicitLittleUid, test::kExplicitLittleUid, test::kExplicitBigUid}) {
    SCOPED_TRACE(syntax);
    const fs::path dir = write_oblique_series(folder(std::string("s") + syntax), syntax);
    VolumeInfo info;
    const DenseVolume v = read_dicom_series(dir, &info);
    expect_oblique_volume(v, info, dir);
    EXPECT_TRUE(info.notes.empty()) << info.notes.front();
  }
}

TEST_F(Dicom, SkipsSequencesAndTheirDecoyTags) {
  // Nested sequences and items of defined and undefined length, a private
  // UN sequence, holding ImagePositionPatient and Rows values that must not
  // be taken for the slice's.
  for (const char* syntax : {test::kImplicitLittleUid, test::kExplicitLittleUid, test::kExplicitBigUid}) {
    SCOPED_TRACE(syntax);
    const fs::path dir = write_oblique_series(folder(std::string("q") + syntax), syntax, true);
    VolumeInfo info;
    const DenseVolume v = read_dicom_series(dir, &info);
    expect_oblique_volume(v, info, dir);
  }
}

TEST_F(Dicom, AxisAlignedSeriesInDescendingPositions) {
  // Standard axial orientation; files named in descending z. The normal is
  // +z, so the slice with the lowest z comes first.
  const fs::path dir = folder("axial");
  for (int k = 0; k < 4; ++k) {
    TestSlice s;
    s.orientation = std::array<double, 6>{1, 0, 0, 0, 1, 0};
    s.position = std::array<double, 3>{-5.0, 7.0, 100.0 - 3.0 * k};
    s.values.assign(12, k);
    write(dir / ("slice" + std::to_string(k) + ".dcm"), test::encode_slice(s));
  }
  VolumeInfo info;
  const DenseVolume v = read_dicom_series(dir, &info);
  EXPECT_TRUE(v.geometry().axis_aligned());
  EXPECT_EQ(v.geometry().origin, Vec3(-5.0, 7.0, 91.0));
  EXPECT_DOUBLE_EQ(v.geometry().spacing.z, 3.0);
  for (Index k = 0; k < 4; ++k) EXPECT_EQ(v.at(0, 0, k), float(3 - k));
  EXPECT_EQ(info.files.front(), dir / "slice3.dcm");
}

// ---- values ----------------------------------------------------------------------

TEST_F(Dicom, RescaleGivesHounsfieldUnitsExactly) {
  const fs::path dir = folder("ct");
  for (int k = 0; k < 3; ++k) {
    TestSlice s;
    s.modality = "CT";
    s.pixel_representation = 1;
    s.rows = 1;
    s.columns = 4;
    s.position = std::array<double, 3>{0, 0, double(k)};
    s.rescale_slope = 0.5;
    s.rescale_intercept = -1024.0;
    s.values = {-2000, 0, 2048 + k, 32767};
    write(dir / ("ct" + std::to_string(k)), test::encode_slice(s));
  }
  VolumeInfo info;
  const DenseVolume v = read_dicom_series(dir, &info);
  EXPECT_EQ(v.at(0, 0, 0), -2024.0f);
  EXPECT_EQ(v.at(1, 0, 0), -1024.0f);
  EXPECT_EQ(v.at(2, 0, 1), 0.5f);  // 0.5 * 2049 - 1024
  EXPECT_EQ(v.at(3, 0, 2), 15359.5f);
  EXPECT_TRUE(info.hounsfield);
  EXPECT_EQ(info.modality, "CT");
  EXPECT_EQ(info.sample_type, "int16");
  EXPECT_EQ(info.rescale_slope, 0.5);
  EXPECT_EQ(info.rescale_intercept, -1024.0);
  // Kept as stored int16, the rescaling in the value table: the same floats.
  const SampleVolume stored = read_dicom_series_samples(dir);
  ASSERT_EQ(stored.type(), StoredType::int16);
  EXPECT_EQ(static_cast<const std::int16_t*>(stored.stored_data())[4 + 2], 2049);
  for (Index k = 0; k < 3; ++k)
    for (Index i = 0; i < 4; ++i) EXPECT_EQ(stored.value(i, 0, k), v.at(i, 0, k));
  // Slices that rescale differently are read as floats, each its own.
  TestSlice odd;
  odd.modality = "CT";
  odd.pixel_representation = 1;
  odd.rows = 1;
  odd.columns = 4;
  odd.position = std::array<double, 3>{0, 0, 3.0};
  odd.rescale_slope = 1.0;
  odd.rescale_intercept = -1000.0;
  odd.values = {0, 1, 2, 3};
  write(dir / "ct3", test::encode_slice(odd));
  const SampleVolume mixed = read_dicom_series_samples(dir);
  EXPECT_TRUE(mixed.is_float());
  EXPECT_EQ(mixed.value(1, 0, 3), -999.0f);
  EXPECT_EQ(mixed.value(1, 0, 0), -1024.0f);
}

TEST_F(Dicom, BitLayouts) {
  struct Layout {
    const char* name;
    std::uint16_t allocated, stored, high, representation;
    std::uint64_t fill;  // garbage in the unused bits
    std::vector<std::int64_t> values;
    std::vector<float> expected;
  };
  const std::vector<Layout> layouts = {
      {"uint8", 8, 8, 7, 0, 0, {0, 1, 200, 255}, {0, 1, 200, 255}},
      {"int8", 8, 8, 7, 1, 0, {0, -1, 127, -128}, {0, -1, 127, -128}},
      {"uint16 12 stored, overlay bits set", 16, 12, 11, 0, 0xF000, {0, 1, 2048, 4095}, {0, 1, 2048, 4095}},
      {"int16 12 stored", 16, 12, 11, 1, 0xF000, {0, -1, 2047, -2048}, {0, -1, 2047, -2048}},
      {"int16 12 stored at the high end", 16, 12, 15, 1, 0x000F, {5, -1, 2047, -2048}, {5, -1, 2047, -2048}},
      {"uint32", 32, 32, 31, 0, 0, {0, 1, 70000, 4000000000}, {0, 1, 70000, 4000000000.0f}},
      {"int32", 32, 32, 31, 1, 0, {0, -1, -70000, 2147483647}, {0, -1, -70000, 2147483647.0f}},
  };
  for (const char* syntax : {test::kImplicitLittleUid, test::kExplicitLittleUid, test::kExplicitBigUid})
    for (const Layout& l : layouts) {
      SCOPED_TRACE(std::string(syntax) + " " + l.name);
      TestSlice s;
      s.transfer_syntax = syntax;
      s.rows = 1;
      s.columns = 4;
      s.bits_allocated = l.allocated;
      s.bits_stored = l.stored;
      s.high_bit = l.high;
      s.pixel_representation = l.representation;
      s.fill_bits = l.fill;
      s.values = l.values;
      const Bytes file = test::encode_slice(s);
      const detail::DicomSlice h = detail::parse_dicom(file.data(), file.size(), "x.dcm");
      std::vector<float> got(4);
      detail::decode_dicom_pixels(h, file.data(), file.size(), got.data(), "x.dcm");
      EXPECT_EQ(got, l.expected);
      // As stored, in the type that holds them (8 and 16 bits).
      if (l.allocated <= 16) {
        std::int16_t words[4] = {};
        std::int8_t bytes[4] = {};
        void* out = l.allocated == 8 ? static_cast<void*>(bytes) : static_cast<void*>(words);
        detail::decode_dicom_stored(h, file.data(), file.size(), out, "x.dcm");
        for (std::size_t n = 0; n < 4; ++n) {
          const double value = l.allocated == 8 ? (l.representation ? double(bytes[n]) : double(std::uint8_t(bytes[n])))
                                                : (l.representation ? double(words[n]) : double(std::uint16_t(words[n])));
          EXPECT_EQ(float(value), l.expected[n]) << n;
        }
      } else {
        EXPECT_EQ(detail::dicom_stored_type(h), StoredType::float32);
      }
    }
}

TEST_F(Dicom, EightBitOwInBigEndianIsWordSwapped) {
  // Big-endian OW holds 16-bit words: eight-bit samples come swapped in pairs.
  test::DicomEncoder d(true, true);
  d.us(0x0028, 0x0010, 1);
  d.us(0x0028, 0x0011, 3);
  d.us(0x0028, 0x0100, 8);
  d.us(0x0028, 0x0101, 8);
  d.us(0x0028, 0x0102, 7);
  d.us(0x0028, 0x0103, 0);
  d.raw(0x7FE0, 0x0010, "OW", Bytes{20, 10, 0, 30});  // samples 10, 20, 30 and a pad byte
  const Bytes file = test::part10_file(test::kExplicitBigUid, d.bytes);
  const detail::DicomSlice h = detail::parse_dicom(file.data(), file.size(), "x.dcm");
  std::vector<float> got(3);
  detail::decode_dicom_pixels(h, file.data(), file.size(), got.data(), "x.dcm");
  EXPECT_EQ(got, (std::vector<float>{10, 20, 30}));
}

// ---- multi-frame files -----------------------------------------------------------

std::vector<TestSlice> oblique_frames(const std::string& syntax = test::kExplicitLittleUid) {
  std::vector<TestSlice> frames;
  for (Index k = 0; k < 5; ++k) frames.push_back(oblique_slice(k, syntax));
  return frames;
}

std::string notes_text(const VolumeInfo& info) {
  std::string all;
  for (const std::string& n : info.notes) all += n + "\n";
  return all;
}

TEST_F(Dicom, EnhancedMultiFrameInAnyOrderIsTheSeries) {
  // One enhanced file holding the five oblique slices stored out of order:
  // orientation and pixel spacing from the shared functional groups, each
  // frame's position from its own, a decoy position in Frame Content.
  for (const char* syntax : {test::kImplicitLittleUid, test::kExplicitLittleUid, test::kExplicitBigUid})
    for (bool defined : {false, true}) {
      SCOPED_TRACE(std::string(syntax) + (defined ? " defined lengths" : " undefined lengths"));
      const fs::path dir = folder(std::string("mf") + syntax + (defined ? "d" : "u"));
      test::MultiFrameOptions o;
      o.defined_lengths = defined;
      o.order = {3, 0, 4, 1, 2};
      write(dir / "enhanced.dcm", test::encode_multi_frame(oblique_frames(syntax), o));
      VolumeInfo info;
      const DenseVolume v = read_dicom_series(dir, &info);
      expect_oblique_volume(v, info, dir, {dir / "enhanced.dcm"});
      EXPECT_NE(notes_text(info).find("5 slices from 1 multi-frame file"), std::string::npos) << notes_text(info);
      EXPECT_NE(notes_text(info).find("frame positions from the per-frame functional groups"), std::string::npos);
    }
}

TEST_F(Dicom, MultiFrameFilesAndSingleFramesMakeOneSeries) {
  // Frames 0-2 in one enhanced file, slices 3 and 4 as files of their own.
  const fs::path dir = folder("mixed");
  std::vector<TestSlice> frames = oblique_frames();
  frames.resize(3);
  write(dir / "c.dcm", test::encode_multi_frame(frames));
  write(dir / "a.dcm", test::encode_slice(oblique_slice(3)));
  write(dir / "b.dcm", test::encode_slice(oblique_slice(4)));
  VolumeInfo info;
  expect_oblique_volume(read_dicom_series(dir, &info), info, dir, {dir / "c.dcm", dir / "a.dcm", dir / "b.dcm"});
}

TEST_F(Dicom, PerFrameRescale) {
  // Equal rescaling in every frame's group: kept as stored, rescaled by the
  // value table; one frame's differs: floats, each frame its own.
  std::vector<TestSlice> frames = oblique_frames();
  for (TestSlice& f : frames) f.rescale_slope = 0.5, f.rescale_intercept = -10.0;
  const fs::path same = folder("rescale_same");
  write(same / "f.dcm", test::encode_multi_frame(frames));
  const SampleVolume kept = read_dicom_series_samples(same);
  ASSERT_EQ(kept.type(), StoredType::uint16);
  EXPECT_EQ(kept.value(3, 2, 4), float(0.5 * double(stored(3, 2, 4)) - 10.0));
  frames[2].rescale_intercept = 100.0;
  const fs::path mixed = folder("rescale_mixed");
  write(mixed / "f.dcm", test::encode_multi_frame(frames));
  const SampleVolume floats = read_dicom_series_samples(mixed);
  ASSERT_TRUE(floats.is_float());
  EXPECT_EQ(floats.value(1, 1, 2), float(0.5 * double(stored(1, 1, 2)) + 100.0));
  EXPECT_EQ(floats.value(1, 1, 3), float(0.5 * double(stored(1, 1, 3)) - 10.0));
}

TEST_F(Dicom, RtDoseFramesFromGridFrameOffsets) {
  // RT dose: 32-bit doses, the first frame's position and GridFrameOffsetVector
  // along the normal, DoseGridScaling as the slope.
  std::vector<TestSlice> frames = oblique_frames();
  for (TestSlice& f : frames) f.bits_allocated = 32, f.bits_stored = 32, f.high_bit = 31;
  for (bool defined : {false, true}) {
    test::MultiFrameOptions o;
    o.geometry = test::FrameGeometry::grid_offsets;
    o.dose_grid_scaling = 0.25;
    o.defined_lengths = defined;
    const fs::path dir = folder(defined ? "dose_d" : "dose_u");
    write(dir / "dose.dcm", test::encode_multi_frame(frames, o));
    VolumeInfo info;
    const DenseVolume v = read_dicom_series(dir, &info);
    ASSERT_EQ(v.geometry().dims, (Index3{4, 3, 5}));
    EXPECT_NEAR(v.geometry().spacing.z, kSliceStep, 1e-12);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v.geometry().origin[c], kFirst[c], 1e-12);
    EXPECT_EQ(v.at(2, 1, 3), float(0.25 * double(stored(2, 1, 3))));
    EXPECT_NE(notes_text(info).find("GridFrameOffsetVector (3004,000C)"), std::string::npos) << notes_text(info);
  }
  // Offsets that run backwards (frames stored from the far end) order the same.
  test::MultiFrameOptions o;
  o.geometry = test::FrameGeometry::grid_offsets;
  o.order = {4, 3, 2, 1, 0};
  const fs::path dir = folder("dose_back");
  write(dir / "dose.dcm", test::encode_multi_frame(frames, o));
  const DenseVolume v = read_dicom_series(dir);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(v.geometry().origin[c], kFirst[c], 1e-12);
  EXPECT_EQ(v.at(1, 2, 0), float(stored(1, 2, 0)));
}

TEST_F(Dicom, MultiFrameWithoutPerFramePositions) {
  // One ImagePositionPatient and SpacingBetweenSlices: frames stacked along the normal.
  std::vector<TestSlice> frames = oblique_frames();
  frames[0].spacing_between_slices = kSliceStep;
  test::MultiFrameOptions o;
  o.geometry = test::FrameGeometry::stacked;
  const fs::path dir = folder("stacked");
  write(dir / "f.dcm", test::encode_multi_frame(frames, o));
  VolumeInfo info;
  expect_oblique_volume(read_dicom_series(dir, &info), info, dir, {dir / "f.dcm"});
  EXPECT_NE(notes_text(info).find("frames stacked from ImagePositionPatient"), std::string::npos) << notes_text(info);
  // No position at all: frames in stored order, 1 mm apart, axis-aligned.
  for (TestSlice& f : frames) f.position.reset(), f.orientation.reset();
  frames[0].spacing_between_slices.reset();
  const fs::path bare = folder("bare");
  write(bare / "f.dcm", test::encode_multi_frame(frames, o));
  VolumeInfo bare_info;
  const DenseVolume v = read_dicom_series(bare, &bare_info);
  EXPECT_TRUE(v.geometry().axis_aligned());
  EXPECT_EQ(v.geometry().spacing.z, 1.0);
  for (Index k = 0; k < 5; ++k) EXPECT_EQ(v.at(3, 1, k), float(stored(3, 1, k)));
  EXPECT_NE(notes_text(bare_info).find("no positions: frames ordered as stored"), std::string::npos) << notes_text(bare_info);
}

TEST_F(Dicom, MultiFrameErrorsNameTheFrame) {
  auto expect_file = [&](const std::string& name, const Bytes& bytes, const std::string& problem) {
    const fs::path dir = folder(name);
    write(dir / "f.dcm", bytes);
    expect_error(dir, dir / "f.dcm", problem);
  };
  auto expect_folder = [&](const std::string& name, const Bytes& bytes, const std::string& problem) {
    const fs::path dir = folder(name);
    write(dir / "f.dcm", bytes);
    expect_error(dir, dir, problem);
  };
  std::vector<TestSlice> frames = oblique_frames();
  {
    test::MultiFrameOptions o;
    o.number_of_frames = 4;
    expect_file("fewer", test::encode_multi_frame(frames, o),
                "PerFrameFunctionalGroupsSequence (5200,9230) holds more items than the 4 frames");
    o.number_of_frames = 6;
    expect_file("more", test::encode_multi_frame(frames, o), "pixel data holds 120 bytes; 6 frames of 3 x 4 samples of 16 bits need 144");
    o.number_of_frames = 0;
    expect_file("none", test::encode_multi_frame(frames, o), "number of frames is 0");
    o.number_of_frames.reset();
    o.drop_last_per_frame = 1;
    expect_file("items", test::encode_multi_frame(frames, o), "PerFrameFunctionalGroupsSequence (5200,9230) holds 4 items for 5 frames");
  }
  {  // a frame left out: named with its neighbours
    std::vector<TestSlice> gap = frames;
    gap.erase(gap.begin() + 2);
    expect_folder("gap", test::encode_multi_frame(gap), "missing slice: a gap of 5 mm between f.dcm frame 2 and f.dcm frame 3");
  }
  {  // two frames at one place (two phases of a stack)
    std::vector<TestSlice> twice = frames;
    twice[3].position = twice[1].position;
    expect_folder("twice", test::encode_multi_frame(twice), "mm along the normal): f.dcm frame 2 and f.dcm frame 4");
  }
  {  // one frame without a Plane Position
    std::vector<TestSlice> partial = frames;
    partial[2].position.reset();
    expect_file("partial", test::encode_multi_frame(partial),
                "frame 3: has no ImagePositionPatient (0020,0032) while other slices have one");
  }
  {  // GridFrameOffsetVector one short
    test::MultiFrameOptions o;
    o.geometry = test::FrameGeometry::grid_offsets;
    o.drop_last_per_frame = 1;
    expect_file("offsets", test::encode_multi_frame(frames, o), "GridFrameOffsetVector (3004,000C) holds 4 offsets for 5 frames");
  }
}

// ---- deflate -----------------------------------------------------------------------

// The file with its data set deflated (raw deflate, RFC 1951) under
// Deflated Explicit VR Little Endian.
Bytes deflated(const Bytes& file) {
  const std::size_t start = detail::dicom_data_set_offset(file.data(), file.size(), "x.dcm");
  z_stream z{};
  EXPECT_EQ(deflateInit2(&z, 9, Z_DEFLATED, -MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
  Bytes out(deflateBound(&z, uLong(file.size() - start)));
  z.next_in = const_cast<Bytef*>(file.data() + start);
  z.avail_in = uInt(file.size() - start);
  z.next_out = out.data();
  z.avail_out = uInt(out.size());
  EXPECT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(out.size() - z.avail_out);
  deflateEnd(&z);
  return test::part10_file("1.2.840.10008.1.2.1.99", out);
}

TEST_F(Dicom, DeflatedFilesAreInflated) {
  const fs::path dir = folder("deflated");
  const char* names[5] = {"c.dcm", "e.dcm", "a.dcm", "d.dcm", "b.dcm"};
  for (Index k = 0; k < 5; ++k) {
    TestSlice s = oblique_slice(k);
    s.with_sequences = true;
    write(dir / names[k], deflated(test::encode_slice(s)));
  }
  VolumeInfo info;
  expect_oblique_volume(read_dicom_series(dir, &info), info, dir);
  EXPECT_NE(notes_text(info).find("5 files inflated from Deflated Explicit VR Little Endian"), std::string::npos)
      << notes_text(info);
  // A multi-frame file deflated.
  const fs::path multi = folder("deflated_multi");
  write(multi / "f.dcm", deflated(test::encode_multi_frame(oblique_frames())));
  VolumeInfo multi_info;
  expect_oblique_volume(read_dicom_series(multi, &multi_info), multi_info, multi, {multi / "f.dcm"});
  // Cut short, and damaged: one line naming the file.
  const Bytes whole = deflated(test::encode_slice(oblique_slice(0)));
  const fs::path cut = folder("deflated_cut");
  write(cut / "f.dcm", Bytes(whole.begin(), whole.end() - 20));
  expect_error(cut, cut / "f.dcm", "the deflated data set cannot be inflated");
  Bytes bad = whole;
  for (std::size_t n = bad.size() - 40; n < bad.size() - 30; ++n) bad[n] = 0xFF;
  const fs::path damaged = folder("deflated_bad");
  write(damaged / "f.dcm", bad);
  expect_error(damaged, damaged / "f.dcm", "");
}

// ---- fallbacks -------------------------------------------------------------------

TEST_F(Dicom, WithoutPositionsOrdersByInstanceNumber) {
  const fs::path dir = folder("nopos");
  const int instance[3] = {3, 1, 2};
  for (int f = 0; f < 3; ++f) {
    TestSlice s;
    s.instance_number = instance[f];
    s.spacing_between_slices = 4.0;
    s.slice_thickness = 3.0;
    s.values.assign(12, instance[f]);
    write(dir / ("f" + std::to_string(f)), test::encode_slice(s));
  }
  VolumeInfo info;
  const DenseVolume v = read_dicom_series(dir, &info);
  for (Index k = 0; k < 3; ++k) EXPECT_EQ(v.at(0, 0, k), float(k + 1));
  EXPECT_DOUBLE_EQ(v.geometry().spacing.z, 4.0);
  EXPECT_EQ(v.geometry().origin, Vec3(0.0));
  EXPECT_TRUE(v.geometry().axis_aligned());
  const auto has_note = [&](const std::string& text) {
    return std::any_of(info.notes.begin(), info.notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has_note("ordered by InstanceNumber"));
  EXPECT_TRUE(has_note("SpacingBetweenSlices"));
  EXPECT_TRUE(has_note("axis-aligned"));
}

TEST_F(Dicom, OneSliceTakesItsThickness) {
  const fs::path dir = folder("one");
  TestSlice s = oblique_slice(0);
  s.slice_thickness = 1.25;
  write(dir / "only.dcm", test::encode_slice(s));
  write(dir / "README.txt", Bytes{'h', 'i'});
  VolumeInfo info;
  const DenseVolume v = read_dicom_series(dir, &info);
  EXPECT_EQ(v.dims(), (Index3{4, 3, 1}));
  EXPECT_DOUBLE_EQ(v.geometry().spacing.z, 1.25);
  EXPECT_EQ(info.files, std::vector<fs::path>{dir / "only.dcm"});
  EXPECT_NE(std::find(info.notes.begin(), info.notes.end(), "1 non-DICOM files skipped"), info.notes.end());
}

// ---- errors ----------------------------------------------------------------------

TEST_F(Dicom, FolderErrors) {
  expect_error(dir_ / "nowhere", dir_ / "nowhere", "no such folder");
  const fs::path file = write(dir_ / "plain.dcm", test::encode_slice(oblique_slice(0)));
  expect_error(file, file, "not a folder");
  expect_error(folder("empty"), dir_ / "empty", "empty folder");
  const fs::path text = folder("text");
  write(text / "notes.txt", Bytes(300, 'x'));
  expect_error(text, text, "no DICOM images");
}

TEST_F(Dicom, SeriesErrors) {
  {  // two series, both named
    const fs::path dir = folder("two");
    for (int k = 0; k < 4; ++k) {
      TestSlice s = oblique_slice(k);
      s.series_uid = k < 2 ? "1.2.3.100" : "1.2.3.200";
      write(dir / ("s" + std::to_string(k)), test::encode_slice(s));
    }
    expect_error(dir, dir, "2 series in one folder: 1.2.3.100 (2 files");
    expect_error(dir, dir, "1.2.3.200 (2 files");
  }
  {  // a missing slice, named by its neighbours
    const fs::path dir = folder("gap");
    for (Index k : {0, 1, 2, 4, 5}) write(dir / ("s" + std::to_string(k)), test::encode_slice(oblique_slice(k)));
    expect_error(dir, dir, "missing slice: a gap of 5 mm between s2 and s4 where the spacing is 2.5 mm (about 1 slice missing)");
  }
  {  // two slices at one position
    const fs::path dir = folder("same");
    write(dir / "s0", test::encode_slice(oblique_slice(0)));
    write(dir / "s1", test::encode_slice(oblique_slice(1)));
    write(dir / "s1copy", test::encode_slice(oblique_slice(1)));
    write(dir / "s2", test::encode_slice(oblique_slice(2)));
    expect_error(dir, dir, "two slices at the same position (");
    expect_error(dir, dir, " mm along the normal): s1 and s1copy");
  }
  {  // a gap of 1.5 times the spacing
    const fs::path dir = folder("uneven");
    int n = 0;
    for (double z : {0.0, 2.0, 4.0, 7.0, 9.0}) {
      TestSlice s;
      s.position = std::array<double, 3>{0, 0, z};
      s.values.assign(12, 0);
      write(dir / ("s" + std::to_string(n++)), test::encode_slice(s));
    }
    expect_error(dir, dir, "uneven slice spacing: 3 mm between s2 and s3, 2.25 mm on average");
  }
  {  // sheared (gantry tilt): positions step sideways
    const fs::path dir = folder("tilt");
    for (int k = 0; k < 3; ++k) {
      TestSlice s;
      s.orientation = std::array<double, 6>{1, 0, 0, 0, 1, 0};
      s.position = std::array<double, 3>{0, 0.8 * k, 2.0 * k};
      s.values.assign(12, 0);
      write(dir / ("s" + std::to_string(k)), test::encode_slice(s));
    }
    expect_error(dir, dir / "s1", "shifted 0.8 mm sideways");
  }
  {  // different image sizes
    const fs::path dir = folder("sizes");
    write(dir / "a", test::encode_slice(oblique_slice(0)));
    TestSlice s = oblique_slice(1);
    s.rows = 2;
    s.values.resize(8);
    write(dir / "b", test::encode_slice(s));
    expect_error(dir, dir / "b", "4 x 2 pixels (columns x rows), but a has 4 x 3");
  }
  {  // different orientation
    const fs::path dir = folder("turned");
    write(dir / "a", test::encode_slice(oblique_slice(0)));
    TestSlice s = oblique_slice(1);
    s.orientation = std::array<double, 6>{1, 0, 0, 0, 1, 0};
    write(dir / "b", test::encode_slice(s));
    expect_error(dir, dir / "b", "slice orientation differs from a's");
  }
}

// Writes one file into its own folder and expects the error naming the file.
class DicomFileErrors : public Dicom {
 protected:
  void expect_file_error(const std::string& name, const Bytes& bytes, const std::string& problem) {
    const fs::path dir = folder(name);
    const fs::path file = write(dir / "slice.dcm", bytes);
    expect_error(dir, file, problem);
  }
  static TestSlice plain() {
    TestSlice s;
    s.values.assign(12, 1);
    return s;
  }
};

TEST_F(DicomFileErrors, UnsupportedEncodings) {
  TestSlice s = plain();
  // Compressed syntaxes go to GDCM (dicom_compressed_test.cpp decodes real
  // ones); pixel data that is not encapsulated under one is an error, and so
  // is a syntax neither uncompressed nor GDCM's.
  s.transfer_syntax_override = "1.2.840.10008.1.2.4.50";
  expect_file_error("jpeg", test::encode_slice(s),
                    "pixel data is not encapsulated although the transfer syntax JPEG Baseline (Process 1) is a compressed one");
  s.transfer_syntax_override = "1.2.840.10008.1.2.5";
  expect_file_error("rle", test::encode_slice(s), "pixel data is not encapsulated although the transfer syntax RLE Lossless");
  s.transfer_syntax_override = "1.9.9.9";
  expect_file_error("unknown", test::encode_slice(s), "unsupported transfer syntax '1.9.9.9'; only the uncompressed syntaxes");
  {  // an encapsulated syntax that GDCM does not decode
    test::DicomEncoder d(true, false);
    d.us(0x0028, 0x0010, 1);
    d.us(0x0028, 0x0011, 1);
    d.us(0x0028, 0x0100, 8);
    d.begin_sequence(0x7FE0, 0x0010, "OB");
    d.item(Bytes{});
    d.item(Bytes{1, 2});
    d.end_sequence();
    expect_file_error("unknown_jpeg", test::part10_file("1.2.840.10008.1.2.4.999", d.bytes),
                      "unsupported transfer syntax '1.2.840.10008.1.2.4.999' (neither uncompressed nor one GDCM decodes)");
  }
  // Encapsulated pixel data (undefined length) under an uncompressed syntax.
  test::DicomEncoder d(true, false);
  d.us(0x0028, 0x0010, 1);
  d.begin_sequence(0x7FE0, 0x0010, "OB");
  d.item(Bytes{});
  d.end_sequence();
  expect_file_error("encapsulated", test::part10_file(test::kExplicitLittleUid, d.bytes), "pixel data is encapsulated");
}

TEST_F(DicomFileErrors, ImageLayouts) {
  TestSlice s = plain();
  s.bits_allocated = 12;
  s.bits_stored = 12;
  s.high_bit = 11;
  expect_file_error("bits12", test::encode_slice(s), "bits allocated is 12; only 8, 16 or 32 are supported");
  s = plain();
  s.bits_stored = 17;
  expect_file_error("stored17", test::encode_slice(s), "bits stored 17 exceeds bits allocated 16");
  s = plain();
  s.samples_per_pixel = 3;
  expect_file_error("rgb", test::encode_slice(s), "samples per pixel is 3");
  s = plain();
  s.rows = 0;
  s.values.clear();
  expect_file_error("norows", test::encode_slice(s), "must be positive");
  s = plain();
  s.values.resize(6);  // half the pixel data
  expect_file_error("short", test::encode_slice(s), "pixel data holds 12 bytes; 3 x 4 samples of 16 bits need 24");
  s = plain();
  s.orientation = std::array<double, 6>{1, 0, 0, 0.5, 0.5, 0};
  expect_file_error("skew", test::encode_slice(s), "not two orthogonal unit vectors");
  s = plain();
  s.position = std::array<double, 3>{0, 0, 0};
  Bytes bad = test::encode_slice(s);
  const std::string decimal = "0\\0\\0";  // the position's text, made non-numeric
  auto at = std::search(bad.begin(), bad.end(), decimal.begin(), decimal.end());
  ASSERT_NE(at, bad.end());
  *at = 'x';
  expect_file_error("baddecimal", bad, "ImagePositionPatient (0020,0032) is 'x\\0\\0 ', not 3 numbers");
}

TEST_F(DicomFileErrors, DamagedStructure) {
  const Bytes good = test::encode_slice(plain());
  {  // a length far past the end of the file
    Bytes bad = good;
    // The Rows element (0028,0010) in explicit VR LE: tag, "US", 2-byte length.
    const Bytes rows_tag = {0x28, 0x00, 0x10, 0x00, 'U', 'S'};
    auto at = std::search(bad.begin(), bad.end(), rows_tag.begin(), rows_tag.end());
    ASSERT_NE(at, bad.end());
    at[6] = 0xFF;
    at[7] = 0x7F;
    expect_file_error("overflow", bad, "has length 32767, more than the");
  }
  {  // a sequence without its end
    test::DicomEncoder d(true, false);
    d.begin_sequence(0x0008, 0x1140);
    d.begin_item();
    d.us(0x0028, 0x0010, 1);
    expect_file_error("openseq", test::part10_file(test::kExplicitLittleUid, d.bytes), "has no end before the end of the file");
  }
  {  // sequences nested 40 deep
    test::DicomEncoder d(false, false);
    for (int n = 0; n < 40; ++n) {
      d.begin_sequence(0x0008, 0x1140);
      d.begin_item();
    }
    expect_file_error("deep", test::part10_file(test::kImplicitLittleUid, d.bytes), "sequences nested more than 32 deep");
  }
  {  // an element in a sequence where an item belongs
    test::DicomEncoder d(true, false);
    d.begin_sequence(0x0008, 0x1140);
    d.us(0x0028, 0x0010, 1);
    expect_file_error("noitem", test::part10_file(test::kExplicitLittleUid, d.bytes), "where an item was expected");
  }
  {  // no transfer syntax in the meta group
    Bytes bad(128, 0);
    bad.insert(bad.end(), {'D', 'I', 'C', 'M'});
    test::DicomEncoder d(true, false);
    d.text(0x0002, 0x0002, "UI", "1.2.3");
    d.text(0x0008, 0x0060, "CS", "MR");
    bad.insert(bad.end(), d.bytes.begin(), d.bytes.end());
    expect_file_error("nosyntax", bad, "has no transfer syntax (0002,0010)");
  }
  {  // truncated in the header and in the pixel data
    expect_file_error("cut1", Bytes(good.begin(), good.begin() + 140), "truncated");
    expect_file_error("cut2", Bytes(good.begin(), good.end() - 1),
                      "element (7FE0,0010) at byte " + std::to_string(good.size() - 24 - 12) +
                          " has length 24, more than the 23 bytes left in the file (truncated file?)");
  }
}

// ---- the parser on damaged bytes ------------------------------------------------

// Every prefix of a file, and many corrupted copies: the parser and the
// decoder either succeed or throw InputError; they never read outside the
// buffer (the sanitizer build checks that) or loop.
TEST(DicomParser, PrefixesAndCorruptions) {
  std::vector<Bytes> files;
  for (const char* syntax : {test::kImplicitLittleUid, test::kExplicitLittleUid, test::kExplicitBigUid}) {
    TestSlice s = oblique_slice(2, syntax);
    s.with_sequences = true;
    files.push_back(test::encode_slice(s));
    // Enhanced (both length styles) and RT dose multi-frame files.
    for (bool defined : {false, true}) {
      test::MultiFrameOptions o;
      o.defined_lengths = defined;
      o.order = {1, 0, 2};
      std::vector<TestSlice> frames = oblique_frames(syntax);
      frames.resize(3);
      files.push_back(test::encode_multi_frame(frames, o));
      o.geometry = test::FrameGeometry::grid_offsets;
      files.push_back(test::encode_multi_frame(frames, o));
    }
  }
  auto attempt = [](Bytes bytes) {
    try {
      const detail::DicomSlice h = detail::parse_dicom(bytes.data(), bytes.size(), "f.dcm");
      if (h.has_pixel_data) {
        const detail::DicomFrames frames = detail::split_dicom_frames(h, bytes.data(), bytes.size());
        EXPECT_EQ(frames.frames.size(), std::size_t(h.number_of_frames));
        std::vector<float> out(std::size_t(h.rows) * h.columns);
        for (const detail::DicomSlice& frame : frames.frames)
          detail::decode_dicom_pixels(frame, bytes.data(), bytes.size(), out.data(), "f.dcm");
      }
      return true;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("f.dcm: ", 0), 0u) << e.what();
      return false;
    }
  };
  for (const Bytes& file : files) {
    ASSERT_TRUE(attempt(file));
    std::size_t parsed_prefixes = 0;
    for (std::size_t n = 0; n < file.size(); ++n) parsed_prefixes += attempt(Bytes(file.begin(), file.begin() + std::ptrdiff_t(n)));
    // A prefix that stops before the pixel data has no image and parses; one
    // that cuts the pixel data fails: so fewer prefixes than bytes parse.
    EXPECT_LT(parsed_prefixes, file.size());
    std::mt19937 rng(7);
    for (int trial = 0; trial < 2000; ++trial) {
      Bytes bad = file;
      const int flips = 1 + int(rng() % 4);
      for (int f = 0; f < flips; ++f) bad[132 + rng() % (bad.size() - 132)] = std::uint8_t(rng());
      attempt(bad);
    }
  }
}

}  // namespace
