// MetaImage (.mha, .mhd): this project reads and checks the text header
// (ITK's MetaIO format: "Key = Value" lines ending with ElementDataFile),
// checks the data's size against it, and lets VTK's vtkMetaImageReader read
// the samples. VTK 9.1's reader ignores TransformMatrix and reads truncated
// data as zeros without an error, so the geometry and every size come from
// the header checked here; VTK only decodes (and byte-swaps, and inflates).
#include "volume_formats.h"

#include "header_checks.h"
#include "index_axes.h"
#include "volume_file.h"
#include "vtk_reading.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <cstdint>
#include <string>

namespace isomesh::detail {
namespace fs = std::filesystem;

DenseVolume read_metaimage(const fs::path& path, VolumeInfo& info) {
  const MetaImageLayout L = read_metaimage_layout(path, info);
  const std::array<std::uint64_t, 3>& dims = L.dims;
  const std::uint64_t samples = L.samples;
  const GridGeometry& g = L.geometry;

  // Decode with VTK.
  VtkReadGuard guard(path);
  auto reader = vtkSmartPointer<vtkMetaImageReader>::New();
  guard.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  guard.throw_if_failed("vtkMetaImageReader");
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  int vtk_dims[3] = {0, 0, 0};
  if (image) image->GetDimensions(vtk_dims);
  if (!scalars || vtk_dims[0] != int(dims[0]) || vtk_dims[1] != int(dims[1]) || vtk_dims[2] != int(dims[2]) ||
      scalars->GetNumberOfComponents() != 1 || std::uint64_t(scalars->GetNumberOfTuples()) != samples ||
      vtk_sample_bytes(scalars->GetDataType()) != L.type_bytes) {
    fail(path, "VTK's vtkMetaImageReader did not read the " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                   " x " + std::to_string(dims[2]) + " " + L.type_name + " samples the header states");
  }

  DenseVolume volume = allocate_volume(g, path);
  copy_to_float(scalars, 0, volume.size(), volume.data(), info.rescale_slope, info.rescale_intercept);
  if (info.rescale_slope != 1.0 || info.rescale_intercept != 0.0) {
    info.notes.push_back("values scaled by ElementToIntensityFunction: " + std::to_string(info.rescale_slope) +
                         " * stored + " + std::to_string(info.rescale_intercept));
  }
  for (const std::string& w : guard.warnings()) info.notes.push_back("VTK: " + w);
  return volume;
}

}  // namespace isomesh::detail
