#include "vector_options.h"

#include "report.h"

#include "isomesh/core/error.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace isomesh::cli {

std::optional<double> parse_number(std::string_view s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<Vec3> parse_vec3(std::string_view s) {
  Vec3 v(0.0);
  for (int a = 0; a < 3; ++a) {
    const std::size_t comma = s.find(',');
    if ((a < 2) != (comma != std::string_view::npos)) return std::nullopt;
    const auto x = parse_number(s.substr(0, comma));
    if (!x) return std::nullopt;
    v[a] = *x;
    s.remove_prefix(a < 2 ? comma + 1 : s.size());
  }
  return v;
}

Vec3 vec3_option(const std::string& option, const std::string& text, const char* what) {
  const auto v = parse_vec3(text);
  if (!v) throw InputError(option + " " + text + ": expected " + what + " as three numbers X,Y,Z");
  for (int a = 0; a < 3; ++a)
    if (std::abs((*v)[a]) > kLargestCoordinate) throw InputError(option + " " + text + ": each number must lie within +-1e30");
  return *v;
}

Vec3 direction_option(const std::string& option, const std::string& text) {
  const Vec3 d = vec3_option(option, text, "a direction");
  const double largest = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (largest == 0.0) throw InputError(option + " " + text + ": the direction must not be zero");
  return d / largest;
}

Vec3 color_option(const std::string& option, const std::string& text) {
  const Vec3 c = vec3_option(option, text, "a linear colour R,G,B");
  if (c.r < 0.0 || c.g < 0.0 || c.b < 0.0) throw InputError(option + " " + text + ": colour components must be >= 0");
  return c;
}

std::string vec3_text(const Vec3& v) {
  const Vec3 w = v + Vec3(0.0);  // -0 + 0 is +0: no "-0" in summaries
  return format_number(w.x) + "," + format_number(w.y) + "," + format_number(w.z);
}

}  // namespace isomesh::cli
