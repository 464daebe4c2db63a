#pragma once
// Keeping the pieces of a mesh that matter: the largest connected components,
// or those of at least a size (a scan's head mesh is one skin and a thousand
// specks of noise). Pieces are vertex-connected, as measure_mesh counts
// components: triangles that share a vertex are one piece.
#include "isomesh/mesh/indexed_mesh.h"

#include <cstddef>

namespace isomesh {

struct ComponentFilter {
  std::size_t keep_largest = 0;   // keep the N pieces of largest area (0: no limit)
  std::size_t min_triangles = 0;  // drop pieces of fewer triangles
  double min_area = 0.0;          // drop pieces of less area (world units squared)

  bool active() const { return keep_largest > 0 || min_triangles > 0 || min_area > 0.0; }
  bool operator==(const ComponentFilter&) const = default;
};

struct ComponentFilterReport {
  std::size_t components = 0;         // pieces before filtering
  std::size_t dropped = 0;            // pieces dropped
  std::size_t dropped_triangles = 0;
  double dropped_area = 0.0;          // world units squared
  double area = 0.0;                  // of the whole mesh before filtering
};

// Drops the pieces below the size limits, then all but the keep_largest of
// the rest (by area; equal areas by triangle count, then by first triangle),
// and the vertices only they used. Kept triangles and vertices stay in their
// order, with their normals.
ComponentFilterReport filter_components(IndexedMesh& mesh, const ComponentFilter& filter);

}  // namespace isomesh
