#pragma once
// --tolerance and --max-triangles: let the command choose the resolution of a
// procedural scene (mesher/resolution_search.h), with a progress line per
// trial and the search's figures in the report.
#include "report.h"

#include "isomesh/field/scene.h"
#include "isomesh/mesher/resolution_search.h"

#include <CLI/CLI.hpp>

#include <cstddef>

namespace isomesh::cli {

struct ResolutionGoalArgs {
  double tolerance = 0.0;
  std::size_t max_triangles = 0;
  bool requested() const { return tolerance > 0.0 || max_triangles > 0; }
};

// Registers both options; they exclude --resolution and --voxel-size.
void add_resolution_goal_options(CLI::App& cmd, ResolutionGoalArgs& args);

// Runs the search; throws InputError (exit code 2) when the goal cannot be
// met, saying why.
ResolutionChoice mesh_to_goal(const ResolutionGoalArgs& args, const Scene& scene, double iso, MeshMethod method,
                              const MeshOptions& options, bool quiet);

// "resolution_search": the goal, the chosen resolution and its measured
// error, and every trial.
void add_resolution_search(Report& report, const ResolutionGoalArgs& args, const ResolutionChoice& choice);

}  // namespace isomesh::cli
