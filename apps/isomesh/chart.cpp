#include "chart.h"

#include "chart_palette.h"
#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/core/interrupt_cleanup.h"
#include "isomesh/io/output_file.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <chrono>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace isomesh::cli {
namespace fs = std::filesystem;
namespace {

// A gnuplot single-quoted string: no escapes but '' for a quote.
std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q += "''";
    else if (c == '\n' || c == '\r') q += ' ';
    else q += c;
  }
  return q + "'";
}

// gnuplot's words for the first error in its messages.
std::string first_error_line(const std::string& log) {
  std::istringstream f(log);
  std::string line, first;
  while (std::getline(f, line)) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    if (first.empty()) first = line;
    if (line.find("rror") != std::string::npos) return line;
  }
  return first;
}

// How long gnuplot may take ($ISOMESH_GNUPLOT_TIMEOUT seconds, default 120):
// a chart takes well under a second; a gnuplot that hangs must not hold the run.
double gnuplot_timeout_seconds() {
  if (const char* env = std::getenv("ISOMESH_GNUPLOT_TIMEOUT"); env && *env) {
    char* end = nullptr;
    const double t = std::strtod(env, &end);
    if (end && *end == '\0' && t > 0.0 && t <= 86400.0) return t;
    throw InputError("ISOMESH_GNUPLOT_TIMEOUT='" + std::string(env) + "': must be a number of seconds in (0, 86400]");
  }
  return 120.0;
}

struct GnuplotRun {
  int status = -1;        // exit code, -1 if it did not exit normally
  std::string image, log;  // its stdout (the PNG) and stderr
};

