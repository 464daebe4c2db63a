#pragma once
// A plain indexed triangle mesh: what the meshers fill directly, before any
// half-edge structure is built. Positions in world coordinates, float32 as
// every mesh format but text stores them and as VTK's and OpenVDB's meshers
// give them (computed in double, rounded once when stored: 6e-5 mm at a
// scanner origin of 1000 mm); unit vertex normals pointing outward.
#include "isomesh/core/bulk_allocator.h"
#include "isomesh/core/vec.h"

#include <array>
#include <cstdint>
#include <vector>

namespace isomesh {

using VertexId = std::uint32_t;
using Triangle = std::array<VertexId, 3>;

// Vectors for bulk mesh data: elements are not zeroed on resize (see BulkAllocator).
template <typename T>
using MeshBuffer = std::vector<T, BulkAllocator<T>>;

struct IndexedMesh {
  MeshBuffer<Vec3f> positions;
  MeshBuffer<Vec3f> normals;   // empty or one per position
  MeshBuffer<Triangle> triangles;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
};

}  // namespace isomesh
