#pragma once
// The per-format readers behind read_volume (internal to the io layer; one
// .cpp per format). Each fills every field of `info` it knows and throws
// InputError "<path>: <problem>" on any failure. Raw, NRRD and NIfTI keep
// 8- and 16-bit integers at their type (sample_decoding.h).
#include "isomesh/io/volume_reader.h"

#include <cstdint>
#include <filesystem>

namespace isomesh::detail {

SampleVolume read_nrrd_volume(const std::filesystem::path& path, VolumeInfo& info, const ProgressCallback& progress = {});          // .nrrd .nhdr
DenseVolume read_metaimage(const std::filesystem::path& path, VolumeInfo& info);            // .mha .mhd
DenseVolume read_vtk_xml_image(const std::filesystem::path& path, VolumeInfo& info);        // .vti
DenseVolume read_vtk_legacy_image(const std::filesystem::path& path, VolumeInfo& info);     // .vtk
SampleVolume read_nifti(const std::filesystem::path& path, VolumeInfo& info, const ProgressCallback& progress = {});                // .nii .nii.gz
SampleVolume read_raw(const std::filesystem::path& path, const RawLayout& layout, VolumeInfo& info,
                      const ProgressCallback& progress = {});  // .raw .bin

}  // namespace isomesh::detail
