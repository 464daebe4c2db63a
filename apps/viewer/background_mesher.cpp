#include "background_mesher.h"

#include <chrono>
#include <exception>

namespace isomesh::viewer {
namespace {
constexpr Index kBlockCells = 16;  // as bench/block_skip.cpp measures
}

MeshResult mesh_now(const DenseVolume& volume, const MeshRequest& r, const BlockRange* blocks) {
  MeshResult out;
  out.request = r;
  MeshOptions options;
  options.blocks = blocks;
  const auto t0 = std::chrono::steady_clock::now();
  out.mesh = extract_isosurface(volume, r.iso, r.method, options);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.pieces.active()) out.pieces = filter_components(out.mesh, r.pieces);
  out.measures = measure_mesh(out.mesh);
  return out;
}

BackgroundMesher::BackgroundMesher(const DenseVolume& volume) : volume_(volume), thread_([this] { work(); }) {}

BackgroundMesher::~BackgroundMesher() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void BackgroundMesher::request(const MeshRequest& r) {
  {
    std::lock_guard lock(mutex_);
    pending_ = r;
  }
  wake_.notify_all();
}

std::optional<MeshResult> BackgroundMesher::take() {
  std::lock_guard lock(mutex_);
  std::optional<MeshResult> r = std::move(done_);
  done_.reset();
  return r;
}

void BackgroundMesher::wait_idle() {
  std::unique_lock lock(mutex_);
  idle_.wait(lock, [this] { return !pending_ && !busy_; });
}

void BackgroundMesher::work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || pending_; });
    if (stop_) return;
    const MeshRequest r = *pending_;
    pending_.reset();
    busy_ = true;
    lock.unlock();
    MeshResult result;
    try {
      if (!blocks_) blocks_.emplace(volume_, kBlockCells);
      result = mesh_now(volume_, r, &*blocks_);
    } catch (const std::exception& e) {
      result.request = r;
      result.error = e.what();
    }
    lock.lock();
    busy_ = false;
    // A newer request supersedes this result only once it is done itself.
    done_ = std::move(result);
    if (!pending_) idle_.notify_all();
  }
}

}  // namespace isomesh::viewer
