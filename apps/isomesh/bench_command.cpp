// isomesh bench [--scene NAME...] [--resolutions 32,64,...] [--method mc,...]
//               [--repeats N] [--threads T] [--raymarch-steps 2,1,...] [--raymarch-size WxH]
//               [--csv OUT.csv] [--chart OUT.png]
// Speed against accuracy on analytic scenes: every method on the same volume
// at the same thread count, timed (median of N runs after a warm-up that also
// measures peak memory) and measured against the scene's true surface. The
// meshers' rows measure their mesh; raymarch-iso's rows (one per march step)
// the hit points of one image rendered from the same volume.
#include "bench_command.h"

#include "command_summaries.h"

#include "bench_methods.h"
#include "bench_raymarch.h"
#include "chart.h"
#include "image_size_option.h"
#include "option_checks.h"
#include "progress.h"
#include "peak_memory.h"
#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/output_file.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesh/surface_error.h"
#include "isomesh/volume/voxelizer.h"

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <functional>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <optional>

namespace isomesh::cli {
namespace {

struct BenchArgs {
  std::vector<std::string> scenes = {"sphere", "torus", "gyroid", "marschner-lobb"};
  std::vector<Index> resolutions = {32, 64, 128, 256};
  std::vector<std::string> methods = bench_method_names();
  int repeats = 5;
  int threads = 0;  // all cores, as every command; the count used is printed
  std::size_t error_triangles = 200000;
  Index cgal_max_resolution = 64;
  std::vector<double> raymarch_steps = {2.0, 1.0, 0.5, 0.25};  // voxels
  std::string raymarch_size = "256x256";
  std::string csv, chart;
};

struct Row {
  std::string scene, method;
  Index resolution = 0;
  double voxel = 0.0;
  int threads = 1;
  double median_seconds = 0.0, min_seconds = 0.0;
  double peak_mb = 0.0;
  // Peak memory beyond the output mesh (as an IndexedMesh with normals holds
  // it), as a share of input volume plus output: the budget is 10%.
  double memory_overhead = 0.0;
  std::size_t vertices = 0, triangles = 0;
  SurfaceError error;
  double area = 0.0, volume = 0.0;
  std::optional<double> area_error, volume_error;  // relative, where the truth is known
  // raymarch-iso rows: no mesh (its columns stay empty); the error is of the
  // hit points, each hit pixel alike, and the image's coverage is checked
  // against the true surface's.
  bool rendered = false;
  double step_voxels = 0.0;
  std::size_t image_pixels = 0, hit_pixels = 0;
  double hit_miss_disagreement = 0.0;
};

// Closed forms for the scenes that have them (built-in definitions, scene.h).
struct Truth {
  double area, volume;
};
std::optional<Truth> truth_of(const std::string& scene) {
  const double pi = std::numbers::pi;
  if (scene == "sphere") return Truth{4.0 * pi * 0.36, 4.0 / 3.0 * pi * 0.216};
  if (scene == "torus") return Truth{4.0 * pi * pi * 0.5 * 0.2, 2.0 * pi * pi * 0.5 * 0.04};
  return std::nullopt;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

const std::vector<std::string> kColumns = {"scene", "resolution", "voxel", "method", "threads", "median_ms", "min_ms", "peak_mb", "memory_overhead",
                                           "vertices", "triangles", "mean_distance", "max_distance", "mean_normal_degrees",
                                           "triangles_sampled", "area", "volume", "area_error", "volume_error",
                                           "step_voxels", "image_pixels", "hit_pixels", "hit_miss_disagreement"};

// Cells that do not apply to a row are empty: the mesh's for raymarch-iso, the image's for meshes.
std::vector<std::string> csv_cells(const Row& r) {
  auto opt = [](const std::optional<double>& v) { return v ? format_exact(*v) : std::string(); };
  const bool mesh = !r.rendered;
  auto m = [mesh](std::string cell) { return mesh ? cell : std::string(); };
  auto i = [mesh](std::string cell) { return mesh ? std::string() : cell; };
  return {r.scene, std::to_string(r.resolution), format_exact(r.voxel), r.method, std::to_string(r.threads),
          format_exact(1e3 * r.median_seconds), format_exact(1e3 * r.min_seconds), format_exact(r.peak_mb), m(format_exact(r.memory_overhead)),
          m(std::to_string(r.vertices)), m(std::to_string(r.triangles)), format_exact(r.error.mean_distance),
          format_exact(r.error.max_distance), format_exact(r.error.mean_normal_degrees), m(std::to_string(r.error.triangles_sampled)),
          m(format_exact(r.area)), m(format_exact(r.volume)), opt(r.area_error), opt(r.volume_error),
          i(format_exact(r.step_voxels)), i(std::to_string(r.image_pixels)), i(std::to_string(r.hit_pixels)), i(format_exact(r.hit_miss_disagreement))};
}

void write_csv(ByteSink& out, const std::vector<Row>& rows) {
  std::string text = join_names(kColumns, ",") + '\n';
  for (const Row& r : rows) text += join_names(csv_cells(r), ",") + '\n';
  out.write(text);
}

// The table's legend: what the run used, and its columns' jargon in a line each.
void print_legend(std::ostream& out, int threads, bool given) {
  out << "# threads " << threads << (given ? " (--threads)" : " (all cores; --threads 1 for one-thread figures)") << "; every method alike\n"
      << "# ms: median of --repeats timed runs; MB: peak memory above the start (warm-up run)\n"
      << "# mem+: peak memory beyond the output mesh, as a share of input volume plus output mesh\n"
      << "# h: the voxel size; mean and max dist/h: distance to the true surface, in voxels\n"
      << "# normal°: mean angle to the true normal; area and vol err: relative to the closed form (sphere, torus)\n"
      << "# hit/miss (raymarch-iso): share of covered pixels where hit or miss differs from the true surface's\n";
}

void print_header(std::ostream& out) {
  out << std::left << std::setw(15) << "scene" << std::right << std::setw(5) << "res" << "  " << std::left << std::setw(19) << "method"
      << std::right << std::setw(10) << "ms" << std::setw(9) << "MB" << std::setw(9) << "mem+" << std::setw(11) << "triangles" << std::setw(13) << "mean dist/h"
      << std::setw(12) << "max dist/h" << std::setw(10) << "normal°" << std::setw(10) << "area err" << std::setw(10) << "vol err"
      << std::setw(10) << "hit/miss" << '\n';
}

// raymarch-iso rows print their step after the name ("raymarch-iso 0.5") and,
// instead of mem+ and triangles, "-"; the last column is their hit/miss disagreement.
void print_row(std::ostream& out, const Row& r) {
  auto pct = [](const std::optional<double>& v) { return v ? format_number(100.0 * *v, 3) + "%" : std::string("-"); };
  const std::string method = r.rendered ? r.method + " " + format_number(r.step_voxels, 3) : r.method;
  char overhead_text[32];
  std::snprintf(overhead_text, sizeof overhead_text, "%.1f%%", 100.0 * r.memory_overhead);  // fixed point: 1234.5% fits
  const std::string overhead = r.rendered ? "-" : overhead_text;
  const std::string triangles = r.rendered ? "-" : std::to_string(r.triangles);
  out << std::left << std::setw(15) << r.scene << std::right << std::setw(5) << r.resolution << "  " << std::left << std::setw(19)
      << method << std::right << std::setw(10) << format_number(1e3 * r.median_seconds, 4) << std::setw(9)
      << format_number(r.peak_mb, 4) << std::setw(9) << overhead << std::setw(11) << triangles << std::setw(13)
      << format_number(r.error.mean_distance / r.voxel, 3) << std::setw(12) << format_number(r.error.max_distance / r.voxel, 3)
      << std::setw(10) << format_number(r.error.mean_normal_degrees, 3) << std::setw(10) << pct(r.area_error) << std::setw(10)
      << pct(r.volume_error) << std::setw(10) << (r.rendered ? pct(r.hit_miss_disagreement) : std::string("-")) << '\n'
      << std::flush;
}

// Per scene (a column each): error against time, error against resolution,
// triangles against time, and with raymarch-iso a fourth row of its hit/miss
// disagreement against the resolution. Distances in voxels, as the table
// prints them. Every line is one series name in every panel (so one colour
// and one legend entry): a mesher each, and raymarch-iso a line per march
// step ("raymarch-iso s=0.5"); points in the error-against-time panels are
// labelled by resolution.
XyChartSpec chart_of(const BenchArgs& args, int threads, const std::vector<Row>& rows) {
  const bool raymarch = std::any_of(args.methods.begin(), args.methods.end(), renders_rays);
  XyChartSpec spec;
  spec.title = "isomesh bench: speed against accuracy (" + std::to_string(threads) + " thread" + (threads == 1 ? "" : "s") + ")";
  spec.rows = raymarch ? 4 : 3;
  spec.columns = int(args.scenes.size());
  spec.width = std::max(640, 520 * spec.columns);
  spec.height = raymarch ? 1800 : 1400;
  const std::size_t n = args.scenes.size();
  spec.panels.resize(std::size_t(spec.rows) * n);
  auto error_of = [](const Row& r) { return std::max(r.error.mean_distance / r.voxel, 1e-12); };
  const std::string distance = "mean distance to the surface (voxels)";
  for (std::size_t s = 0; s < n; ++s) {
    const std::string& scene = args.scenes[s];
    XyPanel& speed = spec.panels[s];
    XyPanel& convergence = spec.panels[n + s];
    XyPanel& size = spec.panels[2 * n + s];
    speed = {scene + ": error against time (labels: resolution)", "time (ms)", distance, true, true, false, {}};
    convergence = {scene + ": error against resolution", "resolution (voxels across)", distance, true, true, false, {}};
    size = {scene + ": triangles against time", "time (ms)", "triangles", true, true, false, {}};
    for (const std::string& m : args.methods) {
      if (renders_rays(m)) {
        XyPanel& hits = spec.panels[3 * n + s];
        hits = {scene + ": " + m + ", hit/miss wrong against resolution", "resolution (voxels across)",
                "pixels hit/miss wrong (% of covered)", true, false, false, {}};
        for (double step : args.raymarch_steps) {
          const std::string name = m + " s=" + format_number(step, 3);
          XySeries a{name, {}, {}, {}}, b{name, {}, {}, {}}, d{name, {}, {}, {}};
          for (const Row& r : rows) {
            if (r.scene != scene || r.method != m || r.step_voxels != step) continue;
            a.x.push_back(1e3 * r.median_seconds);
            a.y.push_back(error_of(r));
            a.labels.push_back(std::to_string(r.resolution));
            b.x.push_back(double(r.resolution));
            b.y.push_back(error_of(r));
            d.x.push_back(double(r.resolution));
            d.y.push_back(100.0 * r.hit_miss_disagreement);
          }
          if (a.x.empty()) continue;
          speed.series.push_back(a);
          convergence.series.push_back(b);
          hits.series.push_back(d);
        }
        continue;  // no triangles
      }
      XySeries a{m, {}, {}, {}}, b{m, {}, {}, {}}, c{m, {}, {}, {}};
      for (const Row& r : rows) {
        if (r.scene != scene || r.method != m) continue;
        a.x.push_back(1e3 * r.median_seconds);
        a.y.push_back(error_of(r));
        a.labels.push_back(std::to_string(r.resolution));
        b.x.push_back(double(r.resolution));
        b.y.push_back(error_of(r));
        c.x.push_back(1e3 * r.median_seconds);
        c.y.push_back(double(std::max<std::size_t>(r.triangles, 1)));
      }
      speed.series.push_back(a);
      convergence.series.push_back(b);
      size.series.push_back(c);
    }
  }
  return spec;
}

double median_of_runs(int repeats, const std::function<void()>& work, double& min_seconds) {
  std::vector<double> times;
  for (int n = 0; n < repeats; ++n) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  min_seconds = *std::min_element(times.begin(), times.end());
  return median(times);
}

// One raymarch-iso row: a warm-up render that gives the peak memory, the
// timed renders, then the last image's hits against the true surface.
Row raymarch_row(Row r, const RaymarchBench& rays, const DenseVolume& volume, double step, int repeats) {
  r.rendered = true;
  r.step_voxels = step;
  SurfaceImages images;
  r.peak_mb = double(peak_extra_memory([&] { images = rays.render(volume, r.voxel, step); })) / (1024.0 * 1024.0);
  r.median_seconds = median_of_runs(repeats, [&] { images = rays.render(volume, r.voxel, step); }, r.min_seconds);
  const HitAccuracy a = rays.measure(images);
  r.error.mean_distance = a.mean_distance;
  r.error.max_distance = a.max_distance;
  r.error.mean_normal_degrees = a.mean_normal_degrees;
  r.error.samples = a.hits;
  r.image_pixels = a.pixels;
  r.hit_pixels = a.hits;
  r.hit_miss_disagreement = a.disagreement_fraction();
  return r;
}

void run_bench(const BenchArgs& args) {
  // Each value was judged by its option's validator; what is left is the work they add up to.
  if (!args.resolutions.empty()) {
    const double r = double(*std::max_element(args.resolutions.begin(), args.resolutions.end())) + 3.0;
    check_memory(2.0 * r * r * r * double(sizeof(float)),
                 "--resolutions " + format_number(r - 3.0) + " (the volume and a peer's copy of it, as floats)");
  }
  const bool raymarch = std::any_of(args.methods.begin(), args.methods.end(), renders_rays);
  const ImageSize image = parse_image_size(args.raymarch_size, "--raymarch-size");
  if (raymarch && args.raymarch_steps.empty()) throw InputError("--raymarch-steps: give at least one step");
  if (!args.csv.empty()) check_output(args.csv);
  std::filesystem::path gnuplot;
  if (!args.chart.empty()) {
    if (!written_in_place(args.chart) && std::filesystem::path(args.chart).extension() != ".png")
      throw InputError(args.chart + ": --chart writes PNG; give the file a .png extension");
    check_output(args.chart);
    gnuplot = find_gnuplot("--chart");
  }
  check_distinct_outputs({{"--csv", args.csv}, {"--chart", args.chart}});
  const int threads = args.threads > 0 ? args.threads : default_thread_count();
  ThreadLimit limit(threads);

  std::vector<Row> rows;
  ProgressLine progress("bench", false);  // what runs, on a terminal only
  print_legend(std::cout, threads, args.threads > 0);
  print_header(std::cout);
  for (const std::string& name : args.scenes) {
    const Scene scene = builtin_scene(name);
    const auto truth = truth_of(name);
    std::optional<RaymarchBench> rays;  // the camera and the true surface's hit mask, once per scene
    if (raymarch) {
      progress.status(name + ": reference hits");
      rays.emplace(scene, image.width, image.height);
    }
    for (Index res : args.resolutions) {
      const DenseVolume volume = voxelize(*scene.field, scene.bounds, {res, 0.0});
      const Vec3 h = volume.geometry().spacing;
      for (const std::string& method : args.methods) {
        if (meshes_the_field(method) && res > args.cgal_max_resolution) continue;
        progress.status(name + " " + std::to_string(res) + "^3: " + method);
        Row r;
        r.scene = name;
        r.method = method;
        r.resolution = res;
        r.voxel = std::max({h.x, h.y, h.z});
        r.threads = threads;
        if (renders_rays(method)) {
          for (double step : args.raymarch_steps) {
            rows.push_back(raymarch_row(r, *rays, volume, step, args.repeats));
            print_row(std::cout, rows.back());
          }
          continue;
        }
        std::unique_ptr<BenchRunner> runner = prepare_bench_method(method, {scene, volume, r.voxel, threads});
        // Warm-up run, which also gives the peak memory (the sampler's cost stays out of the timings).
        r.peak_mb = double(peak_extra_memory([&] { runner->run(scene.iso); })) / (1024.0 * 1024.0);
        r.median_seconds = median_of_runs(args.repeats, [&] { r.triangles = runner->run(scene.iso); }, r.min_seconds);
        const IndexedMesh mesh = runner->mesh();
        runner.reset();
        r.vertices = mesh.positions.size();
        const double input_bytes = double(volume.size() * sizeof(float));
        const double output_bytes = double(r.vertices * (sizeof(Vec3) + sizeof(Vec3f)) + r.triangles * sizeof(Triangle));
        r.memory_overhead = (r.peak_mb * 1024.0 * 1024.0 - output_bytes) / (input_bytes + output_bytes);
        r.error = measure_surface_error(mesh, *scene.field, scene.iso, args.error_triangles);
        const MeshMeasures m = measure_mesh(mesh);
        r.area = m.area;
        r.volume = m.volume;
        if (truth) {
          r.area_error = (m.area - truth->area) / truth->area;
          r.volume_error = (m.volume - truth->volume) / truth->volume;
        }
        print_row(std::cout, r);
        rows.push_back(r);
      }
    }
  }

  // Both outputs are written under temporary names, then renamed together.
  std::optional<OutputFile> csv_out, chart_out;
  if (!args.csv.empty()) {
    csv_out.emplace(args.csv);
    write_csv(*csv_out, rows);
  }
  if (!args.chart.empty()) {
    chart_out.emplace(args.chart);
    render_xy_chart(gnuplot, *chart_out, chart_of(args, threads, rows));
  }
  if (csv_out) csv_out->commit();
  if (chart_out) chart_out->commit();
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", command_description("bench"));
  cmd->footer(
      "For each scene and resolution the scene is voxelized once; every method then meshes that\n"
      "same volume at the same thread count (TBB's limit, and vtkSMPTools for VTK's filters):\n"
      "a warm-up run that also records the peak memory above the start (resident set sampled\n"
      "every millisecond; 'mem+' is the peak beyond the output mesh as a share of input plus\n"
      "output), then --repeats timed runs (median and minimum). --threads defaults to all cores\n"
      "(0), as in every command; the count used heads the table, is in the CSV's threads column\n"
      "and the chart's title: figures quoted for one thread need --threads 1.\n"
      "isomesh and VTK compute vertex normals; OpenVDB's volumeToMesh (on a FloatGrid copy of the\n"
      "volume, not timed) does not.\n"
      "CGAL's Surface_mesher meshes the scene's field itself (facet circumradius up to a voxel,\n"
      "distance up to a tenth of one, angles of 30° and more; single-threaded and slow: only up\n"
      "to --cgal-max-resolution).\n"
      "Error against the true surface: distances at 4 points inside every triangle (exact for\n"
      "sphere and torus, a closest-point search otherwise; every k-th triangle beyond\n"
      "--error-triangles), mean angle between triangle and surface normals, and for sphere and torus\n"
      "the relative error of area and enclosed volume. Means are area-weighted. Distances print\n"
      "in voxels (h: the voxel size; 'dist/h' is a distance in voxels), and are saved in world\n"
      "units in the CSV; the chart plots them in voxels, as the table. Resolutions up to 2048\n"
      "are accepted (512 needs about 0.5 GiB per volume and minutes per scene).\n"
      "raymarch-iso renders the same volume (its trilinear interpolant) in iso mode, one row per\n"
      "--raymarch-steps step (voxels): a --raymarch-size image framed on the scene's bounds, first\n"
      "crossing refined by regula falsi. Its distances and normal angles are of the hit points,\n"
      "each hit pixel alike; 'hit/miss' is the share of the pixels either covers where it\n"
      "disagrees with the true surface (sphere-traced on the exact distance, else marched on the\n"
      "field in steps of 1/4096 of its size). Mesh columns are empty in its CSV rows, and its\n"
      "columns (step_voxels, image_pixels, hit_pixels, hit_miss_disagreement) in the meshers'.\n"
      "Methods (--method, a comma-separated list): " + join_names(bench_method_names()) + ".\n"
      "--chart: per scene, error against time (points labelled by resolution), error against\n"
      "resolution, triangles against time and, with raymarch-iso, its hit/miss against\n"
      "resolution (a line per step); one legend below the panels.\n"
      "Exit codes: 0 ok, 2 bad option or unwritable output, 1 failed write (disk full) or internal\n"
      "failure, 128 + N when stopped by signal N.");
  cmd->add_option("--scene", args->scenes, "Built-in scenes (repeatable)")
      ->capture_default_str()
      ->check(one_of(builtin_scene_names(), "scene"));
  add_list_option(*cmd, "--resolutions", args->resolutions, "Voxels across each scene's longest side (4..2048)", whole_in(4, 2048));
  add_list_option(*cmd, "--method", args->methods, "Methods to compare, comma separated (repeatable)", one_of(bench_method_names(), "method"));
  // The old name, refused with the new one (exit code 2), out of --help: one name, --method, in every command.
  cmd->add_option_function<std::string>("--methods", [](const std::string&) {
       throw InputError("--methods: renamed --method (a comma-separated list, as in sweep, extract and compare)");
     })
      ->expected(0, 1)  // refused with the hint even with no value
      ->group("");
  cmd->add_option("--repeats", args->repeats, "Timed runs per measurement (after one warm-up)")
      ->capture_default_str()
      ->check(whole_in(1, 1000));
  cmd->add_option("--threads", args->threads, "Threads for every method (0 = all cores, printed as the count used; at most 4 x the cores)")
      ->capture_default_str()
      ->check(thread_count());
  cmd->add_option("--error-triangles", args->error_triangles, "Measure the error on at most this many triangles")
      ->capture_default_str()
      ->check(whole_in(1, 1000000000));
  cmd->add_option("--cgal-max-resolution", args->cgal_max_resolution, "Run CGAL's Surface_mesher only up to this resolution")
      ->capture_default_str()
      ->check(whole_in(0, 2048));
  add_list_option(*cmd, "--raymarch-steps", args->raymarch_steps, "raymarch-iso's march steps, in voxels (a row each, 0.01..100)",
                  real_in(0.01, 100.0));
  cmd->add_option("--raymarch-size", args->raymarch_size, "raymarch-iso's image, WxH")->capture_default_str()->check(non_empty());
  cmd->add_option("--csv", args->csv, "Write every row as CSV")->check(non_empty());
  cmd->add_option("--chart", args->chart, "Draw the charts (gnuplot) into this PNG")->check(non_empty());
  cmd->callback([args] { run_bench(*args); });
}

}  // namespace isomesh::cli
