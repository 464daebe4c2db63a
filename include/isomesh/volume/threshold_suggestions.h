#pragma once
// Thresholds worth trying on a volume, for `isomesh info`: Otsu's two-class
// threshold always; for CT numbers in Hounsfield units, the boundaries
// between air, soft tissue and bone.
#include "isomesh/volume/histogram.h"

#include <string>
#include <vector>

namespace isomesh {

struct ThresholdSuggestion {
  std::string name;    // "otsu", "skin", "bone"
  double value = 0.0;
  std::string reason;  // one line
};

// A volume's values look like CT numbers in HU when the scanner said so
// (`hounsfield`) or, as a guess, when they reach down to air (<= -900) and
// up to bone (>= 300).
bool looks_like_hounsfield(const ValueHistogram& histogram, bool hounsfield);

// Suggestions inside the value range, in this order: Otsu's; then, for HU,
// skin at -500 (half-way between air at -1000 and soft tissue near 0) and
// bone at 300 (above soft tissue, which stays below about 100, and below
// cortical bone, 700 and more).
std::vector<ThresholdSuggestion> suggest_thresholds(const ValueHistogram& histogram, bool hounsfield);

// Bins of the histogram that suggestions and the default threshold come
// from (`isomesh info` prints its Otsu threshold from the same histogram).
constexpr int kSuggestionBins = 1024;

// The threshold meshing takes on a volume when none is given (the command
// line and the Python module alike; a scene's own threshold comes first):
// Otsu's threshold of `histogram`, made with kSuggestionBins bins; the value
// of a constant volume; 0 when no sample is finite.
double default_threshold(const ValueHistogram& histogram);

}  // namespace isomesh
