#include "viewer.h"

#include "background_mesher.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/vtk_polydata.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkCharArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSliderRepresentation2D.h>
#include <vtkSliderWidget.h>
#include <vtkShortArray.h>
#include <vtkSignedCharArray.h>
#include <vtkSmartVolumeMapper.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedShortArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include "isomesh/mesher/label_surfaces.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace isomesh::viewer {
namespace {

// The trackball camera with our keys in place of VTK's defaults for them,
// and a click (the left button pressed and released without moving) passed on.
class KeyStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static KeyStyle* New();
  vtkTypeMacro(KeyStyle, vtkInteractorStyleTrackballCamera)
  std::function<bool(char)> on_key;             // true if handled
  std::function<bool(const std::string&)> on_keysym;  // keys without a character (arrows); true if handled
  std::function<void(int, int)> on_click;       // display coordinates (y up)
  void OnChar() override {
    const char key = this->Interactor->GetKeyCode();
    if (!on_key || !on_key(key)) vtkInteractorStyleTrackballCamera::OnChar();
  }
  void OnKeyPress() override {
    const char* sym = this->Interactor->GetKeySym();
    if (!sym || !on_keysym || !on_keysym(sym)) vtkInteractorStyleTrackballCamera::OnKeyPress();
  }
  void OnLeftButtonDown() override {
    this->Interactor->GetEventPosition(down_);
    vtkInteractorStyleTrackballCamera::OnLeftButtonDown();
  }
  void OnLeftButtonUp() override {
    vtkInteractorStyleTrackballCamera::OnLeftButtonUp();
    int up[2];
    this->Interactor->GetEventPosition(up);
    if (on_click && std::abs(up[0] - down_[0]) <= 2 && std::abs(up[1] - down_[1]) <= 2) on_click(up[0], up[1]);
  }

 private:
  int down_[2] = {0, 0};
};
vtkStandardNewMacro(KeyStyle)

