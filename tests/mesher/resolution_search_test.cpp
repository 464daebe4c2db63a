// Resolution from a tolerance or a triangle budget (resolution_search.h), on
// every analytic built-in scene: the chosen mesh meets the goal when measured
// again at every triangle, and a resolution within 1/16 coarser (tolerance)
// or finer (budget) was tried and failed, so the choice is the boundary.
#include "isomesh/mesher/resolution_search.h"

#include "isomesh/field/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace isomesh {
namespace {

const char* const kAnalyticScenes[] = {"sphere", "torus", "box", "gyroid", "double-torus", "marschner-lobb", "csg"};

Index step_at(Index n) { return std::max<Index>(1, n / 16); }

TEST(ResolutionSearch, ToleranceIsMetAtTheCoarsestResolutionOnEveryAnalyticScene) {
  for (const char* name : kAnalyticScenes) {
    const Scene scene = builtin_scene(name);
    // Marschner-Lobb's ridges have a radius of curvature of about 0.002
    // (amplitude 0.16 in z, wavelength 0.1 near r = 1): below 256 voxels its
    // error shrinks only as h, so it gets looser tolerances.
    const bool ridged = std::string(name) == "marschner-lobb";
    for (double tolerance : {ridged ? 0.04 : 0.02, ridged ? 0.02 : 0.008}) {
      ResolutionGoal goal;
      goal.tolerance = tolerance;
      goal.max_resolution = 256;
      const ResolutionChoice c = choose_resolution(*scene.field, scene.bounds, scene.iso, MeshMethod::mc, {}, goal);
      ASSERT_TRUE(c.met) << name << ": " << c.why;
      // Measured again at every triangle, whatever the search sampled.
      const SurfaceError full = measure_surface_error(c.mesh, *scene.field, scene.iso, 0);
      EXPECT_LE(full.max_distance, tolerance) << name;
      EXPECT_EQ(c.mesh.triangle_count(), c.chosen.triangles);
      EXPECT_TRUE(c.chosen.meets);
      Index coarser_failed = 0;
      for (const ResolutionTrial& t : c.trials)
        if (!t.meets && t.resolution < c.resolution) coarser_failed = std::max(coarser_failed, t.resolution);
      EXPECT_GE(coarser_failed, c.resolution - step_at(c.resolution)) << name << " at " << c.resolution;
      std::printf("%-15s tolerance %.3f: resolution %lld, largest distance %.5f, %zu triangles, %zu trials\n", name, tolerance,
                  static_cast<long long>(c.resolution), full.max_distance, c.mesh.triangle_count(), c.trials.size());
    }
  }
}

TEST(ResolutionSearch, TriangleBudgetGivesTheFinestResolutionWithinIt) {
  for (const char* name : kAnalyticScenes) {
    const Scene scene = builtin_scene(name);
    ResolutionGoal goal;
    goal.max_triangles = 30000;
    const ResolutionChoice c = choose_resolution(*scene.field, scene.bounds, scene.iso, MeshMethod::mc33, {}, goal);
    ASSERT_TRUE(c.met) << name << ": " << c.why;
    EXPECT_LE(c.mesh.triangle_count(), goal.max_triangles) << name;
    EXPECT_GT(c.mesh.triangle_count(), goal.max_triangles / 2) << name;  // not needlessly coarse
    Index finer_failed = 1 << 30;
    for (const ResolutionTrial& t : c.trials)
      if (t.triangles > goal.max_triangles && t.resolution > c.resolution) finer_failed = std::min(finer_failed, t.resolution);
    EXPECT_LE(finer_failed, c.resolution + step_at(finer_failed)) << name << " at " << c.resolution;
  }
}

TEST(ResolutionSearch, ConflictingGoalsAndImpossibleGoalsSayWhy) {
  const Scene sphere = builtin_scene("sphere");
  ResolutionGoal both;
  both.tolerance = 0.001;
  both.max_triangles = 500;
  const ResolutionChoice c = choose_resolution(*sphere.field, sphere.bounds, sphere.iso, MeshMethod::mc, {}, both);
  EXPECT_FALSE(c.met);
  EXPECT_NE(c.why.find("triangles"), std::string::npos) << c.why;

  ResolutionGoal fine;
  fine.tolerance = 1e-7;
  fine.max_resolution = 32;
  const ResolutionChoice d = choose_resolution(*sphere.field, sphere.bounds, sphere.iso, MeshMethod::mc, {}, fine);
  EXPECT_FALSE(d.met);
  EXPECT_NE(d.why.find("32"), std::string::npos) << d.why;

  ResolutionGoal tiny;
  tiny.max_triangles = 3;
  tiny.min_resolution = 8;
  const ResolutionChoice e = choose_resolution(*sphere.field, sphere.bounds, sphere.iso, MeshMethod::mc, {}, tiny);
  EXPECT_FALSE(e.met);

  EXPECT_THROW(choose_resolution(*sphere.field, sphere.bounds, sphere.iso, MeshMethod::mc, {}, ResolutionGoal{}), std::invalid_argument);
}

}  // namespace
}  // namespace isomesh
