// Legacy VTK files (.vtk) holding STRUCTURED_POINTS: this project reads and
// checks the text header up to the first point-data SCALARS or
// COLOR_SCALARS (which must come first: no field or cell data before it), checks the data's size against
// the file, and lets VTK's vtkStructuredPointsReader read the samples.
#include "volume_formats.h"

#include "header_checks.h"
#include "volume_file.h"
#include "vtk_image_geometry.h"
#include "vtk_reading.h"

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredPoints.h>
#include <vtkStructuredPointsReader.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace isomesh::detail {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxLine = 4096;
constexpr int kMaxHeaderLines = 64;

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
  return out;
}

std::vector<std::string> words(std::string_view s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
  while (i < s.size()) {
    while (i < s.size() && space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !space(s[i])) ++i;
    if (i > start) out.emplace_back(s.substr(start, i - start));
  }
  return out;
}

class Lines {
 public:
  Lines(const fs::path& path) : in_(path, std::ios::binary), path_(path) {}
  // The next non-blank line (the title line may be blank: `raw` keeps it).
  bool next(std::string& line, bool raw = false) {
    for (;;) {
      line.clear();
      bool any = false;
      for (;;) {
        const int c = in_.rdbuf()->sbumpc();
        if (c == std::char_traits<char>::eof()) break;
        ++offset_;
        any = true;
        if (c == '\n') break;
        if (line.size() >= kMaxLine) fail(path_, "header line " + std::to_string(number_ + 1) + " is longer than 4 KiB");
        line += char(c);
      }
      if (!any) return false;
      if (++number_ > kMaxHeaderLines) fail(path_, "no point data SCALARS in the first " + std::to_string(kMaxHeaderLines) + " lines");
      if (raw || !words(line).empty()) return true;
    }
  }
  int number() const { return number_; }
  std::uint64_t offset() const { return offset_; }

 private:
  std::ifstream in_;
  const fs::path& path_;
  int number_ = 0;
  std::uint64_t offset_ = 0;
};

TextSampleType text_type(const std::string& type) {
  if (type == "unsigned_char") return TextSampleType::uint8;
  if (type == "char") return TextSampleType::int8;
  if (type == "unsigned_short") return TextSampleType::uint16;
  if (type == "short") return TextSampleType::int16;
  if (type == "unsigned_int") return TextSampleType::uint32;
  if (type == "int") return TextSampleType::int32;
  if (type == "float") return TextSampleType::float32;
  return TextSampleType::float64;  // "double": scalar_bytes has refused the rest
}

std::size_t scalar_bytes(const std::string& type) {
  if (type == "unsigned_char" || type == "char") return 1;
  if (type == "unsigned_short" || type == "short") return 2;
  if (type == "unsigned_int" || type == "int" || type == "float") return 4;
  if (type == "double") return 8;
  return 0;
}

struct Declared {
  bool binary = false;
  std::array<std::uint64_t, 3> dims{0, 0, 0};
  std::uint64_t samples = 0;
  std::string name, type;
  bool color = false;  // COLOR_SCALARS
  std::uint64_t data_offset = 0;
};

