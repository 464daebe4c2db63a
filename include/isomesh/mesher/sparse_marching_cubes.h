#pragma once
// Marching cubes (mc or mc33) over a SparseVolume: the active blocks are
// meshed one by one, in parallel, and welded where they meet, so the mesh is
// seamless and equals the dense mesher's on the same lattice: the same
// triangles (as triples of vertex positions, same winding), the same vertex
// positions to the bit, the same normals (central differences of the
// stored samples, one-sided at the lattice's border). Only the order of
// vertices and triangles differs: blocks in z, y, x order, within a block the
// dense mesher's order; it does not depend on the thread count.
//
// Each block's cells (samples 8b .. 8b + 8) are copied into a small
// DenseVolume and meshed by the dense meshers without normals, their
// vertices placed on the whole lattice (the bits the dense mesh has); a
// vertex on a crossed grid edge is recognised by that exact position (the
// meshers emit edge vertices row by row, x-, y-, then z-edges, then the
// cells' own vertices), gets the dense mesher's normal, and is shared by its
// edge with the neighbouring blocks.
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/sparse_volume.h"

#include <functional>

namespace isomesh {

struct SparseMeshOptions {
  MeshOptions mesh;
  // Called with the fraction of blocks done (0..1), from one thread at a time.
  std::function<void(double)> progress;
};

// iso must be the volume's own (its band is around it), else
// std::invalid_argument.
IndexedMesh sparse_extract_isosurface(const SparseVolume& volume, double iso, MeshMethod method,
                                      const SparseMeshOptions& options = {});

}  // namespace isomesh