std::string format_fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
std::string format_general(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Image data of the grid's geometry, without samples.
vtkSmartPointer<vtkImageData> image_on(const GridGeometry& g) {
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(int(g.nx()), int(g.ny()), int(g.nz()));
  img->SetSpacing(g.spacing.x, g.spacing.y, g.spacing.z);
  img->SetOrigin(g.origin.x, g.origin.y, g.origin.z);
  if (!g.axis_aligned()) {
    double m[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[3 * r + c] = g.axes[c][r];  // glm is column-major
    img->SetDirectionMatrix(m);
  }
  return img;
}

// The volume as VTK image data, sharing the samples (no copy).
vtkSmartPointer<vtkImageData> image_of(const DenseVolume& volume) {
  auto img = image_on(volume.geometry());
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetArray(const_cast<float*>(volume.data()), vtkIdType(volume.size()), 1);  // 1: VTK must not free it
  img->GetPointData()->SetScalars(values);
  return img;
}

// A label map as VTK image data: its samples at their stored type, shared.
vtkSmartPointer<vtkImageData> image_of(const SampleVolume& volume) {
  if (volume.is_float()) return image_of(volume.floats());
  auto img = image_on(volume.geometry());
  vtkSmartPointer<vtkDataArray> values;
  switch (volume.type()) {
    case StoredType::uint8: values = vtkSmartPointer<vtkUnsignedCharArray>::New(); break;
    case StoredType::int8: values = vtkSmartPointer<vtkSignedCharArray>::New(); break;
    case StoredType::uint16: values = vtkSmartPointer<vtkUnsignedShortArray>::New(); break;
    case StoredType::int16: values = vtkSmartPointer<vtkShortArray>::New(); break;
    case StoredType::float32: break;
  }
  values->SetName("labels");
  values->SetVoidArray(const_cast<void*>(volume.stored_data()), vtkIdType(volume.size()), 1);  // 1: VTK must not free it
  img->GetPointData()->SetScalars(values);
  return img;
}

constexpr std::uint8_t kDarkest = 32;  // the brightest channel of a colour the viewer draws as it is

// Each sample value the label map holds, as VTK sees it (the stored
// integer, or the float), with the label it stands for, ascending.
std::vector<std::pair<double, Label>> stored_labels(const SampleVolume& volume) {
  std::vector<std::pair<double, Label>> out;
  if (volume.is_float()) {
    for (const LabelCount& c : label_counts(volume)) out.emplace_back(double(c.label), c.label);
    return out;
  }
  int lowest = 0;
  if (volume.type() == StoredType::int8) lowest = std::numeric_limits<std::int8_t>::lowest();
  if (volume.type() == StoredType::int16) lowest = std::numeric_limits<std::int16_t>::lowest();
  const std::vector<std::uint64_t>& counts = volume.stored_counts();
  const std::vector<float>& table = volume.value_table();
  for (std::size_t i = 0; i < counts.size() && i < table.size(); ++i)
    if (counts[i] > 0) out.emplace_back(double(lowest + int(i)), Label(table[i]));
  return out;
}

// The table's colour, else the palette's. A table colour too dark to shade
// on the dark background (AAL's lut gives 17 of its labels black) is
// replaced by the palette's too.
std::array<std::uint8_t, 3> color_of(const LabelNames& names, Label l) {
  const auto it = names.find(l);
  if (it != names.end() && it->second.color) {
    const std::array<std::uint8_t, 3> c = *it->second.color;
    if (std::max({c[0], c[1], c[2]}) >= kDarkest) return c;
  }
  return palette_color(l);
}

constexpr int kListFont = 12, kListRow = 15;  // pixels
constexpr std::size_t kNameWidth = 20;        // characters of a name in the list at most

}  // namespace

struct Viewer::Impl {
  const DenseVolume* volume = nullptr;     // threshold mode
  const SampleVolume* label_map = nullptr;  // label mode
  ViewerOptions options;
  ValueRange range;
  std::unique_ptr<BackgroundMesher> mesher;  // threshold mode only
  ShownMesh shown;
  MeshRequest wanted;
  std::string last_error;
  int screenshots = 0;
  bool volume_on = true, help_on = false, rendered = false;

  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderWindowInteractor> interactor;
  vtkNew<KeyStyle> style;
  vtkNew<vtkRenderer> mesh_view, volume_view;
  vtkNew<vtkCamera> camera;
  vtkNew<vtkPolyDataMapper> mesh_mapper;
  vtkNew<vtkActor> mesh_actor;
  vtkSmartPointer<vtkImageData> image;
  vtkNew<vtkSmartVolumeMapper> volume_mapper;
  vtkNew<vtkVolume> volume_actor;
  vtkNew<vtkVolumeProperty> volume_property;
  vtkNew<vtkPiecewiseFunction> opacity;
  vtkNew<vtkColorTransferFunction> colours;
  vtkNew<vtkTextActor> overlay, help;
  vtkNew<vtkSliderRepresentation2D> slider_rep;
  vtkNew<vtkSliderWidget> slider;
  vtkNew<vtkCallbackCommand> slider_moved, timer, before_render;

  // Label mode: labels[n] is drawn by label_actors[n].
  LabelRequest label_request;
  double label_seconds = 0.0;
  std::vector<ShownLabel> labels;
  std::vector<vtkSmartPointer<vtkActor>> label_actors;
  std::map<vtkProp*, std::size_t> label_of_actor;
  std::vector<std::pair<double, Label>> volume_labels;  // the label map's sample values and their labels
  std::size_t cursor = 0;
  std::string pick_note;              // what the last pick found, for the overlay
  std::vector<vtkSmartPointer<vtkTextActor>> rows;  // the list's lines on screen, the title first
  int list_height = -1;               // the viewport height the list was laid out for
  vtkNew<vtkCellPicker> picker;

  Impl(const DenseVolume& v, const ViewerOptions& o)
      : volume(&v), options(o), range(v.range()), mesher(std::make_unique<BackgroundMesher>(v)) {
    wanted = {o.iso, o.method, o.pieces};
    volume_on = o.show_volume;
    build_window();
    build_mesh_actor();
    image = image_of(v);
    build_volume();
    update_transfer();
    build_slider();
    layout();
    show(mesh_now(v, wanted));
    place_camera();
  }

  Impl(const SampleVolume& map, LabelMeshes surfaces, const LabelNames& names, const ViewerOptions& o)
      : label_map(&map), options(o), range(map.range()) {
    volume_on = o.show_volume;
    label_request = surfaces.request;
    label_seconds = surfaces.seconds;
    build_window();
    build_labels(std::move(surfaces), names);
    image = image_of(map);
    volume_labels = stored_labels(map);
    build_volume();
    update_transfer();
    layout();
    overlay->SetInput(text().c_str());
    place_camera();
  }

  bool label_mode() const { return label_map != nullptr; }

  void place_camera() {
    if (options.camera) {
      const ViewerOptions::StartCamera& c = *options.camera;
      camera->SetFocalPoint(c.target.x, c.target.y, c.target.z);
      camera->SetPosition(c.eye.x, c.eye.y, c.eye.z);
      camera->SetViewUp(c.up.x, c.up.y, c.up.z);
      camera->SetViewAngle(c.fov_degrees);
      mesh_view->ResetCameraClippingRange();
    } else {
      mesh_view->ResetCamera();
      camera->Zoom(1.1);
    }
  }

  // The window, both viewports on one camera, the overlay and the keys.
  void build_window() {
    window->SetSize(options.width, options.height);
    window->SetWindowName(options.title.c_str());
    if (options.offscreen) window->SetOffScreenRendering(1);
    window->AddRenderer(mesh_view);
    window->AddRenderer(volume_view);
    mesh_view->SetActiveCamera(camera);
    volume_view->SetActiveCamera(camera);  // linked: one camera for both
    mesh_view->SetBackground(0.12, 0.13, 0.16);
    volume_view->SetBackground(0.06, 0.06, 0.08);
    camera->SetViewUp(0.0, 0.0, 1.0);
    camera->SetPosition(1.6, -2.4, 1.2);
    camera->SetFocalPoint(0.0, 0.0, 0.0);

    overlay->GetTextProperty()->SetFontSize(14);
    overlay->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
    overlay->SetPosition(10, 10);
    mesh_view->AddActor2D(overlay);
    help->GetTextProperty()->SetFontSize(14);
    help->GetTextProperty()->SetColor(1.0, 1.0, 0.6);
    help->SetInput((label_mode() ? label_key_help() : key_help()).c_str());
    help->SetPosition(10, 120);
    help->SetVisibility(0);
    mesh_view->AddActor2D(help);

    interactor->SetRenderWindow(window);
    style->on_key = [this](char k) { return on_key(k); };
    style->on_keysym = [this](const std::string& k) { return on_keysym(k); };
    if (label_mode())
      style->on_click = [this](int x, int y) {
        int h = window->GetSize()[1];
        pick(x, h - 1 - y);
        window->Render();
      };
    interactor->SetInteractorStyle(style);
  }

  void build_mesh_actor() {
    mesh_mapper->ScalarVisibilityOff();
    mesh_actor->SetMapper(mesh_mapper);
    mesh_actor->GetProperty()->SetColor(0.85, 0.78, 0.62);
    style_surface(mesh_actor->GetProperty());
    mesh_view->AddActor(mesh_actor);
  }

  static void style_surface(vtkProperty* p) {
    p->SetInterpolationToGouraud();
    p->SetSpecular(0.2);
    p->SetSpecularPower(20.0);
  }

  void build_volume() {
    volume_mapper->SetInputData(image);
    volume_property->SetScalarOpacity(opacity);
    volume_property->SetColor(colours);
    // Labels are categories: a sample between two labels is neither.
    if (label_mode()) volume_property->SetInterpolationTypeToNearest();
    else volume_property->SetInterpolationTypeToLinear();
    volume_property->ShadeOn();
    // Opacities count per two voxels, not per world unit (scenes span ~2, scans ~200 mm).
    const Vec3& h = (label_mode() ? label_map->geometry() : volume->geometry()).spacing;
    volume_property->SetScalarOpacityUnitDistance(2.0 * std::min({h.x, h.y, h.z}));
    volume_actor->SetMapper(volume_mapper);
    volume_actor->SetProperty(volume_property);
    volume_view->AddVolume(volume_actor);
  }

  void build_slider() {
    const double lo = range.has_finite ? double(range.min) : 0.0, hi = range.has_finite ? double(range.max) : 1.0;
    slider_rep->SetMinimumValue(lo);
    slider_rep->SetMaximumValue(hi > lo ? hi : lo + 1.0);
    slider_rep->SetValue(options.iso);
    slider_rep->SetTitleText("threshold");
    slider_rep->GetPoint1Coordinate()->SetCoordinateSystemToNormalizedDisplay();
    slider_rep->GetPoint1Coordinate()->SetValue(0.05, 0.93);
    slider_rep->GetPoint2Coordinate()->SetCoordinateSystemToNormalizedDisplay();
    slider_rep->GetPoint2Coordinate()->SetValue(0.45, 0.93);
    slider_rep->SetSliderLength(0.02);
    slider_rep->SetTubeWidth(0.005);
    slider_rep->SetLabelFormat("%.4g");
    slider->SetInteractor(interactor);
    slider->SetRepresentation(slider_rep);
    slider->SetAnimationModeToJump();
    slider->SetCurrentRenderer(mesh_view);
    slider_moved->SetClientData(this);
    slider_moved->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->on_slider(); });
    slider->AddObserver(vtkCommand::InteractionEvent, slider_moved);
    slider->EnabledOn();
  }

  // One actor per label, in its colour; the list beside them.
  void build_labels(LabelMeshes surfaces, const LabelNames& names) {
    labels.reserve(surfaces.surfaces.size());
    for (LabelSurface& s : surfaces.surfaces) {
      ShownLabel l;
      l.label = s.label;
      const auto it = names.find(s.label);
      if (it != names.end()) l.name = it->second.name;
      l.color = color_of(names, s.label);
      l.triangles = s.mesh.triangles.size();
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->ScalarVisibilityOff();
      mapper->SetInputData(to_polydata(s.mesh));
      s.mesh = IndexedMesh();  // VTK holds its own copy
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(l.color[0] / 255.0, l.color[1] / 255.0, l.color[2] / 255.0);
      style_surface(actor->GetProperty());
      mesh_view->AddActor(actor);
      label_of_actor[actor.Get()] = labels.size();
      label_actors.push_back(actor);
      labels.push_back(std::move(l));
    }
    picker->SetTolerance(0.0005);
    // The list follows the viewport's height, checked before every frame.
    before_render->SetClientData(this);
    before_render->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->fit_list(); });
    mesh_view->AddObserver(vtkCommand::StartEvent, before_render);
  }

  // Volume opacity: nothing below the threshold, a ramp above it (inside is value >= iso).
  // Label mode: each label's colour, opaque where the label is shown, clear where hidden.
  void update_transfer() {
    opacity->RemoveAllPoints();
    colours->RemoveAllPoints();
    if (label_mode()) {
      std::map<Label, std::size_t> index;
      for (std::size_t n = 0; n < labels.size(); ++n) index[labels[n].label] = n;
      for (const auto& [value, label] : volume_labels) {
        const auto it = index.find(label);
        const bool on = it != index.end() && labels[it->second].shown;
        const std::array<std::uint8_t, 3> c = it != index.end() ? labels[it->second].color : std::array<std::uint8_t, 3>{128, 128, 128};
        // Steps (sharpness 1): each value's opacity and colour hold halfway to the next value's.
        opacity->AddPoint(value, on ? 0.9 : 0.0, 0.5, 1.0);
        colours->AddRGBPoint(value, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 0.5, 1.0);
      }
      return;
    }
    const double lo = range.has_finite ? double(range.min) : 0.0, hi = range.has_finite ? double(range.max) : 1.0;
    const double iso = std::clamp(wanted.iso, lo, hi), span = std::max(hi - iso, 1e-12);
    opacity->AddPoint(lo, 0.0);
    opacity->AddPoint(iso, 0.0);
    opacity->AddPoint(iso + 0.02 * span, 0.3);
    opacity->AddPoint(hi, 0.8);
    colours->AddRGBPoint(iso, 0.9, 0.5, 0.3);
    colours->AddRGBPoint(iso + 0.5 * span, 1.0, 0.9, 0.7);
    colours->AddRGBPoint(hi, 1.0, 1.0, 1.0);
  }

  void layout() {
    if (volume_on) {
      mesh_view->SetViewport(0.0, 0.0, 0.5, 1.0);
      volume_view->SetViewport(0.5, 0.0, 1.0, 1.0);
      volume_view->DrawOn();
      volume_actor->SetVisibility(1);
    } else {
      mesh_view->SetViewport(0.0, 0.0, 1.0, 1.0);
      volume_view->SetViewport(0.999, 0.999, 1.0, 1.0);
      volume_view->DrawOff();
      volume_actor->SetVisibility(0);
    }
  }

  void show(const MeshResult& r) {
    if (!r.error.empty()) {
      last_error = r.error;
    } else {
      last_error.clear();
      mesh_mapper->SetInputData(to_polydata(r.mesh));
      shown.method = r.request.method;
      shown.iso = r.request.iso;
      shown.vertices = r.measures.vertices;
      shown.triangles = r.measures.triangles;
      shown.components = r.measures.components;
      shown.euler = r.measures.euler;
      shown.closed = r.measures.closed();
      if (r.request.pieces.active()) shown.pieces = r.pieces;
      shown.seconds = r.seconds;
    }
    overlay->SetInput(text().c_str());
  }

  std::size_t shown_triangles() const {
    std::size_t n = 0;
    for (const ShownLabel& l : labels) n += l.shown ? l.triangles : 0;
    return n;
  }

  std::string label_line(const ShownLabel& l) const {
    std::string line = std::to_string(l.label);
    if (!l.name.empty()) line += " " + l.name;
    return line;
  }

  std::string text() const {
    std::ostringstream s;
    if (label_mode()) {
      std::size_t all = 0, on = 0;
      for (const ShownLabel& l : labels) {
        all += l.triangles;
        on += l.shown;
      }
      s << labels.size() << (labels.size() == 1 ? " label, " : " labels, ") << on << " shown: " << shown_triangles() << " of " << all
        << " triangles\n"
        << (label_request.smooth > 0 ? "smoothed interfaces (" + std::to_string(label_request.smooth) + " iterations)"
                                     : std::string("discrete marching cubes"))
        << ", " << format_fixed(label_seconds, 3) << " s\n";
      if (!pick_note.empty()) s << pick_note << "\n";
      else s << "click a surface to pick its label\n";
      s << "h: keys";
      return s.str();
    }
    s << to_string(shown.method) << " at " << format_general(shown.iso) << "\n"
      << shown.vertices << " vertices, " << shown.triangles << " triangles, " << format_fixed(shown.seconds, 3) << " s\n"
      << shown.components << (shown.components == 1 ? " component" : " components") << ", Euler " << shown.euler << ", "
      << (shown.closed ? "closed" : "not closed");
    if (shown.pieces)
      s << "\nkept " << shown.pieces->components - shown.pieces->dropped << " of " << shown.pieces->components << " pieces";
    if (!(wanted.iso == shown.iso && wanted.method == shown.method)) s << "\n(meshing " << to_string(wanted.method) << " at " << format_general(wanted.iso) << "...)";
    if (!last_error.empty()) s << "\nerror: " << last_error;
    s << "\nh: keys";
    return s.str();
  }

  // Column widths of the list, to fit its widest value, name and count.
  struct Columns {
    int value = 1, name = 1, triangles = 1;
  };
  Columns columns() const {
    Columns c{1, 4, 9};  // at least as wide as the title's words
    for (const ShownLabel& l : labels) {
      c.value = std::max(c.value, int(std::to_string(l.label).size()));
      c.name = std::max(c.name, int(std::min(kNameWidth, l.name.size())));
      c.triangles = std::max(c.triangles, int(std::to_string(l.triangles).size()));
    }
    return c;
  }

  // The list's line for labels[n]: the cursor, value, name, triangles, hidden.
  std::string row_text(std::size_t n, const Columns& c) const {
    const ShownLabel& l = labels[n];
    std::string name = l.name.empty() ? "-" : l.name;
    if (name.size() > kNameWidth) name = name.substr(0, kNameWidth - 1) + "~";
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%*d %-*s %*zu%s", n == cursor ? ">" : " ", c.value, int(l.label), c.name, name.c_str(), c.triangles,
                  l.triangles, l.shown ? "" : " hidden");
    return buf;
  }

  // How many labels the list shows at once: as many as fit above the overlay.
  std::size_t list_capacity() const {
    const int h = list_height > 0 ? list_height : options.height;
    return std::size_t(std::max(1, (h - 24 - 110) / kListRow));
  }

  std::size_t list_first() const {
    const std::size_t cap = list_capacity();
    if (labels.size() <= cap) return 0;
    const std::size_t half = cap / 2;
    return std::min(cursor > half ? cursor - half : 0, labels.size() - cap);
  }

  // The list as it stands on screen, a line each: the title, then the labels in view.
  std::vector<std::string> list_lines() const {
    const std::size_t first = list_first(), last = std::min(labels.size(), first + list_capacity());
    const Columns c = columns();
    char title[200];
    std::snprintf(title, sizeof title, " %*s %-*s %*s  (%zu-%zu of %zu)", c.value, "", c.name, "name", c.triangles, "triangles",
                  labels.empty() ? 0 : first + 1, last, labels.size());
    std::vector<std::string> out = {title};
    for (std::size_t n = first; n < last; ++n) out.push_back(row_text(n, c));
    return out;
  }

  void fit_list() {
    const int h = mesh_view->GetSize()[1];
    if (h > 0 && h != list_height) {
      list_height = h;
      update_list();
    }
  }

  // Redraws the list: a text actor per line, in the label's colour (grey when hidden).
  void update_list() {
    if (!label_mode()) return;
    const std::vector<std::string> lines = list_lines();
    const int h = list_height > 0 ? list_height : options.height;
    while (rows.size() < lines.size()) {
      auto a = vtkSmartPointer<vtkTextActor>::New();
      a->GetTextProperty()->SetFontSize(kListFont);
      a->GetTextProperty()->SetFontFamilyToCourier();
      mesh_view->AddActor2D(a);
      rows.push_back(a);
    }
    const std::size_t first = list_first();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      vtkTextActor* a = rows[r];
      a->SetVisibility(r < lines.size() && !help_on ? 1 : 0);
      if (r >= lines.size()) continue;
      a->SetInput(lines[r].c_str());
      a->SetPosition(10, h - 24 - int(r) * kListRow);
      vtkTextProperty* p = a->GetTextProperty();
      // On a dark band, readable over the surfaces; the cursor's lighter.
      p->SetBackgroundColor(0.05, 0.05, 0.07);
      p->SetBackgroundOpacity(0.6);
      if (r == 0) {
        p->SetColor(0.85, 0.85, 0.85);
        continue;
      }
      const std::size_t n = first + r - 1;
      const ShownLabel& l = labels[n];
      if (l.shown) p->SetColor(l.color[0] / 255.0, l.color[1] / 255.0, l.color[2] / 255.0);
      else p->SetColor(0.45, 0.45, 0.45);
      if (n == cursor) {
        p->SetBackgroundColor(0.24, 0.26, 0.34);
        p->SetBackgroundOpacity(1.0);
      }
    }
  }

  // After a label is hidden or shown: its actor, the volume, the list, the overlay.
  void labels_changed() {
    for (std::size_t n = 0; n < labels.size(); ++n) label_actors[n]->SetVisibility(labels[n].shown ? 1 : 0);
    update_transfer();
    update_list();
    overlay->SetInput(text().c_str());
  }

  void move_cursor(long long by) {
    if (labels.empty()) return;
    const long long last = (long long)labels.size() - 1;
    cursor = std::size_t(std::clamp((long long)cursor + by, 0LL, last));
    update_list();
  }

  bool select(Label label) {
    for (std::size_t n = 0; n < labels.size(); ++n)
      if (labels[n].label == label) {
        cursor = n;
        update_list();
        return true;
      }
    return false;
  }

  // The picker stops where the interpolated opacity first rises, between
  // voxels: the label is that of the first voxel (nearest sample) of a shown
  // label within two voxels beyond, along the line of sight.
  std::optional<std::size_t> label_along_ray(const double* at) const {
    const GridGeometry& g = label_map->geometry();
    const Vec3 p(at[0], at[1], at[2]);
    double eye[3];
    camera->GetPosition(eye);
    const Vec3 d = glm::normalize(p - Vec3(eye[0], eye[1], eye[2]));
    const double step = 0.25 * std::min({g.spacing.x, g.spacing.y, g.spacing.z});
    std::map<Label, std::size_t> index;
    for (std::size_t n = 0; n < labels.size(); ++n) index[labels[n].label] = n;
    for (int s = -2; s <= 8; ++s) {
      const Vec3 c = glm::round(g.grid_coords(p + double(s) * step * d));
      if (c.x < 0 || c.y < 0 || c.z < 0 || c.x >= double(g.nx()) || c.y >= double(g.ny()) || c.z >= double(g.nz())) continue;
      const auto it = index.find(Label(label_map->value(Index(c.x), Index(c.y), Index(c.z))));
      if (it != index.end() && labels[it->second].shown) return it->second;
    }
    return std::nullopt;
  }

  std::optional<Label> pick(int x, int y) {
    if (!label_mode()) return std::nullopt;
    if (!rendered) render();
    const int h = window->GetSize()[1];
    std::optional<std::size_t> found;
    const int yd = h - 1 - y;  // VTK's display coordinates run up from the bottom
    if (volume_on && volume_view->IsInViewport(x, yd)) {
      if (picker->Pick(x, yd, 0.0, volume_view) && picker->GetVolume() == volume_actor.Get()) found = label_along_ray(picker->GetPickPosition());
    } else if (mesh_view->IsInViewport(x, yd) && picker->Pick(x, yd, 0.0, mesh_view)) {
      const auto it = label_of_actor.find(picker->GetActor());
      if (it != label_of_actor.end()) found = it->second;
    }
    if (found) {
      cursor = *found;
      const ShownLabel& l = labels[*found];
      pick_note = "picked " + label_line(l) + ": " + std::to_string(l.triangles) + " triangles";
      std::cout << "isomesh view: " << pick_note << '\n' << std::flush;
    } else {
      pick_note = "no label there";
    }
    update_list();
    overlay->SetInput(text().c_str());
    return found ? std::optional<Label>(labels[*found].label) : std::nullopt;
  }

  void request(const MeshRequest& r) {
    wanted = r;
    update_transfer();
    mesher->request(r);
    overlay->SetInput(text().c_str());
  }

  void on_slider() { request({slider_rep->GetValue(), wanted.method, wanted.pieces}); }

  void poll() {
    if (!mesher) return;
    if (auto r = mesher->take()) {
      show(*r);
      window->Render();
    }
  }

  void render() {
    window->Render();
    rendered = true;
  }

  void print_list() const {
    std::cout << "label  name  triangles  shown\n";
    for (const ShownLabel& l : labels)
      std::cout << l.label << "  " << (l.name.empty() ? "-" : l.name) << "  " << l.triangles << "  " << (l.shown ? "shown" : "hidden") << '\n';
    std::cout << std::flush;
  }

  // Keys of label mode; false for the others.
  bool on_label_key(char key) {
    switch (key) {
      case ' ':
        if (labels.empty()) return true;
        labels[cursor].shown = !labels[cursor].shown;
        break;
      case 'a':
        for (ShownLabel& l : labels) l.shown = true;
        break;
      case 'i':
        for (std::size_t n = 0; n < labels.size(); ++n) labels[n].shown = n == cursor;
        break;
      case 'l':
        print_list();
        return true;
      case 'm':  // no methods to switch (and not VTK's animation toggle either)
        return true;
      case 'p': {  // pick under the mouse pointer
        int at[2];
        interactor->GetEventPosition(at);
        pick(at[0], window->GetSize()[1] - 1 - at[1]);
        break;
      }
      default:
        return false;
    }
    labels_changed();
    return true;
  }

  bool on_key(char key) {
    if (label_mode() && on_label_key(key)) {
      if (!options.offscreen) window->Render();
      return true;
    }
    switch (key) {
      case 'm':
        if (label_mode()) return false;
        request({wanted.iso, wanted.method == MeshMethod::mc ? MeshMethod::mc33 : MeshMethod::mc, wanted.pieces});
        break;
      case 'v':
        volume_on = !volume_on;
        layout();
        break;
      case 'w': {
        auto toggle = [](vtkProperty* p) {
          if (p->GetRepresentation() == VTK_WIREFRAME) p->SetRepresentationToSurface();
          else p->SetRepresentationToWireframe();
        };
        if (label_mode()) {
          const bool wire = !label_actors.empty() && label_actors.front()->GetProperty()->GetRepresentation() == VTK_WIREFRAME;
          for (auto& a : label_actors) {
            if (wire) a->GetProperty()->SetRepresentationToSurface();
            else a->GetProperty()->SetRepresentationToWireframe();
          }
        } else {
          toggle(mesh_actor->GetProperty());
        }
        break;
      }
      case 'h':
        help_on = !help_on;
        help->SetVisibility(help_on ? 1 : 0);
        update_list();
        std::cout << (label_mode() ? label_key_help() : key_help()) << std::flush;
        break;
      case 's': {
        const std::string name = options.screenshot_prefix + "-" + std::to_string(++screenshots) + ".png";
        save(name);
        std::cout << "isomesh view: wrote " << name << '\n' << std::flush;
        break;
      }
      default:
        return false;
    }
    if (!options.offscreen) window->Render();
    return true;
  }

  bool on_keysym(const std::string& sym) {
    if (!label_mode()) return false;
    const long long page = (long long)list_capacity();
    if (sym == "Up") move_cursor(-1);
    else if (sym == "Down") move_cursor(1);
    else if (sym == "Prior") move_cursor(-page);
    else if (sym == "Next") move_cursor(page);
    else if (sym == "Home") move_cursor(std::numeric_limits<int>::min());
    else if (sym == "End") move_cursor(std::numeric_limits<int>::max());
    else return false;
    if (!options.offscreen) window->Render();
    return true;
  }

  void save(const std::filesystem::path& path) {
    render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    // Encoded in memory; the bytes go through the checked OutputFile.
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputConnection(grab->GetOutputPort());
    writer->WriteToMemoryOn();
    writer->Write();
    vtkUnsignedCharArray* png = writer->GetResult();
    if (writer->GetErrorCode() != 0 || !png || png->GetNumberOfValues() == 0)
      throw std::runtime_error(output_name(path) + ": VTK could not encode the screenshot");
    write_output(path, std::string_view(reinterpret_cast<const char*>(png->GetPointer(0)), std::size_t(png->GetNumberOfValues())));
  }
};

