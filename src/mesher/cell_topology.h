#pragma once
// The topological decisions of the topology-correct mesher on one cell's
// trilinear interpolant (private to src/mesher): which ambiguous faces join
// their inside corners, the interior critical points, and which of the cell's
// boundary loops belong to one surface component.
//
// One rule for ties. Inside is g >= 0 (g = sample - iso), and the topology at
// a tie is the limit from below: that of {f >= -delta} for delta -> 0+, i.e.
// of the interpolant with every sample raised by the same infinitesimal. A
// uniform raise moves no critical point and raises every value by delta, so
// each decision is the exact sign of a value, with zero counted as inside:
// samples, face saddles ((ac - bd) / (a + c - b - d), Nielson & Hamann 1991)
// and interior critical values alike. Every decision is made exactly on the
// doubles g (exact themselves when sample and iso are floats of similar
// magnitude: integer data, float thresholds): face saddles by exact products
// (fma), the interior in interval arithmetic, and where an interval cannot
// tell, in exact arithmetic in Q(sqrt(disc)), where disc is the discriminant
// of the quadratic whose roots are the critical points.
#include "loop_table.h"

#include <glm/vec3.hpp>

#include <array>

namespace isomesh::detail {

// Case index: bit c set when g[c] >= 0 (NaN outside).
int case_of(const double* g);

// Bit f set for ambiguous face f (of `ambiguous`) whose bilinear saddle value
// is >= 0: the face joins its inside corners. Exact for finite g.
unsigned joined_faces(const double* g, unsigned ambiguous);

// Trilinear interpolant f(u,v,w) = k0 + k1 u + k2 v + k3 w + k4 uv + k5 uw + k6 vw + k7 uvw
// in double, for placing vertices.
struct Trilinear {
  double k[8];
  explicit Trilinear(const double* g);
  double operator()(double u, double v, double w) const {
    return k[0] + k[1] * u + k[2] * v + k[3] * w + k[4] * u * v + k[5] * u * w + k[6] * v * w + k[7] * u * v * w;
  }
};

// What the interior decides for a cell whose face decisions gave `loops`.
struct InteriorTopology {
  int critical_points = 0;                // interior critical points strictly inside the cell (0..2)
  std::array<glm::dvec3, 2> critical{};   // their positions (rounded), unit cell coordinates
  // Per loop: a component id, equal for loops of one surface component. By
  // default every loop is its own (no interior critical point: disks).
  std::array<int, kMaxLoops> component{-1, -2, -3, -4};
  static_assert(kMaxLoops == 4, "one default id per loop");
  bool exact = false;                     // decided in exact arithmetic (an interval could not tell)
};

// Needs loops.loop_count >= 2 (one loop is one disk). Non-finite samples: no
// interior critical points, every loop its own component.
InteriorTopology interior_topology(const double* g, const LoopSet& loops);

// For tests: the same decisions in exact arithmetic only.
InteriorTopology interior_topology_exact(const double* g, const LoopSet& loops);

}  // namespace isomesh::detail
