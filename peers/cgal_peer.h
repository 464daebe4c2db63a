#pragma once
// CGAL's Surface_mesher (Boissonnat & Oudot's Delaunay refinement) on a field's
// implicit surface {f = iso}, sampled through the field itself (no voxels):
// the slow, high-quality reference of `isomesh bench`. Facets have angles of
// at least 30°, circumradii up to `size` and centre-to-surface distances up
// to size / 10; the result is a closed manifold (CGAL's Manifold_tag).
#include "isomesh/field/field.h"
#include "isomesh/mesh/indexed_mesh.h"

namespace isomesh::peers {

// Throws std::runtime_error if no point of the bounds lies inside (CGAL
// needs one as the centre of its bounding sphere).
IndexedMesh cgal_surface_mesh(const Field& field, double iso, const Box3& bounds, double size);

}  // namespace isomesh::peers
