#include "report.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"

#include <array>
#include <charconv>
#include <iostream>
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

void Report::save(const std::filesystem::path& path) const { write_output(path, ordered_.dump(2) + '\n'); }

std::ostream& summary_stream(std::initializer_list<std::string> outputs) {
  for (const std::string& o : outputs)
    if (reaches_standard_output(o)) return std::cerr;
  return std::cout;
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

void add_input(Report& r, const LoadedInput& in) { add_input(r, in, in.volume.geometry()); }

void add_input(Report& r, const LoadedInput& in, const GridGeometry& grid) {
  r.add("input", in.input, in.input + " (" + to_string(in.kind) + (in.description.empty() ? "" : ": " + in.description) + ")");
  add_grid(r, grid);
  if (in.volume_info) add_volume_file(r, *in.volume_info);
}

void add_grid(Report& r, const GridGeometry& g) {
  nlohmann::json grid = {{"dims", {g.nx(), g.ny(), g.nz()}}, {"spacing", {g.spacing.x, g.spacing.y, g.spacing.z}},
                         {"origin", {g.origin.x, g.origin.y, g.origin.z}}};
  std::string line = std::to_string(g.nx()) + " x " + std::to_string(g.ny()) + " x " + std::to_string(g.nz()) + ", spacing " +
                     format_number(g.spacing.x) + " " + format_number(g.spacing.y) + " " + format_number(g.spacing.z) + ", origin " +
                     format_number(g.origin.x) + " " + format_number(g.origin.y) + " " + format_number(g.origin.z);
  if (!g.axis_aligned()) {
    // The world directions of the i, j, k axes (columns of GridGeometry::axes).
    grid["axes"] = nlohmann::json::array();
    line += ", axes";
    for (int a = 0; a < 3; ++a) {
      grid["axes"].push_back({g.axes[a].x, g.axes[a].y, g.axes[a].z});
      line += " (" + format_number(g.axes[a].x) + " " + format_number(g.axes[a].y) + " " + format_number(g.axes[a].z) + ")";
    }
  }
  r.add("grid", grid, line);
}

std::string length_unit(const LoadedInput& in) {
  const bool patient = in.volume_info && !in.volume_info->frame.empty() && in.volume_info->frame != "index";
  return patient ? "mm" : "";
}

void add_volume_file(Report& r, const VolumeInfo& v) {
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : v.files) files.push_back(f.string());
  std::string line = v.format + ", " + v.sample_type;
  if (!v.modality.empty()) line += ", " + v.modality;
  if (v.rescale_slope != 1.0 || v.rescale_intercept != 0.0)
    line += ", values " + format_number(v.rescale_slope) + " * stored + " + format_number(v.rescale_intercept);
  if (v.hounsfield) line += " (HU)";
  if (v.files.size() > 1) line += ", " + std::to_string(v.files.size()) + " files";
  for (const std::string& n : v.notes) line += "; " + n;
  r.add("volume_file",
        {{"format", v.format}, {"sample_type", v.sample_type}, {"modality", v.modality}, {"hounsfield", v.hounsfield}, {"files", files},
         {"rescale", {v.rescale_slope, v.rescale_intercept}}, {"notes", v.notes}},
        line);
  std::string frame;
  if (v.frame == "index") frame = "sample indices (i, j, k), from --frame index";
  else if (v.frame.empty()) frame = "none: the file names no patient frame; positions as stored";
  else if (v.frame == v.file_frame) frame = v.frame + "+, the file's own";
  else frame = v.frame + "+, converted from the file's " + v.file_frame + "+ (--frame lps|ras|index to choose)";
  r.add("frame", {{"positions", v.frame}, {"file", v.file_frame}}, frame);
}

}  // namespace isomesh::cli
