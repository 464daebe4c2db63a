// VTK XML image data (.vti): this project scans the XML header (the
// VTKFile, ImageData, PointData and DataArray tags), bounds the data it
// declares by the file's size before anything is allocated, and lets VTK's
// vtkXMLImageDataReader read the one array wanted (the point data's active
// scalars, or its first array).
#include "volume_formats.h"

#include "header_checks.h"
#include "volume_file.h"
#include "vtk_image_geometry.h"
#include "vtk_reading.h"

#include <vtkDataArray.h>
#include <vtkDataArraySelection.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>

#include <array>
#include <charconv>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace isomesh::detail {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxScan = std::size_t(16) << 20;  // bytes of XML scanned for the tags

using Attributes = std::map<std::string, std::string>;

// The tag starting at `at` ("<Name ...>"): its attributes. Returns the
// position after the tag, or npos if it does not end within `xml`.
std::size_t parse_tag(std::string_view xml, std::size_t at, Attributes& attributes) {
  attributes.clear();
  std::size_t i = at + 1;
  while (i < xml.size() && xml[i] != ' ' && xml[i] != '>' && xml[i] != '/' && xml[i] != '\n' && xml[i] != '\t' && xml[i] != '\r') ++i;
  for (;;) {
    while (i < xml.size() && (xml[i] == ' ' || xml[i] == '\n' || xml[i] == '\t' || xml[i] == '\r')) ++i;
    if (i >= xml.size()) return std::string_view::npos;
    if (xml[i] == '>') return i + 1;
    if (xml[i] == '/') {
      ++i;
      continue;
    }
    const std::size_t eq = xml.find('=', i);
    if (eq == std::string_view::npos) return std::string_view::npos;
    const std::string name(xml.substr(i, eq - i));
    std::size_t q = eq + 1;
    if (q >= xml.size() || (xml[q] != '"' && xml[q] != '\'')) return std::string_view::npos;
    const std::size_t close = xml.find(xml[q], q + 1);
    if (close == std::string_view::npos) return std::string_view::npos;
    attributes[name] = std::string(xml.substr(q + 1, close - q - 1));
    i = close + 1;
  }
}

// Finds the next "<Name" (followed by a space, '>' or '/') from `from`.
std::size_t find_tag(std::string_view xml, std::string_view name, std::size_t from) {
  for (std::size_t at = xml.find(name, from); at != std::string_view::npos; at = xml.find(name, at + 1)) {
    if (at == 0 || xml[at - 1] != '<') continue;
    const std::size_t end = at + name.size();
    if (end < xml.size() && (xml[end] == ' ' || xml[end] == '>' || xml[end] == '/' || xml[end] == '\n' || xml[end] == '\t' || xml[end] == '\r')) {
      return at - 1;
    }
  }
  return std::string_view::npos;
}

