// NIfTI-1 single files (.nii, .nii.gz): this project reads and checks the
// 348-byte header (byte order from sizeof_hdr, magic "n+1", dims, datatype,
// vox_offset, and the data's size), and decodes the samples of 8- to 32-bit
// and float types itself, uncompressed or inflated straight into the volume;
// 64-bit integers, and gzip data compressed beyond kMaxDeflateRatio, go
// through VTK (nifti_vtk_decoding.cpp). Sample (i, j, k) is the file's voxel
// (i, j, k). The geometry comes from the header itself: the sform if
// sform_code > 0, else the qform if qform_code > 0, else pixdim alone
// (NIfTI's "method 1");
// world = M (i, j, k) + offset in the file's RAS+ frame, in millimetres
// (xyzt_units: metres and micrometres are converted).
#include "volume_formats.h"

#include "header_checks.h"
#include "index_axes.h"
#include "sample_decoding.h"
#include "volume_file.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace isomesh::detail {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kHeaderBytes = 348;
constexpr std::uint64_t kDataStart = 352;  // header + extension flag: where a single file's data may start

class HeaderView {
 public:
  HeaderView(const std::string& bytes, bool swap) : bytes_(bytes), swap_(swap) {}
  std::int32_t i32(std::size_t at) const { return get<std::int32_t>(at); }
  std::int16_t i16(std::size_t at) const { return get<std::int16_t>(at); }
  float f32(std::size_t at) const { return get<float>(at); }
  unsigned char u8(std::size_t at) const { return static_cast<unsigned char>(bytes_[at]); }

