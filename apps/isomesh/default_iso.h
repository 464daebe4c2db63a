#pragma once
// The threshold a command meshes at when --iso is not given: the scene's own,
// else the middle of the volume's value range; with a note saying which.
#include "isomesh/io/input_source.h"

#include <optional>
#include <string>

namespace isomesh::cli {

struct ChosenIso {
  double iso = 0.0;
  std::string note;  // "" when given; else " (the scene's default)" or " (middle of the value range; ...)"
};

ChosenIso choose_iso(const std::optional<double>& given, const LoadedInput& input, const ValueRange& range);

}  // namespace isomesh::cli