std::vector<std::string> words_of(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

TextSampleType text_type(const std::string& type) {
  static const std::map<std::string, TextSampleType> types = {
      {"Int8", TextSampleType::int8},       {"UInt8", TextSampleType::uint8},     {"Int16", TextSampleType::int16},
      {"UInt16", TextSampleType::uint16},   {"Int32", TextSampleType::int32},     {"UInt32", TextSampleType::uint32},
      {"Int64", TextSampleType::int64},     {"UInt64", TextSampleType::uint64},   {"Float32", TextSampleType::float32},
      {"Float64", TextSampleType::float64},
  };
  return types.at(type);  // value_bytes has refused other types
}

std::size_t value_bytes(const std::string& type) {
  static const std::map<std::string, std::size_t> sizes = {
      {"Int8", 1},  {"UInt8", 1},  {"Int16", 2},   {"UInt16", 2},  {"Int32", 4},
      {"UInt32", 4}, {"Int64", 8}, {"UInt64", 8},  {"Float32", 4}, {"Float64", 8},
  };
  const auto it = sizes.find(type);
  return it == sizes.end() ? 0 : it->second;
}

struct Declared {
  std::array<std::uint64_t, 3> dims{};
  std::uint64_t samples = 0;
  std::string array_name;
  std::string array_type;
  std::string format;      // ascii, binary, appended
  std::string compressor;  // "" or VTK's class name
  bool base64_appended = true;
  bool big_endian = false;
  std::size_t header_size = 4;            // bytes of each size in a data header (header_type)
  std::uint64_t offset = 0;               // the array's offset into the appended data
  std::uint64_t appended_start = 0;       // file offset just after the appended data's '_'; 0: none
  std::uint64_t inline_start = 0;         // file offset just after the chosen DataArray tag
};

Declared scan_header(const fs::path& path, std::uint64_t file_size) {
  std::ifstream in(path, std::ios::binary);
  std::string text(std::size_t(std::min<std::uint64_t>(file_size, kMaxScan)), '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(std::size_t(in.gcount()));
  // The XML part ends where raw appended data starts.
  std::string_view xml(text);
  std::uint64_t appended_start = 0;
  if (const std::size_t appended = xml.find("<AppendedData"); appended != std::string_view::npos) {
    const std::size_t underscore = xml.find('_', appended);
    if (underscore != std::string_view::npos) {
      xml = xml.substr(0, underscore);
      appended_start = underscore + 1;
    }
  }

  Attributes a;
  const std::size_t file_tag = find_tag(xml.substr(0, std::min<std::size_t>(xml.size(), 4096)), "VTKFile", 0);
  if (file_tag == std::string_view::npos) fail(path, "not a VTK XML file (no <VTKFile> element)");
  std::size_t at = parse_tag(xml, file_tag, a);
  if (at == std::string_view::npos) fail(path, "the <VTKFile> element is cut short");
  if (a["type"] != "ImageData") fail(path, "a VTK XML file of type " + shown(a["type"]) + ", not ImageData");
  Declared d;
  d.compressor = a.count("compressor") ? a["compressor"] : "";
  if (!d.compressor.empty() && d.compressor != "vtkZLibDataCompressor" && d.compressor != "vtkLZ4DataCompressor" &&
      d.compressor != "vtkLZMADataCompressor") {
    fail(path, "unknown compressor " + shown(d.compressor));
  }
  if (a.count("byte_order") && a["byte_order"] != "LittleEndian" && a["byte_order"] != "BigEndian") {
    fail(path, "unknown byte_order " + shown(a["byte_order"]) + " (LittleEndian or BigEndian)");
  }
  if (a.count("header_type") && a["header_type"] != "UInt32" && a["header_type"] != "UInt64") {
    fail(path, "unknown header_type " + shown(a["header_type"]) + " (UInt32 or UInt64)");
  }
  d.big_endian = a["byte_order"] == "BigEndian";
  d.header_size = a["header_type"] == "UInt64" ? 8 : 4;

  const std::size_t image_tag = find_tag(xml, "ImageData", at);
  if (image_tag == std::string_view::npos) fail(path, "no <ImageData> element");
  at = parse_tag(xml, image_tag, a);
  if (at == std::string_view::npos) fail(path, "the <ImageData> element is cut short");
  {
    const std::string& extent = a["WholeExtent"];
    std::int64_t e[6];
    std::string_view rest(extent);
    for (int n = 0; n < 6; ++n) {
      while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
      const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), e[n]);
      if (ec != std::errc() || e[n] < std::numeric_limits<int>::min() || e[n] > std::numeric_limits<int>::max()) {
        fail(path, "WholeExtent " + shown(extent) + ": expected 6 integers");
      }
      rest.remove_prefix(std::size_t(end - rest.data()));
    }
    while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
    if (!rest.empty()) fail(path, "WholeExtent " + shown(extent) + ": expected 6 integers");
    for (int n = 0; n < 3; ++n) {
      if (e[2 * n + 1] < e[2 * n]) fail(path, "WholeExtent " + shown(extent) + ": axis " + std::to_string(n) + " is empty");
      d.dims[std::size_t(n)] = std::uint64_t(e[2 * n + 1] - e[2 * n] + 1);
    }
    d.samples = checked_sample_count(d.dims, path, "WholeExtent");
  }
  // The geometry: VTK's parser puts its defaults (spacing 1, origin 0, the
  // identity) in place of a value it cannot read, without a word.
  if (a.count("Spacing")) {
    const auto s = finite_numbers(a["Spacing"], 3, path, "ImageData Spacing");
    for (int n = 0; n < 3; ++n) {
      if (s[std::size_t(n)] == 0.0) fail(path, "ImageData Spacing: axis " + std::to_string(n) + " has spacing 0");
    }
  }
  if (a.count("Origin")) (void)finite_numbers(a["Origin"], 3, path, "ImageData Origin");
  if (a.count("Direction")) {
    const auto m = finite_numbers(a["Direction"], 9, path, "ImageData Direction");
    std::array<Vec3, 3> columns;  // row-major: column c is index axis c's direction
    for (std::size_t c = 0; c < 3; ++c) columns[c] = Vec3(m[c], m[3 + c], m[6 + c]);
    require_regular_axes(columns, path, "ImageData Direction");
  }
  // One piece covering the whole extent: VTK leaves what pieces do not cover
  // unset, without a word.
  const std::string whole = a["WholeExtent"];
  const std::size_t piece_tag = find_tag(xml, "Piece", at);
  if (piece_tag == std::string_view::npos) fail(path, "no <Piece> element");
  if (find_tag(xml, "Piece", piece_tag + 2) != std::string_view::npos) fail(path, "several pieces: only single-piece files are read");
  at = parse_tag(xml, piece_tag, a);
  if (at == std::string_view::npos) fail(path, "the <Piece> element is cut short");
  if (words_of(a["Extent"]) != words_of(whole)) {
    fail(path, "the piece's Extent " + shown(a["Extent"]) + " is not the WholeExtent " + shown(whole));
  }

  const std::size_t point_tag = find_tag(xml, "PointData", at);
  if (point_tag == std::string_view::npos) fail(path, "no point data");
  at = parse_tag(xml, point_tag, a);
  if (at == std::string_view::npos) fail(path, "the <PointData> element is cut short");
  const std::string active = a.count("Scalars") ? a["Scalars"] : "";
  const std::size_t point_end = xml.find("</PointData>", at);
  std::optional<Attributes> chosen;
  for (std::size_t tag = find_tag(xml, "DataArray", at); tag != std::string_view::npos && (point_end == std::string_view::npos || tag < point_end);
       tag = find_tag(xml, "DataArray", tag + 2)) {  // past "<D": the next tag
    Attributes array;
    const std::size_t after = parse_tag(xml, tag, array);
    if (after == std::string_view::npos) break;
    if (!chosen || (!active.empty() && array["Name"] == active && (*chosen)["Name"] != active)) {
      chosen = array;
      d.inline_start = after;
    }
    if (!active.empty() && array["Name"] == active) break;
  }
  if (!chosen) {
    if (point_end == std::string_view::npos && xml.size() == kMaxScan) fail(path, "no point data array in the first 16 MiB");
    fail(path, "no point data array");
  }
  d.array_name = (*chosen)["Name"];
  d.array_type = (*chosen)["type"];
  d.format = (*chosen)["format"];
  const std::string label = "point data array " + shown(d.array_name);
  if (value_bytes(d.array_type) == 0) fail(path, label + ": type " + shown(d.array_type) + " is not supported");
  if (chosen->count("NumberOfComponents")) {
    const std::string& c = (*chosen)["NumberOfComponents"];
    if (c != "1") fail(path, label + " has " + c + " components (one expected)");
  }
  if (d.format != "ascii" && d.format != "binary" && d.format != "appended") fail(path, label + ": unknown format " + shown(d.format));
  if (d.format == "appended") {
    const std::size_t appended = std::string_view(text).find("<AppendedData");
    if (appended == std::string_view::npos || appended_start == 0) fail(path, label + " is appended, but there is no appended data");
    Attributes ad;
    if (parse_tag(text, appended, ad) != std::string_view::npos) d.base64_appended = ad["encoding"] == "base64";
    if (ad.count("encoding") && ad["encoding"] != "base64" && ad["encoding"] != "raw") {
      fail(path, "unknown appended data encoding " + shown(ad["encoding"]) + " (raw or base64)");
    }
    d.appended_start = appended_start;
    const std::string& offset = (*chosen)["offset"];
    const auto [end, ec] = std::from_chars(offset.data(), offset.data() + offset.size(), d.offset);
    if (ec != std::errc() || end != offset.data() + offset.size()) fail(path, label + ": bad offset " + shown(offset));
  }
  return d;
}

