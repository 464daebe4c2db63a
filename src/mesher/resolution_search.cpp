#include "isomesh/mesher/resolution_search.h"

#include "isomesh/volume/voxelizer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace isomesh {
namespace {

struct Attempt {
  ResolutionTrial trial;
  bool flag = false;  // the searched predicate
  DenseVolume volume;
  IndexedMesh mesh;
};

class Search {
 public:
  Search(const Field& field, const Box3& box, double iso, MeshMethod method, const MeshOptions& options,
         const ResolutionGoal& goal, const std::function<void(const ResolutionTrial&)>& progress)
      : field_(field), box_(box), iso_(iso), method_(method), options_(options), goal_(goal), progress_(progress) {
    // Fields that know their exact distance know it everywhere (field.h).
    exact_ = field.exact_distance(0.5 * (box.lo + box.hi), iso).has_value();
  }

  Attempt attempt(Index n, bool measure) {
    Attempt a;
    a.trial.resolution = n;
    a.volume = voxelize(field_, box_, VoxelizeOptions{n, 0.0});
    a.mesh = extract_isosurface(a.volume, iso_, method_, options_);
    a.trial.triangles = a.mesh.triangle_count();
    if (measure) a.trial.error = measure_surface_error(a.mesh, field_, iso_, exact_ ? 0 : goal_.max_measured_triangles);
    a.trial.meets = (!(goal_.tolerance > 0.0) || (measure && a.trial.error.max_distance <= goal_.tolerance)) &&
                    (goal_.max_triangles == 0 || a.trial.triangles <= goal_.max_triangles);
    return a;
  }
  void record(const ResolutionTrial& t) {
    trials.push_back(t);
    if (progress_) progress_(t);
  }

  // The boundary of a predicate that is false below some resolution and true
  // from it on (as far as the trials show): returns the attempts at the
  // largest false and the smallest true resolution tried, either empty if
  // the range [min, max] holds none. The search up also ends, with `above`
  // empty, at a trial where `give_up` holds.
  template <typename Pred, typename GiveUp>
  std::pair<std::optional<Attempt>, std::optional<Attempt>> boundary(Pred&& pred, GiveUp&& give_up, bool measure) {
    const Index lo_bound = goal_.min_resolution, hi_bound = goal_.max_resolution;
    auto eval = [&](Index n) {
      Attempt a = attempt(n, measure);
      a.flag = pred(a.trial);
      record(a.trial);
      return a;
    };
    std::optional<Attempt> below, above;  // pred false, pred true
    Attempt a = eval(std::clamp<Index>(16, lo_bound, hi_bound));
    if (a.flag) {
      above = std::move(a);
      while (above->trial.resolution > lo_bound) {
        Attempt b = eval(std::max(lo_bound, above->trial.resolution / 2));
        if (!b.flag) {
          below = std::move(b);
          break;
        }
        above = std::move(b);
      }
    } else {
      below = std::move(a);
      while (below->trial.resolution < hi_bound && !give_up(below->trial)) {
        Attempt b = eval(std::min(hi_bound, below->trial.resolution * 2));
        if (b.flag) {
          above = std::move(b);
          break;
        }
        below = std::move(b);
      }
    }
    if (!below || !above) return {std::move(below), std::move(above)};
    while (above->trial.resolution - below->trial.resolution > std::max<Index>(1, above->trial.resolution / 16)) {
      Attempt m = eval((below->trial.resolution + above->trial.resolution) / 2);
      (m.flag ? above : below) = std::move(m);
    }
    return {std::move(below), std::move(above)};
  }

  std::vector<ResolutionTrial> trials;

 private:
  const Field& field_;
  Box3 box_;
  double iso_;
  MeshMethod method_;
  MeshOptions options_;
  ResolutionGoal goal_;
  const std::function<void(const ResolutionTrial&)>& progress_;
  bool exact_ = false;
};

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

void take(ResolutionChoice& out, Attempt&& a) {
  out.resolution = a.trial.resolution;
  out.chosen = a.trial;
  out.volume = std::move(a.volume);
  out.mesh = std::move(a.mesh);
}

}  // namespace

ResolutionChoice choose_resolution(const Field& field, const Box3& box, double iso, MeshMethod method,
                                   const MeshOptions& options, const ResolutionGoal& goal,
                                   const std::function<void(const ResolutionTrial&)>& progress) {
  if (!(goal.tolerance > 0.0) && goal.max_triangles == 0)
    throw std::invalid_argument("choose_resolution: ask for a tolerance > 0 or a triangle budget");
  if (goal.tolerance < 0.0 || !std::isfinite(goal.tolerance))
    throw std::invalid_argument("choose_resolution: the tolerance must be a finite number >= 0");
  if (goal.min_resolution < 1 || goal.max_resolution < goal.min_resolution)
    throw std::invalid_argument("choose_resolution: need 1 <= min_resolution <= max_resolution");

  Search search(field, box, iso, method, options, goal, progress);
  ResolutionChoice out;
  if (goal.tolerance > 0.0) {
    // Coarsest within the tolerance: the predicate "within" turns true as n grows.
    // Finer grids only add triangles: once over the budget and still not
    // within the tolerance, no finer one meets both.
    auto over_budget = [&](const ResolutionTrial& t) { return goal.max_triangles > 0 && t.triangles > goal.max_triangles; };
    auto [below, above] =
        search.boundary([&](const ResolutionTrial& t) { return t.error.max_distance <= goal.tolerance; }, over_budget, true);
    if (!above && over_budget(below->trial)) {
      out.why = "the tolerance " + number(goal.tolerance) + " needs a resolution above " + std::to_string(below->trial.resolution) +
                ", which already gives " + std::to_string(below->trial.triangles) + " triangles, more than " +
                std::to_string(goal.max_triangles);
    } else if (!above) {
      out.why = "no resolution up to " + std::to_string(goal.max_resolution) + " keeps the mesh within " + number(goal.tolerance) +
                " (largest distance " + number(below->trial.error.max_distance) + " there)";
    } else if (goal.max_triangles > 0 && above->trial.triangles > goal.max_triangles) {
      out.why = "the tolerance " + number(goal.tolerance) + " needs resolution " + std::to_string(above->trial.resolution) + " and " +
                std::to_string(above->trial.triangles) + " triangles, more than " + std::to_string(goal.max_triangles);
    } else {
      out.met = true;
      take(out, std::move(*above));
    }
  } else {
    // Finest within the budget: the predicate "over budget" turns true as n grows.
    auto [below, above] = search.boundary([&](const ResolutionTrial& t) { return t.triangles > goal.max_triangles; },
                                          [](const ResolutionTrial&) { return false; }, false);
    if (!below) {
      out.why = "even resolution " + std::to_string(goal.min_resolution) + " gives " + std::to_string(above->trial.triangles) +
                " triangles, more than " + std::to_string(goal.max_triangles);
    } else {
      out.met = true;
      take(out, std::move(*below));
    }
  }
  out.trials = std::move(search.trials);
  return out;
}

}  // namespace isomesh
