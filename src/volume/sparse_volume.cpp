#include "isomesh/volume/sparse_volume.h"

#include "sparse_volume_impl.h"

#include "isomesh/volume/vdb_archive.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <cmath>
#include <limits>

namespace isomesh {

SparseVolume::SparseVolume() : impl_(std::make_unique<Impl>()) {
  openvdb::initialize();
  impl_->grid = openvdb::FloatGrid::create(impl_->outside);
}
SparseVolume::SparseVolume(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SparseVolume::~SparseVolume() = default;
SparseVolume::SparseVolume(SparseVolume&&) noexcept = default;
SparseVolume& SparseVolume::operator=(SparseVolume&&) noexcept = default;

const GridGeometry& SparseVolume::geometry() const { return impl_->geometry; }
double SparseVolume::iso() const { return impl_->iso; }
float SparseVolume::inside_value() const { return impl_->inside; }
float SparseVolume::outside_value() const { return impl_->outside; }
const std::vector<Index3>& SparseVolume::active_blocks() const { return impl_->active_blocks; }

float SparseVolume::value(Index i, Index j, Index k) const {
  return impl_->grid->tree().getValue(openvdb::Coord(openvdb::Int32(i), openvdb::Int32(j), openvdb::Int32(k)));
}

void SparseVolume::copy_samples(const Index3& lo, const Index3& dims, float* out) const {
  // An accessor per call: accessors cache nodes and are not shared between threads.
  openvdb::FloatGrid::ConstAccessor acc = impl_->grid->getConstAccessor();
  for (Index k = 0; k < dims[2]; ++k)
    for (Index j = 0; j < dims[1]; ++j)
      for (Index i = 0; i < dims[0]; ++i)
        *out++ = acc.getValue(openvdb::Coord(openvdb::Int32(lo[0] + i), openvdb::Int32(lo[1] + j), openvdb::Int32(lo[2] + k)));
}

std::size_t SparseVolume::stored_sample_count() const { return std::size_t(impl_->grid->tree().activeVoxelCount()); }
std::size_t SparseVolume::leaf_count() const { return std::size_t(impl_->grid->tree().leafCount()); }
std::size_t SparseVolume::memory_bytes() const { return std::size_t(impl_->grid->tree().memUsage()); }

ValueRange SparseVolume::range() const {
  using Leaf = openvdb::FloatTree::LeafNodeType;
  std::vector<const Leaf*> leaves;
  leaves.reserve(leaf_count());
  for (auto it = impl_->grid->tree().cbeginLeaf(); it; ++it) leaves.push_back(it.getLeaf());
  struct Acc {
    ValueRange r;
    void add(float v) {
      if (std::isnan(v)) { ++r.nan_count; return; }
      if (std::isinf(v)) { ++r.inf_count; return; }
      if (!r.has_finite) { r.min = r.max = v; r.has_finite = true; return; }
      r.min = std::min(r.min, v);
      r.max = std::max(r.max, v);
    }
    void merge(const ValueRange& o) {
      r.nan_count += o.nan_count;
      r.inf_count += o.inf_count;
      if (!o.has_finite) return;
      if (!r.has_finite) { r.min = o.min; r.max = o.max; r.has_finite = true; return; }
      r.min = std::min(r.min, o.min);
      r.max = std::max(r.max, o.max);
    }
  };
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, leaves.size()), ValueRange{},
      [&](const tbb::blocked_range<std::size_t>& b, ValueRange r) {
        Acc a{r};
        for (std::size_t l = b.begin(); l < b.end(); ++l)
          for (auto v = leaves[l]->cbeginValueOn(); v; ++v) a.add(*v);
        return a.r;
      },
      [](ValueRange x, const ValueRange& y) {
        Acc a{x};
        a.merge(y);
        return a.r;
      });
}

void SparseVolume::write_vdb(std::ostream& os, const std::string& grid_name) const {
  openvdb::FloatGrid::Ptr grid = impl_->grid->deepCopy();
  grid->setName(grid_name);
  grid->setTransform(vdb_transform(impl_->geometry));
  grid->insertMeta("isomesh_iso", openvdb::DoubleMetadata(impl_->iso));
  write_vdb_archive(os, grid);
}

}  // namespace isomesh
