// Raw volumes: every sample type in both byte orders, header skip, geometry
// from the layout, and files whose size is not exactly header + samples.
#include "volume_test_util.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace isomesh::test {
namespace {

using Raw = VolumeFiles;

RawLayout layout(Index nx, Index ny, Index nz, RawSampleType type, ByteOrder order = ByteOrder::little) {
  RawLayout l;
  l.dims = {nx, ny, nz};
  l.type = type;
  l.byte_order = order;
  return l;
}

ReadOptions with(const RawLayout& l) {
  ReadOptions o;
  o.raw = l;
  return o;
}

template <class T>
void check_type(const Raw& t, RawSampleType type, const std::vector<T>& values) {
  for (ByteOrder order : {ByteOrder::little, ByteOrder::big}) {
    SCOPED_TRACE(std::string(to_string(type)) + (order == ByteOrder::big ? " big" : " little"));
    const fs::path p = t.file(std::string(to_string(type)) + ".raw",
                              bytes_of(values, order == ByteOrder::big ? std::endian::big : std::endian::little));
    VolumeInfo info;
    const DenseVolume v = read_volume(p, with(layout(Index(values.size()), 1, 1, type, order)), &info);
    ASSERT_EQ(v.size(), values.size());
    for (std::size_t n = 0; n < values.size(); ++n) EXPECT_EQ(v.data()[n], static_cast<float>(values[n])) << n;
    // At the stored type: 8- and 16-bit integers kept as stored (swapped into
    // native order), each reading as the float above.
    const SampleVolume s = read_volume_samples(p, with(layout(Index(values.size()), 1, 1, type, order)));
    const bool kept = std::is_integral_v<T> && sizeof(T) <= 2;
    ASSERT_EQ(s.is_float(), !kept);
    if (kept) {
      EXPECT_EQ(std::memcmp(s.stored_data(), values.data(), values.size() * sizeof(T)), 0);
      for (std::size_t n = 0; n < values.size(); ++n) EXPECT_EQ(s.value(Index(n), 0, 0), static_cast<float>(values[n])) << n;
    }
    EXPECT_EQ(info.format, "raw");
    EXPECT_EQ(info.sample_type, to_string(type));
    ASSERT_EQ(info.files.size(), 1u);
    EXPECT_EQ(info.files[0], p);
  }
}

TEST_F(Raw, EveryTypeInBothByteOrders) {
  check_type<std::uint8_t>(*this, RawSampleType::uint8, {0, 1, 127, 128, 255});
  check_type<std::int8_t>(*this, RawSampleType::int8, {-128, -1, 0, 1, 127});
  check_type<std::uint16_t>(*this, RawSampleType::uint16, {0, 1, 258, 40000, 65535});
  check_type<std::int16_t>(*this, RawSampleType::int16, {-32768, -1024, 0, 300, 32767});
  check_type<std::uint32_t>(*this, RawSampleType::uint32, {0, 1, 70000, 16777216, 4294967295u});
  check_type<std::int32_t>(*this, RawSampleType::int32, {-2147483647 - 1, -5, 0, 8000000, 2147483647});
  check_type<float>(*this, RawSampleType::float32, {-1.5f, 0.0f, 3.25f, 1e30f, std::numeric_limits<float>::denorm_min()});
  check_type<double>(*this, RawSampleType::float64, {-2.5, 0.1, 1e300, -1e-300, 123456.789});
}

// float64 beyond float's range reads as infinity with its sign.
TEST_F(Raw, Float64BeyondFloatRangeIsInfinity) {
  const fs::path p = file("big.raw", bytes_of(std::vector<double>{1e300, -1e300, 3.5e38, -3.5e38, 3.4e38}, std::endian::little));
  const DenseVolume v = read_volume(p, with(layout(5, 1, 1, RawSampleType::float64)));
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(v.data()[0], inf);
  EXPECT_EQ(v.data()[1], -inf);
  EXPECT_EQ(v.data()[2], inf);
  EXPECT_EQ(v.data()[3], -inf);
  EXPECT_EQ(v.data()[4], 3.4e38f);
}

TEST_F(Raw, NamesOfTypes) {
  for (const char* name : {"uint8", "int8", "uint16", "int16", "uint32", "int32", "float32", "float64"}) {
    const auto t = raw_sample_type_from_name(name);
    ASSERT_TRUE(t) << name;
    EXPECT_STREQ(to_string(*t), name);
  }
  EXPECT_FALSE(raw_sample_type_from_name("float"));
  EXPECT_FALSE(raw_sample_type_from_name("int64"));
  EXPECT_EQ(sample_bytes(RawSampleType::float64), 8u);
  EXPECT_EQ(sample_bytes(RawSampleType::int16), 2u);
}

TEST_F(Raw, HeaderSkipGeometryAndLayoutOrder) {
  std::vector<std::int16_t> values(4 * 3 * 2);
  for (std::size_t n = 0; n < values.size(); ++n) values[n] = std::int16_t(int(n) * 10 - 100);
  const fs::path p = file("scan.img", "HEADER!!" + bytes_of(values, std::endian::big));
  RawLayout l = layout(4, 3, 2, RawSampleType::int16, ByteOrder::big);
  l.header_bytes = 8;
  l.spacing = Vec3(0.5, 0.75, 2.5);
  l.origin = Vec3(-10, 20, 1e6);
  VolumeInfo info;
  const DenseVolume v = read_volume(p, with(l), &info);  // any extension, given a layout
  EXPECT_EQ(v.dims(), (Index3{4, 3, 2}));
  EXPECT_EQ(v.geometry().spacing, l.spacing);
  EXPECT_EQ(v.geometry().origin, l.origin);
  EXPECT_TRUE(v.geometry().axis_aligned());
  EXPECT_EQ(v.at(3, 2, 1), float(23 * 10 - 100));  // x fastest: 3 + 4 (2 + 3 * 1) = 23
  EXPECT_EQ(v.at(1, 0, 1), float(13 * 10 - 100));
  ASSERT_EQ(info.notes.size(), 1u);
  EXPECT_EQ(info.notes[0], "layout as given: 4 x 3 x 2 int16, big-endian, header 8 bytes");
}

TEST_F(Raw, SizeMustBeExactlyHeaderPlusSamples) {
  const RawLayout l = layout(4, 4, 2, RawSampleType::uint16);  // 64 bytes
  expect_error(file("short.raw", Bytes(60, '\0')), "file is 60 bytes, expected 64 (header 0 + 4 x 4 x 2 uint16 samples of 2 bytes): 4 bytes short", with(l));
  expect_error(file("long.raw", Bytes(65, '\0')), "file is 65 bytes, expected 64 (header 0 + 4 x 4 x 2 uint16 samples of 2 bytes): 1 bytes too many", with(l));
  RawLayout h = l;
  h.header_bytes = 100;
  expect_error(file("header.raw", Bytes(64, '\0')), "expected 164 (header 100 + 4 x 4 x 2", with(h));
  expect_error(file("empty.raw", ""), "empty file, expected 64", with(l));
  const RawLayout one = layout(3, 1, 1, RawSampleType::uint8);
  expect_error(file("one.raw", Bytes(4, '\0')), "expected 3 (header 0 + 3 x 1 x 1 uint8 samples of 1 byte)", with(one));
}

TEST_F(Raw, BadLayoutsAndFiles) {
  const fs::path p = file("v.raw", Bytes(8, '\0'));
  expect_error(p, "raw dims 0 x 2 x 2: every size must be at least 1", with(layout(0, 2, 2, RawSampleType::uint8)));
  expect_error(p, "raw dims 2 x -2 x 2", with(layout(2, -2, 2, RawSampleType::uint8)));
  expect_error(p, "is more than 2^36 samples", with(layout(1 << 20, 1 << 20, 1 << 20, RawSampleType::uint8)));
  expect_error(p, "is more than 2^36 samples",
               with(layout(std::numeric_limits<Index>::max(), std::numeric_limits<Index>::max(), 2, RawSampleType::float64)));
  RawLayout s = layout(2, 2, 2, RawSampleType::uint8);
  s.spacing = Vec3(1, 0, 1);
  expect_error(p, "raw spacing must be positive and finite", with(s));
  expect_error(path("missing.raw"), "no such file", with(layout(2, 2, 2, RawSampleType::uint8)));
  fs::create_directories(path("folder.raw"));
  expect_error(path("folder.raw"), "is a directory", with(layout(2, 2, 2, RawSampleType::uint8)));
  // A .raw file without a layout.
  expect_error(p, "a raw volume needs its layout");
  expect_error(file("v.bin", Bytes(8, '\0')), "a raw volume needs its layout");
}

}  // namespace
}  // namespace isomesh::test
