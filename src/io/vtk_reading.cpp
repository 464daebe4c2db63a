#include "vtk_reading.h"

#include "volume_file.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkLogger.h>
#include <vtkObject.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
#include <type_traits>
#include <iostream>
#include <mutex>
#include <sstream>

namespace isomesh::detail {
namespace {

std::mutex& vtk_mutex() {
  static std::mutex m;
  return m;
}

// "ERROR: In file.cxx, line 12\nvtkXMLImageDataReader (0x5555): the message\n\n"
// -> "the message", on one line.
std::string one_line(const std::string& text) {
  std::string s = text;
  if (s.rfind("ERROR: In ", 0) == 0 || s.rfind("Warning: In ", 0) == 0 || s.rfind("Generic Warning: In ", 0) == 0) {
    const std::size_t nl = s.find('\n');
    s = nl == std::string::npos ? std::string() : s.substr(nl + 1);
  }
  // Drop "vtkClass (0x...): ".
  const std::size_t paren = s.find(" (0x");
  if (paren != std::string::npos && paren < 80) {
    const std::size_t close = s.find("): ", paren);
    if (close != std::string::npos) s = s.substr(close + 3);
  }
  std::string out;
  bool space = false;
  for (char c : s) {
    if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += (c >= 32 && c < 127) ? c : '?';
  }
  if (out.size() > 240) out = out.substr(0, 240) + "...";
  return out;
}

struct Messages {
  std::vector<std::string> errors, warnings;  // in the order VTK gave them
};

// Collects what reaches the output window while a guard lives (errors of
// objects nobody observes: parsers, compressors, executives).
class CaptureWindow : public vtkOutputWindow {
 public:
  static CaptureWindow* New();
  vtkTypeMacro(CaptureWindow, vtkOutputWindow)
  void DisplayText(const char* text) override {
    if (messages) messages->warnings.push_back(one_line(text ? text : ""));
  }
  void DisplayErrorText(const char* text) override {
    if (messages) messages->errors.push_back(one_line(text ? text : ""));
  }
  void DisplayWarningText(const char* text) override { DisplayText(text); }
  void DisplayGenericWarningText(const char* text) override { DisplayText(text); }
  void DisplayDebugText(const char*) override {}
  Messages* messages = nullptr;
};
vtkStandardNewMacro(CaptureWindow);

}  // namespace

struct VtkReadGuard::State {
  std::lock_guard<std::mutex> lock{vtk_mutex()};
  vtkSmartPointer<vtkOutputWindow> previous_window;
  vtkSmartPointer<CaptureWindow> window = vtkSmartPointer<CaptureWindow>::New();
  vtkLogger::Verbosity previous_verbosity = vtkLogger::VERBOSITY_INFO;
  std::ostringstream cerr_text;
  std::streambuf* previous_cerr = nullptr;
  Messages messages;  // from observers and the output window
  std::vector<vtkSmartPointer<vtkCallbackCommand>> commands;
};

namespace {

void on_event(vtkObject*, unsigned long event, void* client, void* call) {
  auto* state = static_cast<VtkReadGuard::State*>(client);
  const std::string text = one_line(call ? static_cast<const char*>(call) : "");
  if (event == vtkCommand::ErrorEvent) {
    state->messages.errors.push_back(text);
  } else {
    state->messages.warnings.push_back(text);
  }
}

}  // namespace

VtkReadGuard::VtkReadGuard(std::filesystem::path source) : source_(std::move(source)), state_(std::make_unique<State>()) {
  state_->previous_window = vtkOutputWindow::GetInstance();
  state_->window->messages = &state_->messages;
  vtkOutputWindow::SetInstance(state_->window);
  state_->previous_verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  state_->previous_cerr = std::cerr.rdbuf(state_->cerr_text.rdbuf());  // MetaIO writes its complaints there
}

VtkReadGuard::~VtkReadGuard() {
  std::cerr.rdbuf(state_->previous_cerr);
  vtkLogger::SetStderrVerbosity(state_->previous_verbosity);
  vtkOutputWindow::SetInstance(state_->previous_window);
}

void VtkReadGuard::watch(vtkObject* object) {
  auto command = vtkSmartPointer<vtkCallbackCommand>::New();
  command->SetCallback(&on_event);
  command->SetClientData(state_.get());
  object->AddObserver(vtkCommand::ErrorEvent, command);
  object->AddObserver(vtkCommand::WarningEvent, command);
  state_->commands.push_back(command);
}

void VtkReadGuard::throw_if_failed(const std::string& reader, const std::vector<std::string>& harmless) const {
  // The first error is the cause (a compressor's, a parser's); the reader's
  // own follow it.
  std::string first;
  bool failed = !state_->messages.errors.empty();
  for (const std::string& e : state_->messages.errors) {
    if (!e.empty()) {
      first = e;
      break;
    }
  }
  if (!failed) {
    for (const std::string& w : state_->messages.warnings) {
      bool known = false;
      for (const std::string& h : harmless) known |= w.rfind(h, 0) == 0;
      if (!known) {
        failed = true;
        first = w;
        break;
      }
    }
  }
  if (!failed && !state_->cerr_text.str().empty()) {
    failed = true;
    first = one_line(state_->cerr_text.str());
  }
  if (failed) fail(source_, (first.empty() ? std::string("unknown error") : first) + " (VTK's " + reader + ")");
}

std::vector<std::string> VtkReadGuard::warnings() const { return state_->messages.warnings; }

std::string vtk_sample_type_name(int type) {
  switch (type) {
    case VTK_SIGNED_CHAR: return "int8";
    case VTK_CHAR: return "int8";
    case VTK_UNSIGNED_CHAR: return "uint8";
    case VTK_SHORT: return "int16";
    case VTK_UNSIGNED_SHORT: return "uint16";
    case VTK_INT: return "int32";
    case VTK_UNSIGNED_INT: return "uint32";
    case VTK_LONG: return sizeof(long) == 8 ? "int64" : "int32";
    case VTK_UNSIGNED_LONG: return sizeof(long) == 8 ? "uint64" : "uint32";
    case VTK_LONG_LONG: return "int64";
    case VTK_UNSIGNED_LONG_LONG: return "uint64";
    case VTK_ID_TYPE: return sizeof(vtkIdType) == 8 ? "int64" : "int32";
    case VTK_FLOAT: return "float32";
    case VTK_DOUBLE: return "float64";
    default: return "VTK type " + std::to_string(type);
  }
}

std::size_t vtk_sample_bytes(int type) {
  switch (type) {
    case VTK_SIGNED_CHAR:
    case VTK_CHAR:
    case VTK_UNSIGNED_CHAR: return 1;
    case VTK_SHORT:
    case VTK_UNSIGNED_SHORT: return 2;
    case VTK_INT:
    case VTK_UNSIGNED_INT:
    case VTK_FLOAT: return 4;
    case VTK_LONG:
    case VTK_UNSIGNED_LONG: return sizeof(long);
    case VTK_LONG_LONG:
    case VTK_UNSIGNED_LONG_LONG:
    case VTK_DOUBLE: return 8;
    case VTK_ID_TYPE: return sizeof(vtkIdType);
    default: return 0;
  }
}

namespace {

template <class T>
void convert(const void* data, std::size_t first, std::size_t count, float* out, double slope, double intercept) {
  const T* in = static_cast<const T*>(data) + first;
  // Integers convert to float exactly or rounded, never out of range; a
  // double, or any scaled value, may lie beyond float's range: infinity.
  if (slope == 1.0 && intercept == 0.0 && !std::is_same_v<T, double>) {
    for (std::size_t n = 0; n < count; ++n) out[n] = static_cast<float>(in[n]);
  } else {
    for (std::size_t n = 0; n < count; ++n) out[n] = to_float_sample(slope * static_cast<double>(in[n]) + intercept);
  }
}

}  // namespace

void copy_to_float(vtkDataArray* array, std::size_t first, std::size_t count, float* out, double slope, double intercept) {
  if (array->HasStandardMemoryLayout()) {
    const void* p = array->GetVoidPointer(0);
    switch (array->GetDataType()) {
      case VTK_SIGNED_CHAR: return convert<signed char>(p, first, count, out, slope, intercept);
      case VTK_CHAR: return convert<char>(p, first, count, out, slope, intercept);
      case VTK_UNSIGNED_CHAR: return convert<unsigned char>(p, first, count, out, slope, intercept);
      case VTK_SHORT: return convert<short>(p, first, count, out, slope, intercept);
      case VTK_UNSIGNED_SHORT: return convert<unsigned short>(p, first, count, out, slope, intercept);
      case VTK_INT: return convert<int>(p, first, count, out, slope, intercept);
      case VTK_UNSIGNED_INT: return convert<unsigned int>(p, first, count, out, slope, intercept);
      case VTK_LONG: return convert<long>(p, first, count, out, slope, intercept);
      case VTK_UNSIGNED_LONG: return convert<unsigned long>(p, first, count, out, slope, intercept);
      case VTK_LONG_LONG: return convert<long long>(p, first, count, out, slope, intercept);
      case VTK_UNSIGNED_LONG_LONG: return convert<unsigned long long>(p, first, count, out, slope, intercept);
      case VTK_ID_TYPE: return convert<vtkIdType>(p, first, count, out, slope, intercept);
      case VTK_FLOAT: return convert<float>(p, first, count, out, slope, intercept);
      case VTK_DOUBLE: return convert<double>(p, first, count, out, slope, intercept);
      default: break;
    }
  }
  for (std::size_t n = 0; n < count; ++n) out[n] = to_float_sample(slope * array->GetComponent(vtkIdType(first + n), 0) + intercept);
}

}  // namespace isomesh::detail