Viewer::Viewer(const DenseVolume& volume, const ViewerOptions& options) : impl_(std::make_unique<Impl>(volume, options)) {}
Viewer::Viewer(const SampleVolume& label_map, LabelMeshes surfaces, const LabelNames& names, const ViewerOptions& options)
    : impl_(std::make_unique<Impl>(label_map, std::move(surfaces), names, options)) {}
Viewer::~Viewer() = default;

void Viewer::move_slider(double iso) {
  if (impl_->label_mode()) return;
  impl_->slider_rep->SetValue(iso);
  impl_->slider->InvokeEvent(vtkCommand::InteractionEvent);
}

void Viewer::wait_for_mesh() {
  if (!impl_->mesher) return;
  impl_->mesher->wait_idle();
  impl_->poll();
}

void Viewer::press_key(char key) { impl_->on_key(key); }
bool Viewer::press_key(std::string_view keysym) { return impl_->on_keysym(std::string(keysym)); }
const ShownMesh& Viewer::shown() const { return impl_->shown; }
std::string Viewer::overlay_text() const { return impl_->text(); }
bool Viewer::volume_visible() const { return impl_->volume_on; }
void Viewer::save_screenshot(const std::filesystem::path& path) { impl_->save(path); }
void Viewer::render() { impl_->render(); }

