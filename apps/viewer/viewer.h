#pragma once
// The VTK viewer behind `isomesh view`: the extracted mesh (smooth shading
// from its normals, trackball camera) beside the volume itself (VTK's
// vtkSmartVolumeMapper), both viewports on one linked camera; a threshold
// slider that re-extracts with the project's own mesher on a worker thread;
// an overlay with the mesh's figures; keys to switch the method, toggle the
// volume, save a screenshot and list the keys. VTK stays inside viewer.cpp.
#include "isomesh/mesh/component_filter.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace isomesh::viewer {

struct ViewerOptions {
  double iso = 0.0;
  MeshMethod method = MeshMethod::mc;
  bool show_volume = true;
  int width = 1200, height = 600;
  bool offscreen = false;       // render without a window (screenshots)
  std::string title = "isomesh view";
  std::string screenshot_prefix = "isomesh-view";  // the 's' key writes <prefix>-<n>.png
  ComponentFilter pieces;       // --keep-largest, --min-component: applied to every mesh shown
  // The starting camera (the command chooses it as render does); none: from
  // 1.6,-2.4,1.2 with z up, fitted to the mesh. The 'r' key refits either.
  struct StartCamera {
    Vec3 eye, target, up;
    double fov_degrees = 35.0;
  };
  std::optional<StartCamera> camera;
};

// What the overlay shows about the mesh on screen.
struct ShownMesh {
  MeshMethod method = MeshMethod::mc;
  double iso = 0.0;
  std::size_t vertices = 0, triangles = 0, components = 0;
  std::optional<ComponentFilterReport> pieces;  // when a filter is on
  long long euler = 0;
  bool closed = false;
  double seconds = 0.0;
};

class Viewer {
 public:
  // Meshes once at options.iso before returning. The volume must outlive the viewer.
  Viewer(const DenseVolume& volume, const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // As the user does it: the slider's value moves and the widget's callback
  // runs (a request to the worker); wait_for_mesh() then blocks until the
  // worker is done and shows its result, as the window's timer would.
  void move_slider(double iso);
  void wait_for_mesh();
  // As the keys do: 'm' switches mc and mc33, 'v' toggles the volume viewport.
  void press_key(char key);

  const ShownMesh& shown() const;
  std::string overlay_text() const;
  bool volume_visible() const;
  // Renders the current frame and writes it as PNG (atomically).
  void save_screenshot(const std::filesystem::path& path);
  // The interactive loop; returns when the window closes.
  void run();

  static std::string key_help();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isomesh::viewer
