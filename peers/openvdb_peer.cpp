#include "openvdb_peer.h"

#include <openvdb/openvdb.h>
#include <openvdb/tools/Dense.h>
#include <openvdb/tools/VolumeToMesh.h>

#include <glm/mat3x3.hpp>

#include <algorithm>
#include <limits>
#include <vector>

namespace isomesh::peers {

struct VdbIsosurface::Impl {
  openvdb::FloatGrid::Ptr grid;
  std::vector<openvdb::Vec3s> points;
  std::vector<openvdb::Vec3I> triangles;
  std::vector<openvdb::Vec4I> quads;
};

VdbIsosurface::VdbIsosurface(const DenseVolume& volume) : impl_(std::make_unique<Impl>()) {
  openvdb::initialize();
  const GridGeometry& g = volume.geometry();
  std::vector<float> negated(volume.size());
  std::transform(volume.data(), volume.data() + volume.size(), negated.begin(), [](float v) { return -v; });
  const openvdb::CoordBBox box(openvdb::Coord(0, 0, 0), openvdb::Coord(int(g.nx()) - 1, int(g.ny()) - 1, int(g.nz()) - 1));
  // x fastest, as our volumes are stored.
  openvdb::tools::Dense<float, openvdb::tools::LayoutXYZ> dense(box, negated.data());
  // The background lies far outside every threshold, so no voxel is dropped.
  impl_->grid = openvdb::FloatGrid::create(std::numeric_limits<float>::max());
  openvdb::tools::copyFromDense(dense, *impl_->grid, 0.0f);
  // Index to world: world = origin + axes * (ijk * spacing); OpenVDB's maps
  // multiply row vectors (ijk * M), so M's rows are the scaled axes.
  openvdb::math::Mat4d m = openvdb::math::Mat4d::identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = g.axes[r][c] * g.spacing[r];
    m(3, r) = g.origin[r];
  }
  impl_->grid->setTransform(openvdb::math::Transform::createLinearTransform(m));
}

VdbIsosurface::~VdbIsosurface() = default;

std::size_t VdbIsosurface::run(double iso) {
  impl_->points.clear();
  impl_->triangles.clear();
  impl_->quads.clear();
  openvdb::tools::volumeToMesh(*impl_->grid, impl_->points, impl_->triangles, impl_->quads, -iso, 0.0);
  return impl_->triangles.size() + 2 * impl_->quads.size();
}

IndexedMesh VdbIsosurface::mesh() const {
  IndexedMesh m;
  m.positions.resize(impl_->points.size());
  for (std::size_t v = 0; v < impl_->points.size(); ++v) {
    const openvdb::Vec3s& p = impl_->points[v];
    m.positions[v] = Vec3(p.x(), p.y(), p.z());
  }
  m.triangles.resize(impl_->triangles.size() + 2 * impl_->quads.size());
  std::size_t t = 0;
  for (const openvdb::Vec3I& tri : impl_->triangles) m.triangles[t++] = {tri[0], tri[1], tri[2]};
  for (const openvdb::Vec4I& q : impl_->quads) {
    m.triangles[t++] = {q[0], q[1], q[2]};
    m.triangles[t++] = {q[0], q[2], q[3]};
  }
  return m;
}

}  // namespace isomesh::peers
