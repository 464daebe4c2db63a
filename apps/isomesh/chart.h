#pragma once
// Line charts rendered to PNG by gnuplot (Debian's gnuplot-nox), run as a
// subprocess: the script and its data (datablocks) on its stdin, the image
// from its stdout, no temporary files; stopped after $ISOMESH_GNUPLOT_TIMEOUT
// seconds (default 120). VTK's charts need an X server here; gnuplot's png and
// pngcairo terminals do not.
#include "isomesh/io/output_file.h"

#include <filesystem>
#include <string>
#include <vector>

namespace isomesh::cli {

struct ChartSeries {
  std::string name;        // one line per series, named in the key
  std::vector<double> x;   // shared by every panel
  std::vector<std::vector<double>> panels;  // y values per panel, each as long as x
};

struct ChartSpec {
  std::string title;
  std::string x_label;
  std::vector<std::string> panel_labels;  // y-axis label of each panel, top to bottom
  std::vector<bool> panel_integer;        // panels whose values are whole numbers (ticks on integers)
  int width = 900;
  int height = 1200;
};

// The gnuplot to run: $ISOMESH_GNUPLOT if set, else `gnuplot` on the PATH.
// Throws InputError (exit code 2) naming what is missing and how to install it.
std::filesystem::path find_gnuplot(const std::string& option_name);

// Scatter-line charts on a grid of panels (rows × columns), each panel with
// its own series of (x, y) points, optional point labels and log axes. A
// series keeps its colour and marker (chart_palette.h) in every panel, by
// name; one legend for the whole chart sits below the panels, off the data.
// Point labels that would overlap another label or a marker are left out.
// Text is drawn as given (no enhanced-text markup: `skull_2` stays `skull_2`),
// and the axis of values that are all >= 0 does not go below 0.
struct XySeries {
  std::string name;
  std::vector<double> x, y;
  std::vector<std::string> labels;  // empty, or one per point (drawn beside it)
};
struct XyPanel {
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  bool integer_y = false;  // whole-number ticks
  std::vector<XySeries> series;
};
struct XyChartSpec {
  std::string title;
  int rows = 1, columns = 1;
  int width = 1200, height = 1200;
  std::vector<XyPanel> panels;  // row by row
};
void render_xy_chart(const std::filesystem::path& gnuplot, OutputFile& png, const XyChartSpec& spec);

// Renders the panels one above the other into `png` (render_xy_chart with one
// column). Both throw std::runtime_error naming png and with gnuplot's first
// error line if it fails.
void render_line_chart(const std::filesystem::path& gnuplot, OutputFile& png, const ChartSpec& spec,
                       const std::vector<ChartSeries>& series);

}  // namespace isomesh::cli
