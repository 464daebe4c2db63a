// NIfTI samples that read_nifti leaves to VTK (volume_formats.h).
//
// Orientation: VTK keeps the samples in file order except when qfac is -1
// (or, without a qform, the sform mirrors), where it reverses the slices to
// keep its matrices proper rotations (vtkNIFTIImageReader::GetQFac() < 0).
// This undoes that, so sample (i, j, k) is the file's voxel (i, j, k).
#include "volume_formats.h"

#include "volume_file.h"
#include "vtk_reading.h"

#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkNIFTIImageReader.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>

namespace isomesh::detail {

DenseVolume decode_nifti_with_vtk(const std::filesystem::path& path, const GridGeometry& grid, const char* type_name,
                                  std::size_t type_bytes, VolumeInfo& info, std::vector<std::string>& vtk_warnings) {
  const std::uint64_t dims[3] = {std::uint64_t(grid.dims[0]), std::uint64_t(grid.dims[1]), std::uint64_t(grid.dims[2])};
  const std::uint64_t samples = dims[0] * dims[1] * dims[2];
  VtkReadGuard guard(path);
  auto reader = vtkSmartPointer<vtkNIFTIImageReader>::New();
  guard.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  // VTK warns when the sform and the qform differ in handedness: read_nifti
  // takes the sform, in file order, whatever VTK does with its matrices.
  guard.throw_if_failed("vtkNIFTIImageReader", {"SFormMatrix is flipped"});
  vtkImageData* image = reader->GetOutput();
  vtkDataArray* scalars = image ? image->GetPointData()->GetScalars() : nullptr;
  int vtk_dims[3] = {0, 0, 0};
  if (image) image->GetDimensions(vtk_dims);
  if (!scalars || std::uint64_t(vtk_dims[0]) != dims[0] || std::uint64_t(vtk_dims[1]) != dims[1] ||
      std::uint64_t(vtk_dims[2]) != dims[2] || scalars->GetNumberOfComponents() != 1 ||
      std::uint64_t(scalars->GetNumberOfTuples()) != samples || vtk_sample_bytes(scalars->GetDataType()) != type_bytes) {
    fail(path, "VTK's vtkNIFTIImageReader did not read the " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                   " x " + std::to_string(dims[2]) + " " + type_name + " samples the header states");
  }

  DenseVolume volume = allocate_volume(grid, path);
  const bool reversed = reader->GetQFac() < 0.0;  // VTK stored slice k at nz - 1 - k
  const std::size_t slice = std::size_t(dims[0] * dims[1]);
  for (std::size_t k = 0; k < dims[2]; ++k) {
    copy_to_float(scalars, (reversed ? dims[2] - 1 - k : k) * slice, slice, volume.data() + k * slice,
                  info.rescale_slope, info.rescale_intercept);
  }
  if (reversed) info.notes.push_back("VTK reversed the slices (qfac -1); read back in file order");
  vtk_warnings = guard.warnings();
  return volume;
}

}  // namespace isomesh::detail
