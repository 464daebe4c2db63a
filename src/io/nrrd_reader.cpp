// NRRD reader: an own parser of the header (teem's format definition) and a
// streaming decoder of raw and gzip data into float32.
#include "isomesh/io/nrrd.h"

#include "isomesh/core/error.h"

#include "sample_decoding.h"
#include "volume_file.h"
#include "volume_formats.h"

#include "header_checks.h"
#include "index_axes.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <istream>
#include <limits>
#include <map>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace isomesh {
namespace fs = std::filesystem;
namespace {

constexpr std::size_t kMaxMagicLine = 64;
constexpr std::size_t kMaxLine = 64 * 1024;
constexpr std::size_t kMaxHeader = 1024 * 1024;
constexpr std::uint64_t kMaxSamples = std::uint64_t(1) << 36;
constexpr std::size_t kChunk = std::size_t(1) << 18;

using detail::fail;
using detail::kMaxDeflateRatio;
using detail::shown;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

// Lower case, runs of white space as one space, trimmed: how field names and
// type and encoding names compare.
std::string normalize(std::string_view s) {
  std::string out;
  bool space = false;
  for (char c : trim(s)) {
    if (is_space(c)) {
      space = true;
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += (c >= 'A' && c <= 'Z') ? char(c - 'A' + 'a') : c;
  }
  return out;
}

std::vector<std::string_view> split_words(std::string_view s) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) words.push_back(s.substr(start, i - start));
  }
  return words;
}

std::optional<std::int64_t> parse_integer(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::optional<std::uint64_t> parse_unsigned(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '-') return std::nullopt;
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// A number as teem writes it: decimal, exponent, nan, inf.
std::optional<double> parse_double(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec == std::errc::result_out_of_range) return std::nullopt;
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// "(a, b, c)" with any number of components.
std::optional<std::vector<double>> parse_vector(std::string_view s) {
  s = trim(s);
  if (s.size() < 2 || s.front() != '(' || s.back() != ')') return std::nullopt;
  s = s.substr(1, s.size() - 2);
  std::vector<double> out;
  while (true) {
    const std::size_t comma = s.find(',');
    const auto v = parse_double(s.substr(0, comma));
    if (!v) return std::nullopt;
    out.push_back(*v);
    if (comma == std::string_view::npos) break;
    s.remove_prefix(comma + 1);
  }
  return out;
}

// Space directions: "none" or "(...)" per axis; parentheses may hold spaces.
std::optional<std::vector<std::string_view>> split_vectors(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    if (i == s.size()) break;
    const std::size_t start = i;
    if (s[i] == '(') {
      const std::size_t close = s.find(')', i);
      if (close == std::string_view::npos) return std::nullopt;
      i = close + 1;
    } else {
      while (i < s.size() && !is_space(s[i])) ++i;
    }
    out.push_back(s.substr(start, i - start));
  }
  return out;
}

// ---- types ----------------------------------------------------------------

enum class Scalar { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64 };

struct ScalarType {
  Scalar scalar;
  std::size_t bytes;
  const char* name;  // teem's canonical name
};

std::optional<ScalarType> parse_type(std::string_view value) {
  struct Spelling {
    const char* text;
    ScalarType type;
  };
  static const ScalarType i8{Scalar::int8, 1, "int8"}, u8{Scalar::uint8, 1, "uint8"};
  static const ScalarType i16{Scalar::int16, 2, "int16"}, u16{Scalar::uint16, 2, "uint16"};
  static const ScalarType i32{Scalar::int32, 4, "int32"}, u32{Scalar::uint32, 4, "uint32"};
  static const ScalarType i64{Scalar::int64, 8, "int64"}, u64{Scalar::uint64, 8, "uint64"};
  static const ScalarType f32{Scalar::float32, 4, "float"}, f64{Scalar::float64, 8, "double"};
  static const Spelling spellings[] = {
      {"signed char", i8},
      {"int8", i8},
      {"int8_t", i8},
      {"uchar", u8},
      {"unsigned char", u8},
      {"uint8", u8},
      {"uint8_t", u8},
      {"short", i16},
      {"short int", i16},
      {"signed short", i16},
      {"signed short int", i16},
      {"int16", i16},
      {"int16_t", i16},
      {"ushort", u16},
      {"unsigned short", u16},
      {"unsigned short int", u16},
      {"uint16", u16},
      {"uint16_t", u16},
      {"int", i32},
      {"signed int", i32},
      {"int32", i32},
      {"int32_t", i32},
      {"uint", u32},
      {"unsigned int", u32},
      {"uint32", u32},
      {"uint32_t", u32},
      {"longlong", i64},
      {"long long", i64},
      {"long long int", i64},
      {"signed long long", i64},
      {"signed long long int", i64},
      {"int64", i64},
      {"int64_t", i64},
      {"ulonglong", u64},
      {"unsigned long long", u64},
      {"unsigned long long int", u64},
      {"uint64", u64},
      {"uint64_t", u64},
      {"float", f32},
      {"double", f64},
  };
  const std::string t = normalize(value);
  for (const Spelling& s : spellings) {
    if (t == s.text) return s.type;
  }
  return std::nullopt;
}

