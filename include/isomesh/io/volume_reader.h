#pragma once
// One entry point for every volume file format: read_volume(path, options)
// picks the reader from the extension (or a folder: a DICOM series) and
// returns the project's DenseVolume with spacing, origin and orientation in
// physical units (millimetres for scans). Values are converted to float32
// once, after the format's own scaling (NIfTI scl_slope/scl_inter, DICOM
// rescale slope/intercept: Hounsfield units for CT).
//
// Every failure throws InputError with one line "<path>: <problem>".
#include "isomesh/volume/dense_volume.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace isomesh {

enum class RawSampleType { uint8, int8, uint16, int16, uint32, int32, float32, float64 };
enum class ByteOrder { little, big };

// How to read a headerless raw file: given on the command line.
struct RawLayout {
  Index3 dims{0, 0, 0};
  RawSampleType type = RawSampleType::uint8;
  ByteOrder byte_order = ByteOrder::little;
  Vec3 spacing{1.0};
  Vec3 origin{0.0};
  std::uint64_t header_bytes = 0;  // bytes to skip at the start of the file
};

struct ReadOptions {
  std::optional<RawLayout> raw;  // needed for .raw files
  std::string grid_name;         // .vdb: the grid to read (default: the first float grid)
};

// What a file said, beyond the volume itself (for `isomesh info` and tests).
struct VolumeInfo {
  std::string format;        // "NRRD", "MetaImage", "VTK image data", "NIfTI-1", "DICOM", "INRIMAGE", "OpenVDB", "raw"
  std::string sample_type;   // as stored: uint8 int16 float32 ...
  std::string modality;      // DICOM's Modality ("CT", "MR"), or ""
  bool hounsfield = false;   // values are CT numbers in HU
  double rescale_slope = 1.0;      // value = slope * stored + intercept, as applied
  double rescale_intercept = 0.0;
  std::vector<std::filesystem::path> files;  // every file read, in order (DICOM: slice order)
  std::vector<std::string> notes;            // things worth telling the user, one line each
};

// Lower-case extensions that read_volume takes, with the dot (".nii.gz" too).
const std::vector<std::string>& volume_file_extensions();

// True if `path` names something read_volume would try: a file with one of
// those extensions, or an existing folder (a DICOM series).
bool is_volume_path(const std::filesystem::path& path);

DenseVolume read_volume(const std::filesystem::path& path, const ReadOptions& options = {}, VolumeInfo* info = nullptr);

}  // namespace isomesh
