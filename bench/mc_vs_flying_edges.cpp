// isomesh mc and mc33 against VTK's vtkFlyingEdges3D on the same volumes, at
// 1 and 2 threads, in one process: gyroid, turbulence and the Colin27 MRI head
// (data cache) resampled, each at 256^3 (volumes 0-2) and 512^3 (3-5). Also the
// floor: one parallel pass that reads every sample (the least any extractor
// must do). Prints Google Benchmark's table, then per volume and thread count
// the times, FE/mc and mc33/mc, mc's time over the floor, and whether mc's
// triangle count equals VTK's.
//
//   build/bench/bench_mc --benchmark_min_time=0.5 --benchmark_repetitions=9
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
// (medians; random interleaving spreads the machine's slow spells over every method)
//   (--benchmark_filter='volume:[012]/' leaves out the 512^3 volumes: 0.5 GiB each, minutes to build)
#include "bench_volumes.h"
#include "isomesh/core/parallel.h"
#include "isomesh/field/noise_field.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesher/marching_cubes.h"
#include "isomesh/mesher/marching_cubes_33.h"
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/volume_field.h"
#include "isomesh/volume/voxelizer.h"
#include "vtk_peer.h"

#include "ratio_reporter.h"

#include <benchmark/benchmark.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <cstdio>
#include <malloc.h>
#include <filesystem>
#include <map>
#include <string>

namespace {

using namespace isomesh;

constexpr int kVolumes = 6;

using bench::BenchVolume;
using bench::cube_grid;

// Built on first use only, so a filter that leaves a volume out never builds it.
const BenchVolume& bench_volume(int which) {
  static std::map<int, BenchVolume> built;
  if (auto it = built.find(which); it != built.end()) return it->second;
  const Index n = which < 3 ? 256 : 512;
  BenchVolume v = which % 3 == 0 ? bench::gyroid_volume(n) : which % 3 == 1 ? bench::turbulence_volume(n) : bench::mri_head(n);
  v.name.append(1, ' ').append(std::to_string(n));
  return built.emplace(which, std::move(v)).first->second;
}

void set_counters(benchmark::State& state, const DenseVolume& v, std::size_t triangles) {
  state.counters["voxels/s"] = benchmark::Counter(double(v.size()), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tris/s"] = benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["tris"] = double(triangles);
}

// One of our meshers on a bench volume.
template <IndexedMesh (*Mesher)(const DenseVolume&, double, const MarchingCubesOptions&)>
void run_isomesh(benchmark::State& state) {
  const BenchVolume& bv = bench_volume(int(state.range(0)));
  if (bv.volume.size() == 0) return state.SkipWithError("scripts/fetch_data.sh has not fetched this volume");
  ThreadLimit limit(int(state.range(1)));
  std::size_t triangles = 0;
  for (auto _ : state) {
    IndexedMesh m = Mesher(bv.volume, bv.iso, {});
    triangles = m.triangle_count();
    benchmark::DoNotOptimize(m.triangles.data());
  }
  state.SetLabel(bv.name);
  set_counters(state, bv.volume, triangles);
}

void BM_isomesh_mc(benchmark::State& state) { run_isomesh<marching_cubes>(state); }
void BM_isomesh_mc33(benchmark::State& state) { run_isomesh<marching_cubes_33>(state); }

// The floor: every sample read once, in parallel (a sum, so nothing is skipped).
void BM_stream_volume(benchmark::State& state) {
  const BenchVolume& bv = bench_volume(int(state.range(0)));
  if (bv.volume.size() == 0) return state.SkipWithError("scripts/fetch_data.sh has not fetched this volume");
  ThreadLimit limit(int(state.range(1)));
  const float* p = bv.volume.data();
  for (auto _ : state) {
    const double sum = tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, bv.volume.size(), 1 << 16), 0.0,
        [&](const tbb::blocked_range<std::size_t>& r, double acc) {
          float part = 0.0f;
          for (std::size_t i = r.begin(); i < r.end(); ++i) part += p[i];
          return acc + double(part);
        },
        [](double a, double b) { return a + b; });
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(bv.name);
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(bv.volume.size() * sizeof(float)));
}

void BM_vtk_flying_edges(benchmark::State& state) {
  const BenchVolume& bv = bench_volume(int(state.range(0)));
  if (bv.volume.size() == 0) return state.SkipWithError("scripts/fetch_data.sh has not fetched this volume");
  peers::set_vtk_threads(int(state.range(1)));
  peers::VtkIsosurface fe(bv.volume, peers::VtkFilter::flying_edges);
  std::size_t triangles = 0;
  for (auto _ : state) triangles = fe.run(bv.iso, true);
  state.SetLabel(bv.name);
  set_counters(state, bv.volume, triangles);
}

const auto kArgs = [](benchmark::internal::Benchmark* b) {
  b->ArgNames({"volume", "threads"})->Unit(benchmark::kMillisecond)->UseRealTime();
  for (int v = 0; v < kVolumes; ++v)
    for (int t : {1, 2}) b->Args({v, t});
};
BENCHMARK(BM_stream_volume)->Apply(kArgs);
BENCHMARK(BM_isomesh_mc)->Apply(kArgs);
BENCHMARK(BM_isomesh_mc33)->Apply(kArgs);
BENCHMARK(BM_vtk_flying_edges)->Apply(kArgs);


}  // namespace

int main(int argc, char** argv) {
  // glibc raises its mmap threshold to the size of the last large block freed,
  // so after the first repetition some output buffers came from the reused
  // heap (no page faults) and others from fresh mappings, at random: times
  // scattered by 20-50%. A fixed threshold gives every method, in every
  // iteration, fresh mappings as a one-shot command sees them.
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  benchmark::Initialize(&argc, argv);
  bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\n%-12s %-8s %10s %10s %10s %10s %7s %8s %9s %s\n", "volume", "threads", "floor ms", "mc ms", "mc33 ms", "vtkFE ms",
              "FE/mc", "mc33/mc", "mc/floor", "triangles mc = FE");
  for (int v = 0; v < kVolumes; ++v)
    for (int t : {1, 2}) {
      const std::string args = "/volume:" + std::to_string(v) + "/threads:" + std::to_string(t) + "/real_time";
      auto get = [&](const std::string& name) {
        const auto it = reporter.times.find(name + args);
        return it == reporter.times.end() ? -1.0 : it->second;
      };
      const double floor = get("BM_stream_volume"), mc = get("BM_isomesh_mc"), mc33 = get("BM_isomesh_mc33"), fe = get("BM_vtk_flying_edges");
      if (mc < 0.0 || mc33 < 0.0 || fe < 0.0) continue;
      const double tri_mc = reporter.triangles["BM_isomesh_mc" + args], tri_fe = reporter.triangles["BM_vtk_flying_edges" + args];
      std::printf("%-12s %-8d %10.1f %10.1f %10.1f %10.1f %7.2f %8.2f %9.2f %s (%.0f)\n", bench_volume(v).name.c_str(), t, floor, mc, mc33,
                  fe, fe / mc, mc33 / mc, floor > 0.0 ? mc / floor : 0.0, tri_mc == tri_fe ? "yes" : "NO", tri_mc);
    }
  benchmark::Shutdown();
  return 0;
}
