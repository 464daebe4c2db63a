#pragma once
// The per-format readers behind read_volume (internal to the io layer; one
// .cpp per format). Each fills every field of `info` it knows and throws
// InputError "<path>: <problem>" on any failure. Raw, NRRD and NIfTI keep
// 8- and 16-bit integers at their type (sample_decoding.h).
//
// What VTK or OpenVDB decode sits in two files of its own (library_formats.cpp,
// nifti_vtk_decoding.cpp), which the front end `isomesh` replaces at link time
// (without_libraries.cpp) so that it starts without loading either library.
#include "isomesh/io/nrrd.h"
#include "isomesh/io/volume_reader.h"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace isomesh::detail {

SampleVolume read_nrrd_volume(const std::filesystem::path& path, VolumeInfo& info, const ProgressCallback& progress = {});          // .nrrd .nhdr
DenseVolume read_metaimage(const std::filesystem::path& path, VolumeInfo& info);            // .mha .mhd
DenseVolume read_vtk_xml_image(const std::filesystem::path& path, VolumeInfo& info);        // .vti
DenseVolume read_vtk_legacy_image(const std::filesystem::path& path, VolumeInfo& info);     // .vtk
SampleVolume read_nifti(const std::filesystem::path& path, VolumeInfo& info, const ProgressCallback& progress = {});                // .nii .nii.gz
// The samples of a NIfTI file whose header read_nifti has checked, decoded by
// vtkNIFTIImageReader and put back in file order (nifti_vtk_decoding.cpp);
// notes in `info` when VTK had reversed the slices, and returns its warnings.
DenseVolume decode_nifti_with_vtk(const std::filesystem::path& path, const GridGeometry& grid, const char* type_name,
                                  std::size_t type_bytes, VolumeInfo& info, std::vector<std::string>& vtk_warnings);
// The formats decoded by VTK or OpenVDB (.mha .mhd .vti .vtk .vdb), given
// their extension (library_formats.cpp).
SampleVolume read_library_format(const std::filesystem::path& path, const std::string& extension, const ReadOptions& options,
                                 VolumeInfo& info);
// Where a volume file's samples lie, for reading them z-layer by z-layer
// (slab_reader.cpp): the file, the offset of the first sample (of the
// compressed stream, for gzip), the bytes to skip once inflated, the sample
// type, byte order and scaling, and the geometry in the file's own frame.
struct SamplePlace {
  std::filesystem::path file;
  std::uint64_t offset = 0;
  bool gzip = false;                  // a gzip or zlib stream from `offset`
  std::uint64_t skip_inflated = 0;    // bytes before the samples, once inflated
  RawSampleType type = RawSampleType::uint8;
  bool swap = false;
  double slope = 1.0, intercept = 0.0;
  GridGeometry geometry;
};
// NRRD (.nrrd, .nhdr): nullopt for layouts read only whole (line skips, and
// 64-bit integer samples, which no kept or raw type holds). `info` as
// read_nrrd_volume fills it (describe_nrrd).
std::optional<SamplePlace> nrrd_sample_place(const std::filesystem::path& path, VolumeInfo& info);
void describe_nrrd(const NrrdInfo& nrrd, const std::filesystem::path& path, VolumeInfo& info);
// NIfTI-1 (.nii, .nii.gz) of the types read here (8 to 32 bits, floats):
// nullopt for 64-bit integers and the gzip data VTK decodes. `info` as
// read_nifti fills it.
std::optional<SamplePlace> nifti_sample_place(const std::filesystem::path& path, VolumeInfo& info);
// MetaImage: the header read and checked (metaimage_header.cpp), what the
// decoding needs; metaimage_sample_place gives its place for the slab reader
// (raw or zlib data, attached or detached), nullopt for no such type.
struct MetaImageLayout {
  GridGeometry geometry;
  std::array<std::uint64_t, 3> dims{1, 1, 1};
  std::uint64_t samples = 0;
  std::string type_name;    // MET_UCHAR ...
  std::string sample_type;  // uint8 ...
  std::size_t type_bytes = 1;
  std::filesystem::path data_path;
  std::uint64_t data_offset = 0;
  bool compressed = false;
  bool msb = false;
};
// `count_compressed`: inflate compressed data once to check it holds the samples.
MetaImageLayout read_metaimage_layout(const std::filesystem::path& path, VolumeInfo& info, bool count_compressed = true);
std::optional<SamplePlace> metaimage_sample_place(const std::filesystem::path& path, VolumeInfo& info);

// Raw files: the layout given, checked against the file's size.
SamplePlace raw_sample_place(const std::filesystem::path& path, const RawLayout& layout, VolumeInfo& info);
SampleVolume read_raw(const std::filesystem::path& path, const RawLayout& layout, VolumeInfo& info,
                      const ProgressCallback& progress = {});  // .raw .bin

}  // namespace isomesh::detail
