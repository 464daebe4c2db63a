#pragma once
// The figures a command prints: an ordered list of named values shown as an
// aligned summary on stdout and, with --stats, saved as JSON.
#include "isomesh/core/grid_geometry.h"
#include "isomesh/io/input_source.h"
#include "isomesh/io/volume_reader.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <initializer_list>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace isomesh::cli {

class Report {
 public:
  // `display` is the human-readable line; `value` the JSON value under `key`.
  void add(const std::string& key, const nlohmann::json& value, const std::string& display);
  void add(const std::string& key, const nlohmann::json& value);
  // In the JSON only (a figure the printed lines already show another way).
  void add_json(const std::string& key, const nlohmann::json& value) { ordered_[key] = value; }

  void print(std::ostream& out) const;
  const nlohmann::ordered_json& json() const { return ordered_; }
  void save(const std::filesystem::path& path) const;  // through an OutputFile (output_file.h)

 private:
  nlohmann::ordered_json ordered_;
  std::vector<std::pair<std::string, std::string>> lines_;
};

// Where a command prints its summary: stdout, or stderr when one of its
// outputs is standard output ("-"), so that the summary and the data never mix.
std::ostream& summary_stream(std::initializer_list<std::string> outputs);

std::string format_number(double v, int precision = 6);
// The shortest text that reads back as exactly v (for CSV and thresholds to pass on).
std::string format_exact(double v);
std::string join_names(const std::vector<std::string>& names, const std::string& separator = ", ");

// "mm" for scans in a patient frame (their positions are millimetres), else
// "" (scenes and other volumes are in units of their own).
std::string length_unit(const LoadedInput& input);

// "input" (as given, its kind and description), "grid", and "volume_file" for volume files.
void add_input(Report& report, const LoadedInput& input);
// The same with the grid given (the sparse path leaves input.volume empty).
void add_input(Report& report, const LoadedInput& input, const GridGeometry& grid);
// "grid": dims, spacing, origin, and the axes when the grid is rotated or mirrored.
void add_grid(Report& report, const GridGeometry& grid);
// "volume_file": what a volume file's header said (format, type, rescale, files, notes).
void add_volume_file(Report& report, const VolumeInfo& info);

}  // namespace isomesh::cli
