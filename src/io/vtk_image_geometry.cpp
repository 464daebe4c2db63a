#include "vtk_image_geometry.h"

#include "index_axes.h"
#include "volume_file.h"

#include <vtkImageData.h>
#include <vtkMatrix3x3.h>

#include <cmath>

namespace isomesh::detail {

GridGeometry vtk_image_geometry(vtkImageData* image, const std::filesystem::path& source, std::vector<std::string>& notes) {
  int extent[6];
  image->GetExtent(extent);
  const double* spacing = image->GetSpacing();
  const double* origin = image->GetOrigin();
  std::array<Vec3, 3> directions{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  if (vtkMatrix3x3* d = image->GetDirectionMatrix()) {
    for (int a = 0; a < 3; ++a) directions[std::size_t(a)] = Vec3(d->GetElement(0, a), d->GetElement(1, a), d->GetElement(2, a));
  }
  const std::array<Vec3, 3> vtk_directions = directions;
  GridGeometry g;
  for (int a = 0; a < 3; ++a) {
    g.dims[std::size_t(a)] = Index(extent[2 * a + 1]) - Index(extent[2 * a]) + 1;
    if (!std::isfinite(spacing[a]) || spacing[a] == 0.0) {
      fail(source, "spacing " + std::to_string(spacing[a]) + " on axis " + std::to_string(a) + " (must be non-zero and finite)");
    }
    if (!std::isfinite(origin[a])) fail(source, "origin is not finite");
    g.spacing[a] = std::abs(spacing[a]);
    if (spacing[a] < 0.0) directions[std::size_t(a)] = -directions[std::size_t(a)];
  }
  const IndexAxes axes = index_axes_from_directions(directions);
  if (axes.orthogonal) {
    g.axes = axes.axes;
  } else {
    notes.push_back("the direction matrix is not orthogonal (sheared): orientation dropped; world positions differ from the file's");
  }
  // The first sample sits at index (extent[0], extent[2], extent[4]):
  // origin + D (extent_min * spacing), VTK's index-to-world map.
  g.origin = Vec3(origin[0], origin[1], origin[2]);
  for (int a = 0; a < 3; ++a) g.origin += vtk_directions[std::size_t(a)] * (double(extent[2 * a]) * spacing[a]);
  return g;
}

}  // namespace isomesh::detail