void Viewer::send_key(const std::string& keysym, char character) {
  vtkRenderWindowInteractor* i = impl_->interactor;
  i->SetKeyEventInformation(0, 0, character, 0, keysym.c_str());
  i->InvokeEvent(vtkCommand::KeyPressEvent);
  i->InvokeEvent(vtkCommand::CharEvent);
  i->InvokeEvent(vtkCommand::KeyReleaseEvent);
}

void Viewer::send_click(int x, int y, int drag) {
  if (!impl_->rendered) impl_->render();
  vtkRenderWindowInteractor* i = impl_->interactor;
  const int yd = impl_->window->GetSize()[1] - 1 - y;
  i->SetEventInformation(x, yd);
  i->InvokeEvent(vtkCommand::LeftButtonPressEvent);
  if (drag != 0) {
    i->SetEventInformation(x + drag, yd);
    i->InvokeEvent(vtkCommand::MouseMoveEvent);
  }
  i->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
}
bool Viewer::label_mode() const { return impl_->label_mode(); }
const std::vector<ShownLabel>& Viewer::labels() const { return impl_->labels; }
std::size_t Viewer::cursor() const { return impl_->cursor; }
std::size_t Viewer::shown_triangles() const { return impl_->shown_triangles(); }
bool Viewer::select_label(Label label) { return impl_->select(label); }
std::optional<Label> Viewer::pick(int x, int y) { return impl_->pick(x, y); }
std::vector<std::string> Viewer::list_lines() const { return impl_->list_lines(); }

