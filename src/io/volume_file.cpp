#include "volume_file.h"

#include "isomesh/core/error.h"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <limits>
#include <new>
#include <system_error>
#include <vector>

namespace isomesh::detail {
namespace fs = std::filesystem;

void fail(const fs::path& source, const std::string& problem) { throw InputError(source.string() + ": " + problem); }

std::string shown(std::string_view text) {
  std::string out = "'";
  for (char c : text.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  if (text.size() > 40) out += "...";
  return out + "'";
}

std::uint64_t regular_file_size(const fs::path& file, const fs::path& source, const std::string& what) {
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);
  if (ec || !fs::exists(st)) {
    if (ec && ec != std::errc::no_such_file_or_directory) fail(source, what + "cannot access (" + ec.message() + ")");
    fail(source, what + "no such file");
  }
  if (fs::is_directory(st)) fail(source, what + "is a directory");
  if (!fs::is_regular_file(st)) fail(source, what + "not a regular file");
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) fail(source, what + "cannot access (" + ec.message() + ")");
  // Readable? (Permissions are checked by opening, not by mode bits.)
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(source, what + "cannot open (" + std::generic_category().message(errno) + ")");
  return std::uint64_t(size);
}

std::uint64_t checked_sample_count(const std::array<std::uint64_t, 3>& dims, const fs::path& source,
                                   const std::string& field) {
  std::uint64_t samples = 1;
  for (std::size_t a = 0; a < 3; ++a) {
    if (dims[a] == 0) fail(source, field + ": axis " + std::to_string(a) + " has size 0");
    if (dims[a] > kMaxVolumeSamples || samples > kMaxVolumeSamples / dims[a]) {
      fail(source, field + ": " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                       std::to_string(dims[2]) + " is more than 2^36 samples");
    }
    samples *= dims[a];
  }
  return samples;
}

std::string read_file_bytes(const fs::path& file, std::uint64_t offset, std::size_t count, const fs::path& source) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(source, "cannot open (" + std::generic_category().message(errno) + ")");
  in.seekg(std::streamoff(offset));
  std::string bytes(count, '\0');
  in.read(bytes.data(), std::streamsize(count));
  if (std::size_t(in.gcount()) != count) {
    fail(source, "expected " + std::to_string(count) + " bytes at offset " + std::to_string(offset) + ", found " +
                     std::to_string(in.gcount()));
  }
  return bytes;
}

bool has_gzip_magic(const fs::path& file, std::uint64_t offset) {
  std::ifstream in(file, std::ios::binary);
  in.seekg(std::streamoff(offset));
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  return in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

InflateResult inflate_count(const fs::path& file, std::uint64_t offset, std::uint64_t compressed_bytes,
                            std::uint64_t enough, const fs::path& source, const std::string& what, std::string* prefix,
                            std::size_t prefix_bytes) {
  if (prefix) prefix->clear();
  return inflate_file(file, offset, compressed_bytes, enough, source, what, [&](const unsigned char* p, std::size_t n) {
    if (prefix && prefix->size() < prefix_bytes)
      prefix->append(reinterpret_cast<const char*>(p), std::min(n, prefix_bytes - prefix->size()));
    return true;
  });
}

InflateResult inflate_file(const fs::path& file, std::uint64_t offset, std::uint64_t compressed_bytes, std::uint64_t enough,
                           const fs::path& source, const std::string& what, const InflateSink& sink) {
  constexpr std::size_t kChunk = std::size_t(1) << 18;
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(source, what + "cannot open (" + std::generic_category().message(errno) + ")");
  in.seekg(std::streamoff(offset));

  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw std::runtime_error("zlib: inflateInit2 failed");  // gzip or zlib
  struct End {
    z_stream* zs;
    ~End() { inflateEnd(zs); }
  } end{&zs};

  const bool gzip = has_gzip_magic(file, offset);
  const std::string kind = gzip ? "gzip" : "zlib";
  std::vector<unsigned char> input(kChunk), output(kChunk);
  std::uint64_t left = compressed_bytes;
  InflateResult result;
  for (;;) {
    if (zs.avail_in == 0) {
      const auto want = std::size_t(std::min<std::uint64_t>(input.size(), left));
      in.read(reinterpret_cast<char*>(input.data()), std::streamsize(want));
      const auto got = std::size_t(in.gcount());
      left -= got;
      zs.next_in = input.data();
      zs.avail_in = uInt(got);
      if (got == 0) return result;  // the data ends before the stream does
    }
    zs.next_out = output.data();
    zs.avail_out = uInt(output.size());
    const int ret = inflate(&zs, Z_NO_FLUSH);
    if (ret == Z_DATA_ERROR || ret == Z_NEED_DICT || ret == Z_STREAM_ERROR) {
      fail(source, what + "corrupt " + kind + " data (" + (zs.msg ? zs.msg : "invalid stream") + ")");
    }
    if (ret == Z_MEM_ERROR) fail(source, what + "out of memory while inflating " + kind + " data");
    const std::size_t have = output.size() - zs.avail_out;
    result.bytes += have;
    if (have > 0 && !sink(output.data(), have)) return result;
    if (ret == Z_STREAM_END) {
      // Another gzip member may follow (as gzip -c a b > c makes); zlib
      // streams end here.
      if (!gzip) {
        result.complete = true;
        return result;
      }
      if (zs.avail_in == 0) {
        const auto want = std::size_t(std::min<std::uint64_t>(input.size(), left));
        in.read(reinterpret_cast<char*>(input.data()), std::streamsize(want));
        const auto got = std::size_t(in.gcount());
        left -= got;
        zs.next_in = input.data();
        zs.avail_in = uInt(got);
      }
      if (zs.avail_in < 2 || zs.next_in[0] != 0x1f || zs.next_in[1] != 0x8b) {
        result.complete = true;  // trailing bytes that are not a gzip member are ignored, as gzip does
        return result;
      }
      if (inflateReset(&zs) != Z_OK) fail(source, what + "corrupt gzip data");
    }
    if (result.bytes >= enough) return result;
  }
}

DenseVolume allocate_volume(const GridGeometry& geometry, const fs::path& source) {
  try {
    return DenseVolume(geometry, DenseVolume::Uninitialized{});
  } catch (const std::bad_alloc&) {
    fail(source, "not enough memory for " + std::to_string(geometry.sample_count()) + " samples");
  } catch (const std::length_error&) {
    fail(source, "not enough memory for " + std::to_string(geometry.sample_count()) + " samples");
  }
}

}  // namespace isomesh::detail
