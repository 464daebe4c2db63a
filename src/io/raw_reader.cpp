// Headerless raw volumes: the layout comes from the caller, and the file must
// hold exactly the header plus the samples, so that a wrong layout is caught
// instead of meshed.
#include "volume_formats.h"
#include "volume_file.h"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <system_error>
#include <type_traits>
#include <vector>

namespace isomesh {

std::optional<RawSampleType> raw_sample_type_from_name(std::string_view name) {
  static const std::pair<const char*, RawSampleType> names[] = {
      {"uint8", RawSampleType::uint8},     {"int8", RawSampleType::int8},     {"uint16", RawSampleType::uint16},
      {"int16", RawSampleType::int16},     {"uint32", RawSampleType::uint32}, {"int32", RawSampleType::int32},
      {"float32", RawSampleType::float32}, {"float64", RawSampleType::float64},
  };
  for (const auto& [text, type] : names) {
    if (name == text) return type;
  }
  return std::nullopt;
}

const char* to_string(RawSampleType type) {
  switch (type) {
    case RawSampleType::uint8: return "uint8";
    case RawSampleType::int8: return "int8";
    case RawSampleType::uint16: return "uint16";
    case RawSampleType::int16: return "int16";
    case RawSampleType::uint32: return "uint32";
    case RawSampleType::int32: return "int32";
    case RawSampleType::float32: return "float32";
    case RawSampleType::float64: return "float64";
  }
  return "?";
}

std::size_t sample_bytes(RawSampleType type) {
  switch (type) {
    case RawSampleType::uint8:
    case RawSampleType::int8: return 1;
    case RawSampleType::uint16:
    case RawSampleType::int16: return 2;
    case RawSampleType::uint32:
    case RawSampleType::int32:
    case RawSampleType::float32: return 4;
    case RawSampleType::float64: return 8;
  }
  return 0;
}

namespace detail {
namespace fs = std::filesystem;
namespace {

// value = slope * stored + intercept, computed in double from the stored
// value (an int32 above 2^24 is scaled before it is rounded to float);
// beyond float's range, infinity.
template <class T>
void decode(const unsigned char* in, std::size_t count, bool swap, double slope, double intercept, float* out) {
  const bool plain = slope == 1.0 && intercept == 0.0;
  for (std::size_t n = 0; n < count; ++n) {
    unsigned char b[sizeof(T)];
    std::memcpy(b, in + n * sizeof(T), sizeof(T));
    if (swap) {
      for (std::size_t x = 0; x < sizeof(T) / 2; ++x) std::swap(b[x], b[sizeof(T) - 1 - x]);
    }
    T v;
    std::memcpy(&v, b, sizeof(T));
    if constexpr (std::is_same_v<T, double>) {
      out[n] = to_float_sample(plain ? v : slope * v + intercept);
    } else {
      out[n] = plain ? static_cast<float>(v) : to_float_sample(slope * static_cast<double>(v) + intercept);
    }
  }
}

void decode(RawSampleType type, const unsigned char* in, std::size_t count, bool swap, double slope, double intercept, float* out) {
  switch (type) {
    case RawSampleType::uint8: return decode<std::uint8_t>(in, count, false, slope, intercept, out);
    case RawSampleType::int8: return decode<std::int8_t>(in, count, false, slope, intercept, out);
    case RawSampleType::uint16: return decode<std::uint16_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::int16: return decode<std::int16_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::uint32: return decode<std::uint32_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::int32: return decode<std::int32_t>(in, count, swap, slope, intercept, out);
    case RawSampleType::float32: return decode<float>(in, count, swap, slope, intercept, out);
    case RawSampleType::float64: return decode<double>(in, count, swap, slope, intercept, out);
  }
}

}  // namespace

void read_samples(const fs::path& path, std::uint64_t offset, RawSampleType type, bool swap, std::uint64_t samples, double slope,
                  double intercept, float* out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open (" + std::generic_category().message(errno) + ")");
  in.seekg(std::streamoff(offset));
  const std::size_t size = sample_bytes(type);
  constexpr std::size_t kChunkSamples = std::size_t(1) << 16;
  std::vector<unsigned char> buffer(kChunkSamples * size);
  for (std::uint64_t first = 0; first < samples; first += kChunkSamples) {
    const auto count = std::size_t(std::min<std::uint64_t>(kChunkSamples, samples - first));
    in.read(reinterpret_cast<char*>(buffer.data()), std::streamsize(count * size));
    if (std::size_t(in.gcount()) != count * size) fail(path, "read failed at sample " + std::to_string(first));
    decode(type, buffer.data(), count, swap, slope, intercept, out + first);
  }
}

DenseVolume read_raw(const fs::path& path, const RawLayout& layout, VolumeInfo& info) {
  info = {};
  info.format = "raw";
  info.sample_type = to_string(layout.type);
  info.files = {path};

  for (std::size_t a = 0; a < 3; ++a) {
    if (layout.dims[a] <= 0) {
      fail(path, "raw dims " + std::to_string(layout.dims[0]) + " x " + std::to_string(layout.dims[1]) + " x " +
                     std::to_string(layout.dims[2]) + ": every size must be at least 1");
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (!(layout.spacing[a] > 0.0) || !std::isfinite(layout.spacing[a])) fail(path, "raw spacing must be positive and finite");
    if (!std::isfinite(layout.origin[a])) fail(path, "raw origin must be finite");
  }
  const std::uint64_t samples =
      checked_sample_count({std::uint64_t(layout.dims[0]), std::uint64_t(layout.dims[1]), std::uint64_t(layout.dims[2])},
                           path, "raw dims");
  const std::size_t size = sample_bytes(layout.type);
  const std::uint64_t data_bytes = samples * size;  // < 2^39
  if (layout.header_bytes > (std::uint64_t(1) << 62)) fail(path, "raw header of " + std::to_string(layout.header_bytes) + " bytes is too large");
  const std::uint64_t expected = layout.header_bytes + data_bytes;

  const std::uint64_t file_size = regular_file_size(path, path);
  if (file_size != expected) {
    const std::string layout_text = "header " + std::to_string(layout.header_bytes) + " + " +
                                    std::to_string(layout.dims[0]) + " x " + std::to_string(layout.dims[1]) + " x " +
                                    std::to_string(layout.dims[2]) + " " + to_string(layout.type) + " samples of " +
                                    std::to_string(size) + (size == 1 ? " byte" : " bytes");
    const std::string start = file_size == 0 ? "empty file" : "file is " + std::to_string(file_size) + " bytes";
    fail(path, start + ", expected " + std::to_string(expected) + " (" + layout_text + "): " +
                   (file_size < expected ? std::to_string(expected - file_size) + " bytes short"
                                         : std::to_string(file_size - expected) + " bytes too many"));
  }

  GridGeometry g;
  g.dims = layout.dims;
  g.spacing = layout.spacing;
  g.origin = layout.origin;
  DenseVolume volume = allocate_volume(g, path);

  const bool swap = size > 1 && (layout.byte_order == ByteOrder::big) != (std::endian::native == std::endian::big);
  read_samples(path, layout.header_bytes, layout.type, swap, samples, 1.0, 0.0, volume.data());
  info.notes.push_back("layout as given: " + std::to_string(layout.dims[0]) + " x " + std::to_string(layout.dims[1]) +
                       " x " + std::to_string(layout.dims[2]) + " " + to_string(layout.type) + ", " +
                       (size == 1 ? std::string("one byte") : layout.byte_order == ByteOrder::big ? "big-endian" : "little-endian") +
                       ", header " + std::to_string(layout.header_bytes) + " bytes");
  return volume;
}

}  // namespace detail
}  // namespace isomesh
