#pragma once
// The VTK viewer behind `isomesh view`: the extracted mesh (smooth shading
// from its normals, trackball camera) beside the volume itself (VTK's
// vtkSmartVolumeMapper), both viewports on one linked camera; a threshold
// slider that re-extracts with the project's own mesher on a worker thread;
// an overlay with the mesh's figures; keys to switch the method, toggle the
// volume, save a screenshot and list the keys. VTK stays inside viewer.cpp.
//
// Label mode (a label map): one actor per label's surface in its colour, the
// label map in the volume viewport with the same colours, a list of the
// labels to walk through and hide or show, and picking a label by clicking
// its surface, in place of the threshold slider.
#include "background_mesher.h"

#include "isomesh/io/label_names.h"
#include "isomesh/mesh/component_filter.h"
#include "isomesh/mesher/method.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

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

// A label as label mode lists it.
struct ShownLabel {
  Label label = 0;
  std::string name;                    // from the names table; may be empty
  std::array<std::uint8_t, 3> color{};  // the table's colour, else palette_color
  std::size_t triangles = 0;
  bool shown = true;
};

class Viewer {
 public:
  // Meshes once at options.iso before returning. The volume must outlive the viewer.
  Viewer(const DenseVolume& volume, const ViewerOptions& options);
  // Label mode: shows `surfaces` (of `label_map`, which must outlive the
  // viewer: the volume viewport renders its samples in place), named and
  // coloured from `names`. options.iso, method and pieces are not used.
  Viewer(const SampleVolume& label_map, LabelMeshes surfaces, const LabelNames& names, const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  // As the user does it: the slider's value moves and the widget's callback
  // runs (a request to the worker); wait_for_mesh() then blocks until the
  // worker is done and shows its result, as the window's timer would.
  void move_slider(double iso);
  void wait_for_mesh();
  // As the keys do: 'm' switches mc and mc33, 'v' toggles the volume viewport;
  // in label mode ' ' hides or shows the current label, 'a' shows all, 'i'
  // shows the current one alone.
  void press_key(char key);
  // Keys without a character, by VTK's key symbol: in label mode "Up" and
  // "Down" move the list's cursor, "Prior" and "Next" (page up and down) by a
  // page, "Home" and "End" to either end. False if the key does nothing here.
  bool press_key(std::string_view keysym);

  // As VTK's interactor delivers them to the window's handlers: a key (its
  // key symbol, and its character if it has one: "space" and ' ', "Up" and 0),
  // and a left click at pixel (x, y) (y down, as in a screenshot), the button
  // released `drag` pixels to the right of where it was pressed (more than 2:
  // a drag, which turns the camera instead of picking).
  void send_key(const std::string& keysym, char character = 0);
  void send_click(int x, int y, int drag = 0);

  // Label mode.
  bool label_mode() const;
  const std::vector<ShownLabel>& labels() const;  // ascending by label
  std::size_t cursor() const;                     // index into labels() of the current label
  std::size_t shown_triangles() const;            // of the labels shown
  // Makes `label` the current one, as clicking its surface does; false if it is not listed.
  bool select_label(Label label);
  // As a click at pixel (x, y) of the window (x right, y down from the top
  // left, as in a screenshot) does: picks the surface there (vtkCellPicker),
  // makes its label the current one and names it in the overlay. Nothing
  // (and nullopt) where no surface shows.
  std::optional<Label> pick(int x, int y);
  // The list as it stands on screen, a line each: a title, then the labels
  // in view (as many as fit, the cursor's among them), each "value name
  // triangles", "hidden" after those hidden, ">" before the current one.
  std::vector<std::string> list_lines() const;

  const ShownMesh& shown() const;
  std::string overlay_text() const;
  bool volume_visible() const;
  // Renders the current frame (off-screen without a window, as for a screenshot).
  void render();
  // Renders the current frame and writes it as PNG (atomically).
  void save_screenshot(const std::filesystem::path& path);
  // The interactive loop; returns when the window closes.
  void run();

  static std::string key_help();
  static std::string label_key_help();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace isomesh::viewer