// ---- header -----------------------------------------------------------------

struct Field {
  std::string value;
  std::size_t line = 0;
};

struct Header {
  int version = 0;
  std::map<std::string, Field> fields;  // normalized name -> last value given
  bool ended_by_blank_line = false;

  const Field* find(const std::string& name) const {
    const auto it = fields.find(name);
    return it == fields.end() ? nullptr : &it->second;
  }
};

// Reads header lines straight from the stream buffer, so that the data starts
// exactly after the blank line. Bounded: no line longer than kMaxLine, no
// header longer than kMaxHeader, whatever the file holds.
class LineReader {
 public:
  LineReader(std::streambuf* buffer, const fs::path& source) : buffer_(buffer), source_(source) {}

  // False at the end of the input with nothing read.
  bool next(std::string& line, std::size_t max_length) {
    line.clear();
    for (;;) {
      const int c = buffer_->sbumpc();
      if (c == std::char_traits<char>::eof()) {
        if (line.empty()) return false;
        break;
      }
      if (++consumed_ > kMaxHeader) fail(source_, "header longer than 1 MiB (no blank line ends it)");
      if (c == '\n') break;
      if (line.size() >= max_length) {
        if (number_ == 0) fail(source_, "not an NRRD file (no NRRD magic)");
        fail(source_, "header line " + std::to_string(number_ + 1) + " is longer than 64 KiB");
      }
      line += char(c);
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    ++number_;
    return true;
  }
  std::size_t line_number() const { return number_; }

 private:
  std::streambuf* buffer_;
  const fs::path& source_;
  std::size_t consumed_ = 0;
  std::size_t number_ = 0;
};

std::string canonical_field(const std::string& name) {
  static const std::map<std::string, std::string> aliases = {
      {"datafile", "data file"}, {"lineskip", "line skip"}, {"byteskip", "byte skip"},
      {"axismins", "axis mins"}, {"axis min", "axis mins"},
  };
  const auto it = aliases.find(name);
  return it == aliases.end() ? name : it->second;
}

Header read_header(std::istream& in, const fs::path& source) {
  std::streambuf* buffer = in.rdbuf();
  if (!buffer) fail(source, "cannot read");
  LineReader reader(buffer, source);
  Header h;
  std::string line;
  if (!reader.next(line, kMaxMagicLine)) fail(source, "empty file");
  const std::string_view magic = trim(line);
  if (magic.size() == 8 && magic.substr(0, 7) == "NRRD000" && magic[7] >= '1' && magic[7] <= '5') {
    h.version = magic[7] - '0';
  } else if (magic.substr(0, 4) == "NRRD") {
    fail(source, "unsupported NRRD version " + shown(magic) + " (NRRD0001 to NRRD0005)");
  } else {
    fail(source, "not an NRRD file (no NRRD magic)");
  }

  while (reader.next(line, kMaxLine)) {
    if (trim(line).empty()) {
      h.ended_by_blank_line = true;
      break;
    }
    if (line[0] == '#') continue;
    if (line.find(":=") != std::string::npos) continue;  // key/value pair: not ours to interpret
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) {
      fail(source, "header line " + std::to_string(reader.line_number()) + " is not a field: " + shown(line));
    }
    const std::string name = canonical_field(normalize(std::string_view(line).substr(0, colon)));
    const std::string_view value = trim(std::string_view(line).substr(colon + 1));
    if (name == "data file" && (value == "LIST" || value.substr(0, 5) == "LIST ")) {
      // The file names would follow as the rest of the header.
      fail(source, "header line " + std::to_string(reader.line_number()) + ": data file: multi-file data is not supported");
    }
    h.fields[name] = {std::string(value), reader.line_number()};
  }
  return h;
}

// ---- geometry and layout ------------------------------------------------------

struct Layout {
  ScalarType type{Scalar::uint8, 1, "uint8"};
  bool swap = false;
  bool gzip = false;
  Index3 dims{1, 1, 1};
  std::uint64_t samples = 0;
  std::uint64_t bytes = 0;
  std::uint64_t line_skip = 0;
  std::int64_t byte_skip = 0;  // -1: the data is the last `bytes` of the file
  fs::path data_file;          // empty: attached
  GridGeometry geometry;
  NrrdInfo info;
};