// Base64 text to bytes (as many whole quads as `text` holds); nullopt on a
// character outside the alphabet.
std::optional<std::string> base64_decode(std::string_view text) {
  auto value = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  std::string out;
  for (std::size_t q = 0; q + 4 <= text.size(); q += 4) {
    int v[4];
    int pad = 0;
    for (int n = 0; n < 4; ++n) {
      const char c = text[q + std::size_t(n)];
      if (c == '=') {
        v[n] = 0;
        ++pad;
      } else if ((v[n] = value(c)) < 0 || pad > 0) {
        return std::nullopt;
      }
    }
    const std::uint32_t triple = std::uint32_t(v[0]) << 18 | std::uint32_t(v[1]) << 12 | std::uint32_t(v[2]) << 6 | std::uint32_t(v[3]);
    out += char(triple >> 16);
    if (pad < 2) out += char((triple >> 8) & 0xff);
    if (pad < 1) out += char(triple & 0xff);
    if (pad > 0) break;
  }
  return out;
}

// The data's own header (its byte count, or its compressed blocks' sizes) is
// read here and checked against the declared samples and the data there:
// VTK reads a cut or inconsistent appended or inline-binary array as
// garbage without a word (its XML parser does not look past the XML, and
// takes inline base64 as it comes).
struct DataRegion {
  bool base64 = true;
  std::uint64_t available = 0;                                       // bytes, or base64 characters
  std::function<std::string(std::uint64_t, std::size_t)> read;  // bytes [offset, offset + n) of the region
};

