#include "isomesh/render/tone_map.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace isomesh {

ToneMap tone_map_from_name(const std::string& name) {
  if (name == "none") return ToneMap::none;
  if (name == "reinhard") return ToneMap::reinhard;
  if (name == "filmic") return ToneMap::filmic;
  throw std::invalid_argument("unknown tone map '" + name + "' (valid: none, reinhard, filmic)");
}

std::string to_string(ToneMap map) {
  switch (map) {
    case ToneMap::none: return "none";
    case ToneMap::reinhard: return "reinhard";
    case ToneMap::filmic: return "filmic";
  }
  return "none";
}

std::vector<std::string> tone_map_names() { return {"none", "reinhard", "filmic"}; }

float tone_map(float x, ToneMap map) {
  if (!(x > 0.0f)) return 0.0f;  // NaN and negatives: black
  float y = x;
  switch (map) {
    case ToneMap::none: break;
    case ToneMap::reinhard: y = std::isinf(x) ? 1.0f : x / (1.0f + x); break;
    case ToneMap::filmic:
      // Past the shoulder the curve is 1 (and inf/inf would be NaN).
      y = x > 8.0f ? 1.0f : x * (2.51f * x + 0.03f) / (x * (2.43f * x + 0.59f) + 0.14f);
      break;
  }
  return std::clamp(y, 0.0f, 1.0f);
}

glm::vec3 tone_map(const glm::vec3& c, ToneMap map) { return {tone_map(c.r, map), tone_map(c.g, map), tone_map(c.b, map)}; }

void expose_and_tone_map(ColorImage& image, double exposure_stops, ToneMap map) {
  const float scale = float(std::exp2(exposure_stops));
  for (std::size_t i = 0; i < image.size(); ++i) {
    glm::vec4& p = image.data()[i];
    const glm::vec3 c = tone_map(glm::vec3(p) * scale, map);
    p = glm::vec4(c, p.a);
  }
}

}  // namespace isomesh
