#include "volume_options.h"

#include "option_checks.h"

#include "isomesh/core/error.h"
#include "isomesh/volume/resample.h"

#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

namespace isomesh::cli {
namespace {

std::vector<std::string_view> split_commas(std::string_view s) {
  std::vector<std::string_view> parts;
  for (;;) {
    const std::size_t comma = s.find(',');
    parts.push_back(s.substr(0, comma));
    if (comma == std::string_view::npos) return parts;
    s.remove_prefix(comma + 1);
  }
}

std::optional<Index3> parse_dims(std::string_view s) {
  const auto parts = split_commas(s);
  if (parts.size() != 3) return std::nullopt;
  Index3 dims{};
  for (std::size_t a = 0; a < 3; ++a) {
    const std::string_view p = parts[a];
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), dims[a]);
    if (ec != std::errc() || end != p.data() + p.size() || p.empty() || dims[a] < 1) return std::nullopt;
  }
  return dims;
}

std::optional<Vec3> parse_spacing(std::string_view s) {
  const auto parts = split_commas(s);
  if (parts.size() != 3) return std::nullopt;
  Vec3 v(0.0);
  for (std::size_t a = 0; a < 3; ++a) {
    const std::string_view p = parts[a];
    double x = 0.0;
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), x);
    if (ec != std::errc() || end != p.data() + p.size() || p.empty() || !(x > 0.0) || !std::isfinite(x)) return std::nullopt;
    v[int(a)] = x;
  }
  return v;
}

// Six whole numbers of at least 0: the two corners of a sample box.
std::optional<SampleBox> parse_roi(std::string_view s) {
  const auto parts = split_commas(s);
  if (parts.size() != 6) return std::nullopt;
  SampleBox box;
  for (std::size_t n = 0; n < 6; ++n) {
    const std::string_view p = parts[n];
    Index v = 0;
    const auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
    if (ec != std::errc() || end != p.data() + p.size() || p.empty() || v < 0) return std::nullopt;
    (n < 3 ? box.lo : box.hi)[n % 3] = v;
  }
  for (int a = 0; a < 3; ++a)
    if (box.lo[a] > box.hi[a]) return std::nullopt;
  return box;
}

std::string dims_text(const Index3& d) { return std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]); }

std::string shown(const std::string& s) { return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'"; }

}  // namespace

const char* const volume_help =
    "Volume file formats, the raw layout options and --frame: isomesh formats; built-in scenes:\n"
    "isomesh scenes.\n";

const char* const volume_formats_text =
    "Volume files: NRRD (.nrrd, .nhdr), MetaImage (.mha, .mhd), VTK image data (.vti, and\n"
    "legacy .vtk STRUCTURED_POINTS), NIfTI-1 (.nii, .nii.gz), INRIMAGE (.inr, .inr.gz),\n"
    "OpenVDB (.vdb: the first float grid, or --grid NAME), raw (.raw, .bin), and a folder\n"
    "of DICOM slices (one series, ordered by ImagePositionPatient). Spacing,\n"
    "origin and orientation carry through: mesh coordinates are world coordinates\n"
    "(millimetres for scans); --frame auto (default) puts every scan in a patient frame in\n"
    "RAS+ (NIfTI's frame; DICOM's and ITK's MetaImage's LPS+ turned, a NRRD by its space),\n"
    "--frame lps in LPS+, --frame index in sample indices. A raw file needs --raw-dims X,Y,Z and --raw-type T (uint8 int8\n"
    "uint16 int16 uint32 int32 float32 float64); --raw-endian little|big (default little),\n"
    "--spacing X,Y,Z (default 1,1,1), --raw-header BYTES to skip; the file must hold exactly\n"
    "the header and the samples. Given --raw-dims, INPUT is read as raw whatever its name.\n"
    "--roi X0,Y0,Z0,X1,Y1,Z1 keeps the samples X0..X1, Y0..Y1, Z0..Z1 (indices from 0, both\n"
    "ends kept; for scenes, of the voxelized grid); --downsample K then averages K x K x K\n"
    "blocks (spacing times K; the last samples of an axis that fill no whole block are dropped).\n";

ReadOptions VolumeArgs::read_options() const {
  ReadOptions o;
  o.grid_name = grid;
  o.frame = *frame_choice_from_name(frame);  // checked by the option's validator
  if (raw_dims.empty()) return o;
  RawLayout l;
  l.dims = *parse_dims(raw_dims);  // checked by the option's validator
  l.type = *raw_sample_type_from_name(raw_type);
  l.byte_order = raw_endian == "big" ? ByteOrder::big : ByteOrder::little;
  if (!spacing.empty()) l.spacing = *parse_spacing(spacing);
  l.header_bytes = raw_header;
  o.raw = l;
  return o;
}

