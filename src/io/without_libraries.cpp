// Stand-ins for the io code that calls VTK or OpenVDB (without_libraries.h).
// Linked ahead of isomesh_io, these definitions keep the linker from taking
// library_formats.o, nifti_vtk_decoding.o and library_messages.o out of the
// archive, and with them every reference to VTK and OpenVDB.
#include "volume_formats.h"

#include "isomesh/io/library_messages.h"
#include "isomesh/io/without_libraries.h"

namespace isomesh {

// Nothing to route: neither library is loaded.
void route_library_messages(bool) {}

namespace detail {

SampleVolume read_library_format(const std::filesystem::path&, const std::string& extension, const ReadOptions&, VolumeInfo&) {
  throw LibraryNeeded{(extension == ".vdb" ? "OpenVDB, to read " : "VTK, to read ") + extension + " files"};
}

DenseVolume decode_nifti_with_vtk(const std::filesystem::path&, const GridGeometry&, const char*, std::size_t, VolumeInfo&,
                                  std::vector<std::string>&) {
  throw LibraryNeeded{"VTK, to decode this NIfTI file's samples"};
}

}  // namespace detail
}  // namespace isomesh
