#pragma once
// Running VTK's readers on files that may be bad (internal to the io layer).
// VTK reports problems by printing (its output window, its logger, MetaIO's
// std::cerr) and may carry on with garbage, so while a VtkReadGuard lives
// all of that is captured instead, and throw_if_failed() turns the first
// error into one InputError line. Guards are serialized: the output window,
// the logger's verbosity and std::cerr are process-wide.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

class vtkDataArray;
class vtkObject;

namespace isomesh::detail {

class VtkReadGuard {
 public:
  explicit VtkReadGuard(std::filesystem::path source);
  ~VtkReadGuard();
  VtkReadGuard(const VtkReadGuard&) = delete;
  VtkReadGuard& operator=(const VtkReadGuard&) = delete;

  // Observes the object's error and warning events (which then reach
  // neither the output window nor the logger).
  void watch(vtkObject* object);

  // Throws InputError "<source>: <VTK's first error> (VTK's <reader>)" if
  // anything reported an error, MetaIO printed a complaint, or VTK warned
  // (its readers warn of short data and carry on with zeros) other than a
  // warning starting with one of `harmless`.
  void throw_if_failed(const std::string& reader, const std::vector<std::string>& harmless = {}) const;

  // Warnings VTK gave, one line each.
  std::vector<std::string> warnings() const;

  struct State;

 private:
  std::filesystem::path source_;
  std::unique_ptr<State> state_;
};

// Sample type names as this project writes them ("uint8", "int16", "float32").
std::string vtk_sample_type_name(int vtk_type);
// Bytes per value of a VTK scalar type (0 for types the readers refuse).
std::size_t vtk_sample_bytes(int vtk_type);

// Converts values [first, first + count) of a one-component array to
// float32, as slope * value + intercept (computed in double).
void copy_to_float(vtkDataArray* array, std::size_t first, std::size_t count, float* out, double slope = 1.0,
                   double intercept = 0.0);

}  // namespace isomesh::detail
