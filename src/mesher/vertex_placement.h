#pragma once
// Where the meshers put their vertices (private to src/mesher): computed in
// double in the world frame, rounded once to the mesh's float positions. The
// dense and the sparse mesher both place edge vertices here, so that the same
// edge gives the same bits in both.
#include "isomesh/core/grid_geometry.h"
#include "isomesh/core/vec.h"

#include <glm/common.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace isomesh::detail {

// Keeps coordinate v strictly between the floats a and b (in either order),
// where there is a float between them.
inline float strictly_between(float v, float a, float b) {
  constexpr float inf = std::numeric_limits<float>::infinity();
  const float lo = std::min(a, b), hi = std::max(a, b);
  if (!(v > lo)) v = std::nextafter(lo, inf);
  if (!(v < hi)) v = std::nextafter(hi, -inf);
  return v;
}

// The world coordinate that an index axis moves most: the axis itself on
// axis-aligned grids.
inline int dominant_coordinate(const GridGeometry& g, int axis) {
  const Vec3 d = glm::abs(g.axes[axis]);
  return d.x >= d.y && d.x >= d.z ? 0 : d.y >= d.z ? 1 : 2;
}

// The vertex on the grid edge from sample (i, j, k) to its neighbour along
// `axis`, at fraction t of the edge. With `off_samples` (a positive
// min_edge_fraction) the rounded position is kept strictly between the
// rounded positions of the edge's two samples in the world coordinate the
// edge moves most: at a coordinate of 1000 a float step is 6e-5, far more
// than the 1e-6 of an edge the clamp leaves, and without this two vertices
// either side of a sample equal to iso would round onto one point.
inline Vec3f edge_vertex_position(const GridGeometry& g, Index i, Index j, Index k, int axis, double t, bool off_samples) {
  Vec3 grid{double(i), double(j), double(k)};
  grid[axis] += t;
  Vec3f p(g.world(grid.x, grid.y, grid.z));
  if (!off_samples) return p;
  const int c = dominant_coordinate(g, axis);
  Vec3 a{double(i), double(j), double(k)};
  Vec3 b = a;
  b[axis] += 1.0;
  p[c] = strictly_between(p[c], float(g.world(a.x, a.y, a.z)[c]), float(g.world(b.x, b.y, b.z)[c]));
  return p;
}

// The same on a grid known to be axis-aligned (`aligned`, worked out once by
// the caller): the same bits, without the rotation and the tests per vertex.
inline Vec3f edge_vertex_position(const GridGeometry& g, bool aligned, Index i, Index j, Index k, int axis, double t,
                                  bool off_samples) {
  if (!aligned) return edge_vertex_position(g, i, j, k, axis, t, off_samples);
  Vec3 grid{double(i), double(j), double(k)};
  const double start = grid[axis];
  grid[axis] += t;
  Vec3f p(g.origin + grid * g.spacing);
  if (off_samples)
    p[axis] = strictly_between(p[axis], float(g.origin[axis] + start * g.spacing[axis]),
                               float(g.origin[axis] + (start + 1.0) * g.spacing[axis]));
  return p;
}

// One float step of the positions at the grid's largest coordinate, in
// units of its smallest spacing (an upper bound): how far apart inner
// vertices must be placed to stay apart once rounded.
inline double float_step_in_cells(const GridGeometry& g) {
  const Box3 b = g.bounds();
  if (b.empty()) return 0.0;
  const Vec3 far = glm::max(glm::abs(b.lo), glm::abs(b.hi));
  const double h = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
  return std::ldexp(std::max({far.x, far.y, far.z}), -23) / h;
}

// The lattice the vertices are placed on: a mesher that meshes a part of a
// bigger grid (a sparse block) places them on the whole grid, at the part's
// offset, so that they are the bits the whole grid's mesh would have.
struct VertexFrame {
  const GridGeometry* geometry = nullptr;  // null: the meshed grid itself
  Index3 offset{0, 0, 0};
};

// A vertex inside cell (i, j, k) at unit cell coordinates c. On axis-aligned
// grids its rounded position stays strictly inside the cell's rounded box,
// so that it never meets a vertex on the cell's edges (mc33 puts some within
// 1e-6 of an edge of them).
inline Vec3f cell_vertex_position(const GridGeometry& g, Index i, Index j, Index k, const Vec3& c) {
  Vec3f p(g.world(double(i) + c.x, double(j) + c.y, double(k) + c.z));
  if (!g.axis_aligned()) return p;
  const Index at[3] = {i, j, k};
  for (int a = 0; a < 3; ++a)
    p[a] = strictly_between(p[a], float(g.origin[a] + double(at[a]) * g.spacing[a]),
                            float(g.origin[a] + double(at[a] + 1) * g.spacing[a]));
  return p;
}

}  // namespace isomesh::detail
