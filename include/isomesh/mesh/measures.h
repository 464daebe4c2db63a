#pragma once
// Figures that say how good a triangle mesh is: size, area, enclosed volume,
// Euler characteristic, connected components, and every way it can fail to be a
// closed, consistently oriented 2-manifold. Computed in O(n) plus small local
// sorts, in parallel; fast enough to run on every extraction of 10^7 triangles.
//
// Definitions (every figure below uses these words exactly):
//  - a triangle is *invalid* if one of its indices is >= the number of
//    vertices; invalid triangles are counted in `invalid_triangles` and ignored
//    by every other figure except `triangles`.
//  - a valid triangle is *degenerate* if it repeats an index, or if
//    |(p1 - p0) x (p2 - p0)| <= 1e-12 * L^2, L its longest edge (zero area up
//    to rounding; this includes three coincident corners, where L = 0).
//  - a *face* is a valid triangle with three distinct indices. Faces are the
//    topology: edges, Euler, components, boundary, manifoldness and
//    orientation are of faces only. Geometrically degenerate triangles with
//    distinct indices are faces (meshers emit zero-area slivers that still
//    connect the surface); triangles with a repeated index are not.
//  - an *edge* is an unordered pair of distinct vertices that are consecutive
//    in some face. Its *use count* is the number of faces having it as a side.
//
// The measures are of the indexed triangles as given: no vertex welding, so
// two faces meeting at coincident but distinct vertices are not connected
// (see `coincident_vertices`).
#include "isomesh/core/progress.h"
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesh/tri_mesh.h"

#include <cstddef>

namespace isomesh {

struct MeshMeasures {
  std::size_t vertices = 0;   // all vertices, referenced or not
  std::size_t triangles = 0;  // all triangles, including invalid and degenerate ones
  std::size_t edges = 0;      // distinct edges of faces

  double area = 0.0;          // sum of valid triangle areas
  // Signed enclosed volume by the divergence theorem: the sum over valid
  // triangles of det(p0 - c, p1 - c, p2 - c) / 6, c the centre of the bounding
  // box of the vertices with finite coordinates (for precision with large
  // origins; the value of a closed mesh does not depend on c). Positive for a
  // closed mesh whose triangles are counter-clockwise seen from outside. For an
  // open mesh the value depends on c and means little.
  double volume = 0.0;

  // V - E + F with V = vertices referenced by faces, E = edges, F = faces.
  // 2 for a sphere, 0 for a torus, 2 - 2g for a closed orientable surface of
  // genus g, summed over components.
  long long euler = 0;
  std::size_t components = 0;      // connected components of faces (joined by shared vertices)
  std::size_t boundary_edges = 0;  // edges used by exactly one face
  // Connected components of the graph formed by the boundary edges. A boundary
  // that passes twice through one vertex (two holes touching at a corner)
  // counts once.
  std::size_t boundary_loops = 0;
  std::size_t non_manifold_edges = 0;  // edges used by more than two faces
  // Edges used by exactly two faces that traverse them in the same direction
  // (a→b in both): one of the two is flipped relative to the other.
  std::size_t inconsistent_edges = 0;
  // Vertices whose faces do not form a single disk or half-disk around them:
  // the faces fall into two or more fans that share only the vertex (bow-tie),
  // or the vertex lies on a non-manifold edge.
  std::size_t non_manifold_vertices = 0;
  std::size_t degenerate_triangles = 0;  // see above; counts repeated-index ones too
  std::size_t invalid_triangles = 0;     // index out of range; see above
  // Vertices whose position exactly equals (==) the position of a vertex with
  // a lower index: k copies of one point count k - 1. -0.0 equals 0.0; a
  // position with a NaN coordinate equals nothing.
  std::size_t coincident_vertices = 0;
  std::size_t isolated_vertices = 0;  // vertices referenced by no face

  // Every edge used by exactly two faces (watertight), with no boundary and no
  // non-manifold edge. An empty mesh counts as closed.
  bool closed() const { return boundary_edges == 0 && non_manifold_edges == 0; }
  // No non-manifold edge and no non-manifold vertex (boundaries allowed).
  bool manifold() const { return non_manifold_edges == 0 && non_manifold_vertices == 0; }
  // Neighbouring faces agree on orientation everywhere.
  bool oriented() const { return inconsistent_edges == 0; }
};

// Measures an indexed mesh. Runs in parallel under the current TBB limits
// (see ThreadLimit); the result does not depend on the thread count. Throws
// std::length_error if the mesh has 2^32 vertices or more, or more than
// (2^32 - 1) / 3 triangles.
// `progress` hears how far the passes have come (core/progress.h).
MeshMeasures measure_mesh(const IndexedMesh& mesh, const ProgressCallback& progress = {});

// Measures a TriMesh as its vertices and faces stand (faces OpenMesh refused
// when the mesh was built are not in it). Deleted elements not yet garbage
// collected are skipped.
MeshMeasures measure_mesh(const TriMesh& mesh);

}  // namespace isomesh
