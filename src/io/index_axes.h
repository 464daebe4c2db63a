#pragma once
// Index axes from the world directions a file gives for them (NRRD space
// directions, MetaImage TransformMatrix rows, NIfTI sform columns, VTK's
// Direction). Header-only, so that the NRRD fuzz target needs nothing more.
#include "isomesh/core/vec.h"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <array>
#include <cmath>

namespace isomesh::detail {

struct IndexAxes {
  glm::dmat3 axes{1.0};   // columns: unit world directions of i, j, k
  bool orthogonal = true;  // false: sheared (or degenerate) directions; axes is the identity
};

// `directions` need not be unit length (only their direction is used) but
// must be non-zero. Directions orthogonal to within 1e-6 (what float32 file
// fields hold) are accepted and made exactly orthonormal, keeping i's
// direction, j's plane and the handedness; an exactly axis-aligned set stays
// exact (a mirrored axis gives -1 on the diagonal).
inline IndexAxes index_axes_from_directions(const std::array<Vec3, 3>& directions) {
  constexpr double kTolerance = 1e-6;
  IndexAxes out;
  std::array<Vec3, 3> u;
  for (int a = 0; a < 3; ++a) {
    const double length = glm::length(directions[std::size_t(a)]);
    if (!(length > 0.0) || !std::isfinite(length)) {
      out.orthogonal = false;
      return out;
    }
    u[std::size_t(a)] = directions[std::size_t(a)] / length;
  }
  for (int a = 0; a < 3; ++a) {
    for (int b = a + 1; b < 3; ++b) {
      if (std::abs(glm::dot(u[std::size_t(a)], u[std::size_t(b)])) > kTolerance) {
        out.orthogonal = false;
        return out;
      }
    }
  }
  // Gram-Schmidt: a no-op on exactly orthogonal input.
  const Vec3 i = u[0];
  Vec3 j = u[1] - glm::dot(u[1], i) * i;
  j /= glm::length(j);
  Vec3 k = glm::cross(i, j);
  if (glm::dot(k, u[2]) < 0.0) k = -k;
  out.axes = glm::dmat3(i, j, k);
  for (int a = 0; a < 3; ++a) {
    // Exactly axis-aligned input stays exact: rounding in the cross product
    // must not turn 1 into 0.9999999999999999.
    const Vec3& d = u[std::size_t(a)];
    int nonzero = 0;
    for (int c = 0; c < 3; ++c) nonzero += d[c] != 0.0 ? 1 : 0;
    if (nonzero == 1) out.axes[a] = d;
  }
  return out;
}

}  // namespace isomesh::detail
