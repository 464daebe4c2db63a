// isomesh's label meshers against VTK's vtkDiscreteFlyingEdges3D and
// vtkDiscreteMarchingCubes on the AAL atlas (data cache: 181 x 217 x 181
// uint8, 116 labels), all labels at once, in one process, at 1 and 2
// threads: the per-label surfaces (label_surfaces: the same triangles as
// VTK's) and beside them the interface mesh, unsmoothed and smoothed 20
// iterations. Prints Google Benchmark's table, then per thread count the
// times and ratio of each to VTK's flying edges.
//
//   build/bench/bench_labels --benchmark_min_time=1 --benchmark_repetitions=5
//     --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true
#include "isomesh/core/parallel.h"
#include "isomesh/io/volume_reader.h"
#include "isomesh/mesher/label_surfaces.h"
#include "vtk_discrete_peer.h"
#include "vtk_peer.h"

#include "ratio_reporter.h"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <optional>
#include <string>

namespace {

using namespace isomesh;

const SampleVolume* atlas() {
  static std::optional<SampleVolume> v;
  static bool tried = false;
  if (!tried) {
    tried = true;
    const std::filesystem::path p = std::filesystem::path(ISOMESH_DATA_DIR) / "aal.nii.gz";
    if (std::filesystem::exists(p)) v = read_volume_samples(p);
  }
  return v ? &*v : nullptr;
}

std::vector<std::int32_t> all_labels() {
  std::vector<std::int32_t> l(116);
  std::iota(l.begin(), l.end(), 1);
  return l;
}

void BM_isomesh_labels(benchmark::State& state) {
  const SampleVolume* v = atlas();
  if (!v) return state.SkipWithError("aal.nii.gz is not in the data cache (scripts/fetch_data.sh)");
  ThreadLimit limit(int(state.range(0)));
  std::size_t triangles = 0;
  for (auto _ : state) {
    const LabeledMesh m = label_surfaces(*v);
    triangles = m.mesh.triangles.size();
    benchmark::DoNotOptimize(m.mesh.triangles.data());
  }
  state.counters["tris"] = double(triangles);
}

void run_interfaces(benchmark::State& state, int smoothing) {
  const SampleVolume* v = atlas();
  if (!v) return state.SkipWithError("aal.nii.gz is not in the data cache (scripts/fetch_data.sh)");
  ThreadLimit limit(int(state.range(0)));
  std::size_t triangles = 0;
  InterfaceOptions o;
  o.smoothing_iterations = smoothing;
  for (auto _ : state) {
    const LabeledMesh m = label_interfaces(*v, {}, o);
    triangles = m.mesh.triangles.size();
    benchmark::DoNotOptimize(m.mesh.triangles.data());
  }
  state.counters["tris"] = double(triangles);
}
void BM_isomesh_interfaces(benchmark::State& state) { run_interfaces(state, 0); }
void BM_isomesh_interfaces_smooth20(benchmark::State& state) { run_interfaces(state, 20); }

void run_vtk(benchmark::State& state, peers::VtkDiscreteFilter filter) {
  const SampleVolume* v = atlas();
  if (!v) return state.SkipWithError("aal.nii.gz is not in the data cache (scripts/fetch_data.sh)");
  peers::set_vtk_threads(int(state.range(0)));
  peers::VtkDiscreteSurfaces vtk(*v, filter);
  const std::vector<std::int32_t> labels = all_labels();
  std::size_t triangles = 0;
  for (auto _ : state) triangles = vtk.run(labels).triangles;
  state.counters["tris"] = double(triangles);
}
void BM_vtk_discrete_flying_edges(benchmark::State& state) { run_vtk(state, peers::VtkDiscreteFilter::flying_edges); }
void BM_vtk_discrete_marching_cubes(benchmark::State& state) { run_vtk(state, peers::VtkDiscreteFilter::marching_cubes); }

const auto kArgs = [](benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads"})->Unit(benchmark::kMillisecond)->UseRealTime()->Arg(1)->Arg(2);
};
BENCHMARK(BM_isomesh_labels)->Apply(kArgs);
BENCHMARK(BM_isomesh_interfaces)->Apply(kArgs);
BENCHMARK(BM_isomesh_interfaces_smooth20)->Apply(kArgs);
BENCHMARK(BM_vtk_discrete_flying_edges)->Apply(kArgs);
BENCHMARK(BM_vtk_discrete_marching_cubes)->Apply(kArgs);


}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  bench::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  std::printf("\nthreads  vtkDFE ms  vtkDMC ms  labels ms  /DFE   interfaces ms  /DFE   smoothed(20) ms  /DFE\n");
  for (int t : {1, 2}) {
    auto ms = [&](const char* name) {
      const auto it = reporter.times.find(std::string(name) + "/threads:" + std::to_string(t) + "/real_time");
      return it == reporter.times.end() ? 0.0 : it->second;
    };
    const double fe = ms("BM_vtk_discrete_flying_edges");
    auto ratio = [fe](double x) { return fe > 0.0 ? x / fe : 0.0; };
    const double l = ms("BM_isomesh_labels"), i = ms("BM_isomesh_interfaces"), s = ms("BM_isomesh_interfaces_smooth20");
    std::printf("%7d  %9.1f  %9.1f  %9.1f  %4.2f  %13.1f  %4.2f  %15.1f  %4.2f\n", t, fe, ms("BM_vtk_discrete_marching_cubes"), l,
                ratio(l), i, ratio(i), s, ratio(s));
  }
  benchmark::Shutdown();
  return 0;
}
