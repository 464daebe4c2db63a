#include "header_checks.h"

#include "volume_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace isomesh::detail {
namespace fs = std::filesystem;
namespace {

bool is_space(int c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// The direction scaled to unit length without overflow or underflow (its
// largest component first); a zero vector stays zero.
Vec3 unit(const Vec3& d) {
  const double m = std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  if (!(m > 0.0)) return Vec3(0.0);
  const Vec3 s = d / m;
  return s / glm::length(s);
}

template <class T>
bool integer_fits(std::string_view t) {
  if (t.empty()) return false;
  if (t.front() == '-') {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    return ec == std::errc() && end == t.data() + t.size() && v >= std::int64_t(std::numeric_limits<T>::min());
  }
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && end == t.data() + t.size() && v <= std::uint64_t(std::numeric_limits<T>::max());
}

bool real_fits(std::string_view t, double lo, double hi, bool allow_special) {
  if (t.empty()) return false;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (end != t.data() + t.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    // Too large, or too small (a negative exponent): the latter is ~0.
    const std::size_t e = t.find_first_of("eE");
    return e != std::string_view::npos && e + 1 < t.size() && t[e + 1] == '-' && lo <= 0.0 && hi >= 0.0;
  }
  if (ec != std::errc()) return false;
  if (std::isnan(v) || std::isinf(v)) return allow_special;
  return v >= lo && v <= hi;
}

std::string range_of(TextSampleType type) {
  auto span = [](auto lo, auto hi) { return std::to_string(lo) + " to " + std::to_string(hi); };
  switch (type) {
    case TextSampleType::int8: return span(-128, 127);
    case TextSampleType::uint8: return span(0, 255);
    case TextSampleType::int16: return span(-32768, 32767);
    case TextSampleType::uint16: return span(0, 65535);
    case TextSampleType::int32: return span(std::numeric_limits<std::int32_t>::min(), std::numeric_limits<std::int32_t>::max());
    case TextSampleType::uint32: return span(0u, std::numeric_limits<std::uint32_t>::max());
    case TextSampleType::int64: return span(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max());
    case TextSampleType::uint64: return span(0u, std::numeric_limits<std::uint64_t>::max());
    case TextSampleType::float32: return "numbers of magnitude up to 3.4e38";
    case TextSampleType::float64: return "numbers of magnitude up to 1.8e308";
    case TextSampleType::unit_interval: return "numbers from 0 to 1";
  }
  return "";
}

// Digits, with an optional sign: an integer however large.
bool is_integer_text(std::string_view t) {
  if (!t.empty() && (t.front() == '-' || t.front() == '+')) t.remove_prefix(1);
  if (t.empty()) return false;
  for (char c : t)
    if (c < '0' || c > '9') return false;
  return true;
}

bool is_integer_type(TextSampleType type) {
  return type != TextSampleType::float32 && type != TextSampleType::float64 && type != TextSampleType::unit_interval;
}

}  // namespace

std::vector<double> finite_numbers(std::string_view text, std::size_t count, const fs::path& source, const std::string& field) {
  std::vector<std::string_view> words;
  for (std::size_t i = 0; i < text.size();) {
    while (i < text.size() && is_space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  if (words.size() != count) {
    fail(source, field + ": expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", found " +
                     (words.empty() ? std::string("none") : std::to_string(words.size()) + " in " + shown(text)));
  }
  std::vector<double> out;
  out.reserve(count);
  for (std::string_view w : words) {
    std::string_view t = w;
    if (t.size() > 1 && t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size()) fail(source, field + ": bad number " + shown(w));
    if (!std::isfinite(v)) fail(source, field + ": " + shown(w) + " is not finite");
    out.push_back(v);
  }
  return out;
}

double axes_condition(const std::array<Vec3, 3>& directions) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  std::array<Vec3, 3> u;
  for (std::size_t a = 0; a < 3; ++a) {
    const Vec3& d = directions[a];
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) return kInfinity;
    u[a] = unit(d);
    if (u[a] == Vec3(0.0)) return kInfinity;
  }
  // The rows of U^-1 are the cross products of the columns over det U.
  const Vec3 c0 = glm::cross(u[1], u[2]), c1 = glm::cross(u[2], u[0]), c2 = glm::cross(u[0], u[1]);
  const double det = std::abs(glm::dot(u[0], c0));
  const double adjugate = std::sqrt(glm::dot(c0, c0) + glm::dot(c1, c1) + glm::dot(c2, c2));
  if (!(det > 0.0)) return kInfinity;
  return std::sqrt(3.0) * adjugate / det;  // ||U||_F = sqrt(3) for unit columns
}

void require_regular_axes(const std::array<Vec3, 3>& directions, const fs::path& source, const std::string& field) {
  for (std::size_t a = 0; a < 3; ++a) {
    const Vec3& d = directions[a];
    if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) {
      fail(source, field + ": the direction of axis " + std::to_string(a) + " is not finite");
    }
    if (d == Vec3(0.0)) fail(source, field + ": the direction of axis " + std::to_string(a) + " is zero");
  }
  const double condition = axes_condition(directions);
  if (condition <= kMaxAxesCondition) return;
  // Name the pair that is (nearly) parallel if one is, else the plane.
  std::string which = "the three axes are (nearly) coplanar";
  for (std::size_t a = 0; a < 3; ++a) {
    const std::size_t b = (a + 1) % 3;
    // The pair alone, with a third axis orthogonal to both, has condition
    // number sqrt(3) sqrt(2 + s^2) / s for s = |sin| of their angle.
    const double s = glm::length(glm::cross(unit(directions[a]), unit(directions[b])));
    if (std::sqrt(3.0) * std::sqrt(2.0 + s * s) > kMaxAxesCondition * s) {
      which = "axes " + std::to_string(std::min(a, b)) + " and " + std::to_string(std::max(a, b)) + " are (nearly) parallel";
      break;
    }
  }
  fail(source, field + ": singular axes (" + which + (std::isinf(condition) ? "" : "; condition number " + number_text(condition) +
                                                                                        ", more than " + number_text(kMaxAxesCondition)) +
                   "): the grid would be flat");
}

