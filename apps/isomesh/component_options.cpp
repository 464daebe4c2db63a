#include "component_options.h"

#include "option_checks.h"

#include <charconv>
#include <cmath>
#include <optional>

namespace isomesh::cli {
namespace {

struct MinimumSize {
  std::size_t triangles = 0;
  double area = 0.0;
};

// "500" is a triangle count, "25mm2" an area in world units squared
// (millimetres on scans); anything else is not a size.
std::optional<MinimumSize> parse_minimum(const std::string& text) {
  const std::string suffix = "mm2";
  if (text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string number = text.substr(0, text.size() - suffix.size());
    double a = 0.0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), a);
    if (ec != std::errc() || end != number.data() + number.size() || !std::isfinite(a) || a < 0.0) return std::nullopt;
    return MinimumSize{0, a};
  }
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (ec != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return MinimumSize{n, 0.0};
}

std::string percent(double part, double whole) { return format_number(whole > 0.0 ? 100.0 * part / whole : 0.0, 3) + "%"; }

}  // namespace

ComponentFilter ComponentArgs::filter() const {
  ComponentFilter f;
  f.keep_largest = keep_largest;
  if (!min_component.empty()) {
    const MinimumSize m = parse_minimum(min_component).value();  // validated when parsed
    f.min_triangles = m.triangles;
    f.min_area = m.area;
  }
  return f;
}

void add_component_options(CLI::App& command, ComponentArgs& args) {
  command.add_option("--keep-largest", args.keep_largest,
                     "Keep only the N connected pieces of largest area (e.g. 1: a scan's skin without its specks)")
      ->check(whole_in(1, 1'000'000'000));
  command
      .add_option("--min-component", args.min_component,
                  "Drop pieces smaller than SIZE: a triangle count (500) or an area with mm2 (25mm2, in world "
                  "units squared: mm² on scans); applied before --keep-largest")
      ->check(CLI::Validator(
          [](const std::string& text) {
            return parse_minimum(text) ? std::string()
                                       : "a triangle count (500) or an area in mm2 (25mm2), not '" + text + "'";
          },
          "SIZE"));
}

void add_component_report(Report& report, const ComponentArgs& args, const ComponentFilterReport& d, const std::string& unit) {
  const ComponentFilter f = args.filter();
  if (!f.active()) return;
  std::string rule;
  if (f.min_triangles > 0) rule = "--min-component " + std::to_string(f.min_triangles) + " triangles";
  if (f.min_area > 0.0) rule = "--min-component " + format_number(f.min_area) + " mm2";
  if (f.keep_largest > 0) rule += (rule.empty() ? "" : ", ") + std::string("--keep-largest ") + std::to_string(f.keep_largest);
  report.add("pieces",
             {{"before", d.components},
              {"dropped", d.dropped},
              {"dropped_triangles", d.dropped_triangles},
              {"dropped_area", d.dropped_area},
              {"area_before", d.area},
              {"keep_largest", f.keep_largest},
              {"min_triangles", f.min_triangles},
              {"min_area", f.min_area}},
             component_summary(d) + " (" + rule + "); dropped " + std::to_string(d.dropped_triangles) +
                 (d.dropped_triangles == 1 ? " triangle, " : " triangles, ") + format_number(d.dropped_area, 6) +
                 (unit.empty() ? " of area" : " " + unit + "² of area"));
}

std::string component_summary(const ComponentFilterReport& d) {
  const std::size_t kept = d.components - d.dropped;
  return "kept " + std::to_string(kept) + " of " + std::to_string(d.components) + (d.components == 1 ? " piece" : " pieces") +
         " (" + percent(d.area - d.dropped_area, d.area) + " of the area)";
}

}  // namespace isomesh::cli
