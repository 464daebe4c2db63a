// Empty-space skipping in the volume ray marcher: the same render with
// skipping off and on, in one process, on sparse scenes: a small fire and a
// small scattering cloud (balls of radius 0.3) in the box [-1, 1]^3. Each benchmark
// times both renders per iteration (manual time: the skipping render) and
// reports off_ms, on_ms, speedup = off / on and max_diff_255, the largest
// difference between the two images in units of 1/255.
//
//   build/bench/bench_render --benchmark_min_time=2
#include "isomesh/field/hypertexture.h"
#include "isomesh/render/occupancy_grid.h"
#include "isomesh/render/volume_marcher.h"
#include "isomesh/volume/block_range.h"
#include "isomesh/volume/volume_field.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace {

using namespace isomesh;

// A field seen through the big box.
class InBox final : public Field {
 public:
  InBox(std::shared_ptr<const Field> f, const Box3& box) : f_(std::move(f)), box_(box) {}
  double value(const Vec3& p) const override { return f_->value(p); }
  Box3 bounds() const override { return box_; }

 private:
  std::shared_ptr<const Field> f_;
  Box3 box_;
};

struct Sparse {
  InBox field;
  TransferFunction transfer;
};

Sparse sparse_scene(int which) {
  const Box3 box = Box3::cube(1.0);
  if (which == 0) return {InBox(std::make_shared<FireField>(Vec3(0.3, -0.2, 0.1), 0.3, 7), box), fire_transfer()};
  return {InBox(std::make_shared<HypertextureField>(Vec3(0.3, -0.2, 0.1), 0.1, 0.3, NoiseField(NoiseKind::fbm, 3, 10.0, 5), 0.8,
                                                    0.5, 0.75),
                box),
          cloud_transfer()};
}

double seconds(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Renders with skipping off and on each iteration; the manual time is the
// skipping render's. Counters: both times, their ratio, the grid's build time,
// its occupied fraction and the largest channel difference in 1/255.
void measure(benchmark::State& state, const Field& field, const TransferFunction& tf, const Camera& cam,
             VolumeRenderOptions o, const OccupancyGrid& grid, double grid_seconds) {
  double off_total = 0.0, on_total = 0.0;
  float worst = 0.0f;
  for (auto _ : state) {
    o.skip = nullptr;
    auto t = std::chrono::steady_clock::now();
    const VolumeImage off = render_volume(field, tf, cam, o);
    off_total += seconds(t);
    o.skip = &grid;
    t = std::chrono::steady_clock::now();
    const VolumeImage on = render_volume(field, tf, cam, o);
    const double on_seconds = seconds(t);
    on_total += on_seconds;
    state.SetIterationTime(on_seconds);
    for (std::size_t i = 0; i < on.color.size(); ++i)
      for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(on.color.data()[i][c] - off.color.data()[i][c]));
  }
  const double n = double(state.iterations());
  state.counters["off_ms"] = 1e3 * off_total / n;
  state.counters["on_ms"] = 1e3 * on_total / n;
  state.counters["speedup"] = off_total / on_total;
  state.counters["grid_ms"] = 1e3 * grid_seconds;
  state.counters["occupied"] = grid.occupied_fraction();
  state.counters["max_diff_255"] = 255.0 * worst;
}

void BM_SkipSpeedup(benchmark::State& state) {
  const Sparse s = sparse_scene(int(state.range(0)));
  const int size = int(state.range(1));
  const Box3 b = s.field.bounds();
  VolumeRenderOptions o;
  o.step = 0.5 * 2.0 / 128.0;  // the command's default: half a voxel of 128 across the box
  o.extinction = s.transfer.optical_depth() / glm::length(b.size());
  o.ambient = Vec3(0.1);
  const auto t = std::chrono::steady_clock::now();
  const OccupancyGrid grid = OccupancyGrid::from_field(s.field, b, s.transfer);
  measure(state, s.field, s.transfer, frame_bounds(b, size, size), o, grid, seconds(t));
  state.SetLabel(int(state.range(0)) == 0 ? "small fire" : "small cloud");
}

BENCHMARK(BM_SkipSpeedup)->Args({0, 128})->Args({1, 128})->UseManualTime()->Unit(benchmark::kMillisecond);

// A scan-like volume: 160^3 samples of CT-like numbers, one bone-dense ball of
// radius 20 voxels off centre, marched through its trilinear interpolant with
// the bone preset; blocks of 8 cells.
void BM_SkipSpeedupVolume(benchmark::State& state) {
  GridGeometry g;
  g.dims = {160, 160, 160};
  DenseVolume v(g);
  for (Index k = 0; k < 160; ++k)
    for (Index j = 0; j < 160; ++j)
      for (Index i = 0; i < 160; ++i) {
        const double r = glm::length(Vec3(double(i), double(j), double(k)) - Vec3(100.0, 60.0, 90.0));
        v.at(i, j, k) = float(std::max(-1000.0, 1200.0 - 50.0 * r));
      }
  const VolumeField field(v);
  const TransferFunction tf = bone_transfer();
  const int size = int(state.range(0));
  VolumeRenderOptions o;
  o.step = 0.5;
  o.extinction = tf.optical_depth() / glm::length(field.bounds().size());
  o.ambient = Vec3(0.1);
  const Camera cam = frame_bounds(field.bounds(), size, size);
  const auto t = std::chrono::steady_clock::now();
  const OccupancyGrid grid(BlockRange(v, 8), tf);
  measure(state, field, tf, cam, o, grid, seconds(t));
  state.SetLabel("sparse volume 160^3");
}

BENCHMARK(BM_SkipSpeedupVolume)->Arg(128)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
