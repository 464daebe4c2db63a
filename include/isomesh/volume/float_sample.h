#pragma once
// A sample value as float, as every reader converts and SampleVolume's value
// tables hold it: beyond float's range it is infinity with its sign,
// explicitly (the cast itself would be undefined).
#include <cmath>
#include <limits>

namespace isomesh {

inline float to_float_sample(double v) {
  if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max()))
    return std::signbit(v) ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
  return static_cast<float>(v);
}

}  // namespace isomesh
