// The input of bench/streaming.sh: the Colin27 MRI head of the data cache
// resampled (trilinear) onto NX x NY x NZ uint8 samples over its extent,
// written to a raw file layer by layer (one layer held at a time, so that a
// volume larger than the machine's memory can be made). Prints "path nx ny
// nz iso", iso the head's Otsu threshold mapped to 0..255.
//
//   build/bench/bench_make_large_volume OUT.raw NX NY NZ
#include "isomesh/io/volume_reader.h"
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/volume_field.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

using namespace isomesh;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: bench_make_large_volume OUT.raw NX NY NZ\n");
    return 2;
  }
  const std::filesystem::path file = std::filesystem::path(ISOMESH_DATA_DIR) / "ch2.nii.gz";
  if (!std::filesystem::exists(file)) {
    std::fprintf(stderr, "bench_make_large_volume: %s is missing (scripts/fetch_data.sh)\n", file.c_str());
    return 2;
  }
  const Index nx = std::atol(argv[2]), ny = std::atol(argv[3]), nz = std::atol(argv[4]);
  const DenseVolume head = read_volume(file);
  const VolumeField f(head);
  const Box3 b = f.bounds();
  const auto [lo, hi] = std::minmax_element(head.data(), head.data() + head.size());
  const double scale = 255.0 / (double(*hi) - double(*lo));
  const double iso = std::round((otsu_threshold(value_histogram(head, 1024)) - double(*lo)) * scale);
  const Vec3 step = b.size() / Vec3(double(nx - 1), double(ny - 1), double(nz - 1));
  const std::filesystem::path part = std::string(argv[1]) + ".part";
  std::ofstream out(part, std::ios::binary);
  std::vector<unsigned char> layer(std::size_t(nx * ny));
  for (Index k = 0; k < nz; ++k) {
    tbb::parallel_for(tbb::blocked_range<Index>(0, ny), [&](const tbb::blocked_range<Index>& r) {
      for (Index j = r.begin(); j < r.end(); ++j)
        for (Index i = 0; i < nx; ++i) {
          const Vec3 p = b.lo + Vec3(double(i), double(j), double(k)) * step;
          layer[std::size_t(i + nx * j)] = (unsigned char)std::clamp(std::lround((f.value(p) - double(*lo)) * scale), 0L, 255L);
        }
    });
    out.write(reinterpret_cast<const char*>(layer.data()), std::streamsize(layer.size()));
  }
  if (!out.flush()) {
    std::fprintf(stderr, "bench_make_large_volume: cannot write %s\n", part.c_str());
    return 1;
  }
  out.close();
  std::filesystem::rename(part, argv[1]);
  std::printf("%s %ld %ld %ld %.0f\n", argv[1], long(nx), long(ny), long(nz), iso);
  return 0;
}