// Runs gnuplot with the script on stdin, the image from stdout and its
// messages from stderr, all through pipes (no temporary files to leave or to
// fail on), killed after the timeout.
GnuplotRun run_gnuplot(const fs::path& program, const std::string& script) {
  int in[2], out[2], err[2];
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0)
    throw std::runtime_error("cannot make pipes for gnuplot: " + std::string(std::strerror(errno)));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], 0);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_adddup2(&actions, err[1], 2);
  std::string prog = program.string();
  char* argv[] = {prog.data(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, prog.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(in[0]);
  ::close(out[1]);
  ::close(err[1]);
  if (rc != 0) {
    ::close(in[1]);
    ::close(out[0]);
    ::close(err[0]);
    throw std::runtime_error("cannot run " + prog + ": " + std::strerror(rc));
  }
  const KillOnInterrupt kill_on_interrupt(pid);
  ::fcntl(in[1], F_SETFL, O_NONBLOCK);
  GnuplotRun r;
  std::size_t sent = 0;
  int to_child = in[1];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(gnuplot_timeout_seconds());
  bool timed_out = false;
  for (int open_outputs = 2; open_outputs > 0;) {
    pollfd fds[3] = {{out[0], POLLIN, 0}, {err[0], POLLIN, 0}, {to_child, POLLOUT, 0}};
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    const int n = ::poll(fds, to_child >= 0 ? 3 : 2, int(std::min<long long>(left, 1000)));
    if (n < 0 && errno != EINTR) break;
    if (to_child >= 0 && (fds[2].revents & (POLLOUT | POLLERR | POLLHUP))) {
      const ssize_t w = ::write(to_child, script.data() + sent, script.size() - sent);
      if (w > 0) sent += std::size_t(w);
      if (w < 0 && errno != EAGAIN && errno != EINTR) sent = script.size();  // gnuplot closed its input
      if (sent == script.size()) {
        ::close(to_child);
        to_child = -1;
      }
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[1 << 16];
      const ssize_t got = ::read(fds[i].fd, buf, sizeof buf);
      if (got > 0) (i == 0 ? r.image : r.log).append(buf, std::size_t(got));
      else if (got == 0 || (errno != EINTR && errno != EAGAIN)) {
        ::close(fds[i].fd);
        (i == 0 ? out[0] : err[0]) = -1;
        --open_outputs;
      }
    }
  }
  if (to_child >= 0) ::close(to_child);
  if (out[0] >= 0) ::close(out[0]);
  if (err[0] >= 0) ::close(err[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (timed_out)
    throw std::runtime_error("gnuplot (" + prog + ") did not finish within " + format_number(gnuplot_timeout_seconds()) +
                             " s and was stopped (ISOMESH_GNUPLOT_TIMEOUT sets the limit)");
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// pngcairo where gnuplot has it (anti-aliased), else png; the image to stdout.
// Not enhanced: titles and names are drawn as given (`_2` is no subscript).
void terminal(std::ostream& g, int width, int height) {
  g << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "  set terminal pngcairo noenhanced size " << width << "," << height << " font 'Sans,10'\n"
    << "} else {\n"
    << "  set terminal png noenhanced size " << width << "," << height << "\n"
    << "}\n"
    << "set output\n";
}

// A whole PNG: the signature, and the IEND chunk (with its CRC) at the end.
bool complete_png(const std::string& bytes) {
  static const std::string signature = "\x89PNG\r\n\x1a\n";
  static const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return bytes.size() > signature.size() + iend.size() && bytes.compare(0, signature.size(), signature) == 0 &&
         bytes.compare(bytes.size() - iend.size(), iend.size(), iend) == 0;
}

// Runs the script and writes the image into `png`; else throws with gnuplot's error.
void draw(const fs::path& gnuplot, const std::string& script, OutputFile& png) {
  const GnuplotRun r = run_gnuplot(gnuplot, script);
  if (r.status != 0 || !complete_png(r.image)) {
    const std::string why = first_error_line(r.log);
    throw std::runtime_error(output_name(png.target()) + ": gnuplot (" + gnuplot.string() + ") failed" +
                             (r.status > 0 ? " with exit code " + std::to_string(r.status) : r.status < 0 ? " (killed)" : "") +
                             (r.status == 0 ? ": it made no complete PNG" : "") + (why.empty() ? "" : ": " + why));
  }
  png.write(r.image);
}

// A gnuplot datablock: `name << EOD`, the lines, `EOD`.
void datablock(std::ostream& g, const std::string& name, const std::string& lines) {
  g << name << " << EOD\n" << lines << "EOD\n";
}

bool executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

// Every series name over the panels, in the order first met: its index picks its style.
std::vector<std::string> series_names(const XyChartSpec& spec) {
  std::vector<std::string> names;
  for (const XyPanel& p : spec.panels)
    for (const XySeries& s : p.series)
      if (std::find(names.begin(), names.end(), s.name) == names.end()) names.push_back(s.name);
  return names;
}

// A series' look: its colour and marker, a dash pattern once the colours repeat;
// the first line and marker largest, so that later ones drawn over it (equal
// figures, as mc's and mc33's often are) leave both visible.
std::string style_of(std::size_t k) {
  const ChartColour c = kChartColours[k % kChartColours.size()];
  char colour[8];
  std::snprintf(colour, sizeof colour, "#%02x%02x%02x", c.r, c.g, c.b);
  return std::string(k == 0 ? "lw 3.5" : "lw 1.5") + " dt " + std::to_string(1 + k / kChartColours.size()) + " pt " +
         std::to_string(kChartPoints[k % kChartPoints.size()]) + (k == 0 ? " ps 1.4" : " ps 0.9") + " lc rgb '" + colour + "'";
}

struct Range {
  double lo = 0.0, hi = 1.0;
};

// An axis over the values: whole decades on a log axis; else the values with
// 5% to spare (whole numbers, at least 1, for whole numbers), never below zero
// when every value is >= 0 (areas and counts do not go negative).
Range axis_range(const std::vector<double>& values, bool log, bool integer) {
  double lo = 0.0, hi = 0.0;
  bool any = false;
  for (double v : values) {
    if (!std::isfinite(v) || (log && v <= 0.0)) continue;
    lo = any ? std::min(lo, v) : v;
    hi = any ? std::max(hi, v) : v;
    any = true;
  }
  if (!any) return log ? Range{1.0, 10.0} : Range{0.0, 1.0};
  if (log) {
    Range r{std::pow(10.0, std::floor(std::log10(lo))), std::pow(10.0, std::ceil(std::log10(hi)))};
    if (r.hi <= r.lo) r.hi = 10.0 * r.lo;
    return r;
  }
  const bool non_negative = lo >= 0.0;
  Range r;
  if (integer) {
    const double pad = std::max(1.0, std::ceil(0.05 * (hi - lo)));
    r = {std::floor(lo) - pad, std::ceil(hi) + pad};
  } else {
    const double pad = hi > lo ? 0.05 * (hi - lo) : lo != 0.0 ? 0.05 * std::abs(lo) : 1.0;
    r = {lo - pad, hi + pad};
  }
  if (non_negative && r.lo < 0.0) r.lo = 0.0;
  return r;
}

// Rectangles in pixels, from the image's top left.
struct Rect {
  double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;
  bool overlaps(const Rect& o) const { return left < o.right && o.left < right && top < o.bottom && o.top < bottom; }
  bool inside(const Rect& o) const { return left >= o.left && right <= o.right && top >= o.top && bottom <= o.bottom; }
};

// Where everything goes, so that nothing meets: the chart's title on top, the
// panels on a grid (each plot frame with room for its title, tick labels and
// axis labels), the legend in a band of its own below them.
struct Layout {
  std::vector<Rect> plots;
  Rect legend;
  int legend_columns = 1;
};

Layout layout_of(const XyChartSpec& spec, const std::vector<std::string>& names) {
  const double w = spec.width, h = spec.height;
  std::size_t longest = 1;
  for (const std::string& n : names) longest = std::max(longest, n.size());
  const double entry = 7.0 * double(longest) + 80.0;  // sample line, marker and name
  Layout l;
  l.legend_columns = std::clamp(int((w - 40.0) / entry), 1, std::max(1, int(names.size())));
  const int legend_rows = int((names.size() + std::size_t(l.legend_columns) - 1) / std::size_t(l.legend_columns));
  const double legend_height = names.empty() ? 0.0 : 20.0 * legend_rows + 24.0;
  const double title_height = 40.0;
  const bool panel_titles = std::any_of(spec.panels.begin(), spec.panels.end(), [](const XyPanel& p) { return !p.title.empty(); });
  const double cell_w = w / spec.columns, cell_h = (h - title_height - legend_height) / spec.rows;
  for (int r = 0; r < spec.rows; ++r)
    for (int c = 0; c < spec.columns; ++c)
      l.plots.push_back({c * cell_w + 85.0, title_height + r * cell_h + (panel_titles ? 30.0 : 10.0), (c + 1) * cell_w - 25.0,
                         title_height + (r + 1) * cell_h - 55.0});
  l.legend = {10.0, h - legend_height, w - 10.0, h - 4.0};
  return l;
}

// The point labels of a panel that fit: beside their point (right or left,
// above or below, or centred above or below), inside the frame, clear of every
// marker and of the labels placed before; the others are left out.
std::string point_labels(const XyPanel& panel, const Rect& frame, const Range& xr, const Range& yr, double width, double height) {
  auto at = [](double v, const Range& r, bool log, double a, double b) {
    const double t = log ? std::log10(v) : v, t0 = log ? std::log10(r.lo) : r.lo, t1 = log ? std::log10(r.hi) : r.hi;
    return a + (t - t0) / (t1 - t0) * (b - a);
  };
  struct Point {
    double x, y;
    const std::string* label;
  };
  std::vector<Point> points;
  for (const XySeries& s : panel.series)
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || (panel.log_x && s.x[i] <= 0.0) || (panel.log_y && s.y[i] <= 0.0)) continue;
      points.push_back({at(s.x[i], xr, panel.log_x, frame.left, frame.right), at(s.y[i], yr, panel.log_y, frame.bottom, frame.top),
                        i < s.labels.size() && !s.labels[i].empty() ? &s.labels[i] : nullptr});
    }
  std::vector<Rect> taken;
  for (const Point& p : points) taken.push_back({p.x - 6.0, p.y - 6.0, p.x + 6.0, p.y + 6.0});  // the largest marker's size
  std::ostringstream g;
  for (const Point& p : points) {
    if (!p.label) continue;
    const double w = 6.5 * double(p.label->size()) + 4.0, h = 12.0;
    const Rect candidates[] = {{p.x + 7.0, p.y - h - 2.0, p.x + 7.0 + w, p.y - 2.0}, {p.x + 7.0, p.y + 2.0, p.x + 7.0 + w, p.y + 2.0 + h},
                               {p.x - 7.0 - w, p.y - h - 2.0, p.x - 7.0, p.y - 2.0}, {p.x - 7.0 - w, p.y + 2.0, p.x - 7.0, p.y + 2.0 + h},
                               {p.x - w / 2, p.y - h - 7.0, p.x + w / 2, p.y - 7.0},   {p.x - w / 2, p.y + 7.0, p.x + w / 2, p.y + 7.0 + h}};
    for (const Rect& c : candidates) {
      if (!c.inside(frame) || std::any_of(taken.begin(), taken.end(), [&](const Rect& t) { return c.overlaps(t); })) continue;
      taken.push_back(c);
      g << "set label " << quoted(*p.label) << " at screen " << format_exact((c.left + 2.0) / width) << ","
        << format_exact(1.0 - 0.5 * (c.top + c.bottom) / height) << " left front font ',8'\n";
      break;
    }
  }
  return g.str();
}

// gnuplot's margins set to put the plot frame at `r` exactly.
void frame_at(std::ostream& g, const Rect& r, double width, double height) {
  g << "set lmargin at screen " << format_exact(r.left / width) << "\nset rmargin at screen " << format_exact(r.right / width)
    << "\nset tmargin at screen " << format_exact(1.0 - r.top / height) << "\nset bmargin at screen "
    << format_exact(1.0 - r.bottom / height) << "\n";
}

std::string xy_chart_script(const XyChartSpec& spec) {
  std::ostringstream g;
  for (std::size_t p = 0; p < spec.panels.size(); ++p)
    for (std::size_t si = 0; si < spec.panels[p].series.size(); ++si) {
      const XySeries& s = spec.panels[p].series[si];
      std::string d = "# " + s.name + "\n";
      for (std::size_t i = 0; i < s.x.size(); ++i) d += format_exact(s.x[i]) + ' ' + format_exact(s.y[i]) + '\n';
      datablock(g, "$p" + std::to_string(p) + "s" + std::to_string(si), d);
    }
  terminal(g, spec.width, spec.height);
  const std::vector<std::string> names = series_names(spec);
  auto index_of = [&](const std::string& name) { return std::size_t(std::find(names.begin(), names.end(), name) - names.begin()); };
  const Layout layout = layout_of(spec, names);
  const double w = spec.width, h = spec.height;
  g << "set datafile commentschars '#'\n"
    << "set multiplot title " << quoted(spec.title) << " font ',12'\n"
    << "set grid\nset key off\nset format x '%g'\n";
  for (std::size_t p = 0; p < spec.panels.size() && p < layout.plots.size(); ++p) {
    const XyPanel& panel = spec.panels[p];
    std::vector<double> xs, ys;
    for (const XySeries& s : panel.series) {
      xs.insert(xs.end(), s.x.begin(), s.x.end());
      ys.insert(ys.end(), s.y.begin(), s.y.end());
    }
    const Range xr = axis_range(xs, panel.log_x, false), yr = axis_range(ys, panel.log_y, panel.integer_y);
    frame_at(g, layout.plots[p], w, h);
    g << "set title " << quoted(panel.title) << "\nset xlabel " << quoted(panel.x_label) << "\nset ylabel " << quoted(panel.y_label) << "\n"
      << (panel.log_x ? "set logscale x\n" : "unset logscale x\n") << (panel.log_y ? "set logscale y\n" : "unset logscale y\n")
      << "set xrange [" << format_exact(xr.lo) << ":" << format_exact(xr.hi) << "]\n"
      << "set yrange [" << format_exact(yr.lo) << ":" << format_exact(yr.hi) << "]\n";
    if (panel.integer_y) g << "set format y '%.0f'\n" << (yr.hi - yr.lo <= 12.0 ? "set ytics 1\n" : "set ytics autofreq\n");
    else g << "set format y '%g'\nset ytics autofreq\n";
    g << "unset label\n" << point_labels(panel, layout.plots[p], xr, yr, w, h) << "plot ";
    for (std::size_t s = 0; s < panel.series.size(); ++s)
      g << (s ? ", \\\n     " : "") << "$p" << p << "s" << s << " using 1:2 with linespoints " << style_of(index_of(panel.series[s].name))
        << " notitle";
    if (panel.series.empty()) g << "NaN notitle";
    g << "\n";
  }
  if (!names.empty()) {
    // The legend: a plot with no frame, axes or data, only its key, in the band below the panels.
    frame_at(g, layout.legend, w, h);
    g << "unset title\nunset xlabel\nunset ylabel\nunset label\nunset logscale\nunset border\nunset tics\nunset grid\n"
      << "set xrange [0:1]\nset yrange [0:1]\n"
      << "set key on inside center center horizontal Left reverse maxcols " << layout.legend_columns << " samplen 3 spacing 1.3 font ',10'\n"
      << "plot ";
    for (std::size_t k = 0; k < names.size(); ++k)
      g << (k ? ", \\\n     " : "") << "NaN with linespoints " << style_of(k) << " title " << quoted(names[k]);
    g << "\n";
  }
  g << "unset multiplot\nset output\n";
  return g.str();
}

}  // namespace

fs::path find_gnuplot(const std::string& option_name) {
  (void)gnuplot_timeout_seconds();  // a bad $ISOMESH_GNUPLOT_TIMEOUT is an error before the work, not after
  const std::string hint = "install Debian's gnuplot-nox (apt-get install gnuplot-nox) or drop " + option_name;
  if (const char* env = std::getenv("ISOMESH_GNUPLOT"); env && *env) {
    if (executable(env)) return env;
    throw InputError(option_name + ": ISOMESH_GNUPLOT='" + env + "' is not an executable file; " + hint);
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const fs::path p = fs::path(dir) / "gnuplot";
    if (executable(p)) return p;
  }
  throw InputError(option_name + ": charts are drawn by gnuplot, which is not on the PATH; " + hint);
}

void render_line_chart(const fs::path& gnuplot, OutputFile& out, const ChartSpec& spec, const std::vector<ChartSeries>& series) {
  XyChartSpec xy;
  xy.title = spec.title;
  xy.rows = int(spec.panel_labels.size());
  xy.columns = 1;
  xy.width = spec.width;
  xy.height = spec.height;
  for (std::size_t p = 0; p < spec.panel_labels.size(); ++p) {
    XyPanel panel;
    panel.x_label = spec.x_label;
    panel.y_label = spec.panel_labels[p];
    panel.integer_y = p < spec.panel_integer.size() && spec.panel_integer[p];
    for (const ChartSeries& s : series) panel.series.push_back({s.name, s.x, s.panels[p], {}});
    xy.panels.push_back(std::move(panel));
  }
  render_xy_chart(gnuplot, out, xy);
}

void render_xy_chart(const fs::path& gnuplot, OutputFile& out, const XyChartSpec& spec) {
  draw(gnuplot, xy_chart_script(spec), out);
}

}  // namespace isomesh::cli
