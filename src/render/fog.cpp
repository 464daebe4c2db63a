#include "isomesh/render/fog.h"

namespace isomesh {

ColorImage fog_image(const VolumeImage& objects, double h, const Vec3& fog_color, const Vec3& background,
                     double background_distance) {
  ColorImage out(objects.color.width(), objects.color.height());
  const Vec3 far = fog_blend(background, fog_color, h, background_distance);
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) {
      const glm::vec4 c = objects.color.at(x, y);
      const double alpha = c.a;
      const double f = fog_fraction(h, objects.depth.at(x, y));
      const Vec3 v = f * Vec3(c.r, c.g, c.b) + ((1.0 - f) * alpha) * fog_color + (1.0 - alpha) * far;
      out.at(x, y) = glm::vec4(float(v.r), float(v.g), float(v.b), 1.0f);
    }
  return out;
}

}  // namespace isomesh
