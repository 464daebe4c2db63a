// read_volume: picks the reader from the lower-case extension, or the DICOM
// series reader for a folder.
#include "isomesh/io/volume_reader.h"

#include "isomesh/core/error.h"
#include "isomesh/io/dicom.h"
#include "isomesh/io/inrimage.h"
#include "isomesh/io/nrrd.h"

#include "volume_file.h"
#include "volume_formats.h"

#include <algorithm>
#include <system_error>

namespace isomesh {
namespace fs = std::filesystem;

namespace detail {

SampleVolume read_nrrd_volume(const fs::path& path, VolumeInfo& info, const ProgressCallback& progress) {
  NrrdInfo nrrd;
  SampleVolume volume = read_nrrd_samples(path, &nrrd, progress);
  describe_nrrd(nrrd, path, info);
  return volume;
}

void describe_nrrd(const NrrdInfo& nrrd, const fs::path& path, VolumeInfo& info) {
  info = {};
  info.format = "NRRD";
  // teem's names, as this project writes them.
  info.sample_type = nrrd.type == "float" ? "float32" : nrrd.type == "double" ? "float64" : nrrd.type;
  info.files = {path};
  if (!nrrd.data_file.empty()) info.files.push_back(nrrd.data_file);
  if (!nrrd.space.empty()) info.notes.push_back("world frame: " + nrrd.space + " (the file's space)");
  info.file_frame = nrrd_patient_frame(nrrd.space);
  if (nrrd.orientation_dropped) {
    info.notes.push_back("space directions are not orthogonal (sheared): orientation dropped; world positions differ from the file's");
  }
}

}  // namespace detail

namespace {

std::string extension_list() {
  std::string out;
  for (const std::string& e : volume_file_extensions()) out += (out.empty() ? "" : " ") + e;
  return out;
}

}  // namespace

const std::vector<std::string>& volume_file_extensions() {
  static const std::vector<std::string> extensions = {
      ".nrrd", ".nhdr", ".mha", ".mhd", ".vti", ".vtk", ".nii", ".nii.gz", ".raw", ".bin", ".inr", ".inr.gz", ".vdb",
  };
  return extensions;
}

std::string volume_file_extension(const fs::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  for (const char* two : {".nii.gz", ".inr.gz"}) {
    const std::string t(two);
    if (name.size() > t.size() && name.compare(name.size() - t.size(), t.size(), t) == 0) return t;
  }
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot);
}

bool is_volume_path(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return true;
  const std::string ext = volume_file_extension(path);
  const auto& known = volume_file_extensions();
  return std::find(known.begin(), known.end(), ext) != known.end();
}

DenseVolume read_volume(const fs::path& path, const ReadOptions& options, VolumeInfo* info) {
  return read_volume_samples(path, options, info).to_dense();
}

namespace {

// The samples in the file's own world frame.
SampleVolume read_as_stored(const fs::path& path, const ReadOptions& options, VolumeInfo& out) {
  out = {};
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory) detail::fail(path, "cannot access (" + ec.message() + ")");
  if (!fs::exists(status)) detail::fail(path, "no such file");

  if (options.raw) {
    if (fs::is_directory(status)) detail::fail(path, "is a directory");
    return detail::read_raw(path, *options.raw, out, options.progress);
  }
  if (fs::is_directory(status)) {
    return read_dicom_series_samples(path, &out);
  }
  const std::string ext = volume_file_extension(path);
  if (ext == ".nrrd" || ext == ".nhdr") return detail::read_nrrd_volume(path, out, options.progress);
  if (ext == ".mha" || ext == ".mhd" || ext == ".vti" || ext == ".vtk" || ext == ".vdb") {
    return detail::read_library_format(path, ext, options, out);
  }
  if (ext == ".nii" || ext == ".nii.gz") return detail::read_nifti(path, out, options.progress);
  if (ext == ".raw" || ext == ".bin") {
    detail::fail(path, "a raw volume needs its layout (dims, sample type, byte order, header bytes), which the file does not "
                       "hold: give it as the raw layout options");
  }
  if (ext == ".inr" || ext == ".inr.gz") {
    return SampleVolume(read_inrimage(path, &out));
  }
  detail::fail(path, "unknown volume file type " + (ext.empty() ? std::string("(no extension)") : "'" + ext + "'") +
                         " (known: " + extension_list() + ")");
}

}  // namespace

SampleVolume read_volume_samples(const fs::path& path, const ReadOptions& options, VolumeInfo* info) {
  VolumeInfo local;
  VolumeInfo& out = info ? *info : local;
  SampleVolume volume = read_as_stored(path, options, out);
  const GridGeometry g = in_frame(volume.geometry(), out.file_frame, options.frame, out.frame, path);
  if (out.frame != out.file_frame) volume.place(g);
  return volume;
}

}  // namespace isomesh
