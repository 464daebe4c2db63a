#pragma once
// The threshold a command meshes at when --iso may be left out: the one
// given, else the scene's own, else Otsu's threshold of the volume's samples
// (the one `isomesh info` suggests); with a note saying which, for the
// printed summary.
#include "isomesh/io/input_source.h"

#include <optional>
#include <string>

namespace isomesh::cli {

struct ChosenThreshold {
  double iso = 0.0;
  std::string note;  // "" when given, else " (the scene's default)" or " (Otsu's ...)"
};

ChosenThreshold choose_threshold(const std::optional<double>& given, const LoadedInput& input);

}  // namespace isomesh::cli
