// Headerless raw volumes: the layout comes from the caller, and the file must
// hold exactly the header plus the samples, so that a wrong layout is caught
// instead of meshed.
#include "sample_decoding.h"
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

namespace detail {
namespace fs = std::filesystem;
SamplePlace raw_sample_place(const fs::path& path, const RawLayout& layout, VolumeInfo& info) {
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

  SamplePlace place;
  place.file = path;
  place.offset = layout.header_bytes;
  place.type = layout.type;
  place.swap = size > 1 && (layout.byte_order == ByteOrder::big) != (std::endian::native == std::endian::big);
  place.geometry.dims = layout.dims;
  place.geometry.spacing = layout.spacing;
  place.geometry.origin = layout.origin;
  info.notes.push_back("layout as given: " + std::to_string(layout.dims[0]) + " x " + std::to_string(layout.dims[1]) +
                       " x " + std::to_string(layout.dims[2]) + " " + to_string(layout.type) + ", " +
                       (size == 1 ? std::string("one byte") : layout.byte_order == ByteOrder::big ? "big-endian" : "little-endian") +
                       ", header " + std::to_string(layout.header_bytes) + " bytes");
  return place;
}

SampleVolume read_raw(const fs::path& path, const RawLayout& layout, VolumeInfo& info, const ProgressCallback& progress) {
  const SamplePlace place = raw_sample_place(path, layout, info);
  SampleVolume volume = allocate_samples(place.geometry, layout.type, 1.0, 0.0, path);
  read_samples(path, place.offset, layout.type, place.swap, volume.size(), 1.0, 0.0, volume, &progress);
  return volume;
}

}  // namespace detail
}  // namespace isomesh
