#pragma once
// Progress lines on stderr, in one style for every command. Only when stderr
// is a terminal: there a person watches a long run, and a later error line
// follows progress they have already seen; a script or a log that captures
// stderr gets only the lines it can act on (an error is then exactly one
// line, warnings their own lines). Progress is not on stdout, which holds the
// summary that scripts read.
//
//   isomesh extract: meshing 42%, 118 M samples/s, 2.1 s
//   isomesh sweep: 3 of 9 meshes (iso 0.1, mc), 1.4 s
//   isomesh extract: done in 3.2 s
//
// A line comes once the run has lasted a second, at most one a second, each
// on its own line (no "\r" that a following message would overwrite);
// ISOMESH_PROGRESS_SECONDS sets another interval (0: every report).
#include "isomesh/core/progress.h"

#include <chrono>
#include <mutex>
#include <string>

namespace isomesh::cli {

bool progress_wanted(bool quiet);

class ProgressLine {
 public:
  ProgressLine(std::string command, bool quiet);

  // A callback for one phase of the work, `units` units of `unit` in all
  // ("samples", "B" for bytes; 0 units: no rate): its lines give the percent
  // and the rate.
  // Thread-safe: a worker that finds another printing skips its turn.
  ProgressCallback phase(const std::string& name, double units, const std::string& unit);
  // Work counted in steps: a line with this text, when one is due.
  void status(const std::string& text);
  // "done in N s", if any line was printed.
  void done();

 private:
  using Clock = std::chrono::steady_clock;
  bool due(Clock::time_point now) const;
  void print(const std::string& text, Clock::time_point now);

  std::string command_;
  bool show_;
  Clock::duration interval_;
  Clock::time_point start_, last_;
  bool printed_ = false;
  std::mutex mutex_;
};

}  // namespace isomesh::cli
