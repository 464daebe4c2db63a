#include "background_mesher.h"

#include "isomesh/mesher/label_surfaces.h"

#include <tbb/parallel_for.h>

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

void add_vertex_normals(IndexedMesh& mesh) {
  std::vector<Vec3> sum(mesh.positions.size(), Vec3(0.0));
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a(mesh.positions[t[0]]), b(mesh.positions[t[1]]), c(mesh.positions[t[2]]);
    const Vec3 n = glm::cross(b - a, c - a);  // twice the area, along the normal
    for (VertexId v : t) sum[v] += n;
  }
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t v = 0; v < sum.size(); ++v) {
    const double len = glm::length(sum[v]);
    mesh.normals[v] = len > 0.0 ? Vec3f(sum[v] / len) : Vec3f(0.0f, 0.0f, 1.0f);
  }
}

LabelMeshes mesh_labels(const SampleVolume& labels, const LabelRequest& r) {
  LabelMeshes out;
  out.request = r;
  const auto t0 = std::chrono::steady_clock::now();
  LabelOptions lopt;
  lopt.labels = r.labels;
  lopt.background = r.background;
  InterfaceOptions iopt;
  iopt.smoothing_iterations = r.smooth;
  // Smoothed: from the interfaces (each once), whose background "surface" is
  // every other label's and is left out, as isomesh labels --smooth does.
  const bool interfaces = r.smooth > 0;
  const LabeledMesh mesh = interfaces ? label_interfaces(labels, lopt, iopt) : label_surfaces(labels, lopt);
  const LabelTriangles index = triangles_by_label(mesh);
  std::vector<std::size_t> kept;
  for (std::size_t n = 0; n < index.labels.size(); ++n)
    if (!(interfaces && index.labels[n] == r.background) && index.start[n + 1] > index.start[n]) kept.push_back(n);
  out.surfaces.resize(kept.size());
  tbb::parallel_for(std::size_t(0), kept.size(), [&](std::size_t m) {
    LabelSurface& s = out.surfaces[m];
    s.label = index.labels[kept[m]];
    s.mesh = label_surface(mesh, index, kept[m]);
    add_vertex_normals(s.mesh);
  });
  for (const LabelSurface& s : out.surfaces) out.triangles += s.mesh.triangles.size();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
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
