// MetaImage (.mha, .mhd) headers: this project reads and checks the text
// header (ITK's MetaIO format: "Key = Value" lines ending with
// ElementDataFile) and the data's size against it (metaimage_reader.cpp
// has VTK decode the samples). A file of its own, without VTK, so that the
// slab reader (slab_reader.cpp), which the front end links, can read
// MetaImage files in slabs.
#include "volume_formats.h"

#include "header_checks.h"
#include "index_axes.h"
#include "volume_file.h"

#include <algorithm>
#include <bit>
#include <array>
#include <cctype>
#include <charconv>
#include <limits>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace isomesh::detail {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxLine = 64 * 1024;
constexpr std::size_t kMaxHeader = 1024 * 1024;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
  return out;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

struct Field {
  std::string key;  // as written
  std::string value;
  std::size_t line = 0;
};

struct Header {
  std::map<std::string, Field> fields;  // lower-case key -> field
  std::uint64_t bytes = 0;              // through the ElementDataFile line: where LOCAL data starts

  const Field* find(std::initializer_list<const char*> names) const {
    for (const char* n : names) {
      const auto it = fields.find(n);
      if (it != fields.end()) return &it->second;
    }
    return nullptr;
  }
};

std::string where(const Field& f) { return "line " + std::to_string(f.line) + ": " + f.key + ": "; }

Header read_header(const fs::path& path, std::uint64_t file_size) {
  if (file_size == 0) fail(path, "empty file");
  std::ifstream in(path, std::ios::binary);
  Header h;
  std::string line;
  std::size_t number = 0;
  std::streambuf* buffer = in.rdbuf();
  for (;;) {
    line.clear();
    bool ended = false;
    for (;;) {
      const int c = buffer->sbumpc();
      if (c == std::char_traits<char>::eof()) break;
      if (++h.bytes > kMaxHeader) fail(path, "header longer than 1 MiB (no ElementDataFile line ends it)");
      if (c == '\n') {
        ended = true;
        break;
      }
      if (line.size() >= kMaxLine) {
        if (number == 0) fail(path, "not a MetaImage file (no 'Key = Value' header)");
        fail(path, "header line " + std::to_string(number + 1) + " is longer than 64 KiB");
      }
      line += char(c);
    }
    if (!ended && line.empty()) break;
    ++number;
    const std::string_view text = trim(line);
    if (text.empty()) continue;
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos) {
      if (number == 1 || h.fields.empty()) fail(path, "not a MetaImage file (no 'Key = Value' header)");
      fail(path, "header line " + std::to_string(number) + " is not 'Key = Value': " + shown(text));
    }
    const std::string key(trim(text.substr(0, eq)));
    const std::string value(trim(text.substr(eq + 1)));
    if (key.empty() || key.find(' ') != std::string::npos) {
      if (h.fields.empty()) fail(path, "not a MetaImage file (no 'Key = Value' header)");
      fail(path, "header line " + std::to_string(number) + " is not 'Key = Value': " + shown(text));
    }
    h.fields[lower(key)] = {key, value, number};
    if (lower(key) == "elementdatafile") return h;  // the last header line: data follows
    if (!ended) break;
  }
  if (h.fields.empty()) fail(path, "not a MetaImage file (no 'Key = Value' header)");
  fail(path, "no ElementDataFile line (the header's last line, naming the data)");
}

std::optional<std::int64_t> parse_integer(std::string_view s) {
  std::int64_t v = 0;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::vector<double> numbers(const fs::path& path, const Field& f, std::size_t count) {
  return finite_numbers(f.value, count, path, "line " + std::to_string(f.line) + ": " + f.key);
}

bool boolean(const fs::path& path, const Field& f) {
  const std::string v = lower(f.value);
  if (v == "true" || v == "1") return true;
  if (v == "false" || v == "0") return false;
  fail(path, where(f) + "expected True or False, found " + shown(f.value));
}

struct ElementType {
  const char* name;
  const char* sample_type;
  std::size_t bytes;
};

const ElementType* element_type(const fs::path& path, const Field& f) {
  static const ElementType known[] = {
      {"MET_CHAR", "int8", 1},    {"MET_UCHAR", "uint8", 1},  {"MET_SHORT", "int16", 2},     {"MET_USHORT", "uint16", 2},
      {"MET_INT", "int32", 4},    {"MET_UINT", "uint32", 4},  {"MET_FLOAT", "float32", 4},   {"MET_DOUBLE", "float64", 8},
  };
  for (const ElementType& t : known) {
    if (f.value == t.name) return &t;
  }
  // MetaIO's MET_LONG holds 4 bytes but VTK's reader allocates a C long (8
  // here) for it; 64-bit and vector types VTK's reader refuses.
  static const char* unsupported[] = {"MET_LONG", "MET_ULONG", "MET_LONG_LONG", "MET_ULONG_LONG", "MET_ASCII_CHAR",
                                      "MET_STRING", "MET_FLOAT_MATRIX"};
  for (const char* u : unsupported) {
    if (f.value == u) fail(path, where(f) + f.value + " is not supported");
  }
  if (f.value.size() > 6 && f.value.substr(f.value.size() - 6) == "_ARRAY") {
    fail(path, where(f) + f.value + " is not supported (one scalar per sample)");
  }
  fail(path, where(f) + "unknown element type " + shown(f.value));
}

}  // namespace

