#pragma once
// --nan-as and --inf-as, shared by the commands that mesh a volume: by
// default a volume with NaN or +-Inf samples is an input error naming how
// many there are and where the first is; with the options the samples are
// replaced (see isomesh/volume/non_finite.h) before each extraction.
#include "report.h"

#include "isomesh/volume/non_finite.h"

#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace isomesh::cli {

struct NonFiniteArgs {
  std::string nan_as;  // "", "outside" or "inside"
  std::string inf_as;  // "", "sign", "outside" or "inside"
};

void add_non_finite_options(CLI::App& cmd, NonFiniteArgs& args);

// Help text for the command's footer: the rule in a few lines.
extern const char* const non_finite_help;

// What was found in a volume, and the rule to apply (none if all finite).
struct NonFinitePlan {
  NonFiniteSamples found;
  std::optional<NonFiniteRule> rule;

  // Replaces the samples in `volume` (a copy of the input) for threshold iso; no-op without a rule.
  void apply(DenseVolume& volume, double iso) const;
  // Adds "non_finite" (counts and rule) to a report.
  void report(Report& r) const;
};

// Scans the volume; throws InputError "<input>: ..." when it holds non-finite
// samples the options give no rule for. `range` is the volume's own: when it
// counted no NaN or Inf, the volume is not scanned again.
NonFinitePlan plan_non_finite(const std::string& input, const DenseVolume& volume, const ValueRange& range, const NonFiniteArgs& args);

}  // namespace isomesh::cli
