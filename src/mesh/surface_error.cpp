#include "isomesh/mesh/surface_error.h"

#include "isomesh/field/surface_distance.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/partitioner.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace isomesh {
namespace {

// Area-weighted sums: each sample stands for a quarter of its triangle.
struct Sums {
  std::size_t samples = 0;
  double max_distance = 0.0, area = 0.0, distance = 0.0, degrees = 0.0;
  void add(const Sums& o) {
    samples += o.samples;
    max_distance = std::max(max_distance, o.max_distance);
    area += o.area;
    distance += o.distance;
    degrees += o.degrees;
  }
};

}  // namespace

SurfaceError measure_surface_error(const IndexedMesh& mesh, const Field& field, double iso, std::size_t max_triangles) {
  const std::size_t n = mesh.triangles.size();
  const std::size_t stride = max_triangles > 0 && n > max_triangles ? (n + max_triangles - 1) / max_triangles : 1;
  const std::size_t sampled = (n + stride - 1) / stride;
  // Deterministic: the same sums in the same order whatever the thread count.
  const Sums total = tbb::parallel_deterministic_reduce(
      tbb::blocked_range<std::size_t>(0, sampled, 1024), Sums{},
      [&](const tbb::blocked_range<std::size_t>& r, Sums s) {
        for (std::size_t k = r.begin(); k < r.end(); ++k) {
          const Triangle& tri = mesh.triangles[k * stride];
          const Vec3 a = mesh.positions[tri[0]], b = mesh.positions[tri[1]], c = mesh.positions[tri[2]];
          const Vec3 cross = glm::cross(b - a, c - a);
          const double area2 = glm::length(cross);
          const double weight = 0.125 * area2;  // a quarter of the area
          const Vec3 points[4] = {(a + b + c) / 3.0, (4.0 * a + b + c) / 6.0, (a + 4.0 * b + c) / 6.0, (a + b + 4.0 * c) / 6.0};
          for (const Vec3& p : points) {
            const auto [d, normal_at] = surface_distance(field, iso, p);
            ++s.samples;
            s.max_distance = std::max(s.max_distance, d);
            if (!(weight > 0.0)) continue;  // zero-area triangles cover nothing
            s.area += weight;
            s.distance += weight * d;
            const Vec3 g = field.gradient(normal_at);
            const double gl = glm::length(g);
            const double cosang = gl > 0.0 ? std::clamp(glm::dot(cross / area2, -g / gl), -1.0, 1.0) : 1.0;
            s.degrees += weight * std::acos(cosang) * 180.0 / std::numbers::pi;
          }
        }
        return s;
      },
      [](Sums x, const Sums& y) {
        x.add(y);
        return x;
      });
  SurfaceError e;
  e.triangles_sampled = sampled;
  e.samples = total.samples;
  e.max_distance = total.max_distance;
  e.mean_distance = total.area > 0.0 ? total.distance / total.area : 0.0;
  e.mean_normal_degrees = total.area > 0.0 ? total.degrees / total.area : 0.0;
  return e;
}

}  // namespace isomesh
