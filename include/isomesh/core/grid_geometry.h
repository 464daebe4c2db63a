#pragma once
// Geometry of a regular grid of samples: dims, spacing per axis, origin, and
// the world directions of the index axes (scans are often rotated or
// mirrored). Sample (i, j, k) sits at origin + axes * ((i, j, k) * spacing).
// Indices are 64-bit so that grids of 2048^3 and beyond index without overflow.
#include "isomesh/core/vec.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <array>
#include <cstdint>

namespace isomesh {

using Index = std::int64_t;
using Index3 = std::array<Index, 3>;

struct GridGeometry {
  Index3 dims{0, 0, 0};
  Vec3 spacing{1.0};
  Vec3 origin{0.0};
  // Columns: unit world directions of the i, j and k axes (orthonormal; a
  // determinant of -1 mirrors). The identity for axis-aligned grids.
  glm::dmat3 axes{1.0};

  Index nx() const { return dims[0]; }
  Index ny() const { return dims[1]; }
  Index nz() const { return dims[2]; }
  Index sample_count() const { return dims[0] * dims[1] * dims[2]; }
  bool empty() const { return dims[0] <= 0 || dims[1] <= 0 || dims[2] <= 0; }

  // Linear index of sample (i, j, k), x fastest.
  Index linear(Index i, Index j, Index k) const { return i + dims[0] * (j + dims[1] * k); }

  bool axis_aligned() const { return axes == glm::dmat3(1.0); }

  Vec3 world(double i, double j, double k) const {
    const Vec3 local = Vec3(i, j, k) * spacing;
    return origin + (axis_aligned() ? local : axes * local);
  }
  // Continuous grid coordinates of a world point (inverse of world()).
  Vec3 grid_coords(const Vec3& p) const {
    const Vec3 d = p - origin;
    return (axis_aligned() ? d : glm::transpose(axes) * d) / spacing;
  }

  // The world box holding every sample position.
  Box3 bounds() const {
    if (empty()) return {};
    Box3 box;
    for (int c = 0; c < 8; ++c)
      box.expand(world((c & 1) ? double(dims[0] - 1) : 0.0, (c & 2) ? double(dims[1] - 1) : 0.0,
                       (c & 4) ? double(dims[2] - 1) : 0.0));
    return box;
  }
};

}  // namespace isomesh
