#pragma once
// The resolution a field needs (`extract --tolerance`, `--max-triangles`).
//
// Marching cubes' error against the true surface shrinks as the grid gets
// finer (about h² on smooth surfaces, h at sharp edges) while its triangle
// count grows as 1/h². This finds, by meshing and measuring on the fly:
//   tolerance E:      the coarsest resolution whose mesh lies within E of the
//                     surface (largest distance at points inside every
//                     triangle, surface_error.h), and
//   max triangles N:  the finest resolution whose mesh has at most N triangles,
// by doubling from a coarse grid until the goal flips, then bisecting between
// the last two resolutions to within 1/16 of the finer (the error is not
// strictly monotone in the resolution, so "coarsest" is of the resolutions
// tried; every accepted mesh was measured and meets the goal). With both,
// the coarsest mesh within E is returned if it has at most N triangles, and
// the search says it failed otherwise (it stops at the first trial that is
// over the budget and not yet within E: finer grids only add triangles).
#include "isomesh/field/field.h"
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesh/surface_error.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace isomesh {

struct ResolutionGoal {
  double tolerance = 0.0;         // > 0: largest distance to the surface, in world units
  std::size_t max_triangles = 0;  // > 0: the most triangles allowed
  Index min_resolution = 4;       // cells across the longest side of the box
  Index max_resolution = 1024;
  // Distances are measured at every triangle where the field knows its exact
  // distance, else at every k-th triangle up to this many (closest-point
  // search costs microseconds per point).
  std::size_t max_measured_triangles = 200000;
};

struct ResolutionTrial {
  Index resolution = 0;
  std::size_t triangles = 0;
  SurfaceError error;  // measured only when a tolerance is asked for
  bool meets = false;
};

struct ResolutionChoice {
  bool met = false;
  std::string why;  // when not met: which goal failed, and at what resolution
  Index resolution = 0;
  DenseVolume volume;  // the samples of the chosen mesh
  IndexedMesh mesh;
  ResolutionTrial chosen;
  std::vector<ResolutionTrial> trials;  // in the order tried
};

// `progress` (optional) is called after every trial. Throws
// std::invalid_argument when the goal asks for nothing or its bounds are bad.
ResolutionChoice choose_resolution(const Field& field, const Box3& box, double iso, MeshMethod method,
                                   const MeshOptions& options, const ResolutionGoal& goal,
                                   const std::function<void(const ResolutionTrial&)>& progress = {});

}  // namespace isomesh
