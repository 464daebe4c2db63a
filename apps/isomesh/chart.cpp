#include "chart.h"

#include "report.h"

#include "isomesh/core/error.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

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

// A temporary folder, removed with everything in it when this goes.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "isomesh-chart-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary folder: " + std::string(std::strerror(errno)));
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string first_error_line(const fs::path& log) {
  std::ifstream f(log);
  std::string line, first;
  while (std::getline(f, line)) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;
    if (first.empty()) first = line;
    if (line.find("rror") != std::string::npos) return line;
  }
  return first;
}

// How long gnuplot may take: a chart takes it well under a second, and one
// that never returns must not hold the command (and its temporary files)
// forever. $ISOMESH_GNUPLOT_TIMEOUT (seconds) overrides.
constexpr double kDefaultTimeoutSeconds = 120.0;

double timeout_seconds() {
  const char* env = std::getenv("ISOMESH_GNUPLOT_TIMEOUT");
  if (!env || !*env) return kDefaultTimeoutSeconds;
  char* end = nullptr;
  const double t = std::strtod(env, &end);
  if (*end != '\0' || !(t > 0.0 && t <= 86400.0))
    throw InputError(std::string("ISOMESH_GNUPLOT_TIMEOUT='") + env + "': expected seconds in (0, 86400]");
  return t;
}

