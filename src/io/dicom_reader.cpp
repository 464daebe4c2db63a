// DICOM series reader: parses every file of a folder, keeps one series,
// orders its slices along the slice normal and stacks them into a volume.
#include "isomesh/io/dicom.h"

#include "dicom_decompression.h"
#include "dicom_deflate.h"
#include "dicom_frames.h"
#include "dicom_parser.h"
#include "volume_file.h"

#include "isomesh/core/error.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

namespace isomesh {
namespace fs = std::filesystem;
namespace {

// Slice gaps may differ from the mean by this fraction (scanners round
// positions to 0.1 mm or less; a missing slice doubles a gap).
constexpr double kSpacingTolerance = 0.05;
// Gaps further than this fraction from the mean are noted (not refused).
constexpr double kSpacingNoteTolerance = 0.005;
// Direction cosines of the slices may differ by this much.
constexpr double kOrientationTolerance = 1e-3;
// Pixel spacings of the slices may differ by this fraction.
constexpr double kPixelSpacingTolerance = 1e-3;

using detail::fail;

const char kDeflatedSyntax[] = "1.2.840.10008.1.2.1.99";

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

struct Slice {
  fs::path file;
  std::int64_t frame = -1;           // 1-based frame of a multi-frame file, or -1
  detail::DicomSlice header;
  std::vector<std::uint8_t> pixels;  // the frame's samples (header offsets rebased to 0)
  double distance = 0.0;             // position along the slice normal

  // How messages name the slice: "b.dcm", or "enhanced.dcm frame 7".
  std::string name() const { return file.filename().string() + (frame > 0 ? " frame " + std::to_string(frame) : ""); }
};

// Reads a whole file; empty optional if it is not a DICOM Part 10 file.
std::optional<std::vector<std::uint8_t>> read_if_dicom(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open the file");
  std::uint8_t head[132];
  in.read(reinterpret_cast<char*>(head), sizeof head);
  if (std::size_t(in.gcount()) < sizeof head || !detail::has_dicom_magic(head, sizeof head)) return std::nullopt;
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) fail(file, "cannot read the file size: " + ec.message());
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  if (std::size_t(in.gcount()) != bytes.size()) fail(file, "cannot read the file (it changed while reading?)");
  return bytes;
}

std::string sample_type_name(const detail::DicomSlice& h) {
  return std::string(h.pixel_representation == 1 ? "int" : "uint") + std::to_string(h.bits_allocated);
}

std::size_t file_count(const std::vector<const Slice*>& slices) {
  std::set<fs::path> files;
  for (const Slice* s : slices) files.insert(s->file);
  return files.size();
}

// Fails naming the slice's file, and its frame in a multi-frame file.
[[noreturn]] void fail_at(const Slice& s, const std::string& problem) {
  fail(s.file, (s.frame > 0 ? "frame " + std::to_string(s.frame) + ": " : std::string()) + problem);
}

Vec3 vec(const std::array<double, 6>& o, int first) { return Vec3(o[first], o[first + 1], o[first + 2]); }

// The row and column direction cosines, checked, made exactly orthonormal.
glm::dmat3 slice_axes(const fs::path& file, const std::array<double, 6>& o) {
  const Vec3 row = vec(o, 0), col = vec(o, 3);
  const double lr = glm::length(row), lc = glm::length(col);
  if (std::abs(lr - 1.0) > 1e-2 || std::abs(lc - 1.0) > 1e-2 || std::abs(glm::dot(row, col)) > 1e-2)
    fail(file, "ImageOrientationPatient (0020,0037) is not two orthogonal unit vectors");
  const Vec3 r = row / lr;
  const Vec3 c = glm::normalize(col - glm::dot(col, r) * r);
  return glm::dmat3(r, c, glm::cross(r, c));
}

}  // namespace

DenseVolume read_dicom_series(const fs::path& folder, VolumeInfo* info) { return read_dicom_series_samples(folder, info).to_dense(); }

