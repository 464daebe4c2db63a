#include "dicom_deflate.h"

#include "dicom_parser.h"

#include "isomesh/core/error.h"

#include <zlib.h>

#include <algorithm>
#include <climits>

namespace isomesh::detail {
namespace {

// A bound on the inflated data set: deflate reaches about 1000:1 on runs of
// zeros, so a small hostile file could otherwise ask for any amount.
constexpr std::uint64_t kMaxInflated = std::uint64_t(4) << 30;

}  // namespace

std::vector<std::uint8_t> inflate_dicom_data_set(const std::vector<std::uint8_t>& bytes, const std::string& source) {
  const std::size_t start = dicom_data_set_offset(bytes.data(), bytes.size(), source);
  std::vector<std::uint8_t> out(bytes.begin(), bytes.begin() + std::ptrdiff_t(start));
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) throw InputError(source + ": zlib could not start inflating");
  const std::uint8_t* in = bytes.data() + start;
  std::size_t in_left = bytes.size() - start;
  std::vector<std::uint8_t> chunk(std::size_t(1) << 20);
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    if (z.avail_in == 0 && in_left > 0) {
      const std::size_t n = std::min<std::size_t>(in_left, UINT_MAX);
      z.next_in = const_cast<Bytef*>(in);
      z.avail_in = uInt(n);
      in += n;
      in_left -= n;
    }
    z.next_out = chunk.data();
    z.avail_out = uInt(chunk.size());
    status = inflate(&z, Z_NO_FLUSH);
    const std::size_t made = chunk.size() - z.avail_out;
    if (status != Z_OK && status != Z_STREAM_END && !(status == Z_BUF_ERROR && made > 0)) {
      const std::string why = z.msg ? z.msg : (status == Z_BUF_ERROR ? "the stream is cut short" : "damaged stream");
      inflateEnd(&z);
      throw InputError(source + ": the deflated data set cannot be inflated (" + why + ")");
    }
    if (out.size() - start + made > kMaxInflated) {
      inflateEnd(&z);
      throw InputError(source + ": the deflated data set inflates to more than 4 GiB");
    }
    out.insert(out.end(), chunk.begin(), chunk.begin() + std::ptrdiff_t(made));
    if (status == Z_BUF_ERROR && made == 0 && z.avail_in == 0 && in_left == 0) {
      inflateEnd(&z);
      throw InputError(source + ": the deflated data set cannot be inflated (the stream is cut short)");
    }
  }
  inflateEnd(&z);
  return out;
}

}  // namespace isomesh::detail
