#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/io/atomic_output.h"

#include <array>
#include <charconv>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace isomesh::cli {

void Report::add(const std::string& key, const nlohmann::json& value, const std::string& display) {
  ordered_[key] = value;
  lines_.emplace_back(key, display);
}

void Report::add(const std::string& key, const nlohmann::json& value) {
  add(key, value, value.is_string() ? value.get<std::string>() : value.dump());
}

void Report::print(std::ostream& out) const {
  std::size_t width = 0;
  for (const auto& [k, v] : lines_) width = std::max(width, k.size());
  for (const auto& [k, v] : lines_) out << std::left << std::setw(int(width) + 2) << k << v << '\n';
}

void Report::save(const std::filesystem::path& path) const {
  AtomicOutput out(path);
  {
    std::ofstream f(out.temp_path());
    f << ordered_.dump(2) << '\n';
    if (!f) throw OutputError(path.string() + ": cannot write");
  }
  out.commit();
}

std::string format_number(double v, int precision) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

std::string format_exact(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

std::string join_names(const std::vector<std::string>& names, const std::string& separator) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : separator) + n;
  return s;
}

void add_grid(Report& r, const GridGeometry& g) {
  r.add("grid", {{"dims", {g.nx(), g.ny(), g.nz()}}, {"spacing", {g.spacing.x, g.spacing.y, g.spacing.z}}, {"origin", {g.origin.x, g.origin.y, g.origin.z}}},
        std::to_string(g.nx()) + " x " + std::to_string(g.ny()) + " x " + std::to_string(g.nz()) + ", spacing " + format_number(g.spacing.x) + " " +
            format_number(g.spacing.y) + " " + format_number(g.spacing.z) + ", origin " + format_number(g.origin.x) + " " +
            format_number(g.origin.y) + " " + format_number(g.origin.z));
  if (g.axis_aligned()) return;
  nlohmann::json axes = nlohmann::json::array();
  std::string line;
  for (int c = 0; c < 3; ++c) {
    axes.push_back({g.axes[c].x, g.axes[c].y, g.axes[c].z});
    line += std::string(c ? "; " : "") + "ijk"[c] + " -> (" + format_number(g.axes[c].x, 4) + " " + format_number(g.axes[c].y, 4) + " " +
            format_number(g.axes[c].z, 4) + ")";
  }
  r.add("axes", axes, line);
}

}  // namespace isomesh::cli
