#pragma once
// --labels as the labels command takes it: "all", or a comma-separated list
// of labels and inclusive ranges ("3,7,10-20", negative labels too: "-5--2").
#include "isomesh/mesh/labeled_mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace isomesh::cli {

// nullopt for "all"; the labels ascending, each once. Throws InputError
// naming the item that is not a label or a range.
std::optional<std::vector<Label>> parse_label_selection(const std::string& text);

}  // namespace isomesh::cli
