#include "isomesh/volume/threshold_suggestions.h"

namespace isomesh {

bool looks_like_hounsfield(const ValueHistogram& h, bool hounsfield) {
  return hounsfield || (h.total > 0 && h.min <= -900.0 && h.max >= 300.0);
}

std::vector<ThresholdSuggestion> suggest_thresholds(const ValueHistogram& h, bool hounsfield) {
  std::vector<ThresholdSuggestion> out;
  if (h.total == 0) return out;
  if (h.max > h.min) out.push_back({"otsu", otsu_threshold(h), "Otsu's threshold: best split into two classes"});
  if (looks_like_hounsfield(h, hounsfield)) {
    if (h.min < -500.0 && h.max > -500.0) out.push_back({"skin", -500.0, "CT: air (-1000 HU) | soft tissue (about 0 HU)"});
    if (h.min < 300.0 && h.max > 300.0) out.push_back({"bone", 300.0, "CT: soft tissue (below 100 HU) | bone (300 HU and more)"});
  }
  return out;
}

double default_threshold(const ValueHistogram& histogram) {
  return histogram.total > 0 ? otsu_threshold(histogram) : 0.0;
}

}  // namespace isomesh