void VolumeArgs::reduce(LoadedInput& in) const {
  const Index3 before = in.volume.dims();
  std::string note;
  if (!roi.empty()) {
    const SampleBox box = *parse_roi(roi);  // parsed by the option's validator
    for (int a = 0; a < 3; ++a)
      if (box.hi[a] >= before[a])
        throw InputError("--roi " + roi + ": not inside " + in.input + "'s samples (dims " + dims_text(before) + ", indices 0.." +
                         std::to_string(before[0] - 1) + ", 0.." + std::to_string(before[1] - 1) + ", 0.." +
                         std::to_string(before[2] - 1) + ")");
    in.volume = crop(in.volume, box);
    note += "cropped to samples " + roi;
  }
  if (downsample > 1) {
    // A block must fit on every axis: partial blocks are dropped, so a
    // shorter axis would keep nothing.
    const Index3 d = in.volume.dims();
    if (d[0] < downsample || d[1] < downsample || d[2] < downsample)
      throw InputError("--downsample " + std::to_string(downsample) + ": larger than " + in.input + "'s volume" +
                       (roi.empty() ? "" : " after --roi") + " (dims " + dims_text(d) + "): no whole block of " +
                       std::to_string(downsample) + "^3 samples fits");
    in.volume = isomesh::downsample(in.volume, downsample);
    note += std::string(note.empty() ? "" : ", then ") + "averaged in blocks of " + std::to_string(downsample) + "^3";
  }
  if (!note.empty()) in.description += "; " + note + " (from " + dims_text(before) + ")";
}

void add_volume_options(CLI::App& cmd, VolumeArgs& args) {
  const CLI::Validator dims_check(
      [](std::string& s) -> std::string {
        return parse_dims(s) ? std::string() : "expected three sizes of at least 1, X,Y,Z, got " + shown(s);
      },
      "X,Y,Z");
  const CLI::Validator spacing_check(
      [](std::string& s) -> std::string {
        return parse_spacing(s) ? std::string() : "expected three positive numbers, X,Y,Z, got " + shown(s);
      },
      "X,Y,Z");
  const CLI::Validator type_check(
      [](std::string& s) -> std::string {
        return raw_sample_type_from_name(s) ? std::string()
                                            : "unknown sample type " + shown(s) +
                                                  " (uint8 int8 uint16 int16 uint32 int32 float32 float64)";
      },
      "TYPE");
  const CLI::Validator endian_check(
      [](std::string& s) -> std::string {
        return s == "little" || s == "big" ? std::string() : "expected little or big, got " + shown(s);
      },
      "little|big");
  const CLI::Validator bytes_check(
      [](std::string& s) -> std::string {
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        return ec == std::errc() && end == s.data() + s.size() && !s.empty()
                   ? std::string()
                   : "expected a byte count (a whole number, 0 or more), got " + shown(s);
      },
      "BYTES");
  auto* dims = cmd.add_option("--raw-dims", args.raw_dims, "Read INPUT as raw samples: sizes X,Y,Z (x fastest)")
                   ->check(dims_check);
  auto* type = cmd.add_option("--raw-type", args.raw_type, "Raw sample type: uint8 int8 uint16 int16 uint32 int32 float32 float64")
                   ->check(type_check);
  auto* endian = cmd.add_option("--raw-endian", args.raw_endian, "Raw byte order: little or big")->check(endian_check)->capture_default_str();
  auto* spacing = cmd.add_option("--spacing", args.spacing, "Raw sample spacing X,Y,Z (default 1,1,1)")->check(spacing_check);
  auto* header = cmd.add_option("--raw-header", args.raw_header, "Raw: bytes to skip at the start of the file")
                     ->check(bytes_check);
  dims->needs(type);
  type->needs(dims);
  endian->needs(dims);
  spacing->needs(dims);
  header->needs(dims);
  cmd.add_option("--grid", args.grid, "OpenVDB input (.vdb): the grid to read (default: the first float grid)")->check(non_empty());
  cmd.add_option("--frame", args.frame,
                 "World frame of a scan's positions: ras, lps, index (sample indices), or auto: RAS+ for every file "
                 "with a patient frame (NIfTI, DICOM, MetaImage, NRRD with an anatomical space), else as stored")
      ->check(one_of({"auto", "ras", "lps", "index"}, "frame"))
      ->capture_default_str();
  const CLI::Validator roi_check(
      [](std::string& s) -> std::string {
        return parse_roi(s) ? std::string() : "expected sample indices X0,Y0,Z0,X1,Y1,Z1 (0 or more, X0 <= X1 ...), got " + shown(s);
      },
      "X0,Y0,Z0,X1,Y1,Z1");
  cmd.add_option("--roi", args.roi, "Keep only the samples in this index box (both corners kept)")->check(roi_check);
  cmd.add_option("--downsample", args.downsample, "Average K x K x K blocks of samples into one")
      ->check(whole_in(1, 1024))
      ->capture_default_str();
}

}  // namespace isomesh::cli
