#include "chart.h"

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
void terminal(std::ostream& g, int width, int height) {
  g << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    << "  set terminal pngcairo size " << width << "," << height << " font 'Sans,10'\n"
    << "} else {\n"
    << "  set terminal png size " << width << "," << height << "\n"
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
  std::ostringstream g;
  {
    for (std::size_t s = 0; s < series.size(); ++s) {
      std::string d = "# " + series[s].name + "\n";
      for (std::size_t i = 0; i < series[s].x.size(); ++i) {
        d += format_exact(series[s].x[i]);
        for (const auto& panel : series[s].panels) d += ' ' + format_exact(panel[i]);
        d += '\n';
      }
      datablock(g, "$s" + std::to_string(s), d);
    }
    terminal(g, spec.width, spec.height);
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
        g << (s ? ", \\\n     " : "") << "$s" << s << " using 1:" << p + 2
          << " with linespoints lw " << (s == 0 ? "3" : "1.5") << " dt " << s + 1 << " pt " << 7 + 2 * s
          << " ps 0.7 title " << quoted(series[s].name);
      }
      g << "\n";
    }
    g << "unset multiplot\nset output\n";
  }
  draw(gnuplot, g.str(), out);
}

void render_xy_chart(const fs::path& gnuplot, OutputFile& out, const XyChartSpec& spec) {
  std::ostringstream g;
  for (std::size_t p = 0; p < spec.panels.size(); ++p)
    for (std::size_t si = 0; si < spec.panels[p].series.size(); ++si) {
      const XySeries& s = spec.panels[p].series[si];
      std::string d = "# " + s.name + "\n";
      for (std::size_t i = 0; i < s.x.size(); ++i)
        d += format_exact(s.x[i]) + ' ' + format_exact(s.y[i]) + " \"" + (i < s.labels.size() ? s.labels[i] : "") + "\"\n";
      datablock(g, "$p" + std::to_string(p) + "s" + std::to_string(si), d);
    }
  terminal(g, spec.width, spec.height);
  g << "set datafile commentschars '#'\n"
    << "set multiplot layout " << spec.rows << "," << spec.columns << " title " << quoted(spec.title) << "\n"
    << "set grid\nset key top right font ',8'\n";
  for (std::size_t p = 0; p < spec.panels.size(); ++p) {
    const XyPanel& panel = spec.panels[p];
    const std::string block = "$p" + std::to_string(p) + "s";
    g << "set title " << quoted(panel.title) << "\n"
      << "set xlabel " << quoted(panel.x_label) << "\nset ylabel " << quoted(panel.y_label) << "\n"
      << (panel.log_x ? "set logscale x\n" : "unset logscale x\n") << (panel.log_y ? "set logscale y\n" : "unset logscale y\n")
      << "set format y '% h'\nset format x '% h'\n";
    g << "plot ";
    bool any_labels = false;
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      g << (s ? ", \\\n     " : "") << block << s << " using 1:2 with linespoints lw 2 pt " << 5 + 2 * s
        << " ps 0.8 title " << quoted(panel.series[s].name);
      any_labels |= !panel.series[s].labels.empty();
    }
    if (any_labels)
      for (std::size_t s = 0; s < panel.series.size(); ++s)
        if (!panel.series[s].labels.empty())
          g << ", \\\n     " << block << s << " using 1:2:3 with labels offset 0.6,0.5 font ',7' notitle";
    if (panel.series.empty()) g << "NaN notitle";
    g << "\n";
  }
  g << "unset multiplot\nset output\n";
  draw(gnuplot, g.str(), out);
}

}  // namespace isomesh::cli
