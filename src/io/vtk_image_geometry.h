#pragma once
// The geometry of a vtkImageData as this project's GridGeometry (internal).
#include "isomesh/core/grid_geometry.h"

#include <filesystem>
#include <string>
#include <vector>

class vtkImageData;

namespace isomesh::detail {

// Dims, spacing, origin of the first sample (extents need not start at 0)
// and axes from the image's direction matrix; a negative spacing mirrors its
// axis, a zero one fails; sheared directions are dropped with a note.
GridGeometry vtk_image_geometry(vtkImageData* image, const std::filesystem::path& source, std::vector<std::string>& notes);

}  // namespace isomesh::detail
