#pragma once
// Fewer triangles for the same surface, through OpenMesh's tools:
//  - decimate: OpenMesh's Decimater, edge collapses ordered by the quadric
//    error (Garland & Heckbert 1997), each allowed only while the Hausdorff
//    distance of the original vertices to the simplified mesh stays within
//    max_error (ModHausdorff) and no face normal turns over (ModNormalFlipping).
//    OpenMesh's collapse test keeps a closed manifold closed and manifold.
//  - taubin_smooth: Taubin's λ|μ smoothing (SIGGRAPH 1995; λ = 0.5,
//    μ = −0.53, uniform weights), then a scaling about the centroid that
//    restores the enclosed volume exactly (for closed meshes).
#include "isomesh/mesh/tri_mesh.h"

namespace isomesh {

struct DecimateOptions {
  double max_error = 0.0;       // world units (required, > 0)
  std::size_t min_triangles = 0;  // stop there at the latest
};

// Returns the number of collapses; the mesh is garbage-collected and its
// vertex normals recomputed.
std::size_t decimate(TriMesh& mesh, const DecimateOptions& options);

void taubin_smooth(TriMesh& mesh, int iterations);

}  // namespace isomesh
