#include "isomesh/io/library_messages.h"

#include "dicom_decompression.h"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <iostream>
#include <string>

namespace isomesh {
namespace {

// Each message as one line "isomesh: VTK: ..." when verbose, else nothing.
class OneLineWindow : public vtkOutputWindow {
 public:
  static OneLineWindow* New();
  vtkTypeMacro(OneLineWindow, vtkOutputWindow)
  void DisplayText(const char* text) override {
    if (!verbose || !text) return;
    std::string line;
    for (const char* c = text; *c; ++c) line += (*c == '\n' || *c == '\r') ? ' ' : *c;
    while (!line.empty() && line.back() == ' ') line.pop_back();
    std::cerr << "isomesh: VTK: " << line << '\n';
  }
  void DisplayErrorText(const char* text) override { DisplayText(text); }
  void DisplayWarningText(const char* text) override { DisplayText(text); }
  void DisplayGenericWarningText(const char* text) override { DisplayText(text); }
  void DisplayDebugText(const char*) override {}
  bool verbose = false;
};
vtkStandardNewMacro(OneLineWindow);

}  // namespace

void route_library_messages(bool verbose) {
  detail::set_dicom_codec_messages(verbose);
  auto window = vtkSmartPointer<OneLineWindow>::New();
  window->verbose = verbose;
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(verbose ? vtkLogger::VERBOSITY_WARNING : vtkLogger::VERBOSITY_OFF);
}

}  // namespace isomesh
