// The volume formats that VTK or OpenVDB decode, behind read_volume_samples
// (volume_formats.h).
#include "volume_file.h"
#include "volume_formats.h"

#include "isomesh/io/openvdb_volume.h"

namespace isomesh::detail {

SampleVolume read_library_format(const std::filesystem::path& path, const std::string& extension, const ReadOptions& options,
                                 VolumeInfo& info) {
  if (extension == ".mha" || extension == ".mhd") return SampleVolume(read_metaimage(path, info));
  if (extension == ".vti") return SampleVolume(read_vtk_xml_image(path, info));
  if (extension == ".vtk") return SampleVolume(read_vtk_legacy_image(path, info));
  if (extension == ".vdb") return SampleVolume(read_openvdb(path, options.grid_name, &info));
  fail(path, "no library reads '" + extension + "' files");
}

}  // namespace isomesh::detail
