#include "resolution_goal.h"

#include "option_checks.h"
#include "progress.h"

#include "isomesh/core/error.h"

#include <iostream>
#include <string>

namespace isomesh::cli {

void add_resolution_goal_options(CLI::App& cmd, ResolutionGoalArgs& args) {
  CLI::Option* tolerance =
      cmd.add_option("--tolerance", args.tolerance,
                     "Scenes only: choose the coarsest resolution whose mesh lies within this distance of the true "
                     "surface, in world units (0.01, or 0.01mm as --max-error writes them: not voxels, since the "
                     "voxel is what is chosen); largest distance at points inside every triangle, measured on the fly")
          // "0.01mm" reads as 0.01: world units, written as other error bounds write them.
          ->transform(CLI::Validator(
              [](std::string& text) {
                if (text.size() > 2 && text.compare(text.size() - 2, 2, "mm") == 0) text.resize(text.size() - 2);
                return std::string();
              },
              "E[mm]"))
          ->check(positive_real());
  CLI::Option* budget = cmd.add_option("--max-triangles", args.max_triangles,
                                       "Scenes only: choose the finest resolution whose mesh has at most this many triangles "
                                       "(with --tolerance: fail if the tolerance needs more)")
                            ->check(whole_in(1, 4000000000));  // 32-bit vertex indices
  for (const char* name : {"--resolution", "--voxel-size"})
    if (CLI::Option* o = cmd.get_option_no_throw(name)) {
      tolerance->excludes(o);
      budget->excludes(o);
    }
}

ResolutionChoice mesh_to_goal(const ResolutionGoalArgs& args, const Scene& scene, double iso, MeshMethod method,
                              const MeshOptions& options, bool quiet) {
  ResolutionGoal goal;
  goal.tolerance = args.tolerance;
  goal.max_triangles = args.max_triangles;
  const bool show = progress_wanted(quiet);
  auto progress = [&](const ResolutionTrial& t) {
    if (!show) return;
    std::cerr << "isomesh: resolution " << t.resolution << ": " << t.triangles << " triangles";
    if (args.tolerance > 0.0) std::cerr << ", largest distance " << format_number(t.error.max_distance, 4);
    std::cerr << (t.meets ? " (meets the goal)" : "") << "\n";
  };
  ResolutionChoice c = choose_resolution(*scene.field, scene.bounds, iso, method, options, goal, progress);
  if (!c.met) throw InputError(std::string(args.tolerance > 0.0 ? "--tolerance" : "--max-triangles") + ": " + c.why);
  return c;
}

void add_resolution_search(Report& report, const ResolutionGoalArgs& args, const ResolutionChoice& c) {
  nlohmann::json trials = nlohmann::json::array();
  for (const ResolutionTrial& t : c.trials) {
    nlohmann::json row = {{"resolution", t.resolution}, {"triangles", t.triangles}, {"meets", t.meets}};
    if (args.tolerance > 0.0) row["max_distance"] = t.error.max_distance;
    trials.push_back(row);
  }
  nlohmann::json j = {{"resolution", c.resolution}, {"trials", trials}};
  std::string line = "resolution " + std::to_string(c.resolution) + " chosen in " + std::to_string(c.trials.size()) + " trials";
  if (args.tolerance > 0.0) {
    j["tolerance"] = args.tolerance;
    j["max_distance"] = c.chosen.error.max_distance;
    j["mean_distance"] = c.chosen.error.mean_distance;
    j["points_measured"] = c.chosen.error.samples;
    line += "; largest distance " + format_number(c.chosen.error.max_distance, 4) + " (tolerance " + format_number(args.tolerance) +
            ", " + std::to_string(c.chosen.error.samples) + " points)";
  }
  if (args.max_triangles > 0) {
    j["max_triangles"] = args.max_triangles;
    line += "; " + std::to_string(c.chosen.triangles) + " triangles (budget " + std::to_string(args.max_triangles) + ")";
  }
  report.add("resolution_search", j, line);
}

}  // namespace isomesh::cli