SampleVolume read_dicom_series_samples(const fs::path& folder, VolumeInfo* info) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) fail(folder, "no such folder");
  if (!fs::is_directory(folder, ec)) fail(folder, "not a folder (a DICOM series is read from a folder of slices)");

  std::vector<fs::path> files;
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec)) files.push_back(it->path());
  if (ec) fail(folder, "cannot list the folder: " + ec.message());
  if (files.empty()) fail(folder, "empty folder (no files to read as a DICOM series)");
  std::sort(files.begin(), files.end());

  std::vector<Slice> slices;
  std::size_t not_dicom = 0, no_pixels = 0, multi_frame_files = 0;
  std::set<std::string> frame_notes;
  std::map<std::string, std::size_t> decompressed;  // transfer syntax -> files GDCM decompressed
  for (const fs::path& file : files) {
    auto bytes = read_if_dicom(file);
    if (!bytes) {
      ++not_dicom;
      continue;
    }
    // A deflated data set is inflated first; encapsulated pixel data is
    // decoded by GDCM. The tags are the parser's in every syntax.
    const std::string syntax = detail::dicom_transfer_syntax(bytes->data(), bytes->size(), file.string());
    if (syntax == kDeflatedSyntax) *bytes = detail::inflate_dicom_data_set(*bytes, file.string());
    detail::DicomSlice header = detail::parse_dicom(bytes->data(), bytes->size(), file.string());
    if (!header.has_pixel_data) {
      ++no_pixels;
      continue;
    }
    if (header.pixel_encapsulated) {
      *bytes = detail::decode_encapsulated_pixels(*bytes, header, file.string());
      header.pixel_encapsulated = false;
      header.pixel_offset = 0;
      header.pixel_length = bytes->size();
      detail::check_pixel_length(header, file.string());
    }
    if (!detail::is_uncompressed_syntax(syntax)) decompressed[syntax] += 1;
    // Each frame of a multi-frame file is a slice of its own.
    detail::DicomFrames frames = detail::split_dicom_frames(std::move(header), bytes->data(), bytes->size());
    if (frames.frames.size() > 1) {
      ++multi_frame_files;
      frame_notes.insert(detail::frame_positions_note(frames.positions));
    }
    for (std::size_t k = 0; k < frames.frames.size(); ++k) {
      Slice s;
      s.file = file;
      s.frame = frames.frames.size() > 1 ? std::int64_t(k) + 1 : -1;
      s.header = std::move(frames.frames[k]);
      const auto first = bytes->begin() + std::ptrdiff_t(s.header.pixel_offset);
      s.pixels.assign(first, first + std::ptrdiff_t(s.header.pixel_bytes_needed()));
      s.header.pixel_offset = 0;
      s.header.pixel_length = s.pixels.size();
      slices.push_back(std::move(s));
    }
  }
  if (slices.empty())
    fail(folder, "no DICOM images among its " + std::to_string(files.size()) + " files (" + std::to_string(not_dicom) +
                     " not DICOM, " + std::to_string(no_pixels) + " without pixel data)");

  // One series only.
  std::map<std::string, std::vector<const Slice*>> series;
  for (const Slice& s : slices) series[s.header.series_uid].push_back(&s);
  if (series.size() > 1) {
    std::string list;
    int shown = 0;
    for (const auto& [uid, members] : series) {
      if (shown++ == 3) {
        list += ", ...";
        break;
      }
      list += (list.empty() ? "" : ", ") + (uid.empty() ? std::string("(no SeriesInstanceUID)") : uid) + " (" +
              std::to_string(file_count(members)) + " files, e.g. " + members.front()->name() + ")";
    }
    fail(folder, std::to_string(series.size()) + " series in one folder: " + list + "; put each series in its own folder");
  }

  // Equal slice layout.
  const detail::DicomSlice& h0 = slices.front().header;
  for (const Slice& s : slices) {
    const detail::DicomSlice& h = s.header;
    if (h.rows != h0.rows || h.columns != h0.columns)
      fail_at(s, std::to_string(h.columns) + " x " + std::to_string(h.rows) + " pixels (columns x rows), but " +
                       slices.front().name() + " has " + std::to_string(h0.columns) + " x " +
                       std::to_string(h0.rows));
    if (h.orientation.has_value() != h0.orientation.has_value())
      fail_at(s, "ImageOrientationPatient (0020,0037) present in some slices only");
    if (h.orientation)
      for (std::size_t c = 0; c < 6; ++c)
        if (std::abs((*h.orientation)[c] - (*h0.orientation)[c]) > kOrientationTolerance)
          fail_at(s, "slice orientation differs from " + slices.front().name() +
                           "'s (ImageOrientationPatient (0020,0037))");
    if (h.pixel_spacing.has_value() != h0.pixel_spacing.has_value())
      fail_at(s, "PixelSpacing (0028,0030) present in some slices only");
    if (h.pixel_spacing)
      for (std::size_t c = 0; c < 2; ++c)
        if (std::abs((*h.pixel_spacing)[c] - (*h0.pixel_spacing)[c]) > kPixelSpacingTolerance * (*h0.pixel_spacing)[c])
          fail_at(s, "pixel spacing differs from " + slices.front().name() + "'s");
    if (h.position.has_value() != h0.position.has_value())
      fail_at(s, h.position ? "has an ImagePositionPatient (0020,0032) while " +
                                    slices.front().name() + " has none"
                              : "has no ImagePositionPatient (0020,0032) while other slices have one");
  }

  std::vector<std::string> notes;
  for (const auto& [uid, count] : decompressed) {
    const std::string name = detail::transfer_syntax_name(uid);
    // JPEG baseline and extended, JPEG-LS near-lossless and JPEG 2000 (irreversible) may lose detail.
    const bool lossy = uid == "1.2.840.10008.1.2.4.50" || uid == "1.2.840.10008.1.2.4.51" || uid == "1.2.840.10008.1.2.4.81" ||
                       uid == "1.2.840.10008.1.2.4.91";
    notes.push_back(std::to_string(count) + (count == 1 ? " file" : " files") + (uid == kDeflatedSyntax ? " inflated from " : " decompressed by GDCM from ") + name +
                    (lossy ? " (a lossy syntax: the samples may differ from the scanner's)" : ""));
  }
  const fs::path& first_file = slices.front().file;

  // In-plane axes and spacing.
  glm::dmat3 axes(1.0);
  if (h0.orientation) {
    axes = slice_axes(first_file, *h0.orientation);
  } else {
    notes.push_back("no ImageOrientationPatient: slices taken as axis-aligned");
  }
  const Vec3 normal = axes[2];
  Vec3 spacing(1.0);
  const auto& pixel_spacing = h0.pixel_spacing ? h0.pixel_spacing : h0.imager_pixel_spacing;
  if (pixel_spacing) {
    spacing.x = (*pixel_spacing)[1];  // between columns, along a row
    spacing.y = (*pixel_spacing)[0];  // between rows, down a column
    if (!h0.pixel_spacing) notes.push_back("no PixelSpacing: ImagerPixelSpacing used");
  } else {
    notes.push_back("no PixelSpacing: 1 mm pixels assumed");
  }
  if (!(spacing.x > 0.0) || !(spacing.y > 0.0))
    fail(first_file, "pixel spacing " + number(spacing.y) + "\\" + number(spacing.x) + " is not positive");

  // Slice order and spacing.
  auto by_name = [](const Slice& a, const Slice& b) { return a.file < b.file; };
  auto header_spacing = [&](const detail::DicomSlice& h, const char* why) {
    if (h.spacing_between_slices && *h.spacing_between_slices > 0.0) {
      notes.push_back(std::string(why) + ": slice spacing from SpacingBetweenSlices");
      return *h.spacing_between_slices;
    }
    if (h.slice_thickness && *h.slice_thickness > 0.0) {
      notes.push_back(std::string(why) + ": slice spacing from SliceThickness");
      return *h.slice_thickness;
    }
    notes.push_back(std::string(why) + ": slice spacing 1 mm assumed");
    return 1.0;
  };
  if (h0.position) {
    for (Slice& s : slices) s.distance = glm::dot(Vec3((*s.header.position)[0], (*s.header.position)[1], (*s.header.position)[2]), normal);
    std::stable_sort(slices.begin(), slices.end(), [&](const Slice& a, const Slice& b) {
      return a.distance != b.distance ? a.distance < b.distance : by_name(a, b);
    });
  } else {
    for (const Slice& s : slices)
      if (!s.header.instance_number)
        fail_at(s, "has neither ImagePositionPatient (0020,0032) nor InstanceNumber (0020,0013): cannot order the slices");
    std::stable_sort(slices.begin(), slices.end(), [&](const Slice& a, const Slice& b) {
      return *a.header.instance_number != *b.header.instance_number
                 ? *a.header.instance_number < *b.header.instance_number
                 : by_name(a, b);
    });
    for (std::size_t k = 1; k < slices.size(); ++k)
      if (*slices[k].header.instance_number == *slices[k - 1].header.instance_number)
        fail_at(slices[k], "same InstanceNumber as " + slices[k - 1].name() +
                                 " and no ImagePositionPatient: cannot order the slices");
    notes.push_back("no ImagePositionPatient: slices ordered by InstanceNumber");
  }

  const std::size_t n = slices.size();
  if (n == 1) {
    spacing.z = header_spacing(h0, "one slice");
  } else if (!h0.position) {
    spacing.z = header_spacing(h0, "no ImagePositionPatient");
  } else {
    // Gaps along the normal: none may be zero (two slices at one place), a
    // gap of about twice the smallest or more is a missing slice, and all
    // must match the mean.
    const double extent = slices.back().distance - slices.front().distance;
    auto gap = [&](std::size_t k) { return slices[k].distance - slices[k - 1].distance; };
    auto pair = [&](std::size_t k) {
      return slices[k - 1].name() + " and " + slices[k].name();
    };
    double smallest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k < n; ++k) {
      if (gap(k) <= 1e-4 * std::max(1.0, extent))
        fail(folder, "two slices at the same position (" + number(slices[k].distance) + " mm along the normal): " + pair(k));
      smallest = std::min(smallest, gap(k));
    }
    for (std::size_t k = 1; k < n; ++k)
      if (gap(k) > (2.0 - 2.0 * kSpacingTolerance) * smallest) {
        const long missing = std::lround(gap(k) / smallest) - 1;
        fail(folder, "missing slice: a gap of " + number(gap(k)) + " mm between " + pair(k) + " where the spacing is " +
                         number(smallest) + " mm (about " + std::to_string(missing) +
                         (missing == 1 ? " slice" : " slices") + " missing)");
      }
    spacing.z = extent / double(n - 1);
    std::size_t worst = 1;
    for (std::size_t k = 2; k < n; ++k)
      if (std::abs(gap(k) - spacing.z) > std::abs(gap(worst) - spacing.z)) worst = k;
    if (std::abs(gap(worst) - spacing.z) > kSpacingTolerance * spacing.z)
      fail(folder, "uneven slice spacing: " + number(gap(worst)) + " mm between " + pair(worst) + ", " +
                       number(spacing.z) + " mm on average");
    // Within that, gaps that vary more than scanners' rounding are said: the
    // grid takes their mean (other tools take the first gap).
    if (std::abs(gap(worst) - spacing.z) > kSpacingNoteTolerance * spacing.z) {
      double lo = gap(1), hi = gap(1);
      for (std::size_t k = 2; k < n; ++k) lo = std::min(lo, gap(k)), hi = std::max(hi, gap(k));
      notes.push_back("slice gaps vary from " + number(lo) + " to " + number(hi) + " mm (more than " +
                      number(100.0 * kSpacingNoteTolerance) + "% from their mean): the mean, " + number(spacing.z) +
                      " mm, is the slice spacing; the first gap is " + number(gap(1)) + " mm");
    }
    // The slices must stack along the normal: a sideways shift (gantry tilt)
    // would not be a regular grid.
    const auto pos = [](const Slice& s) { return Vec3((*s.header.position)[0], (*s.header.position)[1], (*s.header.position)[2]); };
    const Vec3 p0 = pos(slices.front());
    const double allowed = 0.5 * std::min(spacing.x, spacing.y);
    for (std::size_t k = 1; k < n; ++k) {
      const Vec3 d = pos(slices[k]) - p0;
      const Vec3 sideways = d - glm::dot(d, normal) * normal;
      if (glm::length(sideways) > allowed)
        fail_at(slices[k], "slice is shifted " + number(glm::length(sideways)) +
                                 " mm sideways from the first slice's normal (gantry tilt or sheared series); not a regular grid");
    }
  }

  GridGeometry g;
  g.dims = {Index(h0.columns), Index(h0.rows), Index(n)};
  g.spacing = spacing;
  g.axes = axes;
  if (h0.position) g.origin = Vec3((*slices.front().header.position)[0], (*slices.front().header.position)[1], (*slices.front().header.position)[2]);
  // Slices that agree on their pixel type and rescaling are kept as stored
  // (8 or 16 bits), with the rescaling as the volume's value table.
  bool uniform = detail::dicom_stored_type(h0) != StoredType::float32;
  for (const Slice& s : slices)
    uniform = uniform && detail::dicom_stored_type(s.header) == detail::dicom_stored_type(h0) &&
              s.header.rescale_slope.value_or(1.0) == h0.rescale_slope.value_or(1.0) &&
              s.header.rescale_intercept.value_or(0.0) == h0.rescale_intercept.value_or(0.0);
  const std::size_t per_slice = std::size_t(h0.rows) * std::size_t(h0.columns);
  SampleVolume volume = uniform ? SampleVolume(g, detail::dicom_stored_type(h0), h0.rescale_slope.value_or(1.0),
                                               h0.rescale_intercept.value_or(0.0))
                                : SampleVolume(DenseVolume(g));
  for (std::size_t k = 0; k < n; ++k) {
    const Slice& s = slices[k];
    if (uniform)
      detail::decode_dicom_stored(s.header, s.pixels.data(), s.pixels.size(),
                                  static_cast<unsigned char*>(volume.stored_data()) + k * per_slice * stored_bytes(volume.type()),
                                  s.file.string());
    else
      detail::decode_dicom_pixels(s.header, s.pixels.data(), s.pixels.size(), volume.floats().data() + k * per_slice, s.file.string());
  }

  if (info) {
    VolumeInfo out;
    out.format = "DICOM";
    // Patient coordinates (ImagePositionPatient, ImageOrientationPatient) are LPS+.
    if (h0.position || h0.orientation) out.file_frame = "LPS";
    out.sample_type = sample_type_name(h0);
    out.modality = h0.modality;
    out.hounsfield = h0.modality == "CT";
    out.rescale_slope = h0.rescale_slope.value_or(1.0);
    out.rescale_intercept = h0.rescale_intercept.value_or(0.0);
    bool varied_type = false, varied_rescale = false;
    for (const Slice& s : slices) {
      if (out.files.empty() || out.files.back() != s.file) out.files.push_back(s.file);
      varied_type |= sample_type_name(s.header) != out.sample_type;
      varied_rescale |= s.header.rescale_slope.value_or(1.0) != out.rescale_slope ||
                        s.header.rescale_intercept.value_or(0.0) != out.rescale_intercept;
    }
    if (varied_type) notes.push_back("sample type varies between slices (first: " + out.sample_type + ")");
    if (varied_rescale) notes.push_back("rescale slope or intercept varies between slices (each slice's own applied)");
    if (h0.photometric == "MONOCHROME1") notes.push_back("MONOCHROME1: low values display bright; values kept as stored");
    if (multi_frame_files)
      notes.push_back(std::to_string(slices.size()) + " slices from " + std::to_string(multi_frame_files) +
                      (multi_frame_files == 1 ? " multi-frame file" : " multi-frame files"));
    for (const std::string& note : frame_notes) notes.push_back(note);
    if (not_dicom) notes.push_back(std::to_string(not_dicom) + " non-DICOM files skipped");
    if (no_pixels) notes.push_back(std::to_string(no_pixels) + " DICOM files without pixel data skipped");
    out.notes = std::move(notes);
    *info = std::move(out);
  }
  return volume;
}

}  // namespace isomesh
