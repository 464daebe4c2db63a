#pragma once
// Basic geometric types. Geometry is computed in double precision; meshes
// store float32 positions (mesh/indexed_mesh.h) and samples are stored at
// their scan's type.
#include <glm/vec3.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <limits>

namespace isomesh {

using Vec3 = glm::dvec3;
using Vec3f = glm::vec3;

// Axis-aligned box [lo, hi]. An empty box has lo > hi on some axis.
struct Box3 {
  Vec3 lo{std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity()};

  static Box3 cube(double half) { return {Vec3(-half), Vec3(half)}; }
  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  Vec3 size() const { return empty() ? Vec3(0.0) : hi - lo; }
  Vec3 center() const { return 0.5 * (lo + hi); }
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y && p.z >= lo.z && p.z <= hi.z;
  }
  void expand(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  static Box3 merge(const Box3& a, const Box3& b) { return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)}; }
  static Box3 intersect(const Box3& a, const Box3& b) { return {glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)}; }
};

}  // namespace isomesh