 private:
  template <class T>
  T get(std::size_t at) const {
    unsigned char b[sizeof(T)];
    std::memcpy(b, bytes_.data() + at, sizeof(T));
    if (swap_) {
      for (std::size_t x = 0; x < sizeof(T) / 2; ++x) std::swap(b[x], b[sizeof(T) - 1 - x]);
    }
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  const std::string& bytes_;
  bool swap_;
};

std::uint32_t swapped(std::uint32_t v) { return __builtin_bswap32(v); }

struct DataType {
  int code;
  const char* name;
  std::size_t bytes;  // 0: not supported
};

const DataType* data_type(int code) {
  static const DataType types[] = {
      {2, "uint8", 1},      {4, "int16", 2},      {8, "int32", 4},       {16, "float32", 4},     {64, "float64", 8},
      {256, "int8", 1},     {512, "uint16", 2},   {768, "uint32", 4},    {1024, "int64", 8},     {1280, "uint64", 8},
      {1, "binary", 0},     {32, "complex64", 0}, {128, "RGB24", 0},     {1536, "float128", 0},  {1792, "complex128", 0},
      {2048, "complex256", 0}, {2304, "RGBA32", 0},
  };
  for (const DataType& t : types) {
    if (t.code == code) return &t;
  }
  return nullptr;
}

const char* xform_name(int code) {
  switch (code) {
    case 1: return "scanner";
    case 2: return "aligned";
    case 3: return "Talairach";
    case 4: return "MNI 152";
    case 5: return "template";
    default: return "unknown";
  }
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

}  // namespace

namespace {

// The header read and checked; then the samples read, or (with `place`)
// only where they lie, for the slab reader: nullopt in *place where this
// project does not decode them (64-bit integers; gzip data for VTK).
SampleVolume read_nifti_or_place(const fs::path& path, VolumeInfo& info, const ProgressCallback& progress,
                                 std::optional<SamplePlace>* place) {
  info = {};
  info.format = "NIfTI-1";
  info.files = {path};
  const std::uint64_t file_size = regular_file_size(path, path);
  if (file_size == 0) fail(path, "empty file");
  const bool gzip = has_gzip_magic(path, 0);

  // The header.
  std::string bytes;
  bool cut = false;
  if (gzip) {
    cut = !inflate_count(path, 0, std::numeric_limits<std::uint64_t>::max(), kHeaderBytes, path, "", &bytes, kHeaderBytes).complete;
  } else {
    bytes = read_file_bytes(path, 0, std::size_t(std::min<std::uint64_t>(file_size, kHeaderBytes)), path);
  }
  if (bytes.size() < kHeaderBytes) {
    fail(path, "truncated header: " + std::to_string(bytes.size()) + " bytes" + (cut ? " (the gzip data is cut short)" : "") +
                   ", a NIfTI-1 header has 348");
  }
  std::uint32_t sizeof_hdr = 0;
  std::memcpy(&sizeof_hdr, bytes.data(), 4);
  bool swap = false;
  if (sizeof_hdr == 348) {
    swap = false;
  } else if (swapped(sizeof_hdr) == 348) {
    swap = true;
  } else if (sizeof_hdr == 540 || swapped(sizeof_hdr) == 540) {
    fail(path, "NIfTI-2 files are not supported (NIfTI-1 only)");
  } else {
    fail(path, "not a NIfTI-1 file (sizeof_hdr is " + std::to_string(sizeof_hdr) + ", expected 348 in either byte order)");
  }
  const HeaderView h(bytes, swap);
  const std::string magic = bytes.substr(344, 4);
  if (magic == std::string("ni1\0", 4)) {
    fail(path, "magic 'ni1': the header of a .hdr/.img pair; only single-file NIfTI (magic 'n+1') is read");
  }
  if (magic != std::string("n+1\0", 4)) fail(path, "no NIfTI-1 magic 'n+1' (an Analyze 7.5 file?)");

  const int ndim = h.i16(40);
  if (ndim < 1 || ndim > 7) fail(path, "dim[0] = " + std::to_string(ndim) + " is not 1 to 7 (a wrong byte order?)");
  std::array<std::uint64_t, 3> dims{1, 1, 1};
  for (int a = 1; a <= ndim; ++a) {
    const int v = h.i16(std::size_t(40 + 2 * a));
    if (v < 1) fail(path, "dim[" + std::to_string(a) + "] = " + std::to_string(v) + " (sizes must be at least 1)");
    if (a <= 3) dims[std::size_t(a - 1)] = std::uint64_t(v);
    if (a > 3 && v != 1) {
      fail(path, "dim[" + std::to_string(a) + "] = " + std::to_string(v) + ": " + std::to_string(ndim) +
                     "-D data is not supported (one volume)");
    }
  }
  const std::uint64_t samples = checked_sample_count(dims, path, "dim[1..3]");

  const int datatype = h.i16(70);
  const int bitpix = h.i16(72);
  const DataType* type = data_type(datatype);
  if (!type) fail(path, "unknown datatype " + std::to_string(datatype));
  if (type->bytes == 0) fail(path, std::string("datatype ") + type->name + " is not supported (one real scalar per voxel)");
  if (std::size_t(bitpix) != 8 * type->bytes) {
    fail(path, "bitpix " + std::to_string(bitpix) + " does not match datatype " + type->name);
  }
  info.sample_type = type->name;
  const std::uint64_t data_bytes = samples * type->bytes;

  const float vox_offset = h.f32(108);
  // The 348-byte header and the 4-byte extension flag come first in a
  // single file (magic n+1): data before byte 352 would be header bytes.
  if (!std::isfinite(vox_offset) || vox_offset < float(kDataStart) || vox_offset != std::floor(vox_offset) || vox_offset > 1e15f) {
    fail(path, "vox_offset " + number(vox_offset) + " (a single-file NIfTI-1's data starts at a whole byte at or after " +
                   std::to_string(kDataStart) + ", past the header and its extension flag)");
  }
  const auto offset = std::uint64_t(vox_offset);
  // The standard asks for a multiple of 16, but the data's place is plain
  // either way and nifti1_io reads such files: kept, with a note.
  if (offset % 16 != 0) info.notes.push_back("vox_offset " + std::to_string(offset) + " is not a multiple of 16, as the standard asks");
  auto too_little_gzip_data = [&](const InflateResult& r) {
    fail(path, "expected " + std::to_string(data_bytes) + " bytes of data after offset " + std::to_string(offset) +
                   ", the gzip data holds " + std::to_string(r.bytes > offset ? r.bytes - offset : 0) +
                   (r.complete ? "" : " (cut short)"));
  };
  const std::optional<RawSampleType> raw_type = raw_sample_type_from_name(type->name);
  // gzip data of a type decoded here is inflated once, into the volume, when
  // it can hold that much (deflate expands at most kMaxDeflateRatio times);
  // else, and for VTK's decoding, it is counted first.
  const bool inflate_into_volume = gzip && raw_type && (offset + data_bytes) / kMaxDeflateRatio <= file_size;
  // The slab reader takes only what is inflated into samples: no counting pass for it.
  if (place && gzip && !inflate_into_volume) return {};
  if (gzip && !inflate_into_volume) {
    const InflateResult r = inflate_count(path, 0, std::numeric_limits<std::uint64_t>::max(), offset + data_bytes + 1, path, "");
    if (r.bytes < offset + data_bytes) too_little_gzip_data(r);
  } else if (!gzip && file_size < offset + data_bytes) {
    fail(path, "expected " + std::to_string(data_bytes) + " bytes of data after offset " + std::to_string(offset) +
                   ", found " + std::to_string(file_size > offset ? file_size - offset : 0));
  }

  // Geometry, in millimetres.
  double units = 1.0;
  switch (h.u8(123) & 0x07) {
    case 1: units = 1000.0; info.notes.push_back("spatial units metres, converted to mm"); break;
    case 2: break;
    case 3: units = 1e-3; info.notes.push_back("spatial units micrometres, converted to mm"); break;
    default: info.notes.push_back("spatial units not given: taken as mm"); break;
  }
  float pixdim[8];
  for (int a = 0; a < 8; ++a) pixdim[a] = h.f32(std::size_t(76 + 4 * a));
  const int qform_code = h.i16(252), sform_code = h.i16(254);
  std::array<Vec3, 3> columns{};
  Vec3 translation(0.0);
  auto check_pixdim = [&] {
    for (int a = 1; a <= 3; ++a) {
      if (!(pixdim[a] > 0.0f) || !std::isfinite(pixdim[a])) {
        fail(path, "pixdim[" + std::to_string(a) + "] = " + number(pixdim[a]) + " (voxel sizes must be positive)");
      }
    }
  };
  if (sform_code > 0) {
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        const double v = h.f32(std::size_t(280 + 16 * r + 4 * c));
        if (!std::isfinite(v)) fail(path, "the sform (srow) is not finite");
        if (c < 3) columns[std::size_t(c)][r] = v;
        else translation[r] = v;
      }
    }
    info.notes.push_back(std::string("world frame: RAS+ from the sform (") + xform_name(sform_code) + ")");
    info.file_frame = "RAS";
  } else if (qform_code > 0) {
    check_pixdim();
    double b = h.f32(256), c = h.f32(260), d = h.f32(264);
    for (int a = 0; a < 3; ++a) translation[a] = h.f32(std::size_t(268 + 4 * a));
    if (!std::isfinite(b) || !std::isfinite(c) || !std::isfinite(d) || !std::isfinite(translation.x) ||
        !std::isfinite(translation.y) || !std::isfinite(translation.z)) {
      fail(path, "the qform is not finite");
    }
    double a = 1.0 - (b * b + c * c + d * d);
    if (a < 1e-7) {  // a 180-degree turn: normalize (b, c, d), as nifti1_io does
      const double n = std::sqrt(b * b + c * c + d * d);
      if (n == 0.0) fail(path, "the qform quaternion is degenerate");
      b /= n, c /= n, d /= n;
      a = 0.0;
    } else {
      a = std::sqrt(a);
    }
    const double qfac = pixdim[0] < 0.0f ? -1.0 : 1.0;
    const glm::dmat3 R(Vec3(a * a + b * b - c * c - d * d, 2 * (b * c + a * d), 2 * (b * d - a * c)),   // column 0
                       Vec3(2 * (b * c - a * d), a * a + c * c - b * b - d * d, 2 * (c * d + a * b)),   // column 1
                       Vec3(2 * (b * d + a * c), 2 * (c * d - a * b), a * a + d * d - c * c - b * b));  // column 2
    columns = {R[0] * double(pixdim[1]), R[1] * double(pixdim[2]), R[2] * (double(pixdim[3]) * qfac)};
    info.notes.push_back(std::string("world frame: RAS+ from the qform (") + xform_name(qform_code) + ")");
    info.file_frame = "RAS";
  } else {
    check_pixdim();
    columns = {Vec3(pixdim[1], 0, 0), Vec3(0, pixdim[2], 0), Vec3(0, 0, pixdim[3])};
    info.notes.push_back("no qform or sform: positions are index times pixdim");
  }
  GridGeometry g;
  g.dims = {Index(dims[0]), Index(dims[1]), Index(dims[2])};
  for (int a = 0; a < 3; ++a) {
    const double length = glm::length(columns[std::size_t(a)]);
    if (!(length > 0.0)) fail(path, "the voxel-to-world matrix has a zero column " + std::to_string(a));
    g.spacing[a] = length * units;
  }
  g.origin = translation * units;
  // A singular sform (colinear columns) makes a flat grid: refused.
  require_regular_axes(columns, path, sform_code > 0 ? "the sform (srow)" : qform_code > 0 ? "the qform" : "pixdim");
  const IndexAxes axes = index_axes_from_directions(columns);
  if (axes.orthogonal) {
    g.axes = axes.axes;
  } else {
    info.notes.push_back("the sform is not orthogonal (sheared): orientation dropped; world positions differ from the file's");
  }

