#include "viewer.h"

#include "background_mesher.h"

#include "isomesh/core/error.h"
#include "isomesh/io/output_file.h"
#include "isomesh/io/vtk_polydata.h"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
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
#include <vtkSmartVolumeMapper.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>

namespace isomesh::viewer {
namespace {

// The trackball camera with our keys in place of VTK's defaults for them.
class KeyStyle : public vtkInteractorStyleTrackballCamera {
 public:
  static KeyStyle* New();
  vtkTypeMacro(KeyStyle, vtkInteractorStyleTrackballCamera)
  std::function<bool(char)> on_key;  // true if handled
  void OnChar() override {
    const char key = this->Interactor->GetKeyCode();
    if (!on_key || !on_key(key)) vtkInteractorStyleTrackballCamera::OnChar();
  }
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

// The volume as VTK image data, sharing the samples (no copy).
vtkSmartPointer<vtkImageData> image_of(const DenseVolume& volume) {
  const GridGeometry& g = volume.geometry();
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
  vtkNew<vtkFloatArray> values;
  values->SetName("values");
  values->SetArray(const_cast<float*>(volume.data()), vtkIdType(volume.size()), 1);  // 1: VTK must not free it
  img->GetPointData()->SetScalars(values);
  return img;
}

}  // namespace

struct Viewer::Impl {
  const DenseVolume& volume;
  ViewerOptions options;
  ValueRange range;
  BackgroundMesher mesher;
  ShownMesh shown;
  MeshRequest wanted;
  std::string last_error;
  int screenshots = 0;
  bool volume_on = true, help_on = false;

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
  vtkNew<vtkCallbackCommand> slider_moved, timer;

  Impl(const DenseVolume& v, const ViewerOptions& o) : volume(v), options(o), range(v.range()), mesher(v) {
    wanted = {o.iso, o.method, o.pieces};
    volume_on = o.show_volume;
    build_scene();
    show(mesh_now(volume, wanted));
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

  void build_scene() {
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

    mesh_mapper->ScalarVisibilityOff();
    mesh_actor->SetMapper(mesh_mapper);
    mesh_actor->GetProperty()->SetColor(0.85, 0.78, 0.62);
    mesh_actor->GetProperty()->SetInterpolationToGouraud();
    mesh_actor->GetProperty()->SetSpecular(0.2);
    mesh_actor->GetProperty()->SetSpecularPower(20.0);
    mesh_view->AddActor(mesh_actor);

    image = image_of(volume);
    volume_mapper->SetInputData(image);
    volume_property->SetScalarOpacity(opacity);
    volume_property->SetColor(colours);
    volume_property->SetInterpolationTypeToLinear();
    volume_property->ShadeOn();
    // Opacities count per two voxels, not per world unit (scenes span ~2, scans ~200 mm).
    const Vec3& h = volume.geometry().spacing;
    volume_property->SetScalarOpacityUnitDistance(2.0 * std::min({h.x, h.y, h.z}));
    volume_actor->SetMapper(volume_mapper);
    volume_actor->SetProperty(volume_property);
    volume_view->AddVolume(volume_actor);
    update_transfer();

    overlay->GetTextProperty()->SetFontSize(14);
    overlay->GetTextProperty()->SetColor(1.0, 1.0, 1.0);
    overlay->SetPosition(10, 10);
    mesh_view->AddActor2D(overlay);
    help->GetTextProperty()->SetFontSize(14);
    help->GetTextProperty()->SetColor(1.0, 1.0, 0.6);
    help->SetInput(key_help().c_str());
    help->SetPosition(10, 120);
    help->SetVisibility(0);
    mesh_view->AddActor2D(help);

    interactor->SetRenderWindow(window);
    style->on_key = [this](char k) { return on_key(k); };
    interactor->SetInteractorStyle(style);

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
    layout();
  }

  // Volume opacity: nothing below the threshold, a ramp above it (inside is value >= iso).
  void update_transfer() {
    const double lo = range.has_finite ? double(range.min) : 0.0, hi = range.has_finite ? double(range.max) : 1.0;
    const double iso = std::clamp(wanted.iso, lo, hi), span = std::max(hi - iso, 1e-12);
    opacity->RemoveAllPoints();
    opacity->AddPoint(lo, 0.0);
    opacity->AddPoint(iso, 0.0);
    opacity->AddPoint(iso + 0.02 * span, 0.3);
    opacity->AddPoint(hi, 0.8);
    colours->RemoveAllPoints();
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

  std::string text() const {
    std::ostringstream s;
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

  void request(const MeshRequest& r) {
    wanted = r;
    update_transfer();
    mesher.request(r);
    overlay->SetInput(text().c_str());
  }

  void on_slider() { request({slider_rep->GetValue(), wanted.method, wanted.pieces}); }

  void poll() {
    if (auto r = mesher.take()) {
      show(*r);
      window->Render();
    }
  }

  bool on_key(char key) {
    switch (key) {
      case 'm':
        request({wanted.iso, wanted.method == MeshMethod::mc ? MeshMethod::mc33 : MeshMethod::mc, wanted.pieces});
        break;
      case 'v':
        volume_on = !volume_on;
        layout();
        break;
      case 'w': {
        vtkProperty* p = mesh_actor->GetProperty();
        if (p->GetRepresentation() == VTK_WIREFRAME) p->SetRepresentationToSurface();
        else p->SetRepresentationToWireframe();
        break;
      }
      case 'h':
        help_on = !help_on;
        help->SetVisibility(help_on ? 1 : 0);
        std::cout << key_help() << std::flush;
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

  void save(const std::filesystem::path& path) {
    window->Render();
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
Viewer::~Viewer() = default;

void Viewer::move_slider(double iso) {
  impl_->slider_rep->SetValue(iso);
  impl_->slider->InvokeEvent(vtkCommand::InteractionEvent);
}

void Viewer::wait_for_mesh() {
  impl_->mesher.wait_idle();
  impl_->poll();
}

void Viewer::press_key(char key) { impl_->on_key(key); }
const ShownMesh& Viewer::shown() const { return impl_->shown; }
std::string Viewer::overlay_text() const { return impl_->text(); }
bool Viewer::volume_visible() const { return impl_->volume_on; }
void Viewer::save_screenshot(const std::filesystem::path& path) { impl_->save(path); }

void Viewer::run() {
  Impl& m = *impl_;
  m.interactor->Initialize();
  m.timer->SetClientData(&m);
  m.timer->SetCallback([](vtkObject*, unsigned long, void* self, void*) { static_cast<Impl*>(self)->poll(); });
  m.interactor->AddObserver(vtkCommand::TimerEvent, m.timer);
  m.interactor->CreateRepeatingTimer(50);
  m.window->Render();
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

}  // namespace isomesh::viewer
