// mc33 against mc on the 256^3 gyroid, turbulence and MRI head volumes of bench_mc,
// one thread: the two methods alternate N times in one process and the best
// time of each is kept, so both see the same machine and the same allocator
// state. A check on bench_mc's medians, which scatter on large outputs.
//
//   build/bench/bench_mc33_ratio [N]     (default 10)
#include "bench_volumes.h"
#include "isomesh/core/parallel.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/mesher/marching_cubes_33.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace isomesh;

namespace {

void compare(const char* name, const DenseVolume& v, double iso, int rounds) {
  double best[2] = {1e30, 1e30};
  for (int r = 0; r < rounds; ++r)
    for (int m = 0; m < 2; ++m) {
      const auto t0 = std::chrono::steady_clock::now();
      const IndexedMesh mesh = m ? marching_cubes_33(v, iso, {}) : marching_cubes(v, iso, {});
      best[m] = std::min(best[m], std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  std::printf("%-12s mc %8.1f ms   mc33 %8.1f ms   mc33/mc %.3f\n", name, 1e3 * best[0], 1e3 * best[1], best[1] / best[0]);
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 10;
  const bench::BenchVolume g = bench::gyroid_volume(256), t = bench::turbulence_volume(256);
  const ThreadLimit one(1);
  std::printf("best of %d alternating runs, 1 thread\n", rounds);
  compare("gyroid", g.volume, g.iso, rounds);
  compare("turbulence", t.volume, t.iso, rounds);
  const bench::BenchVolume h = bench::mri_head(256);
  if (h.volume.size() > 0) compare("mri head", h.volume, h.iso, rounds);
  else std::printf("mri head: not in the data cache (scripts/fetch_data.sh)\n");
  return 0;
}
