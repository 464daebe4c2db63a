#pragma once
// How far a mesh lies from the true surface {f = iso} of a field: distances
// at points inside every triangle (its centroid and the three points at
// barycentric (2/3, 1/6, 1/6) and its permutations, so not only vertices),
// and the angle between each triangle's normal and the field's outward
// normal (−∇f/|∇f|, inside being f >= iso) at those points. Distances are
// the field's exact ones where it knows them (sphere, torus, ...), else the
// local closest-point search of surface_distance.h. Parallel over triangles.
#include "isomesh/field/field.h"
#include "isomesh/mesh/indexed_mesh.h"

namespace isomesh {

// Means are over the surface: each sample weighs a quarter of its triangle's
// area, so slivers (meshers make many where samples equal the threshold)
// count for what they cover, and zero-area triangles not at all.
struct SurfaceError {
  std::size_t triangles_sampled = 0;
  std::size_t samples = 0;
  double max_distance = 0.0;         // over all samples
  double mean_distance = 0.0;        // area-weighted
  double mean_normal_degrees = 0.0;  // area-weighted; 0 where the field has no gradient
};

// With max_triangles > 0 and a larger mesh, every k-th triangle only
// (k = ceil(triangles / max_triangles)): the closest-point search costs a few
// microseconds per sample where the field has no exact distance.
SurfaceError measure_surface_error(const IndexedMesh& mesh, const Field& field, double iso, std::size_t max_triangles = 0);

}  // namespace isomesh
