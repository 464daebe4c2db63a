// INRIMAGE reader: the header and the data size are checked here (see
// inrimage_header.cpp), then CGAL's ImageIO reads the file and swaps bytes,
// and the samples are converted once to float32.
#include "isomesh/io/inrimage.h"

#include "volume_file.h"

#include "isomesh/core/error.h"

#include <CGAL/ImageIO.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

// CGAL's ImageIO reads .inr.gz through zlib only when built with it; the
// CGAL::CGAL_ImageIO target defines this when zlib is found.
#ifndef CGAL_USE_ZLIB
#error "CGAL's ImageIO without zlib cannot read .inr.gz: link CGAL::CGAL_ImageIO with zlib installed"
#endif

namespace isomesh {
namespace fs = std::filesystem;
using detail::InrHeader;

namespace {

constexpr std::size_t kChunk = std::size_t(1) << 18;

using detail::fail;
using detail::regular_file_size;

std::ifstream open_file(const fs::path& path, std::uint64_t* size) {
  *size = regular_file_size(path, path, "");
  if (*size == 0) fail(path, "empty file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open (" + std::generic_category().message(errno) + ")");
  return in;
}

// Decodes a gzip file in chunks (several members in a row too, as zlib's
// gzread does; trailing bytes that start no member are ignored, as gzread
// ignores them).
class GzipScan {
 public:
  GzipScan(std::ifstream& in, const fs::path& path) : in_(in), path_(path), input_(kChunk) {
    if (inflateInit2(&zs_, 15 + 16) != Z_OK) throw std::runtime_error("zlib: inflateInit2 failed");
  }
  ~GzipScan() { inflateEnd(&zs_); }
  GzipScan(const GzipScan&) = delete;
  GzipScan& operator=(const GzipScan&) = delete;

  // Up to `max` more decoded bytes into `out` (appended); fewer only at the
  // end of the data. Returns how many.
  std::size_t decode(std::size_t max, std::string* out) {
    std::size_t produced = 0;
    unsigned char buffer[1 << 16];
    while (produced < max && !ended_) {
      if (zs_.avail_in == 0 && !refill()) {
        ended_ = true;
        truncated_ = true;
        break;
      }
      const std::size_t want = std::min<std::size_t>(sizeof buffer, max - produced);
      zs_.next_out = buffer;
      zs_.avail_out = uInt(want);
      const int rc = inflate(&zs_, Z_NO_FLUSH);
      const std::size_t got = want - zs_.avail_out;
      if (out) out->append(reinterpret_cast<const char*>(buffer), got);
      produced += got;
      total_ += got;
      if (rc == Z_STREAM_END) {
        if (!next_member()) ended_ = true;
      } else if (rc == Z_NEED_DICT || rc == Z_DATA_ERROR || rc == Z_MEM_ERROR) {
        fail(path_, std::string("corrupt gzip data (zlib: ") + (zs_.msg ? zs_.msg : "data error") + ")");
      } else if (rc == Z_BUF_ERROR && zs_.avail_in != 0) {
        fail(path_, "corrupt gzip data (zlib made no progress)");
      }
    }
    return produced;
  }

  std::uint64_t total() const { return total_; }
  bool ended() const { return ended_; }
  bool truncated() const { return truncated_; }

 private:
  bool refill() {
    in_.read(reinterpret_cast<char*>(input_.data()), std::streamsize(input_.size()));
    const std::size_t n = std::size_t(in_.gcount());
    if (n == 0) return false;
    zs_.next_in = input_.data();
    zs_.avail_in = uInt(n);
    return true;
  }
  // After a member's end: another member follows if the next bytes are a gzip magic.
  bool next_member() {
    if (zs_.avail_in == 0 && !refill()) return false;
    const int second = zs_.avail_in >= 2 ? zs_.next_in[1] : in_.peek();
    if (zs_.next_in[0] != 0x1f || second != 0x8b) return false;
    return inflateReset(&zs_) == Z_OK;
  }

