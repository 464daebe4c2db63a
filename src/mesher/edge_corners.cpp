// mc_table.h's edge numbering: edges 0-3 along x, 4-7 along y, 8-11 along
// z; within an axis, the two other coordinates of the lower corner, the
// lower axis in bit 0. Its own file, so that the build tool that derives
// VTK's table (write_vtk_case_table) compiles it without the mesher.
#include "isomesh/mesher/mc_table.h"

namespace isomesh::mc {

std::array<int, 2> edge_corners(int edge) {
  const int axis = edge >> 2;
  const int slot = edge & 3;  // the two other coordinates, lower axis first
  const int u = axis == 0 ? 1 : 0;
  const int v = axis == 2 ? 1 : 2;
  const int c0 = ((slot & 1) << u) | (((slot >> 1) & 1) << v);
  return {c0, c0 | (1 << axis)};
}

}  // namespace isomesh::mc