void check_data(const fs::path& path, const Declared& d, const DataRegion& region, std::uint64_t bytes, const std::string& label) {
  const std::size_t H = d.header_size;
  const std::uint64_t available = region.available;
  const bool base64 = region.base64;
  std::string raw_header;          // decoded bytes of the header
  std::uint64_t header_chars = 0;  // characters (base64) or bytes (raw) the header takes
  auto header_value = [&](std::size_t index) -> std::uint64_t {
    if (raw_header.size() < (index + 1) * H) fail(path, label + ": its data header is cut short");
    std::uint64_t v = 0;
    for (std::size_t b = 0; b < H; ++b) {
      const auto byte = std::uint64_t(static_cast<unsigned char>(raw_header[index * H + (d.big_endian ? b : H - 1 - b)]));
      v = (v << 8) | byte;
    }
    return v;
  };
  auto load_header = [&](std::size_t count) {
    const std::uint64_t need = count * H;
    header_chars = base64 ? (need + 2) / 3 * 4 : need;
    if (header_chars > available) fail(path, label + ": its data header is cut short");
    if (header_chars > (std::uint64_t(1) << 26)) fail(path, label + ": its data header is too long");
    const std::string text = region.read(0, std::size_t(header_chars));
    if (base64) {
      const auto decoded = base64_decode(text);
      if (!decoded) fail(path, label + ": its data is not base64");
      raw_header = *decoded;
    } else {
      raw_header = text;
    }
  };
  const bool base64_appended = base64;

  if (d.compressor.empty()) {
    if (base64_appended) {
      // One base64 run holds the byte count and the data.
      load_header(1);
      const std::uint64_t count = header_value(0);
      if (count != bytes) {
        fail(path, label + ": its data header says " + std::to_string(count) + " bytes, the extent and type " + std::to_string(bytes));
      }
      const std::uint64_t chars = (H + bytes + 2) / 3 * 4;
      if (chars > available) {
        fail(path, label + ": expected " + std::to_string(chars) + " characters of base64 data, found " + std::to_string(available));
      }
    } else {
      load_header(1);
      const std::uint64_t count = header_value(0);
      if (count != bytes) {
        fail(path, label + ": its data header says " + std::to_string(count) + " bytes, the extent and type " + std::to_string(bytes));
      }
      if (H + bytes > available) {
        fail(path, label + ": expected " + std::to_string(bytes) + " bytes of data, found " + std::to_string(available - H));
      }
    }
    return;
  }
  // Compressed: [blocks, block size, last block size, compressed size of each block].
  load_header(3);
  const std::uint64_t blocks = header_value(0), block_size = header_value(1), last = header_value(2);
  if (blocks > available / H) fail(path, label + ": the appended data header claims " + std::to_string(blocks) + " blocks");
  const std::uint64_t uncompressed =
      blocks == 0 ? 0 : (blocks - 1) * block_size + (last != 0 ? last : block_size);
  if (blocks != 0 && (block_size == 0 || last > block_size || (blocks - 1) > bytes / std::max<std::uint64_t>(block_size, 1))) {
    fail(path, label + ": the compressed block sizes do not add up to the " + std::to_string(bytes) + " bytes declared");
  }
  if (uncompressed != bytes) {
    fail(path, label + ": its compressed blocks hold " + std::to_string(uncompressed) + " bytes, the extent and type " +
                   std::to_string(bytes));
  }
  load_header(3 + std::size_t(blocks));
  std::uint64_t compressed = 0;
  for (std::size_t b = 0; b < blocks; ++b) compressed += header_value(3 + b);  // each <= file size: no overflow
  const std::uint64_t data_chars = base64 ? (compressed + 2) / 3 * 4 : compressed;
  if (header_chars + data_chars > available) {
    fail(path, label + ": expected " + std::to_string(data_chars) + (base64 ? " characters" : " bytes") +
                   " of compressed data, found " + std::to_string(available - header_chars));
  }
}

}  // namespace

