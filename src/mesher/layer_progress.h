#pragma once
// The progress of a mesher's two passes (count, fill) over z-layers, told
// from whichever thread finishes a layer (private to src/mesher).
#include "isomesh/core/grid_geometry.h"
#include "isomesh/core/progress.h"

#include <atomic>
#include <cstddef>

namespace isomesh::detail {

class LayerProgress {
 public:
  LayerProgress(const ProgressCallback& progress, Index layers) : progress_(progress), layers_(layers) {}
  // One more z-layer through a pass; the two passes are half the work each.
  void layer_done() {
    if (!progress_) return;
    const std::size_t done = done_.fetch_add(1, std::memory_order_relaxed) + 1;
    progress_(double(done) / double(2 * layers_));
  }

 private:
  const ProgressCallback& progress_;
  Index layers_;
  std::atomic<std::size_t> done_{0};
};

}  // namespace isomesh::detail
