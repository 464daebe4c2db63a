// The sparse path against the dense one, in one process: a hypertexture
// sphere (fBm, bias and gain, like the cloud scene) in a box 16 times its
// size, voxelized and meshed with mc on the same lattice by
//   dense:  voxelize() + marching_cubes()
//   sparse: voxelize_sparse() + sparse_extract_isosurface()
// at 256 and 512 cells across the box. Google Benchmark times the whole
// pipeline; before the timed runs, one run of each records its peak memory
// above the start (resident set sampled every millisecond, from a trimmed
// heap: apps/isomesh/peak_memory.h), the volume and the mesh kept to the
// end of the run. The mesh, the same for both, is part of both peaks; the
// timed runs include freeing everything. At the end: per resolution the times, peaks and their ratios
// sparse / dense, and whether the triangle counts agree.
//
//   build/bench/bench_sparse --benchmark_min_time=1
#include "../apps/isomesh/peak_memory.h"

#include "isomesh/field/hypertexture.h"
#include "isomesh/field/noise_field.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/mesher/sparse_marching_cubes.h"
#include "isomesh/volume/sparse_voxelizer.h"
#include "isomesh/volume/voxelizer.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

namespace {

using namespace isomesh;

constexpr double kOuter = 1.0 / 16.0;  // the sphere's radius; the box is [-1, 1]^3
constexpr double kIso = 0.5;

const HypertextureField& cloud() {
  static const HypertextureField f(Vec3(0.013, -0.007, 0.004), 0.35 * kOuter, kOuter,
                                   NoiseField(NoiseKind::fbm, 3, 3.0 / kOuter, 5), 0.8, 0.5, 0.75);
  return f;
}

struct Figures {
  double best_seconds = std::numeric_limits<double>::infinity();
  std::size_t peak_bytes = 0;
  std::size_t triangles = 0;
  std::size_t stored = 0, lattice = 0, grid_bytes = 0;
  bool measured = false;
};
std::map<std::pair<Index, int>, Figures> figures;  // (resolution, 0 dense / 1 sparse)

// The pipeline's outputs, kept until the caller drops them, so that the
// memory run's last sample still sees what the work produced.
struct Outputs {
  DenseVolume dense;
  SparseVolume sparse;
  IndexedMesh mesh;
};

void run_once(Index resolution, bool sparse, Figures& f, Outputs& out) {
  const GridGeometry g = voxel_grid(Box3::cube(1.0), {resolution, 0.0});
  f.lattice = std::size_t(g.sample_count());
  if (!sparse) {
    out.dense = voxelize(cloud(), g);
    out.mesh = marching_cubes(out.dense, kIso);
  } else {
    out.sparse = voxelize_sparse(cloud(), g, kIso);
    f.stored = out.sparse.stored_sample_count();
    f.grid_bytes = out.sparse.memory_bytes();
    out.mesh = sparse_extract_isosurface(out.sparse, kIso, MeshMethod::mc);
  }
  f.triangles = out.mesh.triangle_count();
}

void BM_Pipeline(benchmark::State& state) {
  const Index resolution = state.range(0);
  const bool sparse = state.range(1) == 1;
  Figures& f = figures[{resolution, int(state.range(1))}];
  if (!f.measured) {
    {
      Outputs kept;
      f.peak_bytes = cli::peak_extra_memory([&] { run_once(resolution, sparse, f, kept); });
    }
    f.measured = true;
  }
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    {
      Outputs out;
      run_once(resolution, sparse, f, out);
      benchmark::DoNotOptimize(out.mesh.triangles.data());
    }
    f.best_seconds = std::min(f.best_seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["peak_MB"] = double(f.peak_bytes) / 1048576.0;
  state.counters["triangles"] = double(f.triangles);
  if (sparse) state.counters["stored_share"] = double(f.stored) / double(f.lattice);
  state.SetLabel(sparse ? "sparse" : "dense");
}
BENCHMARK(BM_Pipeline)
    ->ArgNames({"cells", "sparse"})
    ->Args({256, 0})
    ->Args({256, 1})
    ->Args({512, 0})
    ->Args({512, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\ncells  dense ms  sparse ms  time sparse/dense  dense peak MB  sparse peak MB  memory sparse/dense  "
              "stored share  sparse grid MB  triangles (dense = sparse)\n");
  for (const Index r : {Index(256), Index(512)}) {
    const auto d = figures.find({r, 0}), s = figures.find({r, 1});
    if (d == figures.end() || s == figures.end() || !d->second.measured || !s->second.measured) continue;
    const Figures &fd = d->second, &fs = s->second;
    std::printf("%5lld  %8.1f  %9.1f  %17.3f  %13.1f  %14.2f  %19.4f  %12.5f  %14.2f  %zu %s\n", (long long)r,
                1e3 * fd.best_seconds, 1e3 * fs.best_seconds, fs.best_seconds / fd.best_seconds, double(fd.peak_bytes) / 1048576.0,
                double(fs.peak_bytes) / 1048576.0, double(fs.peak_bytes) / double(fd.peak_bytes),
                double(fs.stored) / double(fs.lattice), double(fs.grid_bytes) / 1048576.0, fd.triangles,
                fd.triangles == fs.triangles ? "(equal)" : "(DIFFER)");
  }
  return 0;
}
