// isomesh sweep INPUT [--from A] [--to B] [--count N] [--method mc,...] [--csv OUT.csv]
//               [--chart OUT.png] [--resolution N | --voxel-size H] [--threads T] [--vertex-rule separated|raw]
//               [--nan-as outside|inside] [--inf-as sign|outside|inside] [--quiet]
//
// Meshes one volume at N thresholds with each method and measures every mesh:
// how area, volume and topology change with the threshold, and where a method
// breaks (boundaries, non-manifold edges, degenerate triangles).
#include "sweep_command.h"

#include "command_summaries.h"

#include "chart.h"
#include "non_finite_options.h"
#include "grid_options.h"
#include "option_checks.h"
#include "progress.h"
#include "volume_options.h"
#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/input_source.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/block_range.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>

namespace isomesh::cli {
namespace {

struct SweepArgs {
  std::string input;
  std::optional<double> from, to;
  Index count = 11;
  std::vector<std::string> methods;
  std::string csv;
  std::string chart;
  GridArgs grid;
  VolumeArgs volume;
  bool quiet = false;
  NonFiniteArgs non_finite;
};

struct Row {
  double iso = 0.0;
  std::string method;
  MeshMeasures m;
  double seconds = 0.0;
};

const std::vector<std::string> kColumns = {"iso", "method", "vertices", "triangles", "area", "volume", "components", "euler",
                                           "boundary_loops", "non_manifold_edges", "degenerate_triangles", "seconds"};

// The row's fields in column order; `exact` gives round-trip numbers (CSV),
// otherwise numbers for reading.
std::vector<std::string> fields(const Row& r, bool exact) {
  auto real = [exact](double v, int digits) { return exact ? format_exact(v) : format_number(v, digits); };
  return {format_exact(r.iso),
          r.method,
          std::to_string(r.m.vertices),
          std::to_string(r.m.triangles),
          real(r.m.area, 8),
          real(r.m.volume, 8),
          std::to_string(r.m.components),
          std::to_string(r.m.euler),
          std::to_string(r.m.boundary_loops),
          std::to_string(r.m.non_manifold_edges),
          std::to_string(r.m.degenerate_triangles),
          exact ? format_exact(r.seconds) : format_number(r.seconds, 3)};
}

void print_table(std::ostream& out, const std::vector<Row>& rows) {
  std::vector<std::vector<std::string>> cells;
  cells.push_back(kColumns);
  for (const Row& r : rows) cells.push_back(fields(r, false));
  std::vector<std::size_t> width(kColumns.size(), 0);
  for (const auto& line : cells)
    for (std::size_t c = 0; c < line.size(); ++c) width[c] = std::max(width[c], line[c].size());
  for (const auto& line : cells) {
    for (std::size_t c = 0; c < line.size(); ++c) {
      // The method name reads left-aligned, numbers right-aligned.
      out << (c ? "  " : "") << (c == 1 ? std::left : std::right) << std::setw(int(width[c])) << line[c];
    }
    out << '\n';
  }
}

void write_csv(ByteSink& out, const std::vector<Row>& rows) {
  std::string text = join_names(kColumns, ",") + '\n';
  for (const Row& r : rows) text += join_names(fields(r, true), ",") + '\n';
  out.write(text);
}

// N thresholds from a to b inclusive, evenly spaced (a alone for N = 1). The
// ends are exactly a and b; the others are rounded to 12 significant digits
// of the span (so 0.1 steps print as 0.2, not 0.19999999999999998).
std::vector<double> thresholds(double a, double b, Index n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  const double span = std::abs(b - a);
  const double scale = span > 0.0 ? std::pow(10.0, 12.0 - std::floor(std::log10(span))) : 0.0;
  for (Index i = 0; i < n; ++i) {
    double v = n == 1 ? a : i == n - 1 ? b : a + (b - a) * (double(i) / double(n - 1));
    // Powers of ten up to 1e22 are exact doubles, so the division rounds once.
    if (i > 0 && i < n - 1 && scale >= 1.0 && scale <= 1e22) v = std::round(v * scale) / scale;
    t[std::size_t(i)] = v;
  }
  return t;
}

std::vector<MeshMethod> parse_methods(const std::vector<std::string>& names) {
  if (names.empty()) return all_mesh_methods();
  std::vector<MeshMethod> methods;
  for (const std::string& name : names) {
    if (name.empty()) throw InputError("--method: empty method name in the list (methods: " + join_names(mesh_method_names()) + ")");
    try {
      const MeshMethod m = mesh_method_from_name(name);
      if (std::find(methods.begin(), methods.end(), m) == methods.end()) methods.push_back(m);
    } catch (const InputError& e) {
      throw InputError(std::string("--method: ") + e.what());
    }
  }
  return methods;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void run_sweep(const SweepArgs& args) {
  // Everything that can be checked is checked before the long work starts.
  const std::vector<MeshMethod> methods = parse_methods(split_list(args.methods));
  if (args.from && !std::isfinite(*args.from)) throw InputError("--from: the threshold must be a finite number");
  if (args.to && !std::isfinite(*args.to)) throw InputError("--to: the threshold must be a finite number");
  note_input_file(args.input);
  if (!args.csv.empty()) check_output(args.csv);
  std::filesystem::path gnuplot;
  if (!args.chart.empty()) {
    if (!written_in_place(args.chart) && std::filesystem::path(args.chart).extension() != ".png")
      throw InputError(args.chart + ": --chart writes PNG; give the file a .png extension");
    check_output(args.chart);
    gnuplot = find_gnuplot("--chart");
  }
  check_distinct_outputs({{"--csv", args.csv}, {"--chart", args.chart}});
  ThreadLimit limit(args.grid.threads);
  args.grid.check_scene_grid(args.input, args.volume.read_options());

  LoadedInput in = load_input(args.input, args.grid.voxelize(), args.volume.read_options());

  args.volume.reduce(in);
  const ValueRange range = in.volume.range();
  const NonFinitePlan non_finite = plan_non_finite(args.input, in.volume, range, args.non_finite);
  if ((!args.from || !args.to) && !range.has_finite)
    throw InputError(args.input + ": the volume has no finite sample; give --from and --to");
  const double from = args.from ? *args.from : double(range.min);
  const double to = args.to ? *args.to : double(range.max);
  const std::vector<double> isos = thresholds(from, to, args.count);

  const Index outside = Index(std::count_if(isos.begin(), isos.end(), [&](double iso) {
    return !range.has_finite || iso < double(range.min) || iso > double(range.max);
  }));
  if (outside > 0)
    std::cerr << "isomesh sweep: warning: " << outside << " of " << isos.size() << " thresholds lie outside the value range ["
              << range.min << ", " << range.max << "]: their meshes are empty\n";
  if (range.has_finite && range.min == range.max && !non_finite.found.any())
    std::cerr << "isomesh sweep: warning: the volume is constant (" << range.min << "): every mesh is empty\n";

  MeshOptions options = args.grid.mesh_options();
  // One pass over the samples for block ranges lets every threshold skip the
  // blocks far from it (the meshes are the same). Not when non-finite
  // samples are replaced per threshold: then the volume changes each time.
  std::optional<BlockRange> blocks;
  if (!non_finite.rule) options.blocks = &blocks.emplace(in.volume, 16);

  ProgressLine progress("sweep", args.quiet);
  const std::size_t total = isos.size() * methods.size();
  std::vector<Row> rows;
  rows.reserve(total);
  std::optional<DenseVolume> replaced;  // a copy with non-finite samples replaced for the current threshold
  for (double iso : isos) {
    if (non_finite.rule) {
      replaced = in.volume;
      non_finite.apply(*replaced, iso);
    }
    const DenseVolume& volume = replaced ? *replaced : in.volume;
    for (MeshMethod method : methods) {
      const auto t = std::chrono::steady_clock::now();
      const IndexedMesh mesh = extract_isosurface(volume, iso, method, options);
      Row row;
      row.seconds = seconds_since(t);
      row.iso = iso;
      row.method = to_string(method);
      row.m = measure_mesh(mesh);
      rows.push_back(std::move(row));
      if (rows.size() < total)
        progress.status(std::to_string(rows.size()) + " of " + std::to_string(total) + " meshes (iso " + format_number(iso) + ", " +
                        to_string(method) + ")");
    }
  }

  if (!args.quiet) {
    const GridGeometry& g = in.volume.geometry();
    std::cout << "# input " << args.input << " (" << to_string(in.kind) << (in.description.empty() ? "" : ": " + in.description)
              << ")\n# grid " << g.nx() << " x " << g.ny() << " x " << g.nz() << ", value range [" << format_number(range.min)
              << ", " << format_number(range.max) << "]\n";
    Report nf;
    non_finite.report(nf);
    std::cout << "# non_finite " << nf.json()["non_finite"].dump() << "\n# vertex_rule "
              << (args.grid.raw() ? "raw (--vertex-rule raw)" : "kept " + format_number(options.min_edge_fraction) + " of an edge from samples")
              << "; seconds: extraction only\n";
    print_table(std::cout, rows);
  }

  // Both outputs are written under temporary names, then renamed together.
  std::optional<OutputFile> csv_out, chart_out;
  if (!args.csv.empty()) {
    csv_out.emplace(args.csv);
    write_csv(*csv_out, rows);
  }
  if (!args.chart.empty()) {
    chart_out.emplace(args.chart);
    std::vector<ChartSeries> series;
    for (MeshMethod method : methods) {
      ChartSeries s;
      s.name = to_string(method);
      s.panels.resize(3);
      for (const Row& r : rows) {
        if (r.method != s.name) continue;
        s.x.push_back(r.iso);
        s.panels[0].push_back(r.m.area);
        s.panels[1].push_back(double(r.m.components));
        s.panels[2].push_back(double(r.m.euler));
      }
      series.push_back(std::move(s));
    }
    ChartSpec spec;
    const GridGeometry& g = in.volume.geometry();
    spec.title = "isomesh sweep " + args.input + " (" + std::to_string(g.nx()) + " x " + std::to_string(g.ny()) + " x " +
                 std::to_string(g.nz()) + (args.grid.raw() ? ", raw" : "") + ")";
    spec.x_label = "threshold";
    spec.panel_labels = {"area", "components", "Euler characteristic"};
    spec.panel_integer = {false, true, true};
    render_line_chart(gnuplot, *chart_out, spec, series);
  }
  if (csv_out) csv_out->commit();
  if (chart_out) chart_out->commit();
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand("sweep", command_description("sweep"));
  cmd->footer(std::string(
      "For each threshold (--count values from --from to --to inclusive, evenly spaced;\n"
      "--from may exceed --to for a descending sweep; with --count 1 only --from) and each\n"
      "method, prints one row: iso, method, vertices, triangles, area, volume, components,\n"
      "euler (Euler characteristic), boundary_loops, non_manifold_edges, degenerate_triangles,\n"
      "seconds (extraction only). The figures are those `isomesh extract --iso V --stats` gives.\n"
      "The '# vertex_rule' line says where vertices go at samples equal to the threshold: kept\n"
      "a fraction of an edge away from them (extract's min_edge_fraction), so that no triangle\n"
      "has zero area, or on them (raw).\n"
      "Lines before the table start with '#'. Progress goes to stderr (a terminal)\n"
      "once a run lasts a second.\n"
      "--csv writes the rows with exact numbers (the iso column can be passed to --iso).\n"
      "--chart draws area, components and Euler characteristic against the threshold, one\n"
      "line per method, with gnuplot (Debian's gnuplot-nox; $ISOMESH_GNUPLOT overrides), stopped\n"
      "after 120 s ($ISOMESH_GNUPLOT_TIMEOUT seconds).\n"
      "Inside is where the value is at or above the threshold; samples equal to it are inside\n"
      "(vertices kept 1e-6 of an edge from them unless --vertex-rule raw).\n") +
      volume_help + non_finite_help +
      "\nExit codes: 0 ok, 2 bad input or option or unwritable output (no file is written),\n"
      "1 failed write (disk full) or internal failure (including gnuplot failing), 128 + N when\n"
      "stopped by signal N.");
  cmd->add_option("input", args->input, "Scene name, scene file (.json) or volume file")->required()->check(non_empty());
  cmd->add_option("--from", args->from, "First threshold (default: the smallest finite sample)")->check(finite_real());
  cmd->add_option("--to", args->to, "Last threshold (default: the largest finite sample)")->check(finite_real());
  cmd->add_option("--count,-n", args->count, "Number of thresholds")->check(whole_in(1, 100000))->capture_default_str();
  // Split by split_list(), not CLI11's delimiter, which drops empty items ("mc,,mc33").
  cmd->add_option("--method", args->methods, "Methods, comma separated (default: all: " + join_names(mesh_method_names(), ",") + ")")
      ->check(list_of(one_of(mesh_method_names(), "method")));
  // bench's old spelling, refused with the name every command uses (exit code 2), out of --help.
  cmd->add_option_function<std::string>("--methods", [](const std::string&) {
       throw InputError("--methods: renamed --method (a comma-separated list, as in bench)");
     })
      ->expected(0, 1)  // refused with the hint even with no value
      ->group("");
  cmd->add_option("--csv", args->csv, "Also write the rows as CSV to this file")->check(non_empty());
  cmd->add_option("--chart", args->chart, "Also draw area, components and Euler characteristic against threshold (PNG)")
      ->check(non_empty());
  add_grid_options(*cmd, args->grid);
  add_volume_options(*cmd, args->volume);
  add_non_finite_options(*cmd, args->non_finite);
  cmd->add_flag("--quiet,-q", args->quiet, "Print no table and no progress (only write the files)");
  cmd->callback([args] { run_sweep(*args); });
}

}  // namespace isomesh::cli
