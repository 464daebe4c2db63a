#include "threshold_choice.h"

#include "isomesh/volume/threshold_suggestions.h"

namespace isomesh::cli {

ChosenThreshold choose_threshold(const std::optional<double>& given, const LoadedInput& input, const ValueRange& range) {
  if (given) return {*given, ""};
  return {default_threshold(input.default_iso, range),
          input.default_iso ? " (the scene's default)" : " (middle of the value range; pass --iso to choose)"};
}

}  // namespace isomesh::cli
