#pragma once
// Field-aware refinement: moves each vertex of a mesh extracted from a
// procedural field onto the field's exact surface {f = iso} by a few Newton
// steps along the gradient (surface_distance.h's projection), and sets its
// normal to the field's (−∇f/|∇f|). Topology never changes (only positions
// move); a vertex stays where it was if its projection moves it farther than
// `max_move` or would turn one of its triangles over (its normal against the
// original's), so orientation is kept too.
#include "isomesh/field/field.h"
#include "isomesh/mesh/indexed_mesh.h"

namespace isomesh {

struct RefineOptions {
  int newton_steps = 4;
  double max_move = 0.0;  // world units; 0: no limit. Typically one voxel.
};

struct RefineReport {
  std::size_t moved = 0;
  std::size_t kept_too_far = 0;     // projection beyond max_move
  std::size_t kept_would_flip = 0;  // moving would turn a triangle over
};

RefineReport refine_to_surface(IndexedMesh& mesh, const Field& field, double iso, const RefineOptions& options = {});

}  // namespace isomesh
