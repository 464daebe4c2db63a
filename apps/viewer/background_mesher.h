#pragma once
// Re-extracts the mesh on a worker thread while the viewer's window stays
// responsive: request() records the latest wanted (threshold, method) and
// returns at once; the worker meshes the newest request only (requests made
// while it works replace each other), and take() hands over a finished result.
#include "isomesh/mesh/indexed_mesh.h"
#include "isomesh/mesh/component_filter.h"
#include "isomesh/mesh/labeled_mesh.h"
#include "isomesh/mesh/measures.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/block_range.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace isomesh::viewer {

struct MeshRequest {
  double iso = 0.0;
  MeshMethod method = MeshMethod::mc;
  ComponentFilter pieces;  // the same for every request of one view
  bool operator==(const MeshRequest&) const = default;
};

struct MeshResult {
  MeshRequest request;
  IndexedMesh mesh;
  MeshMeasures measures;          // of the mesh as shown (after the filter)
  ComponentFilterReport pieces;   // what the filter dropped
  double seconds = 0.0;  // extraction alone
  std::string error;     // non-empty if extraction failed (e.g. out of memory)
};

class BackgroundMesher {
 public:
  explicit BackgroundMesher(const DenseVolume& volume);  // the volume must outlive this
  ~BackgroundMesher();
  BackgroundMesher(const BackgroundMesher&) = delete;
  BackgroundMesher& operator=(const BackgroundMesher&) = delete;

  void request(const MeshRequest& r);
  // The newest finished result not yet taken, if any.
  std::optional<MeshResult> take();
  // Blocks until no request is pending or running (for tests and scripts).
  void wait_idle();

 private:
  void work();
  const DenseVolume& volume_;
  std::optional<BlockRange> blocks_;  // built by the worker before its first mesh; serves every threshold
  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<MeshRequest> pending_;
  std::optional<MeshResult> done_;
  bool busy_ = false, stop_ = false;
  std::thread thread_;
};

// Extracts, filters its pieces and measures synchronously (the worker's job); `blocks`, the
// volume's block ranges if given, let the mesher skip empty space.
MeshResult mesh_now(const DenseVolume& volume, const MeshRequest& r, const BlockRange* blocks = nullptr);

// Label mode: the surfaces of a label map, one mesh per label, made once
// (synchronously: nothing is re-meshed while viewing, labels are only shown
// and hidden).
struct LabelRequest {
  std::optional<std::vector<Label>> labels;  // nullopt: every label but the background
  Label background = 0;
  // 0: discrete marching cubes per label (isomesh labels' default output);
  // N > 0: each label's surface taken from the interfaces smoothed N
  // iterations (isomesh labels --smooth N).
  int smooth = 0;
};

struct LabelSurface {
  Label label = 0;
  IndexedMesh mesh;  // outward, with vertex normals (area-weighted)
};

struct LabelMeshes {
  LabelRequest request;
  std::vector<LabelSurface> surfaces;  // ascending by label; labels with no triangle left out
  std::size_t triangles = 0;           // all surfaces together
  double seconds = 0.0;                // meshing, splitting by label and normals
};

// Throws InputError for samples that are not integer labels (as label_surfaces does).
LabelMeshes mesh_labels(const SampleVolume& labels, const LabelRequest& r);

// Sets mesh.normals: per vertex, the area-weighted sum of its triangles'
// normals (counter-clockwise winding), normalised; a vertex of no triangle,
// or of triangles that cancel, gets (0, 0, 1).
void add_vertex_normals(IndexedMesh& mesh);

}  // namespace isomesh::viewer
