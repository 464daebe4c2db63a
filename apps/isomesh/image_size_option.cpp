#include "image_size_option.h"

#include "option_checks.h"
#include "report.h"

#include "isomesh/core/error.h"

#include <charconv>

namespace isomesh::cli {
namespace {

bool parse_side(const std::string& text, int& value) {
  if (text.empty() || text.size() > 9) return false;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), value);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}

}  // namespace

ImageSize parse_image_size(const std::string& text, const std::string& option, double bytes_per_pixel) {
  constexpr int kLargest = 16384;
  const std::size_t x = text.find_first_of("xX");
  ImageSize s;
  if (x == std::string::npos || !parse_side(text.substr(0, x), s.width) || !parse_side(text.substr(x + 1), s.height))
    throw InputError(option + ": expected WIDTHxHEIGHT in pixels (e.g. 512x384), got '" + text + "'");
  if (s.width < 1 || s.height < 1 || s.width > kLargest || s.height > kLargest)
    throw InputError(option + ": each side must lie in 1.." + std::to_string(kLargest) + " pixels, got '" + text + "'");
  check_memory(double(s.width) * double(s.height) * bytes_per_pixel,
               option + " " + text + " (images of " + format_number(bytes_per_pixel) + " bytes a pixel)");
  return s;
}

}  // namespace isomesh::cli
