#pragma once
// --keep-largest N and --min-component SIZE, for the commands that make a
// mesh from a threshold (extract, view): which connected pieces to keep, and
// the figures of what was dropped.
#include "report.h"

#include "isomesh/mesh/component_filter.h"

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>

namespace isomesh::cli {

struct ComponentArgs {
  std::size_t keep_largest = 0;
  std::string min_component;  // "500" (triangles) or "25mm2" (area); empty: none

  // The filter these options ask for (validated when parsed).
  ComponentFilter filter() const;
};

void add_component_options(CLI::App& command, ComponentArgs& args);

// "pieces": how many there were, how many were dropped and what they held;
// nothing when neither option was given.
// `unit` is the length unit ("mm" on scans, "" otherwise) for the area.
void add_component_report(Report& report, const ComponentArgs& args, const ComponentFilterReport& dropped,
                          const std::string& unit);

// "kept 1 of 1608 pieces (93.8% of the area)".
std::string component_summary(const ComponentFilterReport& dropped);

}  // namespace isomesh::cli