  // Scaling: value = scl_slope * stored + scl_inter; a slope of 0 means none.
  const float slope = h.f32(112), inter = h.f32(116);
  if (slope != 0.0f && std::isfinite(slope)) {
    if (!std::isfinite(inter)) fail(path, "scl_inter " + number(inter) + " is not finite");
    info.rescale_slope = slope;
    info.rescale_intercept = inter;
  } else if (slope != 0.0f) {
    info.notes.push_back("scl_slope " + number(slope) + " ignored (not finite)");
  }

  auto note_scaling = [&] {
    if (info.rescale_slope != 1.0 || info.rescale_intercept != 0.0) {
      info.notes.push_back("values scaled: " + number(info.rescale_slope) + " * stored + " + number(info.rescale_intercept) +
                           " (scl_slope, scl_inter)");
    }
  };
  if (place) {
    note_scaling();
    if (raw_type && (!gzip || inflate_into_volume)) {
      SamplePlace p;
      p.file = path;
      p.type = *raw_type;
      p.swap = swap;
      p.slope = info.rescale_slope;
      p.intercept = info.rescale_intercept;
      p.geometry = g;
      p.gzip = gzip;
      p.offset = gzip ? 0 : offset;  // gzip: the whole file is one stream, the header in it
      p.skip_inflated = gzip ? offset : 0;
      *place = p;
    }
    return {};
  }
  // Uncompressed, of a type the raw reader decodes: read the samples in file
  // order straight into the volume (no VTK image beside it).
  if (raw_type && !gzip) {
    SampleVolume volume = allocate_samples(g, *raw_type, info.rescale_slope, info.rescale_intercept, path);
    read_samples(path, offset, *raw_type, swap, samples, info.rescale_slope, info.rescale_intercept, volume, &progress);
    note_scaling();
    return volume;
  }
  if (inflate_into_volume) {
    SampleVolume volume = allocate_samples(g, *raw_type, info.rescale_slope, info.rescale_intercept, path);
    SampleStream stream(*raw_type, swap, info.rescale_slope, info.rescale_intercept, volume, &progress);
    std::uint64_t skipped = 0;
    const InflateResult r = inflate_file(path, 0, std::numeric_limits<std::uint64_t>::max(), std::numeric_limits<std::uint64_t>::max(),
                                         path, "", [&](const unsigned char* p, std::size_t n) {
                                           const auto skip = std::size_t(std::min<std::uint64_t>(n, offset - skipped));
                                           skipped += skip;
                                           if (n > skip) stream.feed(p + skip, n - skip);
                                           return !stream.done();
                                         });
    if (!stream.done()) too_little_gzip_data(r);
    note_scaling();
    return volume;
  }

  // The rest (64-bit integers; gzip data too compressed to inflate into
  // the volume unchecked) VTK decodes.
  std::vector<std::string> vtk_warnings;
  DenseVolume volume = decode_nifti_with_vtk(path, g, type->name, type->bytes, info, vtk_warnings);
  note_scaling();
  for (const std::string& w : vtk_warnings) info.notes.push_back("VTK: " + w);
  return SampleVolume(std::move(volume));
}

}  // namespace

SampleVolume read_nifti(const fs::path& path, VolumeInfo& info, const ProgressCallback& progress) {
  return read_nifti_or_place(path, info, progress, nullptr);
}

std::optional<SamplePlace> nifti_sample_place(const fs::path& path, VolumeInfo& info) {
  std::optional<SamplePlace> place;
  (void)read_nifti_or_place(path, info, {}, &place);
  return place;
}

}  // namespace isomesh::detail
