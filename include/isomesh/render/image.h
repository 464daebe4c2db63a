#pragma once
// A rectangular image of pixels, row 0 at the top, x fastest. Colours are
// linear RGB with alpha (the writers encode sRGB); depth and other channels
// are float images.
#include <glm/vec4.hpp>

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace isomesh {

template <typename Pixel>
class Image {
 public:
  Image() = default;
  Image(int width, int height, const Pixel& fill = Pixel{}) : width_(width), height_(height) {
    if (width < 0 || height < 0) throw std::invalid_argument("Image: negative size");
    pixels_.assign(std::size_t(width) * std::size_t(height), fill);
  }
  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return pixels_.size(); }
  Pixel& at(int x, int y) { return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
  const Pixel& at(int x, int y) const { return pixels_[std::size_t(y) * std::size_t(width_) + std::size_t(x)]; }
  Pixel* data() { return pixels_.data(); }
  const Pixel* data() const { return pixels_.data(); }

 private:
  int width_ = 0, height_ = 0;
  std::vector<Pixel> pixels_;
};

using ColorImage = Image<glm::vec4>;  // linear RGB, alpha = coverage / opacity
using FloatImage = Image<float>;

}  // namespace isomesh