MetaImageLayout read_metaimage_layout(const fs::path& path, VolumeInfo& info, bool count_compressed) {
  info = {};
  info.format = "MetaImage";
  info.files = {path};
  const std::uint64_t file_size = regular_file_size(path, path);
  const Header h = read_header(path, file_size);
  auto require = [&](std::initializer_list<const char*> names, const char* shown) -> const Field& {
    const Field* f = h.find(names);
    if (!f) fail(path, std::string("missing field ") + shown);
    return *f;
  };

  if (const Field* f = h.find({"objecttype"}); f && lower(f->value) != "image") {
    fail(path, where(*f) + "expected Image, found " + shown(f->value));
  }
  const Field& ndims_field = require({"ndims"}, "NDims");
  const auto ndims = parse_integer(ndims_field.value);
  if (!ndims || *ndims < 1 || *ndims > 16) fail(path, where(ndims_field) + "bad value " + shown(ndims_field.value));
  if (*ndims != 2 && *ndims != 3) fail(path, where(ndims_field) + std::to_string(*ndims) + " dimensions are not supported (2 or 3)");
  const auto n = std::size_t(*ndims);

  // Sizes.
  const Field& dims_field = require({"dimsize"}, "DimSize");
  const auto dim_words = words(dims_field.value);
  if (dim_words.size() != n) {
    fail(path, where(dims_field) + "expected " + std::to_string(n) + " sizes, found " + std::to_string(dim_words.size()));
  }
  std::array<std::uint64_t, 3> dims{1, 1, 1};
  for (std::size_t a = 0; a < n; ++a) {
    const auto v = parse_integer(dim_words[a]);
    if (!v || *v < 0) fail(path, where(dims_field) + "bad size " + shown(dim_words[a]));
    if (*v > std::numeric_limits<int>::max()) fail(path, where(dims_field) + "size " + shown(dim_words[a]) + " is too large");
    dims[a] = std::uint64_t(*v);
  }
  const std::uint64_t samples = checked_sample_count(dims, path, "DimSize");

  const Field& type_field = require({"elementtype"}, "ElementType");
  const ElementType* type = element_type(path, type_field);
  info.sample_type = type->sample_type;
  const std::uint64_t data_bytes = samples * type->bytes;

  if (const Field* f = h.find({"elementnumberofchannels"})) {
    const auto c = parse_integer(f->value);
    if (!c || *c < 1) fail(path, where(*f) + "bad value " + shown(f->value));
    if (*c != 1) fail(path, where(*f) + std::to_string(*c) + " channels are not supported (one scalar per sample)");
  }
  if (const Field* f = h.find({"binarydata"}); f && !boolean(path, *f)) {
    fail(path, where(*f) + "text (ASCII) data is not supported");
  }
  // Byte order: VTK's reader swaps; a value other than True or False is refused here.
  bool msb = false;
  if (const Field* f = h.find({"binarydatabyteordermsb", "elementbyteordermsb"})) msb = boolean(path, *f);
  bool compressed = false;
  if (const Field* f = h.find({"compresseddata"})) compressed = boolean(path, *f);
  std::optional<std::uint64_t> compressed_size;
  if (const Field* f = h.find({"compresseddatasize"}); f && compressed) {
    const auto v = parse_integer(f->value);
    if (!v || *v < 0) fail(path, where(*f) + "bad value " + shown(f->value));
    if (*v > 0) compressed_size = std::uint64_t(*v);  // 0: unknown, to the end of the file
  }

  // Geometry: Offset (alias Origin, Position), ElementSpacing (or ElementSize),
  // TransformMatrix (alias Rotation, Orientation): row r is the direction of
  // index axis r, as ITK reads it.
  GridGeometry g;
  g.dims = {Index(dims[0]), Index(dims[1]), Index(dims[2])};
  if (const Field* f = h.find({"elementspacing", "elementsize"})) {
    const auto s = numbers(path, *f, n);
    for (std::size_t a = 0; a < n; ++a) {
      if (!(s[a] > 0.0)) fail(path, where(*f) + "spacing " + std::to_string(s[a]) + " on axis " + std::to_string(a) + " is not positive");
      g.spacing[int(a)] = s[a];
    }
  }
  if (const Field* f = h.find({"offset", "origin", "position"})) {
    const auto o = numbers(path, *f, n);
    for (std::size_t a = 0; a < n; ++a) g.origin[int(a)] = o[a];
  }
  if (const Field* f = h.find({"transformmatrix", "rotation", "orientation"})) {
    const auto m = numbers(path, *f, n * n);
    std::array<Vec3, 3> directions{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
    for (std::size_t r = 0; r < n; ++r) {
      directions[r] = Vec3(0.0);
      for (std::size_t c = 0; c < n; ++c) directions[r][int(c)] = m[r * n + c];
    }
    // Colinear rows make a flat grid: refused, not meshed.
    require_regular_axes(directions, path, "line " + std::to_string(f->line) + ": " + f->key);
    const IndexAxes axes = index_axes_from_directions(directions);
    if (axes.orthogonal) {
      g.axes = axes.axes;
    } else {
      info.notes.push_back(f->key + " is not orthogonal (sheared): orientation dropped; world positions differ from the file's");
    }
  }
  if (const Field* f = h.find({"anatomicalorientation"}); f && f->value.find('?') == std::string::npos) {
    info.notes.push_back("anatomical orientation " + f->value);
    // ITK writes this field, and its MetaImage world is LPS+ (the format has
    // no field for the world frame itself); VTK's writer leaves it out.
    info.file_frame = "LPS";
  }
  if (const Field* f = h.find({"modality"})) {
    if (f->value == "MET_MOD_CT") info.modality = "CT";
    if (f->value == "MET_MOD_MR") info.modality = "MR";
  }
  if (const Field* f = h.find({"elementtointensityfunctionslope"})) info.rescale_slope = numbers(path, *f, 1)[0];
  if (const Field* f = h.find({"elementtointensityfunctionoffset"})) info.rescale_intercept = numbers(path, *f, 1)[0];

  // The data: attached (LOCAL) or a detached file; multi-file lists are refused.
  const Field& data_field = *h.find({"elementdatafile"});
  const std::string data_name = data_field.value;
  const auto data_words = words(data_name);
  if (data_name.empty()) fail(path, where(data_field) + "empty");
  if (data_words[0] == "LIST" || (data_name.find('%') != std::string::npos && data_words.size() >= 3)) {
    fail(path, where(data_field) + "multi-file data is not supported");
  }
  std::int64_t header_size = 0;
  if (const Field* f = h.find({"headersize"})) {
    const auto v = parse_integer(f->value);
    if (!v || *v < -1) fail(path, where(*f) + "bad value " + shown(f->value));
    header_size = *v;
  }
  fs::path data_path = path;
  std::uint64_t data_offset = h.bytes;
  std::uint64_t available = file_size - h.bytes;
  std::string what;  // message prefix for the data file
  if (lower(data_name) != "local") {
    const fs::path p(data_name);
    data_path = p.is_absolute() ? p : path.parent_path() / p;
    what = "data file " + data_path.string() + ": ";
    available = regular_file_size(data_path, path, what);
    data_offset = 0;
    info.files.push_back(data_path);
  }
  if (header_size != 0 && lower(data_name) == "local") {
    fail(path, "HeaderSize with LOCAL data is not supported (it skips bytes of a detached data file)");
  }
  if (header_size == -1) {
    if (compressed) fail(path, "HeaderSize -1 needs uncompressed data");
    if (available < data_bytes) {
      fail(path, what + "expected " + std::to_string(data_bytes) + " bytes of data, found " + std::to_string(available));
    }
    data_offset += available - data_bytes;
    available = data_bytes;
  } else if (header_size > 0) {
    if (std::uint64_t(header_size) > available) {
      fail(path, what + "HeaderSize " + std::to_string(header_size) + " runs past the end of the data (" +
                     std::to_string(available) + " bytes)");
    }
    data_offset += std::uint64_t(header_size);
    available -= std::uint64_t(header_size);
  }

  if (!compressed) {
    if (lower(data_name) == "local" && available > data_bytes) {
      // Attached data starts right after the ElementDataFile line, so more
      // bytes than the header declares mean that the two disagree about
      // where the data starts (a header line after ElementDataFile is read
      // as samples).
      const std::string next = read_file_bytes(path, data_offset, std::size_t(std::min<std::uint64_t>(available, 256)), path);
      const std::string_view line = trim(std::string_view(next).substr(0, next.find('\n')));
      const std::size_t eq = line.find('=');
      const std::string_view key = trim(line.substr(0, eq == std::string_view::npos ? 0 : eq));
      const bool header_line = eq != std::string_view::npos && !key.empty() && key.find(' ') == std::string_view::npos &&
                               std::all_of(key.begin(), key.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)); });
      require_exact_size(available, data_bytes, path,
                         "expected " + std::to_string(data_bytes) + " bytes of LOCAL data (" + std::to_string(dims[0]) + " x " +
                             std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " " + type->name + ") after line " +
                             std::to_string(data_field.line) + " (ElementDataFile), found " + std::to_string(available) +
                             (header_line ? "; it starts with a header line after ElementDataFile, which must be the last: " +
                                                shown(line)
                                          : ""));
    }
    if (available < data_bytes) {
      fail(path, what + "expected " + std::to_string(data_bytes) + " bytes of data (" + std::to_string(dims[0]) + " x " +
                     std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " " + type->name + "), found " +
                     std::to_string(available));
    }
    if (available > data_bytes) info.notes.push_back(std::to_string(available - data_bytes) + " bytes after the data ignored");
  } else {
    if (!compressed_size && lower(data_name) == "local") {
      // MetaIO then takes the rest of the file for the stream and fails to inflate it.
      fail(path, "compressed LOCAL data without CompressedDataSize is not supported (VTK's reader cannot find its end)");
    }
    if (compressed_size && *compressed_size > available) {
      fail(path, what + "CompressedDataSize " + std::to_string(*compressed_size) + " is more than the " +
                     std::to_string(available) + " bytes there");
    }
    // Counted here for VTK, which reads cut-short data as zeros; the slab
    // reader finds a short stream itself, without a pass of its own.
    const InflateResult r = count_compressed ? inflate_count(data_path, data_offset, compressed_size.value_or(available),
                                                             data_bytes + 1, path, what)
                                             : InflateResult{data_bytes, true};
    if (r.bytes < data_bytes) {
      fail(path, what + "compressed data holds " + std::to_string(r.bytes) + " bytes, expected " +
                     std::to_string(data_bytes) + (r.complete ? "" : " (cut short)"));
    }
  }

  MetaImageLayout L;
  L.geometry = g;
  L.dims = dims;
  L.samples = samples;
  L.type_name = type->name;
  L.sample_type = type->sample_type;
  L.type_bytes = type->bytes;
  L.data_path = data_path;
  L.data_offset = data_offset;
  L.compressed = compressed;
  L.msb = msb;
  return L;
}

std::optional<SamplePlace> metaimage_sample_place(const fs::path& path, VolumeInfo& info) {
  const MetaImageLayout L = read_metaimage_layout(path, info, false);
  const std::optional<RawSampleType> type = raw_sample_type_from_name(L.sample_type);
  if (!type) return std::nullopt;
  SamplePlace place;
  place.file = L.data_path;
  place.offset = L.data_offset;
  place.gzip = L.compressed;  // a zlib stream
  place.type = *type;
  place.swap = L.type_bytes > 1 && L.msb != (std::endian::native == std::endian::big);
  place.slope = info.rescale_slope;
  place.intercept = info.rescale_intercept;
  place.geometry = L.geometry;
  if (place.slope != 1.0 || place.intercept != 0.0)
    info.notes.push_back("values scaled by ElementToIntensityFunction: " + std::to_string(place.slope) + " * stored + " +
                         std::to_string(place.intercept));
  return place;
}

}  // namespace isomesh::detail
