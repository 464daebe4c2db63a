#include "threshold_choice.h"

namespace isomesh::cli {

ChosenThreshold choose_threshold(const std::optional<double>& given, const LoadedInput& input, const ValueRange& range) {
  if (given) return {*given, ""};
  if (input.default_iso) return {*input.default_iso, " (the scene's default)"};
  return {range.has_finite ? 0.5 * (double(range.min) + double(range.max)) : 0.0,
          " (middle of the value range; pass --iso to choose)"};
}

}  // namespace isomesh::cli