// Runs `program script` with stdin from /dev/null and stdout and stderr into
// `log`; returns the exit status (-1 if it did not exit normally). Kills it
// and throws if it runs longer than timeout_seconds().
int run(const fs::path& program, const fs::path& script, const fs::path& log) {
  const double timeout = timeout_seconds();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::string prog = program.string(), arg = script.string();
  char* argv[] = {prog.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, prog.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("cannot run " + prog + ": " + std::strerror(rc));
  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  for (;;) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw std::runtime_error("waiting for " + prog + ": " + std::strerror(errno));
    if (std::chrono::steady_clock::now() >= deadline) {
      ::kill(pid, SIGKILL);
      while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
      }
      throw std::runtime_error("gnuplot (" + prog + ") did not finish within " + format_number(timeout) +
                               " s (ISOMESH_GNUPLOT_TIMEOUT); stopped it, no chart written");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// pngcairo where gnuplot has it (anti-aliased), else png.
void terminal(std::ostream& g, int width, int height, const fs::path& png) {
  g << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "  set terminal pngcairo size " << width << "," << height << " font 'Sans,10'\n"
    << "} else {\n"
    << "  set terminal png size " << width << "," << height << "\n"
    << "}\n"
    << "set output " << quoted(png.string()) << "\n";
}

// Runs the script and checks that the image was made; else throws with gnuplot's error.
void run_checked(const fs::path& gnuplot, const fs::path& script, const fs::path& log, const fs::path& png) {
  const int status = run(gnuplot, script, log);
  std::error_code ec;
  if (status != 0 || !fs::is_regular_file(png, ec) || fs::file_size(png, ec) == 0) {
    const std::string why = first_error_line(log);
    throw std::runtime_error("gnuplot (" + gnuplot.string() + ") failed" + (status > 0 ? " with exit code " + std::to_string(status) : "") +
                             (why.empty() ? "" : ": " + why));
  }
}

bool executable(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

}  // namespace

fs::path find_gnuplot(const std::string& option_name) {
  (void)timeout_seconds();  // a bad $ISOMESH_GNUPLOT_TIMEOUT is an error before the work, not after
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

void render_line_chart(const fs::path& gnuplot, const fs::path& png, const ChartSpec& spec, const std::vector<ChartSeries>& series) {
  TempDir tmp;
  const fs::path data = tmp.path() / "data.txt", script = tmp.path() / "chart.gp", log = tmp.path() / "gnuplot.log";
  {
    std::ofstream d(data);
    for (std::size_t s = 0; s < series.size(); ++s) {
      d << "# " << series[s].name << '\n';
      for (std::size_t i = 0; i < series[s].x.size(); ++i) {
        d << format_exact(series[s].x[i]);
        for (const auto& panel : series[s].panels) d << ' ' << format_exact(panel[i]);
        d << '\n';
      }
      d << "\n\n";  // gnuplot: two blank lines end a data set (index)
    }
    if (!d) throw std::runtime_error("cannot write the chart's data to " + data.string());
  }
  {
    std::ofstream g(script);
    terminal(g, spec.width, spec.height, png);
    g << "set datafile commentschars '#'\n"
      << "set multiplot layout " << spec.panel_labels.size() << ",1 title " << quoted(spec.title) << "\n"
      << "set grid\n"
      << "set key outside right top\n"
      << "set offsets graph 0.02, graph 0.02, graph 0.08, graph 0.08\n"
      << "set xlabel " << quoted(spec.x_label) << "\n";
    for (std::size_t p = 0; p < spec.panel_labels.size(); ++p) {
      g << "set ylabel " << quoted(spec.panel_labels[p]) << "\n";
      const bool integer = p < spec.panel_integer.size() && spec.panel_integer[p];
      if (integer) {
        // Whole-number ticks, and room above and below a constant line.
        double lo = 0.0, hi = 0.0;
        bool first = true;
        for (const ChartSeries& s : series)
          for (double v : s.panels[p]) {
            lo = first ? v : std::min(lo, v);
            hi = first ? v : std::max(hi, v);
            first = false;
          }
        g << "set yrange [" << format_exact(lo - 1.0) << ":" << format_exact(hi + 1.0) << "]\n"
          << "set format y '%.0f'\n";
        if (hi - lo <= 12.0) g << "set ytics 1\n";
        else g << "set ytics autofreq\n";
      } else {
        g << "set yrange [*:*]\nset format y '% h'\nset ytics autofreq\n";
      }
      g << "plot ";
      // Later series dashed and thinner, so that lines that coincide stay visible.
      for (std::size_t s = 0; s < series.size(); ++s) {
        g << (s ? ", \\\n     " : "") << quoted(data.string()) << " index " << s << " using 1:" << p + 2
          << " with linespoints lw " << (s == 0 ? "3" : "1.5") << " dt " << s + 1 << " pt " << 7 + 2 * s
          << " ps 0.7 title " << quoted(series[s].name);
      }
      g << "\n";
    }
    g << "unset multiplot\nset output\n";
    if (!g) throw std::runtime_error("cannot write the chart script to " + script.string());
  }
  run_checked(gnuplot, script, log, png);
}

void render_xy_chart(const fs::path& gnuplot, const fs::path& png, const XyChartSpec& spec) {
  TempDir tmp;
  const fs::path script = tmp.path() / "chart.gp", log = tmp.path() / "gnuplot.log";
  std::ofstream g(script);
  terminal(g, spec.width, spec.height, png);
  g << "set datafile commentschars '#'\n"
    << "set multiplot layout " << spec.rows << "," << spec.columns << " title " << quoted(spec.title) << "\n"
    << "set grid\nset key top right font ',8'\n";
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    const XyPanel& panel = spec.panels[p];
    const fs::path data = tmp.path() / ("panel" + std::to_string(p) + ".txt");
    std::ofstream d(data);
    for (const XySeries& s : panel.series) {
      d << "# " << s.name << '\n';
      for (std::size_t i = 0; i < s.x.size(); ++i)
        d << format_exact(s.x[i]) << ' ' << format_exact(s.y[i]) << " \"" << (i < s.labels.size() ? s.labels[i] : "") << "\"\n";
      d << "\n\n";
    }
    if (!d) throw std::runtime_error("cannot write the chart's data to " + data.string());
    g << "set title " << quoted(panel.title) << "\n"
      << "set xlabel " << quoted(panel.x_label) << "\nset ylabel " << quoted(panel.y_label) << "\n"
      << (panel.log_x ? "set logscale x\n" : "unset logscale x\n") << (panel.log_y ? "set logscale y\n" : "unset logscale y\n")
      << "set format y '% h'\nset format x '% h'\n";
    g << "plot ";
    bool any_labels = false;
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      g << (s ? ", \\\n     " : "") << quoted(data.string()) << " index " << s << " using 1:2 with linespoints lw 2 pt " << 5 + 2 * s
        << " ps 0.8 title " << quoted(panel.series[s].name);
      any_labels |= !panel.series[s].labels.empty();
    }
    if (any_labels)
      for (std::size_t s = 0; s < panel.series.size(); ++s)
        if (!panel.series[s].labels.empty())
          g << ", \\\n     " << quoted(data.string()) << " index " << s << " using 1:2:3 with labels offset 0.6,0.5 font ',7' notitle";
    if (panel.series.empty()) g << "NaN notitle";
    g << "\n";
  }
  g << "unset multiplot\nset output\n";
  if (!g) throw std::runtime_error("cannot write the chart script to " + script.string());
  g.close();
  run_checked(gnuplot, script, log, png);
}

}  // namespace isomesh::cli
