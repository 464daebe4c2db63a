#pragma once
// Agreement with VTK's vtkFlyingEdges3D on the same volume and threshold: the
// same triangle and vertex counts, every vertex of ours within 1e-5 voxel of
// one of VTK's (plus VTK's float32 rounding of the coordinates), and the same
// triangles with the same winding.
#include "isomesh/mesher/marching_cubes.h"
#include "vtk_peer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

namespace isomesh::test {

// With `same_triangles` (the default), also the same triangles: each of our
// vertices is matched to a VTK vertex (one to one, nearest pairs first), and
// the triangles, as vertex triples up to rotation (so with the same winding),
// are equal as multisets, except those at a vertex within 1e-4 voxel of a
// sample (see below).
inline void expect_same_as_vtk(const DenseVolume& volume, double iso, bool same_triangles = true) {
  const IndexedMesh ours = marching_cubes(volume, iso);
  peers::VtkIsosurface vtk(volume, peers::VtkFilter::flying_edges);
  vtk.run(iso, false);
  const IndexedMesh theirs = vtk.mesh();
  ASSERT_EQ(ours.triangle_count(), theirs.triangle_count()) << "iso " << iso;
  ASSERT_EQ(ours.vertex_count(), theirs.vertex_count()) << "iso " << iso;
  // Each of our vertices has a VTK vertex within 1e-5 voxel (plus VTK's
  // float32 rounding of the coordinates); buckets of a quarter voxel find it.
  const GridGeometry& g = volume.geometry();
  using Key = std::array<Index, 3>;
  auto bucket = [&](const Vec3& p) {
    const Vec3 c = g.grid_coords(p) * 4.0;
    return Key{Index(std::floor(c.x)), Index(std::floor(c.y)), Index(std::floor(c.z))};
  };
  std::map<Key, std::vector<Vec3>> buckets;
  for (const Vec3& p : theirs.positions) buckets[bucket(p)].push_back(p);
  std::map<Key, std::vector<VertexId>> bucket_ids;
  for (VertexId v = 0; v < theirs.positions.size(); ++v) bucket_ids[bucket(theirs.positions[v])].push_back(v);
  const double tol = 1e-5 * std::min({g.spacing.x, g.spacing.y, g.spacing.z});
  // Candidate pairs within the tolerance, matched nearest first (a vertex
  // near a sample can have a neighbour on another edge within VTK's float
  // rounding: nearest-only matching could give both the same partner).
  struct Pair {
    double d;
    std::size_t ours;
    VertexId theirs;
  };
  std::vector<Pair> pairs;
  for (std::size_t v = 0; v < ours.positions.size(); ++v) {
    const Vec3 p(ours.positions[v]);
    const double allowed = tol + std::ldexp(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), -23);
    const Key b = bucket(p);
    double nearest = std::numeric_limits<double>::infinity();
    for (Index dz = -1; dz <= 1; ++dz)
      for (Index dy = -1; dy <= 1; ++dy)
        for (Index dx = -1; dx <= 1; ++dx) {
          auto it = bucket_ids.find(Key{b[0] + dx, b[1] + dy, b[2] + dz});
          if (it == bucket_ids.end()) continue;
          for (VertexId q : it->second) {
            const double d = glm::length(Vec3(theirs.positions[q]) - p);
            nearest = std::min(nearest, d);
            if (d <= allowed) pairs.push_back({d, v, q});
          }
        }
    ASSERT_LE(nearest, allowed) << "iso " << iso;
  }
  if (!same_triangles) return;
  std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.d < y.d; });
  constexpr VertexId kNone = std::numeric_limits<VertexId>::max();
  std::vector<VertexId> match(ours.positions.size(), kNone);
  std::vector<char> taken(theirs.positions.size(), 0);
  for (const Pair& pr : pairs)
    if (match[pr.ours] == kNone && !taken[pr.theirs]) {
      match[pr.ours] = pr.theirs;
      taken[pr.theirs] = 1;
    }
  for (std::size_t v = 0; v < match.size(); ++v) ASSERT_NE(match[v], kNone) << "vertex " << v << " unmatched, iso " << iso;
  // Rotated so that the smallest id comes first: equal triples, same winding.
  auto canonical = [](Triangle t) {
    while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
    return t;
  };
  // Vertices within 1e-4 voxel of a sample are left out: several edges meet
  // there, and VTK's float32 coordinates cannot tell which vertex is which.
  auto near_sample = [&](VertexId q) {
    const Vec3 c = g.grid_coords(theirs.positions[q]);
    return std::abs(c.x - std::round(c.x)) < 1e-4 && std::abs(c.y - std::round(c.y)) < 1e-4 && std::abs(c.z - std::round(c.z)) < 1e-4;
  };
  auto keep = [&](const Triangle& t) { return !near_sample(t[0]) && !near_sample(t[1]) && !near_sample(t[2]); };
  std::vector<Triangle> a, b;
  for (const Triangle& t : ours.triangles) {
    const Triangle m{match[t[0]], match[t[1]], match[t[2]]};
    if (keep(m)) a.push_back(canonical(m));
  }
  for (const Triangle& t : theirs.triangles)
    if (keep(t)) b.push_back(canonical(t));
  ASSERT_EQ(a.size(), b.size()) << "iso " << iso;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t differ = 0;
  for (std::size_t t = 0; t < a.size(); ++t) differ += a[t] != b[t];
  EXPECT_EQ(differ, 0u) << "of " << a.size() << " triangles, iso " << iso;
}

}  // namespace isomesh::test
