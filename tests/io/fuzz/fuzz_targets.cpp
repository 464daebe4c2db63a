#include "fuzz_targets.h"

#include "isomesh/core/error.h"
#include "isomesh/field/scene.h"
#include "isomesh/io/inrimage.h"
#include "isomesh/io/label_names.h"
#include "isomesh/io/nrrd.h"
#include "isomesh/io/volume_reader.h"

#include "dicom_frames.h"
#include "dicom_parser.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include <unistd.h>

namespace isomesh::fuzz {
namespace fs = std::filesystem;
namespace {

std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A private folder for the targets that need files, removed at exit.
class Scratch {
 public:
  Scratch() {
    std::string tmpl = (fs::temp_directory_path() / "isomesh-fuzz-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) std::abort();
    dir_ = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, std::string_view bytes) const {
    const fs::path p = dir_ / name;
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    return p;
  }
  const fs::path& dir() const { return dir_; }

 private:
  fs::path dir_;
};

const Scratch& scratch() {
  static const Scratch s;
  return s;
}

}  // namespace

bool nrrd(const std::uint8_t* data, std::size_t size) {
  std::istringstream in{std::string(as_text(data, size))};
  try {
    (void)read_nrrd(in, "fuzz.nrrd");
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool nhdr(const std::uint8_t* data, std::size_t size) {
  const std::string_view all = as_text(data, size);
  const std::size_t nul = all.find('\0');
  const std::string_view header = all.substr(0, nul);
  const std::string_view raw = nul == std::string_view::npos ? std::string_view() : all.substr(nul + 1);
  scratch().write("fuzz.raw", raw);
  std::istringstream in{std::string(header)};
  try {
    (void)read_nrrd(in, scratch().dir() / "fuzz.nhdr");
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool scene_json(const std::uint8_t* data, std::size_t size) {
  try {
    const Scene scene = parse_scene_json(std::string(as_text(data, size)), "fuzz.json");
    const Box3 b = scene.bounds;
    volatile double sink = 0.0;
    for (const Vec3& p : {b.lo, b.hi, b.center(), Vec3(0.0), Vec3(0.3, -0.7, 0.1)}) {
      sink = sink + scene.field->value(p);
      const Vec3 g = scene.field->gradient(p);
      sink = sink + g.x;
    }
    (void)sink;
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool inr_header(const std::uint8_t* data, std::size_t size) {
  try {
    (void)detail::parse_inr_header(as_text(data, size), "fuzz.inr");
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool inrimage(const std::uint8_t* data, std::size_t size) {
  const fs::path p = scratch().write("fuzz.inr", as_text(data, size));
  try {
    (void)read_inrimage(p);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

bool dicom(const std::uint8_t* data, std::size_t size) {
  try {
    const detail::DicomSlice slice = detail::parse_dicom(data, size, "fuzz.dcm");
    // parse_dicom has checked that the pixel data holds the frames, so the
    // output is bounded by the input's size. Encapsulated pixel data is
    // GDCM's to decode (not fuzzed here: a third-party codec).
    if (slice.has_pixel_data && !slice.pixel_encapsulated) {
      std::vector<std::uint8_t> bytes(data, data + size);
      const detail::DicomFrames frames = detail::split_dicom_frames(slice, bytes.data(), bytes.size());
      std::vector<float> out(std::size_t(slice.rows) * slice.columns);
      for (const detail::DicomSlice& frame : frames.frames)
        detail::decode_dicom_pixels(frame, bytes.data(), bytes.size(), out.data(), "fuzz.dcm");
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

namespace {

// read_volume on a scratch file named `name` holding the bytes.
bool read_file(const std::string& name, std::string_view bytes, const ReadOptions& options = {}) {
  const fs::path p = scratch().write(name, bytes);
  try {
    (void)read_volume(p, options);
  } catch (const InputError&) {
    return false;
  }
  return true;
}

}  // namespace

bool metaimage(const std::uint8_t* data, std::size_t size) { return read_file("fuzz.mha", as_text(data, size)); }

bool nifti(const std::uint8_t* data, std::size_t size) {
  const bool gzipped = size >= 2 && data[0] == 0x1f && data[1] == 0x8b;
  return read_file(gzipped ? "fuzz.nii.gz" : "fuzz.nii", as_text(data, size));
}

bool vti(const std::uint8_t* data, std::size_t size) { return read_file("fuzz.vti", as_text(data, size)); }

bool vtk_legacy(const std::uint8_t* data, std::size_t size) { return read_file("fuzz.vtk", as_text(data, size)); }

bool raw(const std::uint8_t* data, std::size_t size) {
  constexpr std::size_t kLayoutBytes = 9;
  if (size < kLayoutBytes) return false;
  RawLayout layout;
  layout.type = static_cast<RawSampleType>(data[0] % 8);
  layout.byte_order = (data[1] & 1) ? ByteOrder::big : ByteOrder::little;
  for (std::size_t a = 0; a < 3; ++a) layout.dims[a] = Index(data[2 + 2 * a]) | (Index(data[3 + 2 * a]) << 8);
  layout.header_bytes = data[8];
  ReadOptions options;
  options.raw = layout;
  return read_file("fuzz.raw", as_text(data + kLayoutBytes, size - kLayoutBytes), options);
}

// Label names: a NRRD header's Segment fields (bytes starting "NRRD"),
// else a names table.
bool label_names(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes = as_text(data, size);
  try {
    if (bytes.substr(0, 4) == "NRRD") {
      const fs::path p = scratch().write("fuzz.seg.nrrd", bytes);
      (void)segment_names_from_nrrd(nrrd_key_values(p), p.string());
    } else {
      (void)read_label_names(scratch().write("fuzz.txt", bytes));
    }
  } catch (const InputError&) {
    return false;
  }
  return true;
}

const std::vector<Target>& targets() {
  static const std::vector<Target> all = {
      {"nrrd", &nrrd},
      {"nhdr", &nhdr},
      {"scene_json", &scene_json},
      {"inr_header", &inr_header},
      {"inrimage", &inrimage},
      {"dicom", &dicom},
      {"metaimage", &metaimage},
      {"nifti", &nifti},
      {"vti", &vti},
      {"vtk_legacy", &vtk_legacy},
      {"raw", &raw},
      {"label_names", &label_names},
  };
  return all;
}

}  // namespace isomesh::fuzz