bool text_sample_fits(std::string_view token, TextSampleType type) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-') token.remove_prefix(1);
  switch (type) {
    case TextSampleType::int8: return integer_fits<std::int8_t>(token);
    case TextSampleType::uint8: return integer_fits<std::uint8_t>(token);
    case TextSampleType::int16: return integer_fits<std::int16_t>(token);
    case TextSampleType::uint16: return integer_fits<std::uint16_t>(token);
    case TextSampleType::int32: return integer_fits<std::int32_t>(token);
    case TextSampleType::uint32: return integer_fits<std::uint32_t>(token);
    case TextSampleType::int64: return integer_fits<std::int64_t>(token);
    case TextSampleType::uint64: return integer_fits<std::uint64_t>(token);
    case TextSampleType::float32: {
      const double m = double(std::numeric_limits<float>::max());
      return real_fits(token, -m, m, true);
    }
    case TextSampleType::float64: {
      const double m = std::numeric_limits<double>::max();
      return real_fits(token, -m, m, true);
    }
    case TextSampleType::unit_interval: return real_fits(token, 0.0, 1.0, false);
  }
  return false;
}

void require_text_samples(std::istream& in, std::uint64_t count, TextSampleType type, const std::string& type_name, char stop,
                          const fs::path& source, const std::string& what) {
  constexpr std::size_t kMaxToken = 64;  // longer is no number of any type
  std::streambuf* buffer = in.rdbuf();
  std::string token;
  for (std::uint64_t n = 0; n < count; ++n) {
    int c = buffer->sbumpc();
    while (c != std::char_traits<char>::eof() && is_space(c)) c = buffer->sbumpc();
    token.clear();
    while (c != std::char_traits<char>::eof() && !is_space(c) && c != stop) {
      if (token.size() <= kMaxToken) token += char(c);
      c = buffer->sbumpc();
    }
    if (token.empty()) {
      fail(source, what + "the text data holds " + std::to_string(n) + " values, expected " + std::to_string(count));
    }
    if (!text_sample_fits(token, type)) {
      const bool integer = is_integer_type(type);
      const bool in_kind = integer ? is_integer_text(token) : text_sample_fits(token, TextSampleType::float64) || is_integer_text(token);
      fail(source, what + "value " + std::to_string(n) + " " + shown(token) +
                       (in_kind ? " is out of range for " + type_name + " (" + range_of(type) + ")"
                                : " is not " + std::string(integer ? "an integer" : "a number") + " (" + type_name + ")"));
    }
    if (c == stop) {
      if (n + 1 < count) {
        fail(source, what + "the text data holds " + std::to_string(n + 1) + " values, expected " + std::to_string(count));
      }
      break;
    }
  }
}

void require_exact_size(std::uint64_t found, std::uint64_t expected, const fs::path& source, const std::string& described) {
  if (found == expected) return;
  fail(source, described + " (" + std::to_string(found > expected ? found - expected : expected - found) + " bytes " +
                   (found > expected ? "too many" : "short") + ")");
}

}  // namespace isomesh::detail
