#include "isomesh/volume/vdb_archive.h"

#include <openvdb/io/Archive.h>
#include <openvdb/openvdb.h>

namespace isomesh {
namespace {

// Archive::write is protected: io::File reaches it the same way.
class SeekableArchive : public openvdb::io::Archive {
 public:
  void write_to(std::ostream& os, const openvdb::GridCPtrVec& grids) const { Archive::write(os, grids, /*seekable=*/true); }
};

}  // namespace

openvdb::math::Transform::Ptr vdb_transform(const GridGeometry& g) {
  // The linear part first, then the translation: OpenVDB simplifies a
  // transform when it is made, and finding the scale of a matrix that also
  // translates costs the voxel size its last bits.
  openvdb::Mat4d m = openvdb::Mat4d::identity();
  for (int r = 0; r < 3; ++r) {
    const Vec3 step = g.axes[r] * g.spacing[r];
    for (int c = 0; c < 3; ++c) m(r, c) = step[c];
  }
  auto xf = std::make_shared<openvdb::math::Transform>(std::make_shared<openvdb::math::AffineMap>(m));
  xf->postTranslate(openvdb::Vec3d(g.origin.x, g.origin.y, g.origin.z));
  return xf;
}

void write_vdb_archive(std::ostream& os, openvdb::GridBase::ConstPtr grid) {
  openvdb::initialize();
  SeekableArchive().write_to(os, openvdb::GridCPtrVec{grid});
}

}  // namespace isomesh