void Viewer::run() {
  Impl& m = *impl_;
  m.interactor->Initialize();
  m.timer->SetClientData(&m);
  m.timer->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->poll(); });
  m.interactor->AddObserver(vtkCommand::TimerEvent, m.timer);
  if (m.mesher) m.interactor->CreateRepeatingTimer(50);
  m.render();
  m.interactor->Start();
}

std::string Viewer::key_help() {
  return "keys:\n"
         "  drag the slider   change the threshold (re-meshed in the background)\n"
         "  m                 switch mc / mc33\n"
         "  v                 show / hide the volume viewport\n"
         "  s                 save a screenshot (isomesh-view-N.png)\n"
         "  r                 reset the camera\n"
         "  w                 wireframe / surface\n"
         "  q or e            quit\n"
         "  h                 show / hide this list\n"
         "  mouse             left rotate, middle pan, right or wheel zoom\n";
}

std::string Viewer::label_key_help() {
  return "keys (label mode):\n"
         "  click a surface   pick its label (the list's cursor goes to it)\n"
         "  Up / Down         move the cursor through the list of labels\n"
         "  PgUp / PgDn       a page up / down; Home / End: the first / last\n"
         "  space             hide / show the label at the cursor\n"
         "  i                 isolate: show the label at the cursor alone\n"
         "  a                 show all labels\n"
         "  l                 print the list of labels to the terminal\n"
         "  v                 show / hide the volume viewport\n"
         "  s                 save a screenshot (isomesh-view-N.png)\n"
         "  r                 reset the camera\n"
         "  w                 wireframe / surface\n"
         "  q or e            quit\n"
         "  h                 show / hide this list\n"
         "  mouse             left rotate, middle pan, right or wheel zoom\n";
}

}  // namespace isomesh::viewer
