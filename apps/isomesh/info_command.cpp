// isomesh info INPUT [--bins N] [--stats FILE.json]: what a volume holds
// (grid, orientation, values, their distribution) and thresholds to try.
#include "info_command.h"

#include "command_summaries.h"

#include "grid_options.h"
#include "option_checks.h"
#include "volume_options.h"
#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/input_source.h"
#include "isomesh/volume/histogram.h"
#include "isomesh/volume/threshold_suggestions.h"

#include <algorithm>
#include <iostream>
#include <memory>

namespace isomesh::cli {
namespace {

struct InfoArgs {
  std::string input;
  GridArgs grid;
  VolumeArgs volume;
  int bins = 16;
  std::string stats;
};

// One text line per bin: its value range, count and a bar.
std::string histogram_lines(const ValueHistogram& h) {
  std::string out;
  const std::uint64_t top = h.counts.empty() ? 0 : *std::max_element(h.counts.begin(), h.counts.end());
  for (std::size_t b = 0; b < h.counts.size(); ++b) {
    const double lo = h.min + double(b) * h.bin_width(), hi = lo + h.bin_width();
    std::string line = "  [" + format_number(lo, 5) + ", " + format_number(hi, 5) + (b + 1 == h.counts.size() ? "]" : ")");
    line.resize(std::max<std::size_t>(line.size(), 26), ' ');
    std::string count = std::to_string(h.counts[b]);
    count.insert(count.begin(), std::max<std::size_t>(count.size(), 11) - count.size(), ' ');
    const std::size_t bar = top ? std::size_t(40.0 * double(h.counts[b]) / double(top) + 0.5) : 0;
    out += "\n" + line + count + "  " + std::string(bar, '#');
  }
  return out;
}

void run_info(const InfoArgs& args) {
  note_input_file(args.input);
  if (!args.stats.empty()) check_output(args.stats);
  ThreadLimit limit(args.grid.threads);
  args.grid.check_scene_grid(args.input, args.volume.read_options());
  // Integer scans stay at their stored type: the histogram comes from the
  // count of each stored value.
  const bool keep_stored_type = args.volume.roi.empty() && args.volume.downsample == 1;
  LoadedInput in = load_input(args.input, args.grid.voxelize(), args.volume.read_options(), keep_stored_type);
  args.volume.reduce(in);
  const GridGeometry g = in.geometry();
  const ValueRange range = in.range();
  auto histogram = [&](int bins) { return in.stored ? value_histogram(*in.stored, bins) : value_histogram(in.volume, bins); };

  Report r;
  add_input(r, in, g);
  r.add("samples", g.sample_count());
  r.add("value_range", {range.min, range.max}, range.has_finite ? "[" + format_number(range.min) + ", " + format_number(range.max) + "]" : "no finite sample");
  r.add("nan_samples", range.nan_count);
  r.add("inf_samples", range.inf_count);

  const ValueHistogram fine = histogram(kSuggestionBins);
  nlohmann::json pct = nlohmann::json::object();
  std::string pct_line;
  // Stored integers: the stored values themselves (nearest rank), not fractions of a bin.
  const std::vector<double> qs = {0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99};
  const std::vector<double> exact = in.stored ? stored_percentiles(*in.stored, qs) : std::vector<double>{};
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const double q = qs[i];
    const double v = exact.empty() ? fine.percentile(q) : exact[i];
    const std::string name = format_number(100.0 * q, 3) + "%";
    pct[name] = v;
    pct_line += (pct_line.empty() ? "" : ", ") + name + " " + format_number(v, 5);
  }
  r.add("percentiles", pct, fine.total ? pct_line : "none");
  const ValueHistogram coarse = histogram(args.bins);
  r.add("histogram", {{"min", coarse.min}, {"max", coarse.max}, {"counts", coarse.counts}},
        std::to_string(coarse.counts.size()) + " bins" + (coarse.total ? histogram_lines(coarse) : std::string(" (no finite sample)")));

  const bool said_hu = in.volume_info && in.volume_info->hounsfield;
  const bool hu = looks_like_hounsfield(fine, said_hu);
  nlohmann::json sj = nlohmann::json::array();
  std::string s_line;
  for (const ThresholdSuggestion& s : suggest_thresholds(fine, said_hu)) {
    sj.push_back({{"name", s.name}, {"value", s.value}, {"reason", s.reason}});
    s_line += "\n  --iso " + format_number(s.value, 6) + "   " + s.name + ": " + s.reason;
  }
  r.add("values_look_like_hounsfield", hu, said_hu ? "yes (the scanner says so)" : hu ? "yes (a guess: they reach air and bone)" : "no");
  r.add("suggested_thresholds", sj, sj.empty() ? "none (constant or empty volume)" : std::to_string(sj.size()) + s_line);
  r.print(std::cout);
  if (!args.stats.empty()) r.save(args.stats);
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd = app.add_subcommand("info", command_description("info"));
  cmd->footer(std::string(
      "INPUT is anything extract takes; scenes are voxelized first (--resolution).\n"
      "Suggested thresholds: Otsu's two-class threshold; for CT numbers in Hounsfield\n"
      "units also skin (-500) and bone (300). Otsu uses 1024 bins of the finite samples;\n"
      "percentiles are stored values for integer samples (nearest rank), else read from those bins.\n") + volume_help);
  cmd->add_option("input", args->input, "Scene name, scene file or volume file")->required()->check(non_empty());
  add_grid_options(*cmd, args->grid, false);  // info makes no mesh
  add_volume_options(*cmd, args->volume);
  cmd->add_option("--bins", args->bins, "Bins of the printed histogram")->capture_default_str()->check(whole_in(1, 4096));
  cmd->add_option("--stats", args->stats, "Also write the printed figures as JSON to this file")->check(non_empty());
  cmd->callback([args] { run_info(*args); });
}

}  // namespace isomesh::cli