Declared scan_header(const fs::path& path) {
  Lines lines(path);
  std::string line;
  if (!lines.next(line, true)) fail(path, "empty file");
  if (line.rfind("# vtk DataFile Version", 0) != 0) fail(path, "not a legacy VTK file (no '# vtk DataFile Version' line)");
  if (!lines.next(line, true)) fail(path, "the header ends after its first line");
  Declared d;
  if (!lines.next(line)) fail(path, "the header ends before ASCII or BINARY");
  const std::string encoding = lower(words(line)[0]);
  if (encoding == "binary") {
    d.binary = true;
  } else if (encoding != "ascii") {
    fail(path, "line " + std::to_string(lines.number()) + ": expected ASCII or BINARY, found " + shown(line));
  }
  if (!lines.next(line)) fail(path, "no DATASET line");
  auto w = words(line);
  if (lower(w[0]) != "dataset") fail(path, "line " + std::to_string(lines.number()) + ": expected DATASET, found " + shown(line));
  if (w.size() < 2 || lower(w[1]) != "structured_points") {
    fail(path, "a legacy VTK " + (w.size() < 2 ? std::string("dataset") : w[1]) + " file, not STRUCTURED_POINTS");
  }

  // The numbers after the keyword on the current line.
  auto three_numbers = [&](const std::string& text, const char* what) {
    const auto v = words(text);
    const std::size_t keyword_end = text.find(v[0]) + v[0].size();
    return finite_numbers(std::string_view(text).substr(keyword_end), 3, path, "line " + std::to_string(lines.number()) + ": " + what);
  };
  auto integer = [&](const std::string& t, const char* what) {
    std::int64_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size()) {
      fail(path, "line " + std::to_string(lines.number()) + ": " + what + ": bad integer " + shown(t));
    }
    return v;
  };

  bool have_dims = false;
  for (;;) {
    if (!lines.next(line)) fail(path, "the header ends before POINT_DATA");
    w = words(line);
    const std::string key = lower(w[0]);
    if (key == "dimensions") {
      if (w.size() != 4) fail(path, "line " + std::to_string(lines.number()) + ": DIMENSIONS needs 3 sizes");
      for (int a = 0; a < 3; ++a) {
        const std::int64_t v = integer(w[std::size_t(a) + 1], "DIMENSIONS");
        if (v < 0 || v > std::numeric_limits<int>::max()) {
          fail(path, "line " + std::to_string(lines.number()) + ": DIMENSIONS: bad size " + shown(w[std::size_t(a) + 1]));
        }
        d.dims[std::size_t(a)] = std::uint64_t(v);
      }
      d.samples = checked_sample_count(d.dims, path, "DIMENSIONS");
      have_dims = true;
    } else if (key == "spacing" || key == "aspect_ratio") {
      const auto s = three_numbers(line, "SPACING");
      for (double x : s) {
        if (x == 0.0) fail(path, "line " + std::to_string(lines.number()) + ": SPACING: a spacing of 0");
      }
    } else if (key == "origin") {
      (void)three_numbers(line, "ORIGIN");
    } else if (key == "point_data") {
      if (!have_dims) fail(path, "no DIMENSIONS before POINT_DATA");
      if (w.size() != 2) fail(path, "line " + std::to_string(lines.number()) + ": POINT_DATA needs a count");
      const std::int64_t n = integer(w[1], "POINT_DATA");
      if (n < 0 || std::uint64_t(n) != d.samples) {
        fail(path, "line " + std::to_string(lines.number()) + ": POINT_DATA " + w[1] + " does not match DIMENSIONS (" +
                       std::to_string(d.samples) + " points)");
      }
      break;
    } else if (key == "field" || key == "cell_data") {
      fail(path, "line " + std::to_string(lines.number()) + ": " + w[0] + " before the point data is not supported");
    } else {
      fail(path, "line " + std::to_string(lines.number()) + ": unexpected " + shown(w[0]));
    }
  }

  if (!lines.next(line)) fail(path, "no SCALARS after POINT_DATA");
  w = words(line);
  const std::string attribute = lower(w[0]);
  const std::string at = "line " + std::to_string(lines.number()) + ": ";
  if (attribute == "color_scalars") {
    // VTK's writers store one-component uint8 scalars so: bytes, or text
    // values in [0, 1] that VTK's reader scales back to 0..255.
    if (w.size() != 3) fail(path, at + "COLOR_SCALARS needs a name and a component count");
    d.name = w[1];
    d.type = "unsigned_char";
    d.color = true;
    if (w[2] != "1") fail(path, at + "COLOR_SCALARS " + shown(d.name) + " has " + w[2] + " components (one expected)");
    d.data_offset = lines.offset();
    return d;
  }
  if (attribute != "scalars") fail(path, at + "the first point data is " + shown(w[0]) + ", expected SCALARS");
  if (w.size() < 3 || w.size() > 4) fail(path, at + "SCALARS needs a name and a type");
  d.name = w[1];
  d.type = lower(w[2]);
  if (scalar_bytes(d.type) == 0) fail(path, at + "SCALARS type " + shown(w[2]) + " is not supported");
  if (w.size() == 4 && w[3] != "1") fail(path, at + "SCALARS " + shown(d.name) + " has " + w[3] + " components (one expected)");
  if (!lines.next(line)) fail(path, "no LOOKUP_TABLE after SCALARS");
  w = words(line);
  if (lower(w[0]) != "lookup_table") fail(path, "line " + std::to_string(lines.number()) + ": expected LOOKUP_TABLE, found " + shown(w[0]));
  d.data_offset = lines.offset();
  return d;
}

}  // namespace

DenseVolume read_vtk_legacy_image(const fs::path& path, VolumeInfo& info) {
  info = {};
  info.format = "VTK legacy";
  info.files = {path};
  const std::uint64_t file_size = regular_file_size(path, path);
  if (file_size == 0) fail(path, "empty file");
  const Declared d = scan_header(path);
  const std::size_t value_size = scalar_bytes(d.type);
  const std::uint64_t available = file_size - d.data_offset;
  const std::string declared =
      std::to_string(d.dims[0]) + " x " + std::to_string(d.dims[1]) + " x " + std::to_string(d.dims[2]) + " " + d.type;
  if (d.binary && available < d.samples * value_size) {
    fail(path, "expected " + std::to_string(d.samples * value_size) + " bytes of data (" + declared + "), found " +
                   std::to_string(available));
  }
  if (!d.binary && available < 2 * d.samples - 1) {
    fail(path, "the text data is " + std::to_string(available) + " bytes, too short for " + declared + " values");
  }
  if (!d.binary) {
    // VTK's reader wraps text values out of the type's range (300 as
    // unsigned_char is 44) without a word.
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(d.data_offset));
    require_text_samples(in, d.samples, d.color ? TextSampleType::unit_interval : text_type(d.type),
                         d.color ? std::string("COLOR_SCALARS") : d.type, '\0', path, "");
  }

  VtkReadGuard guard(path);
  auto reader = vtkSmartPointer<vtkStructuredPointsReader>::New();
  guard.watch(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  guard.throw_if_failed("vtkStructuredPointsReader");
  vtkStructuredPoints* image = reader->GetOutput();
  vtkDataArray* array = image ? image->GetPointData()->GetScalars() : nullptr;
  int dims[3] = {0, 0, 0};
  if (image) image->GetDimensions(dims);
  if (!array || std::uint64_t(dims[0]) != d.dims[0] || std::uint64_t(dims[1]) != d.dims[1] ||
      std::uint64_t(dims[2]) != d.dims[2] || array->GetNumberOfComponents() != 1 ||
      std::uint64_t(array->GetNumberOfTuples()) != d.samples || vtk_sample_bytes(array->GetDataType()) != value_size) {
    fail(path, "VTK's vtkStructuredPointsReader did not read the " + declared + " samples the header declares");
  }
  info.sample_type = vtk_sample_type_name(array->GetDataType());
  GridGeometry g = vtk_image_geometry(image, path, info.notes);
  DenseVolume volume = allocate_volume(g, path);
  copy_to_float(array, 0, volume.size(), volume.data());
  info.notes.push_back("point data scalars " + shown(d.name));
  for (const std::string& w : guard.warnings()) info.notes.push_back("VTK: " + w);
  return volume;
}

}  // namespace isomesh::detail