std::string field_problem(const Field& f, const std::string& name, const std::string& problem) {
  return "header line " + std::to_string(f.line) + ": " + name + ": " + problem;
}

int space_dimension_of(const std::string& space) {
  static const std::map<std::string, int> known = {
      {"right-anterior-superior", 3}, {"ras", 3}, {"left-anterior-superior", 3}, {"las", 3},
      {"left-posterior-superior", 3}, {"lps", 3}, {"scanner-xyz", 3}, {"3d-right-handed", 3},
      {"3d-left-handed", 3}, {"right-anterior-superior-time", 4}, {"rast", 4},
      {"left-anterior-superior-time", 4}, {"last", 4}, {"left-posterior-superior-time", 4}, {"lpst", 4},
      {"scanner-xyz-time", 4}, {"3d-right-handed-time", 4}, {"3d-left-handed-time", 4},
  };
  const auto it = known.find(normalize(space));
  return it == known.end() ? 0 : it->second;
}

Layout interpret(const Header& h, const fs::path& source) {
  Layout L;
  L.info.version = h.version;
  auto require = [&](const char* name) -> const Field& {
    const Field* f = h.find(name);
    if (!f) fail(source, std::string("missing field '") + name + "'");
    return *f;
  };

  // Type.
  const Field& type_field = require("type");
  if (normalize(type_field.value) == "block") fail(source, field_problem(type_field, "type", "'block' is not supported"));
  const auto type = parse_type(type_field.value);
  if (!type) fail(source, field_problem(type_field, "type", "unknown type " + shown(type_field.value)));
  L.type = *type;
  L.info.type = type->name;

  // Dimension and sizes.
  const Field& dim_field = require("dimension");
  const auto dimension = parse_integer(dim_field.value);
  if (!dimension || *dimension < 1 || *dimension > 16) {
    fail(source, field_problem(dim_field, "dimension", "bad value " + shown(dim_field.value)));
  }
  const int dim = int(*dimension);
  L.info.dimension = dim;
  const Field& sizes_field = require("sizes");
  const auto size_words = split_words(sizes_field.value);
  if (int(size_words.size()) != dim) {
    fail(source, field_problem(sizes_field, "sizes", std::to_string(size_words.size()) + " sizes for dimension " +
                                                         std::to_string(dim)));
  }
  std::vector<std::uint64_t> sizes;
  for (std::size_t a = 0; a < size_words.size(); ++a) {
    const auto s = parse_unsigned(size_words[a]);
    if (!s) fail(source, field_problem(sizes_field, "sizes", "bad size " + shown(size_words[a])));
    if (*s == 0) fail(source, field_problem(sizes_field, "sizes", "axis " + std::to_string(a) + " has size 0"));
    sizes.push_back(*s);
  }
  L.info.sizes = sizes;

  // Which file axes are the volume's x, y, z (-1: none, size 1).
  std::array<int, 3> axis{-1, -1, -1};
  if (dim == 3) {
    axis = {0, 1, 2};
  } else if (dim == 2) {
    axis = {0, 1, -1};
  } else if (dim == 4 && sizes[0] == 1) {
    axis = {1, 2, 3};
  } else if (dim == 4 && sizes[3] == 1) {
    axis = {0, 1, 2};
  } else {
    fail(source, field_problem(dim_field, "dimension",
                               std::to_string(dim) + " is not supported (3, 2, or 4 with a size-1 axis first or last)"));
  }

  std::uint64_t samples = 1;
  for (std::uint64_t s : sizes) {
    if (s > kMaxSamples || samples > kMaxSamples / s) {
      fail(source, field_problem(sizes_field, "sizes", "volume of more than 2^36 samples (" + sizes_field.value + ")"));
    }
    samples *= s;
  }
  L.samples = samples;
  L.bytes = samples * L.type.bytes;  // < 2^39
  for (int i = 0; i < 3; ++i) L.dims[std::size_t(i)] = axis[std::size_t(i)] < 0 ? 1 : Index(sizes[std::size_t(axis[std::size_t(i)])]);

  // Encoding and endianness.
  const Field& enc_field = require("encoding");
  const std::string encoding = normalize(enc_field.value);
  if (encoding == "raw") {
    L.gzip = false;
  } else if (encoding == "gzip" || encoding == "gz") {
    L.gzip = true;
  } else if (encoding == "txt" || encoding == "text" || encoding == "ascii" || encoding == "hex" ||
             encoding == "bz2" || encoding == "bzip2" || encoding == "zrl") {
    fail(source, field_problem(enc_field, "encoding", shown(enc_field.value) + " is not supported (raw and gzip are)"));
  } else {
    fail(source, field_problem(enc_field, "encoding", "unknown encoding " + shown(enc_field.value)));
  }
  L.info.encoding = L.gzip ? "gzip" : "raw";

  std::endian file_endian = std::endian::little;  // assumed when absent, as most writers are little-endian
  if (const Field* f = h.find("endian")) {
    const std::string e = normalize(f->value);
    if (e == "little") {
      file_endian = std::endian::little;
    } else if (e == "big") {
      file_endian = std::endian::big;
    } else {
      fail(source, field_problem(*f, "endian", "unknown endian " + shown(f->value) + " (little or big)"));
    }
  }
  if (L.type.bytes > 1) {
    L.swap = file_endian != std::endian::native;
    L.info.endian = file_endian == std::endian::little ? "little" : "big";
  }

  // Skips and detached data.
  if (const Field* f = h.find("line skip")) {
    const auto v = parse_unsigned(f->value);
    if (!v) fail(source, field_problem(*f, "line skip", "bad value " + shown(f->value)));
    L.line_skip = *v;
  }
  if (const Field* f = h.find("byte skip")) {
    const auto v = parse_integer(f->value);
    if (!v || *v < -1) fail(source, field_problem(*f, "byte skip", "bad value " + shown(f->value)));
    if (*v == -1 && L.gzip) fail(source, field_problem(*f, "byte skip", "-1 needs raw encoding"));
    L.byte_skip = *v;
  }
  if (const Field* f = h.find("data file")) {
    const std::string& v = f->value;
    const auto words = split_words(v);
    const bool list = !words.empty() && words[0] == "LIST";
    const bool pattern = v.find('%') != std::string::npos && words.size() >= 4;
    if (list || pattern) fail(source, field_problem(*f, "data file", "multi-file data is not supported"));
    if (v.empty()) fail(source, field_problem(*f, "data file", "empty"));
    const fs::path p(v);
    L.data_file = p.is_absolute() ? p : source.parent_path() / p;
    L.info.data_file = L.data_file;
  }

  // Geometry. Spacing per volume axis from the space directions (their norms)
  // or the spacings; axes from the directions' unit vectors; origin from the
  // space origin or the axis mins. Sheared directions keep only their
  // lengths, and info.orientation_dropped says so.
  std::array<Vec3, 3> directions{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
  int space_dim = 0;
  if (const Field* f = h.find("space")) {
    L.info.space = f->value;
    space_dim = space_dimension_of(f->value);
  }
  if (const Field* f = h.find("space dimension")) {
    const auto v = parse_integer(f->value);
    if (!v || *v < 1 || *v > 16) fail(source, field_problem(*f, "space dimension", "bad value " + shown(f->value)));
    space_dim = int(*v);
  }
  bool have_directions = false;
  const Field* directions_field = nullptr;  // where the axes came from, for the frame check
  int given_directions = 0;                  // volume axes with a direction in the file (not 'none')
  if (const Field* f = h.find("space directions")) {
    directions_field = f;
    const auto tokens = split_vectors(f->value);
    if (!tokens || int(tokens->size()) != dim) {
      fail(source, field_problem(*f, "space directions", "expected " + std::to_string(dim) + " vectors or 'none'"));
    }
    for (int i = 0; i < 3; ++i) {
      const int a = axis[std::size_t(i)];
      if (a < 0) continue;
      const std::string_view token = (*tokens)[std::size_t(a)];
      if (normalize(token) == "none") continue;  // a non-spatial axis: spacing 1 (or the spacings field)
      const auto v = parse_vector(token);
      if (!v) fail(source, field_problem(*f, "space directions", "bad vector " + shown(token)));
      if (space_dim == 0) space_dim = int(v->size());
      if (int(v->size()) != space_dim) {
        fail(source, field_problem(*f, "space directions", "vector " + shown(token) + " has " +
                                                               std::to_string(v->size()) + " components, expected " +
                                                               std::to_string(space_dim)));
      }
      Vec3 d(0.0);
      for (std::size_t c = 0; c < std::min<std::size_t>(3, v->size()); ++c) d[int(c)] = (*v)[c];
      for (double x : *v) {
        if (!std::isfinite(x)) fail(source, field_problem(*f, "space directions", "vector " + shown(token) + " is not finite"));
      }
      if (glm::length(d) == 0.0) fail(source, field_problem(*f, "space directions", "axis " + std::to_string(a) + " has a zero vector"));
      directions[std::size_t(i)] = d;
      have_directions = true;
      ++given_directions;
    }
  }
  if (const Field* f = h.find("spacings"); f && !have_directions) {
    const auto words = split_words(f->value);
    if (int(words.size()) != dim) {
      fail(source, field_problem(*f, "spacings", std::to_string(words.size()) + " values for dimension " + std::to_string(dim)));
    }
    for (int i = 0; i < 3; ++i) {
      const int a = axis[std::size_t(i)];
      if (a < 0) continue;
      const auto s = parse_double(words[std::size_t(a)]);
      if (!s) fail(source, field_problem(*f, "spacings", "bad value " + shown(words[std::size_t(a)])));
      if (std::isnan(*s)) continue;  // unknown: 1
      if (std::isinf(*s) || *s == 0.0) {
        fail(source, field_problem(*f, "spacings", "axis " + std::to_string(a) + " has spacing " + std::string(words[std::size_t(a)])));
      }
      directions[std::size_t(i)] = Vec3(0.0);
      directions[std::size_t(i)][i] = *s;  // a negative spacing mirrors the axis
    }
  }

  Vec3 origin(0.0);
  if (const Field* f = h.find("space origin"); f && normalize(f->value) != "none") {
    const auto v = parse_vector(f->value);
    if (!v) fail(source, field_problem(*f, "space origin", "bad vector " + shown(f->value)));
    if (space_dim != 0 && int(v->size()) != space_dim) {
      fail(source, field_problem(*f, "space origin", std::to_string(v->size()) + " components, expected " +
                                                         std::to_string(space_dim)));
    }
    for (std::size_t c = 0; c < v->size(); ++c) {
      if (!std::isfinite((*v)[c])) fail(source, field_problem(*f, "space origin", "not finite"));
      if (c < 3) origin[int(c)] = (*v)[c];
    }
  } else if (const Field* m = h.find("axis mins")) {
    const auto words = split_words(m->value);
    if (int(words.size()) == dim) {
      for (int i = 0; i < 3; ++i) {
        const int a = axis[std::size_t(i)];
        if (a < 0) continue;
        const auto v = parse_double(words[std::size_t(a)]);
        if (v && std::isfinite(*v)) origin[i] = *v;
      }
    }
  }

  // Colinear or coplanar directions make a flat grid: refused, not meshed.
  // (With a 'none' axis among the three, its stand-in direction is no
  // statement of the file's.)
  if (directions_field && given_directions == 3) {
    detail::require_regular_axes(directions, source, "header line " + std::to_string(directions_field->line) + ": space directions");
  }
  L.info.directions = directions;
  L.geometry.dims = L.dims;
  L.geometry.origin = origin;
  for (int i = 0; i < 3; ++i) L.geometry.spacing[i] = glm::length(directions[std::size_t(i)]);
  const detail::IndexAxes axes = detail::index_axes_from_directions(directions);
  L.geometry.axes = axes.axes;
  L.info.orientation_dropped = !axes.orthogonal;
  return L;
}

// ---- data -------------------------------------------------------------------

std::uint16_t swap_bytes(std::uint16_t v) { return __builtin_bswap16(v); }
std::uint32_t swap_bytes(std::uint32_t v) { return __builtin_bswap32(v); }
std::uint64_t swap_bytes(std::uint64_t v) { return __builtin_bswap64(v); }

template <std::size_t N>
struct UnsignedOfSize;
template <>
struct UnsignedOfSize<1> {
  using type = std::uint8_t;
};
template <>
struct UnsignedOfSize<2> {
  using type = std::uint16_t;
};
template <>
struct UnsignedOfSize<4> {
  using type = std::uint32_t;
};
template <>
struct UnsignedOfSize<8> {
  using type = std::uint64_t;
};

template <class T>
float to_float(T v) {
  if constexpr (std::is_same_v<T, double>) {
    // Out of float's range: infinity, explicitly (the cast itself would be undefined).
    if (std::isfinite(v) && std::abs(v) > double(std::numeric_limits<float>::max())) {
      return std::signbit(v) ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
    }
  }
  return static_cast<float>(v);
}

template <class T>
void convert(const unsigned char* in, std::size_t count, bool swap, float* out) {
  using U = typename UnsignedOfSize<sizeof(T)>::type;
  if constexpr (std::is_same_v<T, float>) {
    if (!swap) {
      std::memcpy(out, in, count * sizeof(float));
      return;
    }
  }
  for (std::size_t i = 0; i < count; ++i) {
    U u;
    std::memcpy(&u, in + i * sizeof(T), sizeof(T));
    if constexpr (sizeof(T) > 1) {
      if (swap) u = swap_bytes(u);
    }
    T v;
    std::memcpy(&v, &u, sizeof(T));
    out[i] = to_float(v);
  }
}

// Float samples from `count` samples of `type` at p.
void convert_run(const ScalarType& type, bool swap, const unsigned char* p, std::size_t count, float* out) {
  switch (type.scalar) {
    case Scalar::int8: convert<std::int8_t>(p, count, swap, out); break;
    case Scalar::uint8: convert<std::uint8_t>(p, count, swap, out); break;
    case Scalar::int16: convert<std::int16_t>(p, count, swap, out); break;
    case Scalar::uint16: convert<std::uint16_t>(p, count, swap, out); break;
    case Scalar::int32: convert<std::int32_t>(p, count, swap, out); break;
    case Scalar::uint32: convert<std::uint32_t>(p, count, swap, out); break;
    case Scalar::int64: convert<std::int64_t>(p, count, swap, out); break;
    case Scalar::uint64: convert<std::uint64_t>(p, count, swap, out); break;
    case Scalar::float32: convert<float>(p, count, swap, out); break;
    case Scalar::float64: convert<double>(p, count, swap, out); break;
  }
}

// 8- and 16-bit integers are kept at their type (sample_decoding.h).
std::optional<RawSampleType> kept_type(const ScalarType& type) {
  switch (type.scalar) {
    case Scalar::int8: return RawSampleType::int8;
    case Scalar::uint8: return RawSampleType::uint8;
    case Scalar::int16: return RawSampleType::int16;
    case Scalar::uint16: return RawSampleType::uint16;
    default: return std::nullopt;
  }
}

// A stream that fills the volume from the data's bytes: kept types as
// stored, the others decoded into floats.
detail::SampleStream volume_stream(const ScalarType& type, bool swap, SampleVolume& volume, const ProgressCallback& progress) {
  if (!volume.is_float()) return detail::SampleStream(*kept_type(type), swap, 1.0, 0.0, volume, &progress);
  float* out = volume.floats().data();
  return detail::SampleStream(
      type.bytes, volume.size(),
      [type, swap, out](const unsigned char* p, std::size_t count, std::uint64_t first) { convert_run(type, swap, p, count, out + first); },
      &progress);
}

// Bytes from the current position to the end, if the stream can tell.
std::optional<std::uint64_t> remaining_bytes(std::istream& in) {
  const std::streampos here = in.tellg();
  if (here == std::streampos(-1)) {
    in.clear();
    return std::nullopt;
  }
  in.seekg(0, std::ios::end);
  const std::streampos end = in.tellg();
  in.clear();
  in.seekg(here);
  if (end == std::streampos(-1) || end < here || !in) {
    in.clear();
    return std::nullopt;
  }
  return std::uint64_t(end - here);
}

std::string truncated(std::uint64_t expected, std::uint64_t found) {
  return "expected " + std::to_string(expected) + " bytes of data, found " + std::to_string(found);
}

// Sink: takes decoded bytes, returns false once it needs no more.
using Sink = std::function<bool(const unsigned char*, std::size_t)>;

// Inflates gzip (or zlib) data from `in` into `sink` until the sink is
// satisfied or the data ends; concatenated gzip members are read on. Returns
// the number of bytes delivered.
std::uint64_t inflate_into(std::istream& in, const Sink& sink, const fs::path& source) {
  z_stream zs{};
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw std::runtime_error("zlib: inflateInit2 failed");
  struct End {
    z_stream* zs;
    ~End() { inflateEnd(zs); }
  } end{&zs};

  std::vector<unsigned char> input(kChunk), output(kChunk);
  std::uint64_t delivered = 0;
  bool input_ended = false;
  for (;;) {
    if (zs.avail_in == 0 && !input_ended) {
      in.read(reinterpret_cast<char*>(input.data()), std::streamsize(input.size()));
      zs.next_in = input.data();
      zs.avail_in = uInt(in.gcount());
      if (zs.avail_in == 0) input_ended = true;
    }
    if (zs.avail_in == 0 && input_ended) return delivered;  // cut short

    zs.next_out = output.data();
    zs.avail_out = uInt(output.size());
    const int ret = inflate(&zs, Z_NO_FLUSH);
    const std::size_t have = output.size() - zs.avail_out;
    if (ret == Z_DATA_ERROR || ret == Z_NEED_DICT || ret == Z_STREAM_ERROR) {
      fail(source, std::string("corrupt gzip data (") + (zs.msg ? zs.msg : "invalid stream") + ")");
    }
    if (ret == Z_MEM_ERROR) fail(source, "out of memory while inflating gzip data");
    if (have > 0) {
      delivered += have;
      if (!sink(output.data(), have)) return delivered;
    }
    if (ret == Z_STREAM_END) {
      // Another gzip member may follow; if nothing does, the data ends here.
      if (zs.avail_in == 0 && !input_ended) {
        in.read(reinterpret_cast<char*>(input.data()), std::streamsize(input.size()));
        zs.next_in = input.data();
        zs.avail_in = uInt(in.gcount());
        if (zs.avail_in == 0) input_ended = true;
      }
      if (zs.avail_in == 0) return delivered;
      if (inflateReset(&zs) != Z_OK) fail(source, "corrupt gzip data");
    }
    // Z_BUF_ERROR: no progress without more input; the loop reads more or ends.
  }
}

// Copies raw bytes from `in` into `sink`; returns the number delivered.
std::uint64_t read_into(std::istream& in, std::uint64_t limit, const Sink& sink) {
  std::vector<unsigned char> buffer(std::size_t(std::min<std::uint64_t>(kChunk, std::max<std::uint64_t>(limit, 1))));
  std::uint64_t delivered = 0;
  while (delivered < limit) {
    const auto want = std::size_t(std::min<std::uint64_t>(buffer.size(), limit - delivered));
    in.read(reinterpret_cast<char*>(buffer.data()), std::streamsize(want));
    const auto got = std::size_t(in.gcount());
    delivered += got;
    if (got > 0 && !sink(buffer.data(), got)) break;
    if (got < want) break;
  }
  return delivered;
}

SampleVolume allocate(const GridGeometry& geometry, const ScalarType& type, const fs::path& source) {
  if (const std::optional<RawSampleType> kept = kept_type(type)) return detail::allocate_samples(geometry, *kept, 1.0, 0.0, source);
  try {
    return SampleVolume(DenseVolume(geometry, DenseVolume::Uninitialized{}));
  } catch (const std::bad_alloc&) {
    fail(source, "not enough memory for " + std::to_string(geometry.sample_count()) + " samples");
  } catch (const std::length_error&) {
    fail(source, "not enough memory for " + std::to_string(geometry.sample_count()) + " samples");
  }
}

SampleVolume read_data(std::istream& in, const Layout& L, const fs::path& source, const std::string& where,
                       const ProgressCallback& progress) {
  // Line skip (on the bytes as stored, before any decompression).
  if (L.line_skip > 0) {
    std::streambuf* buffer = in.rdbuf();
    for (std::uint64_t lines = 0; lines < L.line_skip;) {
      const int c = buffer->sbumpc();
      if (c == std::char_traits<char>::eof()) {
        fail(source, where + "line skip " + std::to_string(L.line_skip) + " runs past the end of the data");
      }
      if (c == '\n') ++lines;
    }
  }

  // A stream that cannot tell its length is read into memory first (as much
  // as it holds, not as much as the header claims), so that every size below
  // is checked against the data that is there.
  std::optional<std::uint64_t> remaining = remaining_bytes(in);
  std::istringstream buffered;
  std::istream* data = &in;
  if (!remaining) {
    std::string bytes;
    std::vector<char> chunk(kChunk);
    while (in.read(chunk.data(), std::streamsize(chunk.size())) || in.gcount() > 0) {
      bytes.append(chunk.data(), std::size_t(in.gcount()));
    }
    remaining = bytes.size();
    buffered.str(std::move(bytes));
    data = &buffered;
  }

  SampleVolume volume;
  if (!L.gzip) {
    std::uint64_t skip = 0;
    if (L.byte_skip == -1) {
      if (*remaining < L.bytes) fail(source, where + truncated(L.bytes, *remaining));
      skip = *remaining - L.bytes;
    } else {
      skip = std::uint64_t(L.byte_skip);
      if (skip > *remaining) {
        fail(source, where + "byte skip " + std::to_string(skip) + " runs past the end of the data (" +
                         std::to_string(*remaining) + " bytes)");
      }
    }
    if (*remaining - skip < L.bytes) fail(source, where + truncated(L.bytes, *remaining - skip));
    data->seekg(std::streamoff(skip), std::ios::cur);
    if (!*data) fail(source, where + "cannot seek past the byte skip");

    volume = allocate(L.geometry, L.type, source);
    detail::SampleStream decoder = volume_stream(L.type, L.swap, volume, progress);
    const std::uint64_t got = read_into(*data, L.bytes, [&](const unsigned char* p, std::size_t n) {
      decoder.feed(p, n);
      return !decoder.done();
    });
    if (!decoder.done()) fail(source, where + truncated(L.bytes, got));
    return volume;
  }

  // gzip: byte skip applies to the decompressed bytes.
  const auto skip = std::uint64_t(L.byte_skip);
  const std::uint64_t needed = skip + L.bytes;
  if (*remaining < (needed > 1024 ? (needed - 1024) / kMaxDeflateRatio : 0)) {
    // The compressed data cannot hold that much: count what it does hold,
    // without allocating for the header's claim.
    std::uint64_t produced = inflate_into(*data, [&](const unsigned char*, std::size_t) { return true; }, source);
    fail(source, where + truncated(L.bytes, produced > skip ? produced - skip : 0));
  }
  volume = allocate(L.geometry, L.type, source);
  detail::SampleStream decoder = volume_stream(L.type, L.swap, volume, progress);
  std::uint64_t skipped = 0;
  inflate_into(
      *data,
      [&](const unsigned char* p, std::size_t n) {
        if (skipped < skip) {
          const auto k = std::size_t(std::min<std::uint64_t>(n, skip - skipped));
          skipped += k;
          p += k;
          n -= k;
        }
        if (n > 0) decoder.feed(p, n);
        return !decoder.done();
      },
      source);
  if (!decoder.done()) fail(source, where + truncated(L.bytes, decoder.bytes_taken()));
  return volume;
}

std::ifstream open_regular_file(const fs::path& path, const fs::path& source, const std::string& what) {
  (void)detail::regular_file_size(path, source, what);  // exists, regular, readable
  return std::ifstream(path, std::ios::binary);
}

}  // namespace

