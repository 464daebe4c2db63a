#include "threshold_choice.h"

namespace isomesh::cli {

ChosenThreshold choose_threshold(const std::optional<double>& given, const LoadedInput& input) {
  if (given) return {*given, ""};
  return {default_threshold(input),
          input.default_iso ? " (the scene's default)" : " (Otsu's threshold of the samples; pass --iso to choose)"};
}

}  // namespace isomesh::cli