DenseVolume read_vtk_xml_image(const fs::path& path, VolumeInfo& info) {
  info = {};
  info.format = "VTK image data";
  info.files = {path};
  const std::uint64_t file_size = regular_file_size(path, path);
  if (file_size == 0) fail(path, "empty file");
  const Declared d = scan_header(path, file_size);
  const std::size_t value_size = value_bytes(d.array_type);
  const std::uint64_t bytes = d.samples * value_size;

  // Bound the declared data by what the file can hold, before VTK allocates
  // for it: every value takes at least a byte of text; raw data its size,
  // base64 4/3 of it; compressed data at most the compressor's best ratio
  // (deflate 1032:1, LZ4 255:1, LZMA taken as 8192:1) of it.
  const std::string declared = std::to_string(d.dims[0]) + " x " + std::to_string(d.dims[1]) + " x " +
                               std::to_string(d.dims[2]) + " " + d.array_type;
  std::uint64_t capacity = 0;
  if (!d.compressor.empty() && d.format != "ascii") {
    const std::uint64_t ratio = d.compressor == "vtkZLibDataCompressor" ? 1032 : d.compressor == "vtkLZ4DataCompressor" ? 255 : 8192;
    capacity = file_size * ratio + 4096;
  } else if (d.format == "ascii") {
    capacity = (file_size / 2 + 1) * value_size;
  } else if (d.format == "binary" || d.base64_appended) {
    capacity = file_size / 4 * 3;
  } else {
    capacity = file_size;
  }
  if (bytes > capacity) {
    fail(path, "the header declares " + declared + " (" + std::to_string(bytes) + " bytes), more than the " +
                   std::to_string(file_size) + "-byte file can hold");
  }

  const std::string label = "point data array " + shown(d.array_name);
  if (d.format == "appended") {
    const std::uint64_t start = d.appended_start + d.offset;
    if (start >= file_size) fail(path, label + ": offset " + std::to_string(d.offset) + " is past the end of the file");
    DataRegion region;
    region.base64 = d.base64_appended;
    region.available = file_size - start;
    region.read = [&](std::uint64_t at, std::size_t n) { return read_file_bytes(path, start + at, n, path); };
    check_data(path, d, region, bytes, label);
  } else if (d.format == "binary") {
    // Inline base64: the characters from the tag to the next '<', white space skipped.
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(d.inline_start));
    std::string prefix;  // the first characters, for the data header
    std::uint64_t count = 0;
    for (int c = in.get(); c != std::char_traits<char>::eof() && c != '<'; c = in.get()) {
      if (c == ' ' || c == '\n' || c == '\r' || c == '\t') continue;
      if (prefix.size() < (std::size_t(1) << 26)) prefix += char(c);
      ++count;
    }
    DataRegion region;
    region.base64 = true;
    region.available = count;
    region.read = [&](std::uint64_t at, std::size_t n) { return prefix.substr(std::size_t(at), n); };
    check_data(path, d, region, bytes, label);
  } else if (d.format == "ascii") {
    // VTK's text parser wraps values out of the type's range (-5 as UInt16
    // is 65531) without a word.
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(d.inline_start));
    require_text_samples(in, d.samples, text_type(d.array_type), d.array_type, '<', path, label + ": ");
  }

  VtkReadGuard guard(path);
  auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
  guard.watch(reader);
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  guard.throw_if_failed("vtkXMLImageDataReader");
  if (!d.array_name.empty()) {
    reader->GetPointDataArraySelection()->DisableAllArrays();
    reader->GetPointDataArraySelection()->EnableArray(d.array_name.c_str());
  }
  reader->GetCellDataArraySelection()->DisableAllArrays();
  reader->Update();
  guard.throw_if_failed("vtkXMLImageDataReader");

  vtkImageData* image = reader->GetOutput();
  vtkDataArray* array = nullptr;
  if (image) {
    array = d.array_name.empty() ? image->GetPointData()->GetArray(0) : image->GetPointData()->GetArray(d.array_name.c_str());
  }
  int dims[3] = {0, 0, 0};
  if (image) image->GetDimensions(dims);
  if (!array || std::uint64_t(dims[0]) != d.dims[0] || std::uint64_t(dims[1]) != d.dims[1] ||
      std::uint64_t(dims[2]) != d.dims[2] || array->GetNumberOfComponents() != 1 ||
      std::uint64_t(array->GetNumberOfTuples()) != d.samples || vtk_sample_bytes(array->GetDataType()) != value_size) {
    fail(path, "VTK's vtkXMLImageDataReader did not read the " + declared + " samples the header declares");
  }
  info.sample_type = vtk_sample_type_name(array->GetDataType());
  GridGeometry g = vtk_image_geometry(image, path, info.notes);
  DenseVolume volume = allocate_volume(g, path);
  copy_to_float(array, 0, volume.size(), volume.data());
  info.notes.push_back("point data array " + shown(d.array_name));
  for (const std::string& w : guard.warnings()) info.notes.push_back("VTK: " + w);
  return volume;
}

}  // namespace isomesh::detail
