#pragma once
// Topology-correct marching cubes (`--method mc33`): in every cell the mesh is
// topologically equivalent to the isosurface of the trilinear interpolant of
// the cell's eight samples. Same conventions, options, ordering and
// determinism as marching_cubes(); the one difference in the output is that
// cells with a tunnel, or with a loop that could only be triangulated through
// a cell face, also get vertices inside the cell (see marching_cubes_33.cpp).
#include "isomesh/mesher/marching_cubes.h"

namespace isomesh {

IndexedMesh marching_cubes_33(const DenseVolume& volume, double iso, const MarchingCubesOptions& options = {});
// Samples at their stored type: the same mesh as from their float copy.
IndexedMesh marching_cubes_33(const SampleVolume& volume, double iso, const MarchingCubesOptions& options = {});
// Samples read in place, in any layout: the same mesh as from their float copy.
IndexedMesh marching_cubes_33(const ArrayView& volume, double iso, const MarchingCubesOptions& options = {});

}  // namespace isomesh
