// The generated inputs of bench/end_to_end.sh: the Colin27 MRI head of the
// data cache resampled (trilinear) onto n^3 samples over its extent, at its
// Otsu threshold (a scan's mesh: 2.3 M triangles at 256^3), or 5-octave
// turbulence (a far busier surface: 6.5 M triangles at 256^3), both from
// bench_volumes.h, stored as uint8 (0..255), int16 (-1000..3000, CT-like)
// and float32, each as raw, NRRD (attached, raw encoding) and NIfTI-1 (.nii).
// Prints one line per file: path, type, n, threshold (the field's threshold
// mapped to the type, rounded for the integer types).
//
//   build/bench/bench_make_volumes OUTDIR N [head|turbulence]
#include "bench_volumes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace isomesh;

namespace {

struct Type {
  const char* name;       // as in --raw-type
  const char* nrrd_name;  // NRRD's type field
  int nifti_code;         // NIfTI-1 datatype
  int bytes;
  double lo, hi;          // the field's range maps to [lo, hi]; 0, 0 keeps the values
};

void write_bytes(const std::filesystem::path& path, const std::string& header, const std::vector<char>& body) {
  std::ofstream out(path, std::ios::binary);
  out.write(header.data(), std::streamsize(header.size()));
  out.write(body.data(), std::streamsize(body.size()));
  if (!out.flush()) throw std::runtime_error("cannot write " + path.string());
}

std::string nifti_header(const Type& t, Index n) {
  std::string h(352, '\0');
  auto put32 = [&](std::size_t at, std::int32_t v) { std::memcpy(&h[at], &v, 4); };
  auto put16 = [&](std::size_t at, std::int16_t v) { std::memcpy(&h[at], &v, 2); };
  auto putf = [&](std::size_t at, float v) { std::memcpy(&h[at], &v, 4); };
  put32(0, 348);
  const std::int16_t dim[8] = {3, std::int16_t(n), std::int16_t(n), std::int16_t(n), 1, 1, 1, 1};
  for (int d = 0; d < 8; ++d) put16(40 + 2 * std::size_t(d), dim[d]);
  put16(70, std::int16_t(t.nifti_code));
  put16(72, std::int16_t(8 * t.bytes));
  for (int d = 0; d < 8; ++d) putf(76 + 4 * std::size_t(d), 1.0f);
  putf(108, 352.0f);  // vox_offset
  putf(112, 1.0f);    // scl_slope
  h[123] = 2;         // xyzt_units: mm
  std::memcpy(&h[344], "n+1\0", 4);
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: %s OUTDIR N [head|turbulence]\n", argv[0]);
    return 2;
  }
  const std::string which = argc == 4 ? argv[3] : "head";
  if (which != "head" && which != "turbulence") {
    std::fprintf(stderr, "the field is head or turbulence, not %s\n", which.c_str());
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  const Index n = std::atol(argv[2]);
  if (n < 2 || n > 2048) {
    std::fprintf(stderr, "N must be 2..2048\n");
    return 2;
  }
  std::filesystem::create_directories(dir);
  const bench::BenchVolume field = which == "head" ? bench::mri_head(n) : bench::turbulence_volume(n);
  if (field.volume.size() == 0) {
    std::fprintf(stderr, "the MRI head is not in the data cache (scripts/fetch_data.sh)\n");
    return 1;
  }
  const ValueRange r = field.volume.range();
  const double lo = r.min, hi = r.max;
  const Type types[] = {{"uint8", "uint8", 2, 1, 0.0, 255.0}, {"int16", "int16", 4, 2, -1000.0, 3000.0}, {"float32", "float", 16, 4, 0.0, 0.0}};
  for (const Type& t : types) {
    const bool scaled = t.hi > t.lo;
    auto map = [&](double f) { return scaled ? t.lo + (f - lo) / (hi - lo) * (t.hi - t.lo) : f; };
    std::vector<char> body(std::size_t(field.volume.size()) * std::size_t(t.bytes));
    for (std::size_t i = 0; i < field.volume.size(); ++i) {
      const double v = map(field.volume.data()[i]);
      if (t.bytes == 1) body[i] = char(std::uint8_t(std::lround(std::clamp(v, 0.0, 255.0))));
      else if (t.bytes == 2) {
        const std::int16_t s = std::int16_t(std::lround(std::clamp(v, -32768.0, 32767.0)));
        std::memcpy(&body[2 * i], &s, 2);
      } else {
        const float f = float(v);
        std::memcpy(&body[4 * i], &f, 4);
      }
    }
    const double iso = scaled ? std::round(map(field.iso)) : field.iso;
    const std::string stem = which + "_" + std::to_string(n) + "_" + t.name;
    const std::string nrrd = std::string("NRRD0004\ntype: ") + t.nrrd_name + "\ndimension: 3\nsizes: " + std::to_string(n) + " " +
                             std::to_string(n) + " " + std::to_string(n) + "\nspacings: 1 1 1\nencoding: raw\nendian: little\n\n";
    const std::filesystem::path files[] = {dir / (stem + ".raw"), dir / (stem + ".nrrd"), dir / (stem + ".nii")};
    write_bytes(files[0], "", body);
    write_bytes(files[1], nrrd, body);
    write_bytes(files[2], nifti_header(t, n), body);
    for (const auto& f : files) std::printf("%s %s %ld %.9g\n", f.c_str(), t.name, long(n), iso);
  }
  return 0;
}
