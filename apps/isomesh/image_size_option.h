#pragma once
// --size WxH for the commands that render images.
#include <string>

namespace isomesh::cli {

struct ImageSize {
  int width = 0, height = 0;
};

// "640x480" (or "640X480"): both positive and at most 16384. Throws
// InputError "<option>: ..." naming what is wrong.
ImageSize parse_image_size(const std::string& text, const std::string& option = "--size");

}  // namespace isomesh::cli
