#pragma once
// A dense volume seen as a Field, for the ray marcher and for anything else
// that samples between voxels: the value is the trilinear interpolant of the
// samples (world point -> grid coordinates through the geometry, axes
// included), clamped to the border sample outside the grid; the gradient is
// the trilinear blend of central-difference gradients at the corners (as the
// meshers' vertex normals are), so shading is smooth across cells.
// The volume must outlive the field.
#include "isomesh/field/field.h"
#include "isomesh/volume/dense_volume.h"

namespace isomesh {

class VolumeField final : public Field {
 public:
  explicit VolumeField(const DenseVolume& volume);
  double value(const Vec3& p) const override;
  Vec3 gradient(const Vec3& p) const override;
  Box3 bounds() const override;  // the box of the sample positions

  // The same, at continuous grid coordinates (i, j, k) instead of world points.
  double value_at_grid(const Vec3& g) const;
  const DenseVolume& volume() const { return volume_; }

 private:
  Vec3 sample_gradient(Index i, Index j, Index k) const;  // world units, world frame
  const DenseVolume& volume_;
};

}  // namespace isomesh
