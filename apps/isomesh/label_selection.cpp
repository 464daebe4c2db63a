#include "label_selection.h"

#include "isomesh/core/error.h"

#include <algorithm>
#include <charconv>
#include <cstdint>

namespace isomesh::cli {
namespace {

std::optional<Label> parse_label(const std::string& s) {
  Label v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

}  // namespace

std::optional<std::vector<Label>> parse_label_selection(const std::string& text) {
  if (text == "all") return std::nullopt;
  std::vector<Label> labels;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    auto bad = [&](const std::string& why) { return InputError("--labels: '" + item + "' " + why + " (use all, or labels and ranges: 3,7,10-20)"); };
    // A range's dash is the first one after its first character (which may be a minus sign).
    const std::size_t dash = item.size() > 1 ? item.find('-', 1) : std::string::npos;
    if (dash == std::string::npos) {
      const std::optional<Label> l = parse_label(item);
      if (!l) throw bad("is not a label");
      labels.push_back(*l);
    } else {
      const std::optional<Label> a = parse_label(item.substr(0, dash)), b = parse_label(item.substr(dash + 1));
      if (!a || !b) throw bad("is not a label or a range");
      if (*b < *a) throw bad("is a range that ends before it starts");
      if (std::int64_t(*b) - *a > 1 << 24) throw bad("holds more than 2^24 labels");
      for (std::int64_t l = *a; l <= *b; ++l) labels.push_back(Label(l));
    }
    start = comma + 1;
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  return labels;
}

}  // namespace isomesh::cli
