#include "progress.h"

#include "report.h"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace isomesh::cli {
namespace {

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// "118 M samples/s", "450 MB/s" (unit "B": the prefix joins it).
std::string rate_text(double per_second, const std::string& unit) {
  std::string prefix;
  for (const char* p : {"k", "M", "G"}) {
    if (per_second < 1000.0) break;
    per_second /= 1000.0;
    prefix = p;
  }
  const std::string number = format_number(per_second, 3);
  if (unit == "B") return number + " " + prefix + "B/s";
  return number + (prefix.empty() ? "" : " " + prefix) + " " + unit + "/s";
}

// ISOMESH_PROGRESS_SECONDS (a number >= 0; 1 by default): how long a run
// lasts before its first line, and the least time between lines.
std::chrono::steady_clock::duration progress_interval() {
  const char* text = std::getenv("ISOMESH_PROGRESS_SECONDS");
  char* end = nullptr;
  const double s = text ? std::strtod(text, &end) : 1.0;
  const bool valid = !text || (end != text && *end == '\0' && s >= 0.0 && s <= 3600.0);
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(valid ? s : 1.0));
}

}  // namespace

bool progress_wanted(bool quiet) { return !quiet && ::isatty(STDERR_FILENO) == 1; }

ProgressLine::ProgressLine(std::string command, bool quiet)
    : command_(std::move(command)), show_(progress_wanted(quiet)), interval_(progress_interval()), start_(Clock::now()),
      last_(start_) {}

bool ProgressLine::due(Clock::time_point now) const { return now - start_ >= interval_ && now - last_ >= interval_; }

void ProgressLine::print(const std::string& text, Clock::time_point now) {
  last_ = now;
  printed_ = true;
  std::cerr << "isomesh " << command_ << ": " << text << ", " << format_number(seconds_between(start_, now), 2) << " s\n";
}

ProgressCallback ProgressLine::phase(const std::string& name, double units, const std::string& unit) {
  if (!show_) return {};
  const Clock::time_point begun = Clock::now();
  return [this, name, units, unit, begun](double fraction) {
    const std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return;
    const Clock::time_point now = Clock::now();
    if (fraction >= 1.0 || !due(now)) return;
    const double seconds = seconds_between(begun, now);
    std::string text = name + " " + std::to_string(int(100.0 * fraction)) + "%";
    if (seconds > 0.0 && units > 0.0) text += ", " + rate_text(fraction * units / seconds, unit);
    print(text, now);
  };
}

void ProgressLine::status(const std::string& text) {
  if (!show_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const Clock::time_point now = Clock::now();
  if (due(now)) print(text, now);
}

void ProgressLine::done() {
  if (!show_ || !printed_) return;
  std::cerr << "isomesh " << command_ << ": done in " << format_number(seconds_between(start_, Clock::now()), 3) << " s\n";
}

}  // namespace isomesh::cli