  std::ifstream& in_;
  const fs::path& path_;
  std::vector<unsigned char> input_;
  z_stream zs_{};
  std::uint64_t total_ = 0;
  bool ended_ = false, truncated_ = false;
};

// The header, checked, and the data size checked against the file.
InrHeader check_file(const fs::path& path, std::vector<std::string>* notes) {
  std::uint64_t file_size = 0;
  std::ifstream in = open_file(path, &file_size);
  unsigned char magic[2] = {0, 0};
  in.read(reinterpret_cast<char*>(magic), 2);
  const bool gzip = in.gcount() == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
  in.clear();
  in.seekg(0);

  if (!gzip) {
    std::string head(std::size_t(std::min<std::uint64_t>(file_size, detail::kInrMaxHeaderBytes)), '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    InrHeader h = detail::parse_inr_header(head, path);
    const std::uint64_t need = h.header_bytes + h.data_bytes();
    if (file_size < need)
      fail(path, "truncated: the header says " + std::to_string(h.data_bytes()) + " data bytes (" +
                     std::to_string(h.dims[0]) + "x" + std::to_string(h.dims[1]) + "x" + std::to_string(h.dims[2]) +
                     " " + h.sample_type() + ") after its " + std::to_string(h.header_bytes) + " bytes; the file has " +
                     std::to_string(file_size - h.header_bytes) + " after it");
    if (file_size > need) notes->push_back(std::to_string(file_size - need) + " bytes after the data ignored");
    return h;
  }

  GzipScan scan(in, path);
  std::string head;
  scan.decode(detail::kInrMaxHeaderBytes, &head);
  const auto truncated = [&] {
    fail(path, "truncated gzip data: the file ends inside the compressed stream (" + std::to_string(scan.total()) +
                   " bytes decoded)");
  };
  if (scan.ended() && scan.truncated()) truncated();
  InrHeader h = detail::parse_inr_header(head, path);
  // Decoded to the end, so that every member's CRC is checked.
  while (!scan.ended()) scan.decode(kChunk, nullptr);
  if (scan.truncated()) truncated();
  const std::uint64_t need = h.header_bytes + h.data_bytes();
  if (scan.total() < need)
    fail(path, "gzip data too short: it decodes to " + std::to_string(scan.total() - h.header_bytes) +
                   " data bytes after the header; the header says " + std::to_string(h.data_bytes()) + " (" +
                   std::to_string(h.dims[0]) + "x" + std::to_string(h.dims[1]) + "x" + std::to_string(h.dims[2]) + " " +
                   h.sample_type() + ")");
  if (scan.total() > need) notes->push_back(std::to_string(scan.total() - need) + " decoded bytes after the data ignored");
  notes->push_back("gzip-compressed");
  return h;
}

template <class T>
float to_float(T v) {
  if constexpr (std::is_same_v<T, double>) {
    // Out of float's range: infinity, explicitly (the cast would be undefined).
    if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max()))
      return std::signbit(v) ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
  }
  return static_cast<float>(v);
}

template <class T>
void convert(const void* data, std::size_t count, float* out) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < count; ++i) {
    T v;
    std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
    out[i] = to_float(v);
  }
}

struct ImageDeleter {
  void operator()(_image* im) const { ::_freeImage(im); }
};

}  // namespace

DenseVolume read_inrimage(const fs::path& path, VolumeInfo* info) {
  std::vector<std::string> notes;
  const InrHeader h = check_file(path, &notes);

  // CGAL's ImageIO keeps its format list in globals and sets the C locale
  // while it parses: one read at a time. A relative name is passed with a
  // folder, since CGAL reads standard input for "-".
  static std::mutex cgal_mutex;
  std::unique_ptr<_image, ImageDeleter> im;
  {
    const std::lock_guard<std::mutex> lock(cgal_mutex);
    const fs::path name = path.is_absolute() ? path : fs::path(".") / path;
    im.reset(::_readImage(name.c_str()));
  }
  if (!im || !im->data) fail(path, "CGAL's ImageIO could not read the file");

  // CGAL read the header checked above; anything else is a bug here.
  const WORD_KIND kind = h.kind == InrHeader::Kind::floating ? WK_FLOAT : WK_FIXED;
  const bool same = im->xdim == std::size_t(h.dims[0]) && im->ydim == std::size_t(h.dims[1]) &&
                    im->zdim == std::size_t(h.dims[2]) && im->vdim == 1 && im->wdim == std::size_t(h.word_bytes) &&
                    im->wordKind == kind &&
                    (kind == WK_FLOAT || im->sign == (h.kind == InrHeader::Kind::signed_fixed ? SGN_SIGNED : SGN_UNSIGNED));
  if (!same) throw std::logic_error(path.string() + ": CGAL's ImageIO read the INRIMAGE header differently from isomesh's check");

  GridGeometry g;
  g.dims = h.dims;
  g.spacing = h.spacing;
  g.origin = h.origin;
  DenseVolume volume(g);
  const std::size_t n = volume.size();
  const void* data = im->data;
  switch (h.kind) {
    case InrHeader::Kind::floating:
      if (h.word_bytes == 4) convert<float>(data, n, volume.data());
      else convert<double>(data, n, volume.data());
      break;
    case InrHeader::Kind::signed_fixed:
      switch (h.word_bytes) {
        case 1: convert<std::int8_t>(data, n, volume.data()); break;
        case 2: convert<std::int16_t>(data, n, volume.data()); break;
        case 4: convert<std::int32_t>(data, n, volume.data()); break;
        default: convert<std::int64_t>(data, n, volume.data()); break;
      }
      break;
    case InrHeader::Kind::unsigned_fixed:
      switch (h.word_bytes) {
        case 1: convert<std::uint8_t>(data, n, volume.data()); break;
        case 2: convert<std::uint16_t>(data, n, volume.data()); break;
        case 4: convert<std::uint32_t>(data, n, volume.data()); break;
        default: convert<std::uint64_t>(data, n, volume.data()); break;
      }
      break;
  }

  if (info) {
    *info = VolumeInfo{};
    info->format = "INRIMAGE";
    info->sample_type = h.sample_type();
    info->files = {path};
    info->notes = h.notes;
    info->notes.insert(info->notes.end(), notes.begin(), notes.end());
  }
  return volume;
}

}  // namespace isomesh
