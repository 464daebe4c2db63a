#include "threshold_choice.h"

#include "isomesh/volume/histogram.h"
#include "isomesh/volume/threshold_suggestions.h"

namespace isomesh::cli {

ChosenThreshold choose_threshold(const std::optional<double>& given, const LoadedInput& input) {
  if (given) return {*given, ""};
  if (input.default_iso) return {*input.default_iso, " (the scene's default)"};
  const ValueHistogram h =
      input.stored ? value_histogram(*input.stored, kSuggestionBins) : value_histogram(input.volume, kSuggestionBins);
  return {default_threshold(h), " (Otsu's threshold of the samples; pass --iso to choose)"};
}

}  // namespace isomesh::cli
