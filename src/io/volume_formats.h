#pragma once
// The per-format readers behind read_volume (internal to the io layer; one
// .cpp per format). Each fills every field of `info` it knows and throws
// InputError "<path>: <problem>" on any failure.
#include "isomesh/io/volume_reader.h"

#include <cstdint>
#include <filesystem>

namespace isomesh::detail {

DenseVolume read_nrrd_volume(const std::filesystem::path& path, VolumeInfo& info);          // .nrrd .nhdr
DenseVolume read_metaimage(const std::filesystem::path& path, VolumeInfo& info);            // .mha .mhd
DenseVolume read_vtk_xml_image(const std::filesystem::path& path, VolumeInfo& info);        // .vti
DenseVolume read_vtk_legacy_image(const std::filesystem::path& path, VolumeInfo& info);     // .vtk
DenseVolume read_nifti(const std::filesystem::path& path, VolumeInfo& info);                // .nii .nii.gz
DenseVolume read_raw(const std::filesystem::path& path, const RawLayout& layout, VolumeInfo& info);  // .raw .bin

// `samples` samples of `type` from byte `offset` of `path` (bytes reversed
// when `swap`), in chunks, into out as float(slope * stored + intercept)
// (just float(stored) for slope 1, intercept 0). The raw and uncompressed
// NIfTI readers share it; the caller has checked the file's size.
void read_samples(const std::filesystem::path& path, std::uint64_t offset, RawSampleType type, bool swap, std::uint64_t samples,
                  double slope, double intercept, float* out);

}  // namespace isomesh::detail
