// mc33 against mc on the 256^3 gyroid and turbulence volumes of bench_mc,
// one thread: the two methods alternate N times in one process and the best
// time of each is kept, so both see the same machine and the same allocator
// state. A check on bench_mc's medians, which scatter on large outputs.
//
//   build/bench/bench_mc33_ratio [N]     (default 10)
#include "isomesh/core/parallel.h"
#include "isomesh/field/noise_field.h"
#include "isomesh/field/scene.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/mesher/marching_cubes_33.h"
#include "isomesh/volume/voxelizer.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

using namespace isomesh;

namespace {

GridGeometry cube_grid(const Box3& b, Index samples) {
  GridGeometry g;
  g.dims = {samples, samples, samples};
  g.spacing = b.size() / double(samples - 1);
  g.origin = b.lo;
  return g;
}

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
  const Scene gyroid = builtin_scene("gyroid");
  const DenseVolume g = voxelize(*gyroid.field, cube_grid(gyroid.field->bounds(), 256));
  const NoiseField turbulence(NoiseKind::turbulence, 7, 4.0, 5);
  const DenseVolume t = voxelize(turbulence, cube_grid(Box3::cube(1.0), 256));
  const ThreadLimit one(1);
  std::printf("best of %d alternating runs, 1 thread\n", rounds);
  compare("gyroid", g, gyroid.iso, rounds);
  compare("turbulence", t, 0.25, rounds);
  return 0;
}
