#pragma once
// A dense grid of float32 samples with its geometry, x fastest.
#include "isomesh/core/bulk_allocator.h"
#include "isomesh/core/grid_geometry.h"

#include <cstddef>
#include <vector>

namespace isomesh {

struct ValueRange {
  float min = 0.0f;
  float max = 0.0f;
  Index nan_count = 0;       // NaN samples (ignored by min/max)
  Index inf_count = 0;       // +-Inf samples (ignored by min/max)
  bool has_finite = false;   // false if no finite sample
};

class DenseVolume {
 public:
  struct Uninitialized {};

  DenseVolume() = default;
  explicit DenseVolume(const GridGeometry& geometry, float fill = 0.0f);
  // Samples not written yet (for readers that write every one): no fill pass,
  // and large volumes on huge pages where the kernel allows.
  DenseVolume(const GridGeometry& geometry, Uninitialized);

  const GridGeometry& geometry() const { return geometry_; }
  const Index3& dims() const { return geometry_.dims; }
  // The same samples placed anew in the world (spacing, origin, axes);
  // `geometry` must have the same dims.
  void place(const GridGeometry& geometry);

  float at(Index i, Index j, Index k) const { return values_[std::size_t(geometry_.linear(i, j, k))]; }
  float& at(Index i, Index j, Index k) { return values_[std::size_t(geometry_.linear(i, j, k))]; }

  float* data() { return values_.data(); }
  const float* data() const { return values_.data(); }
  std::size_t size() const { return values_.size(); }

  ValueRange range() const;

 private:
  GridGeometry geometry_;
  std::vector<float, BulkAllocator<float>> values_;
};

}  // namespace isomesh
