#pragma once
// Exposure and tone mapping: from the linear radiance a render computes
// (unbounded: fire emits several times white) to linear values in [0, 1]
// that the PNG writer then encodes as sRGB. Applied per channel in linear
// light, so that a channel far above 1 is compressed instead of clipped:
// fire's core stays yellow (its green is not lost while red clips) and a
// back-lit cloud keeps the gradation of its silver lining.
//
//   exposure: value · 2^stops, first;
//   none:     clamp to [0, 1] (what the writer did alone before);
//   reinhard: x / (1 + x) (Reinhard et al. 2002, per channel): never reaches 1;
//   filmic:   the ACES filmic curve fitted by Narkowicz (2015),
//             x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), clamped: a toe
//             that deepens the darkest values a little, mid-tones about as
//             given (0.18 -> 0.27, 1 -> 0.80) and a shoulder reaching 1 at 7.2.
#include "isomesh/render/image.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace isomesh {

enum class ToneMap { none, reinhard, filmic };

// "none", "reinhard", "filmic"; std::invalid_argument otherwise.
ToneMap tone_map_from_name(const std::string& name);
std::string to_string(ToneMap map);
std::vector<std::string> tone_map_names();

// One channel, already exposed; returns a value in [0, 1] (NaN to 0).
float tone_map(float linear, ToneMap map);
glm::vec3 tone_map(const glm::vec3& linear, ToneMap map);

// Every pixel's RGB times 2^exposure_stops, then tone mapped; alpha kept.
void expose_and_tone_map(ColorImage& image, double exposure_stops, ToneMap map);

}  // namespace isomesh
