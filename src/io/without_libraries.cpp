// Stand-ins for the io code that calls VTK, OpenVDB or GDCM (without_libraries.h).
// Linked ahead of isomesh_io, these definitions keep the linker from taking
// library_formats.o, nifti_vtk_decoding.o, vtp_encoder.o, openvdb_writer.o,
// dicom_decompression.o and library_messages.o out of the archive, and with
// them every reference to VTK, OpenVDB and GDCM. Each throws before any work is done or output made.
#include "dicom_decompression.h"
#include "mesh_encoders.h"
#include "volume_formats.h"

#include "isomesh/io/library_messages.h"
#include "isomesh/io/openvdb_volume.h"
#include "isomesh/io/without_libraries.h"

namespace isomesh {

// Nothing to route: neither library is loaded.
void route_library_messages(bool) {}

void check_openvdb_output(const std::filesystem::path&) { throw LibraryNeeded{"OpenVDB, to write .vdb files"}; }

void write_openvdb(const std::filesystem::path&, const DenseVolume&, const std::string&) {
  throw LibraryNeeded{"OpenVDB, to write .vdb files"};
}

namespace detail {

std::vector<std::uint8_t> decode_encapsulated_pixels(const std::vector<std::uint8_t>&, const DicomSlice&, const std::string&) {
  throw LibraryNeeded{"GDCM, to decompress DICOM files"};
}
void set_dicom_codec_messages(bool) {}

SampleVolume read_library_format(const std::filesystem::path&, const std::string& extension, const ReadOptions&, VolumeInfo&) {
  throw LibraryNeeded{(extension == ".vdb" ? "OpenVDB, to read " : "VTK, to read ") + extension + " files"};
}

void check_vtp_encoder() { throw LibraryNeeded{"VTK, to write .vtp files"}; }

void encode_vtp(ByteSink&, const IndexedMesh&, bool, bool, const std::vector<FaceProperty>&, const std::vector<std::string>&) {
  throw LibraryNeeded{"VTK, to write .vtp files"};
}

DenseVolume decode_nifti_with_vtk(const std::filesystem::path&, const GridGeometry&, const char*, std::size_t, VolumeInfo&,
                                  std::vector<std::string>&) {
  throw LibraryNeeded{"VTK, to decode this NIfTI file's samples"};
}

}  // namespace detail
}  // namespace isomesh
