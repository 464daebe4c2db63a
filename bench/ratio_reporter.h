#pragma once
// Google Benchmark's console table, keeping each run's real time (the median
// when repetitions are asked for, else the single run) and its "tris"
// counter, so that a benchmark can print ratios against its peer at the end.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace isomesh::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")
        times[r.run_name.str()] = r.GetAdjustedRealTime();
      else if (r.run_type == Run::RT_Iteration && !times.count(r.run_name.str()))
        times[r.run_name.str()] = r.GetAdjustedRealTime();
      if (const auto t = r.counters.find("tris"); t != r.counters.end() && (r.run_type == Run::RT_Iteration || r.aggregate_name == "median"))
        triangles[r.run_name.str()] = double(t->second);
    }
  }
  std::map<std::string, double> times, triangles;  // by run name
};

}  // namespace isomesh::bench