SampleVolume read_nrrd_samples(std::istream& in, const fs::path& source, NrrdInfo* info, const ProgressCallback& progress) {
  const Header header = read_header(in, source);
  Layout layout = interpret(header, source);
  layout.info.data_bytes = layout.bytes;

  SampleVolume volume;
  if (!layout.data_file.empty()) {
    const std::string where = "data file " + layout.data_file.string() + ": ";
    std::ifstream data = open_regular_file(layout.data_file, source, where);
    volume = read_data(data, layout, source, where, progress);
  } else {
    // Attached data follows the blank line (a header that runs to the end of
    // the input has none, and fails as truncated data).
    volume = read_data(in, layout, source, "", progress);
  }
  if (info) *info = std::move(layout.info);
  return volume;
}

std::optional<detail::SamplePlace> detail::nrrd_sample_place(const fs::path& path, VolumeInfo& info) {
  std::ifstream in = open_regular_file(path, path, "");
  const Header header = read_header(in, path);
  Layout L = interpret(header, path);
  std::optional<RawSampleType> type;
  switch (L.type.scalar) {
    case Scalar::int8: type = RawSampleType::int8; break;
    case Scalar::uint8: type = RawSampleType::uint8; break;
    case Scalar::int16: type = RawSampleType::int16; break;
    case Scalar::uint16: type = RawSampleType::uint16; break;
    case Scalar::int32: type = RawSampleType::int32; break;
    case Scalar::uint32: type = RawSampleType::uint32; break;
    case Scalar::float32: type = RawSampleType::float32; break;
    case Scalar::float64: type = RawSampleType::float64; break;
    case Scalar::int64:
    case Scalar::uint64: break;
  }
  if (!type || L.line_skip > 0) return std::nullopt;
  SamplePlace place;
  place.type = *type;
  place.swap = L.swap;
  place.gzip = L.gzip;
  place.geometry = L.geometry;
  const std::string where = L.data_file.empty() ? "" : "data file " + L.data_file.string() + ": ";
  std::uint64_t start = 0;  // where the data begins in its file
  if (L.data_file.empty()) {
    const std::streampos here = in.tellg();
    if (here == std::streampos(-1)) return std::nullopt;
    start = std::uint64_t(here);
    place.file = path;
  } else {
    place.file = L.data_file;
  }
  const std::uint64_t size = detail::regular_file_size(place.file, path, where);
  if (size < start) fail(path, where + truncated(L.bytes, 0));
  const std::uint64_t remaining = size - start;
  if (!L.gzip) {
    const std::uint64_t skip = L.byte_skip == -1 ? (remaining >= L.bytes ? remaining - L.bytes : 0) : std::uint64_t(L.byte_skip);
    if (skip > remaining) fail(path, where + "byte skip " + std::to_string(skip) + " runs past the end of the data (" +
                                         std::to_string(remaining) + " bytes)");
    if (remaining - skip < L.bytes) fail(path, where + truncated(L.bytes, remaining - skip));
    place.offset = start + skip;
  } else {
    place.offset = start;
    place.skip_inflated = std::uint64_t(L.byte_skip);
  }
  describe_nrrd(L.info, path, info);
  return place;
}

SampleVolume read_nrrd_samples(const fs::path& path, NrrdInfo* info, const ProgressCallback& progress) {
  std::ifstream in = open_regular_file(path, path, "");
  return read_nrrd_samples(in, path, info, progress);
}

DenseVolume read_nrrd(std::istream& in, const fs::path& source, NrrdInfo* info) {
  return read_nrrd_samples(in, source, info).to_dense();
}

DenseVolume read_nrrd(const fs::path& path, NrrdInfo* info) { return read_nrrd_samples(path, info).to_dense(); }

}  // namespace isomesh
