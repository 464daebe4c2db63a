#include "option_checks.h"

#include "isomesh/core/error.h"
#include "isomesh/core/parallel.h"
#include "isomesh/io/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

namespace isomesh::cli {
namespace {

// The value as typed, quoted and shortened for a message.
std::string shown(const std::string& s) { return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'"; }

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// strtod over the whole text: no leading blanks, nothing after the number.
// Underflow (5e-324) reads as the tiny value it is, for the range check to judge.
std::optional<double> read_real(const std::string& s) {
  if (s.empty() || std::isspace(static_cast<unsigned char>(s.front()))) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size()) return std::nullopt;
  return v;
}

// Returns the error for `s`, or "" with `value` set.
std::string real_error(const std::string& s, double& value) {
  if (s.empty()) return "expected a number, got an empty value";
  const auto v = read_real(s);
  if (!v) return "expected a number, got " + shown(s);
  if (!std::isfinite(*v)) return "expected a finite number, got " + shown(s);
  value = *v;
  return "";
}

// The path with symbolic links and ".." resolved as far as it exists.
// (Absolute first: libstdc++ leaves a relative path whose first part does not
// exist as it is, "a.pfm" beside "./a.pfm".)
std::filesystem::path resolved(const std::string& p) {
  std::error_code ec;
  const std::filesystem::path abs = std::filesystem::absolute(p, ec).lexically_normal();
  const std::filesystem::path r = std::filesystem::weakly_canonical(abs, ec);
  return ec ? abs : r.lexically_normal();
}

}  // namespace

CLI::Validator finite_real() {
  return CLI::Validator(
      [](std::string& s) {
        double v = 0.0;
        return real_error(s, v);
      },
      "");
}

CLI::Validator real_in(double lo, double hi) {
  const std::string range = number_text(lo) + ".." + number_text(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) {
        double v = 0.0;
        std::string e = real_error(s, v);
        if (e.empty() && !(v >= lo && v <= hi)) e = "must lie in " + range + ", got " + shown(s);
        return e;
      },
      "in " + range);
}

CLI::Validator positive_real(double hi) {
  return CLI::Validator(
      [hi](std::string& s) {
        double v = 0.0;
        std::string e = real_error(s, v);
        if (e.empty() && !(v > 0.0)) e = "must be a positive number, got " + shown(s);
        if (e.empty() && v > hi) e = "must be at most " + number_text(hi) + ", got " + shown(s);
        return e;
      },
      "positive");
}

CLI::Validator whole_in(std::int64_t lo, std::int64_t hi) {
  const std::string range = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, range](std::string& s) -> std::string {
        if (s.empty()) return "expected a whole number in " + range + ", got an empty value";
        std::int64_t v = 0;
        const char* first = s.data() + (s.front() == '+' ? 1 : 0);
        const auto [end, ec] = std::from_chars(first, s.data() + s.size(), v);
        if (end != s.data() + s.size() || first == end) return "expected a whole number in " + range + ", got " + shown(s);
        if (ec == std::errc::result_out_of_range || v < lo || v > hi) return "must lie in " + range + ", got " + shown(s);
        if (ec != std::errc()) return "expected a whole number in " + range + ", got " + shown(s);
        return "";
      },
      "in " + range);
}

CLI::Validator non_empty() {
  return CLI::Validator([](std::string& s) { return s.empty() ? std::string("expected a value, got an empty string") : std::string(); },
                        "");
}

CLI::Validator one_of(std::vector<std::string> names, const std::string& what) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return CLI::Validator(
      [names, what, list](std::string& s) -> std::string {
        if (std::find(names.begin(), names.end(), s) != names.end()) return "";
        return (s.empty() ? "empty " + what + " name" : "unknown " + what + " " + shown(s)) + " (" + what + "s: " + list + ")";
      },
      "NAME");
}

CLI::Validator thread_count() {
  const int most = max_thread_count();
  return CLI::Validator(
      [most](std::string& s) -> std::string {
        std::string e = whole_in(0, most)(s);
        if (!e.empty()) e += " (0 = all cores; at most " + std::to_string(most) + ", 4 x the " + std::to_string(default_thread_count()) + " cores)";
        return e;
      },
      "0.." + std::to_string(most));
}

std::vector<std::string> split_list(const std::vector<std::string>& given) {
  std::vector<std::string> items;
  for (const std::string& text : given) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = text.find(',', start);
      items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return items;
}

CLI::Validator list_of(const CLI::Validator& item) {
  return CLI::Validator(
      [item](std::string& s) -> std::string {
        const std::vector<std::string> items = split_list({s});
        for (std::size_t i = 0; i < items.size(); ++i) {
          std::string one = items[i];
          if (one.empty()) return "item " + std::to_string(i + 1) + " of " + shown(s) + " is empty (a stray comma?)";
          std::string e = item(one);
          if (!e.empty()) return e;
        }
        return "";
      },
      "comma list");
}

double physical_memory() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? double(pages) * double(page) : 0.0;
}

std::string bytes_text(double bytes) {
  const char* units[] = {"bytes", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (bytes >= 1000.0 && u < 6) bytes /= 1000.0, ++u;
  char buf[48];
  std::snprintf(buf, sizeof buf, u == 0 ? "%.0f %s" : "%.3g %s", bytes, units[u]);
  return buf;
}

void check_memory(double bytes, const std::string& what) {
  const double have = physical_memory();
  if (have > 0.0 && !(bytes <= have))
    throw InputError(what + ": needs " + bytes_text(bytes) + "; the machine has " + bytes_text(have));
}

void check_distinct_outputs(const std::vector<std::pair<std::string, std::string>>& outputs) {
  namespace fs = std::filesystem;
  for (std::size_t a = 0; a < outputs.size(); ++a)
    for (std::size_t b = a + 1; b < outputs.size(); ++b) {
      const auto& [name_a, path_a] = outputs[a];
      const auto& [name_b, path_b] = outputs[b];
      if (path_a.empty() || path_b.empty()) continue;
      // A device such as /dev/null takes any number of outputs; standard output only one.
      if (written_in_place(path_a) && !is_standard_output(path_a)) continue;
      bool same = resolved(path_a) == resolved(path_b);
      struct stat sa {}, sb {};
      if (!same && ::stat(path_a.c_str(), &sa) == 0 && ::stat(path_b.c_str(), &sb) == 0)
        same = sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
      if (same) throw InputError(name_a + " " + path_a + " and " + name_b + " " + path_b + ": name the same file; give each output its own");
    }
}

}  // namespace isomesh::cli
