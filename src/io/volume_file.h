#pragma once
// Checks and byte access shared by the volume readers (internal to the io
// layer). Every failure throws InputError "<source>: <problem>".
#include "isomesh/core/grid_geometry.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/float_sample.h"


#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <string_view>

namespace isomesh::detail {


// Deflate expands data at most this many times (zlib's technical notes:
// 1032:1), so compressed data of n bytes cannot hold more than 1032 n.
inline constexpr std::uint64_t kMaxDeflateRatio = 1032;

// Volumes larger than this many samples (256 GiB of float32) are refused.
inline constexpr std::uint64_t kMaxVolumeSamples = std::uint64_t(1) << 36;

[[noreturn]] void fail(const std::filesystem::path& source, const std::string& problem);

// A piece of a file shown in a message: printable, quoted, at most 40 characters.
std::string shown(std::string_view text);

// The size of a regular file. `what` prefixes the problem ("" for the file
// given, "data file X: " for a detached one): no such file, is a directory,
// not a regular file, cannot access.
std::uint64_t regular_file_size(const std::filesystem::path& file, const std::filesystem::path& source,
                                const std::string& what = "");

// nx * ny * nz, each at least 1, the product at most kMaxVolumeSamples;
// `field` names where the dims came from ("DimSize", "dim[1..3]").
std::uint64_t checked_sample_count(const std::array<std::uint64_t, 3>& dims, const std::filesystem::path& source,
                                   const std::string& field);

// Bytes [offset, offset + count) of a file; short reads fail.
std::string read_file_bytes(const std::filesystem::path& file, std::uint64_t offset, std::size_t count,
                            const std::filesystem::path& source);

// True if the file has gzip's magic bytes at `offset`.
bool has_gzip_magic(const std::filesystem::path& file, std::uint64_t offset);

// Inflates the gzip or zlib stream that starts at `offset` and holds at most
// `compressed_bytes` bytes (UINT64_MAX: to the end of the file), and returns
// how many decompressed bytes it holds, counting no further than `enough`
// (nothing is kept). Corrupt data fails with "<what>corrupt gzip data (...)"
// (or zlib). The first `prefix_bytes` decompressed bytes are copied to
// `prefix` if given.
struct InflateResult {
  std::uint64_t bytes = 0;   // decompressed bytes seen (<= enough unless the stream ended first)
  bool complete = false;     // the stream ended properly within the compressed bytes
};
using InflateSink = std::function<bool(const unsigned char* bytes, std::size_t count)>;
InflateResult inflate_count(const std::filesystem::path& file, std::uint64_t offset, std::uint64_t compressed_bytes,
                            std::uint64_t enough, const std::filesystem::path& source, const std::string& what,
                            std::string* prefix = nullptr, std::size_t prefix_bytes = 0);
// The same pass, handing each piece of decompressed bytes to `sink`, which
// returns false when it needs no more (the pass then stops).
InflateResult inflate_file(const std::filesystem::path& file, std::uint64_t offset, std::uint64_t compressed_bytes,
                           std::uint64_t enough, const std::filesystem::path& source, const std::string& what,
                           const InflateSink& sink);

// A volume of this geometry, its samples not yet written (the reader writes
// every one), or "not enough memory for N samples".
DenseVolume allocate_volume(const GridGeometry& geometry, const std::filesystem::path& source);

}  // namespace isomesh::detail
