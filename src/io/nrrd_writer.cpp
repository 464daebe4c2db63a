// NRRD writer: float32, little endian, raw or gzip, geometry exact.
#include "isomesh/io/nrrd.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"

#include <zlib.h>

#include <bit>
#include <charconv>
#include <cstring>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace isomesh {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kChunk = std::size_t(1) << 18;  // bytes

// Shortest text that reads back as the same double.
std::string number(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (ec != std::errc()) return "nan";
  return std::string(buffer, end);
}

// Little-endian float32 bytes of samples [first, first + count).
void little_endian_bytes(const float* samples, std::size_t count, unsigned char* out) {
  std::memcpy(out, samples, count * sizeof(float));
  if constexpr (std::endian::native == std::endian::big) {
    for (std::size_t i = 0; i < count; ++i) {
      std::uint32_t u;
      std::memcpy(&u, out + 4 * i, 4);
      u = __builtin_bswap32(u);
      std::memcpy(out + 4 * i, &u, 4);
    }
  }
}

void write_data_raw(std::ostream& out, const DenseVolume& volume) {
  std::vector<unsigned char> bytes(kChunk);
  const std::size_t per_chunk = kChunk / sizeof(float);
  for (std::size_t first = 0; first < volume.size() && out; first += per_chunk) {
    const std::size_t count = std::min(per_chunk, volume.size() - first);
    little_endian_bytes(volume.data() + first, count, bytes.data());
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(count * sizeof(float)));
  }
}

void write_data_gzip(std::ostream& out, const DenseVolume& volume) {
  z_stream zs{};
  // Level 1: float samples gain little from harder work, and volumes are large.
  if (deflateInit2(&zs, 1, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("zlib: deflateInit2 failed");
  }
  struct End {
    z_stream* zs;
    ~End() { deflateEnd(zs); }
  } end{&zs};

  std::vector<unsigned char> input(kChunk), output(kChunk);
  const std::size_t per_chunk = kChunk / sizeof(float);
  std::size_t first = 0;
  int flush = Z_NO_FLUSH;
  do {
    const std::size_t count = std::min(per_chunk, volume.size() - first);
    little_endian_bytes(volume.data() + first, count, input.data());
    first += count;
    flush = first == volume.size() ? Z_FINISH : Z_NO_FLUSH;
    zs.next_in = input.data();
    zs.avail_in = uInt(count * sizeof(float));
    do {
      zs.next_out = output.data();
      zs.avail_out = uInt(output.size());
      if (deflate(&zs, flush) == Z_STREAM_ERROR) throw std::runtime_error("zlib: deflate failed");
      out.write(reinterpret_cast<const char*>(output.data()), std::streamsize(output.size() - zs.avail_out));
    } while (zs.avail_out == 0 && out);
  } while (flush != Z_FINISH && out);
}

}  // namespace

void write_nrrd(std::ostream& out, const DenseVolume& volume, NrrdEncoding encoding) {
  const GridGeometry& g = volume.geometry();
  if (g.empty() || volume.size() == 0) throw std::invalid_argument("write_nrrd: empty volume");
  std::string h;
  h += "NRRD0004\n";
  h += "# Complete NRRD file format specification at:\n";
  h += "# http://teem.sourceforge.net/nrrd/format.html\n";
  h += "# written by isomesh\n";
  h += "type: float\n";
  h += "dimension: 3\n";
  h += "space: 3D-right-handed\n";
  h += "sizes: " + std::to_string(g.nx()) + " " + std::to_string(g.ny()) + " " + std::to_string(g.nz()) + "\n";
  h += "space directions:";
  for (int a = 0; a < 3; ++a) {
    // Column a of the axes, scaled by the spacing: one sample step along axis a in world space.
    const Vec3 step = g.axes[a] * g.spacing[a];
    h += " (" + number(step.x) + "," + number(step.y) + "," + number(step.z) + ")";
  }
  h += "\n";
  h += "space origin: (" + number(g.origin.x) + "," + number(g.origin.y) + "," + number(g.origin.z) + ")\n";
  h += "endian: little\n";
  h += std::string("encoding: ") + (encoding == NrrdEncoding::gzip ? "gzip" : "raw") + "\n";
  h += "\n";
  out.write(h.data(), std::streamsize(h.size()));
  if (encoding == NrrdEncoding::gzip) {
    write_data_gzip(out, volume);
  } else {
    write_data_raw(out, volume);
  }
}

void write_nrrd(const fs::path& path, const DenseVolume& volume, NrrdEncoding encoding) {
  if (volume.geometry().empty() || volume.size() == 0) throw std::invalid_argument("write_nrrd: empty volume");
  OutputFile out(path);
  write_nrrd(out.stream(), volume, encoding);
  out.commit();
}

}  // namespace isomesh
