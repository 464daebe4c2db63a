#pragma once
// One entry point for every volume file format: read_volume(path, options)
// picks the reader from the lower-case extension (or a folder: a DICOM
// series) and returns the project's DenseVolume with spacing, origin and
// orientation (GridGeometry::axes) in physical units (millimetres for scans),
// scans in RAS+ whatever their format's own frame (ReadOptions::frame,
// world_frame.h), other files in their own world. Values are
// converted to float32 once, after the format's own scaling (NIfTI
// scl_slope/scl_inter, MetaImage ElementToIntensityFunction, DICOM rescale
// slope/intercept: Hounsfield units for CT); read_volume_samples keeps 8- and
// 16-bit integers of raw, NRRD and NIfTI files at their type instead, with
// the map to those same floats.
//
//   .nrrd .nhdr      NRRD (own parser; see nrrd.h)
//   .mha .mhd        MetaImage, .mhd with detached .raw or .zraw data (VTK's vtkMetaImageReader)
//   .vti             VTK XML image data (vtkXMLImageDataReader)
//   .vtk             legacy VTK STRUCTURED_POINTS (vtkStructuredPointsReader)
//   .nii .nii.gz     NIfTI-1 single file (vtkNIFTIImageReader)
//   .raw .bin        headerless samples laid out by a RawLayout (own code)
//   a folder         DICOM series; .inr .inr.gz INRIMAGE; .vdb OpenVDB (other readers)
// VTK-backed formats: one scalar component, the first point-data scalar
// array. Headers are checked by this project before VTK sees the file, and
// the sizes VTK reports are checked against the file.
//
// Every failure throws InputError with one line "<path>: <problem>"; sizes
// are checked before anything big is allocated (at most 2^36 samples).
#include "isomesh/core/progress.h"
#include "isomesh/io/world_frame.h"
#include "isomesh/volume/array_view.h"
#include "isomesh/volume/dense_volume.h"
#include "isomesh/volume/sample_volume.h"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isomesh {

// The sample types of raw files are the element types the library reads in
// place (volume/array_view.h): to_string() and element_bytes() name and size them.
using RawSampleType = ElementType;
enum class ByteOrder { little, big };

// "uint8" ... "float64"; nullopt for other names.
std::optional<RawSampleType> raw_sample_type_from_name(std::string_view name);
inline std::size_t sample_bytes(RawSampleType type) { return element_bytes(type); }

// How to read a headerless raw file: given on the command line. The file
// must hold exactly header_bytes + nx * ny * nz * sample_bytes(type) bytes.
struct RawLayout {
  Index3 dims{0, 0, 0};
  RawSampleType type = RawSampleType::uint8;
  ByteOrder byte_order = ByteOrder::little;
  Vec3 spacing{1.0};
  Vec3 origin{0.0};
  std::uint64_t header_bytes = 0;  // bytes to skip at the start of the file
};

struct ReadOptions {
  std::optional<RawLayout> raw;  // needed for .raw files; given, any file is read as raw
  std::string grid_name;         // .vdb: the grid to read (default: the first float grid)
  FrameChoice frame = FrameChoice::automatic;  // the world frame of the volume returned (world_frame.h)
  // How far reading has come (core/progress.h); told by the raw, NRRD and
  // NIfTI readers, which read samples in pieces.
  ProgressCallback progress;
};

// What a file said, beyond the volume itself (for `isomesh info` and tests).
struct VolumeInfo {
  std::string format;        // "NRRD", "MetaImage", "VTK image data" (.vti), "VTK legacy" (.vtk), "NIfTI-1", "DICOM", "INRIMAGE", "OpenVDB", "raw"
  std::string sample_type;   // as stored: uint8 int16 float32 ...
  std::string modality;      // DICOM's Modality ("CT", "MR"), or ""
  bool hounsfield = false;   // values are CT numbers in HU
  double rescale_slope = 1.0;      // value = slope * stored + intercept, as applied
  double rescale_intercept = 0.0;
  std::vector<std::filesystem::path> files;  // every file read, in order (DICOM: slice order)
  std::vector<std::string> notes;            // things worth telling the user, one line each
  // The patient frame the file's world is in ("RAS", "LPS", "LAS"; "" when it
  // names none), and the frame of the volume as read (world_frame.h: "RAS",
  // "LPS", "index", or "" for the file's own world).
  std::string file_frame, frame;
};

// Lower-case extensions that read_volume takes, with the dot (".nii.gz" too).
const std::vector<std::string>& volume_file_extensions();

// The lower-case extension with the dot, two parts for ".nii.gz" and ".inr.gz".
std::string volume_file_extension(const std::filesystem::path& path);

// True if `path` names something read_volume would try: a file with one of
// those extensions, or an existing folder (a DICOM series).
bool is_volume_path(const std::filesystem::path& path);

DenseVolume read_volume(const std::filesystem::path& path, const ReadOptions& options = {}, VolumeInfo* info = nullptr);

// The same samples with 8- and 16-bit integers of raw, NRRD, NIfTI and DICOM
// files kept at their type (a quarter or half of a float copy's memory), other
// files' as floats; read_volume gives their float copy. The meshers take
// either (volume/sample_volume.h).
SampleVolume read_volume_samples(const std::filesystem::path& path, const ReadOptions& options = {}, VolumeInfo* info = nullptr);

}  // namespace isomesh
