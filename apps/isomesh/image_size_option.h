#pragma once
// --size WxH for the commands that render images.
#include <string>

namespace isomesh::cli {

struct ImageSize {
  int width = 0, height = 0;
};

// "640x480" (or "640X480"): both positive and at most 16384. Throws
// InputError "<option>: ..." naming what is wrong, also when the images the
// command keeps (`bytes_per_pixel` in all) would not fit in memory.
ImageSize parse_image_size(const std::string& text, const std::string& option = "--size", double bytes_per_pixel = 64.0);

}  // namespace isomesh::cli
