// The INRIMAGE header check that guards CGAL's ImageIO (see inrimage.h).
// What passes here, CGAL's readInrimageHeader reads the same way: fields are
// matched at the line start as CGAL matches them, every value CGAL would
// parse is parsed in full here, and the layout rules CGAL does not check
// (256-byte blocks, line lengths, text only) are checked.
#include "isomesh/io/inrimage.h"

#include "volume_file.h"

#include "isomesh/core/error.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <system_error>

namespace isomesh::detail {
namespace fs = std::filesystem;
namespace {

constexpr std::string_view kMagic = "#INRIMAGE-4#{";
constexpr std::size_t kMaxLine = 255;  // CGAL reads lines into 257 bytes
constexpr std::uint64_t kMaxSamples = std::uint64_t(1) << 36;

std::string_view trim(std::string_view s) {
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

// Values CGAL compares from the '=' on: trailing space (and CR) only.
std::string_view trim_right(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

[[noreturn]] void bad_value(const fs::path& source, std::string_view key, std::string_view value,
                            const std::string& expected) {
  fail(source, std::string(key) + "=" + shown(trim(value)) + ": expected " + expected);
}

std::optional<std::uint64_t> parse_count(std::string_view s) {
  s = trim(s);
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

std::optional<std::int64_t> parse_int(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return v;
}

// Decimal numbers only (no nan, inf or hex: CGAL's stream parse takes none).
std::optional<double> parse_number(std::string_view s) {
  s = trim(s);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return std::nullopt;
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || c == '.' || c == '-' || c == 'e' || c == 'E' || c == '+')) return std::nullopt;
  }
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// CGAL keeps TX..TZ and RX..RZ in floats: zero or a normal float.
bool fits_float(double v) {
  const double a = std::abs(v);
  return a == 0.0 || (a >= double(std::numeric_limits<float>::min()) && a <= double(std::numeric_limits<float>::max()));
}

// The fields CGAL's reader knows, by the prefix it matches them with.
const std::vector<std::string_view>& known_fields() {
  static const std::vector<std::string_view> fields = {"XDIM", "YDIM", "ZDIM", "VDIM", "VX", "VY", "VZ",
                                                       "TYPE", "PIXSIZE", "SCALE", "CPU", "XO", "YO",
                                                       "ZO", "TX", "TY", "TZ", "RX", "RY", "RZ"};
  return fields;
}

bool is_known(std::string_view key) {
  for (std::string_view f : known_fields())
    if (f == key) return true;
  return false;
}

struct Line {
  std::string_view text;  // without the newline
  std::uint64_t end = 0;  // offset just past the newline
  int number = 0;         // 1-based
};

}  // namespace

std::uint64_t InrHeader::sample_count() const {
  return std::uint64_t(dims[0]) * std::uint64_t(dims[1]) * std::uint64_t(dims[2]);
}

std::string InrHeader::sample_type() const {
  const std::string bits = std::to_string(word_bytes * 8);
  switch (kind) {
    case Kind::floating: return "float" + bits;
    case Kind::signed_fixed: return "int" + bits;
    case Kind::unsigned_fixed: break;
  }
  return "uint" + bits;
}

InrHeader parse_inr_header(std::string_view head, const fs::path& source) {
  if (head.empty()) fail(source, "empty file");
  if (head.size() > kInrMaxHeaderBytes) head = head.substr(0, kInrMaxHeaderBytes);

  // Lines, one at a time; the header must end before the bytes given do.
  std::uint64_t pos = 0;
  int number = 0;
  auto next_line = [&]() -> Line {
    const std::size_t nl = head.find('\n', std::size_t(pos));
    if (nl == std::string_view::npos) {
      if (head.size() >= kInrMaxHeaderBytes) fail(source, "header longer than 1 MiB (no '##}' end line)");
      fail(source, "truncated header (no '##}' end line)");
    }
    Line line{head.substr(std::size_t(pos), nl - std::size_t(pos)), nl + 1, ++number};
    pos = nl + 1;
    if (line.text.size() > kMaxLine)
      fail(source, "header line " + std::to_string(line.number) + " is longer than 255 characters");
    for (char c : line.text) {
      const auto u = static_cast<unsigned char>(c);
      if ((u < 32 && c != '\t' && c != '\r') || u == 127)
        fail(source, "header line " + std::to_string(line.number) + " holds a byte that is not text");
    }
    return line;
  };

  if (head.substr(0, 4) != "#INR") fail(source, "not an INRIMAGE file (no '#INRIMAGE-4#{' magic)");
  const Line magic = next_line();
  if (magic.text != kMagic) fail(source, "not an INRIMAGE-4 file: magic line is " + shown(magic.text) + ", expected '#INRIMAGE-4#{'");

  // Fields: up to the first blank or '#' line, as CGAL reads them.
  std::map<std::string, std::string_view, std::less<>> fields;
  Line line = next_line();
  while (!line.text.empty() && line.text.front() != '#') {
    const std::size_t eq = line.text.find('=');
    const std::string where = "header line " + std::to_string(line.number) + ": ";
    if (eq == std::string_view::npos) fail(source, where + "expected KEY=VALUE, got " + shown(line.text));
    const std::string_view key = line.text.substr(0, eq);
    if (!is_known(key) && is_known(trim(key))) fail(source, where + "space around the field name " + shown(key));
    if (is_known(key)) {
      if (!fields.emplace(std::string(key), line.text.substr(eq + 1)).second)
        fail(source, where + std::string(key) + " given twice");
    }
    line = next_line();
  }
  // Comments and blank padding, then "##}" closing the last 256-byte block.
  while (line.text.substr(0, 3) != "##}") {
    if (!line.text.empty() && line.text.front() != '#' && trim(line.text) != "")
      fail(source, "header line " + std::to_string(line.number) + ": " + shown(line.text) +
                       " after the comments (fields come first)");
    line = next_line();
  }
  if (trim(line.text) != "##}") fail(source, "header end line is " + shown(line.text) + ", expected '##}'");
  if (line.end % 256 != 0)
    fail(source, "header ends at byte " + std::to_string(line.end) + ", not at a multiple of 256");

  InrHeader h;
  h.header_bytes = line.end;
  auto field = [&](std::string_view key) -> std::optional<std::string_view> {
    auto it = fields.find(key);
    if (it == fields.end()) return std::nullopt;
    return it->second;
  };

  // Dimensions.
  std::uint64_t samples = 1;
  for (int a = 0; a < 3; ++a) {
    static constexpr std::string_view names[3] = {"XDIM", "YDIM", "ZDIM"};
    const auto v = field(names[a]);
    if (!v) fail(source, "no " + std::string(names[a]) + "= field");
    const auto n = parse_count(*v);
    if (!n || *n == 0) bad_value(source, names[a], *v, "a positive whole number");
    if (*n > kMaxSamples || samples > kMaxSamples / *n)
      fail(source, "XDIM*YDIM*ZDIM exceeds 2^36 samples (" + std::string(names[a]) + "=" +
                       std::string(trim(*v)).substr(0, 40) + ")");
    samples *= *n;
    h.dims[a] = Index(*n);
  }
  if (const auto v = field("VDIM")) {
    const auto n = parse_count(*v);
    if (!n || *n == 0) bad_value(source, "VDIM", *v, "a positive whole number");
    if (*n != 1) fail(source, "VDIM=" + std::to_string(*n) + ": vector images are not supported (one value per voxel)");
  }

  // Word type.
  const auto type = field("TYPE");
  if (!type) fail(source, "no TYPE= field");
  const std::string_view type_name = trim_right(*type);
  if (type_name == "float") h.kind = InrHeader::Kind::floating;
  else if (type_name == "signed fixed") h.kind = InrHeader::Kind::signed_fixed;
  else if (type_name == "unsigned fixed") h.kind = InrHeader::Kind::unsigned_fixed;
  else fail(source, "unknown TYPE " + shown(type_name) + ": expected float, signed fixed or unsigned fixed");

  const auto pixsize = field("PIXSIZE");
  if (!pixsize) fail(source, "no PIXSIZE= field");
  {
    // CGAL reads exactly "<bits> bits" with no leading zeros.
    const std::string_view p = trim_right(*pixsize);
    int bits = 0;
    if (p == "8 bits") bits = 8;
    else if (p == "16 bits") bits = 16;
    else if (p == "32 bits") bits = 32;
    else if (p == "64 bits") bits = 64;
    else bad_value(source, "PIXSIZE", *pixsize, "8 bits, 16 bits, 32 bits or 64 bits");
    if (h.kind == InrHeader::Kind::floating && bits != 32 && bits != 64)
      fail(source, "TYPE=float with PIXSIZE=" + std::to_string(bits) + " bits: float samples are 32 or 64 bits");
    h.word_bytes = bits / 8;
  }
  if (const auto v = field("SCALE")) {
    if (trim(*v) != "2**0") {
      if (h.kind != InrHeader::Kind::floating) fail(source, "SCALE=" + std::string(trim(*v)).substr(0, 40) + ": fixed-point scaling is not supported (only 2**0)");
      h.notes.push_back("SCALE=" + std::string(trim(*v)).substr(0, 40) + " ignored (float samples)");
    }
  }

  const auto cpu = field("CPU");
  if (!cpu) fail(source, "no CPU= field (byte order)");
  const std::string_view cpu_name = trim_right(*cpu);
  if (cpu_name == "decm" || cpu_name == "alpha" || cpu_name == "pc") h.byte_order = ByteOrder::little;
  else if (cpu_name == "sun" || cpu_name == "sgi") h.byte_order = ByteOrder::big;
  else fail(source, "unknown CPU " + shown(cpu_name) + " (byte order): expected decm, alpha, pc, sun or sgi");

  // Geometry.
  static constexpr std::string_view voxel[3] = {"VX", "VY", "VZ"};
  static constexpr std::string_view offset[3] = {"TX", "TY", "TZ"};
  static constexpr std::string_view rotation[3] = {"RX", "RY", "RZ"};
  static constexpr std::string_view centre[3] = {"XO", "YO", "ZO"};
  bool rotated = false, centred = false;
  for (int a = 0; a < 3; ++a) {
    if (const auto v = field(voxel[a])) {
      const auto x = parse_number(*v);
      if (!x || !(*x > 0.0) || !std::isnormal(*x)) bad_value(source, voxel[a], *v, "a positive voxel size");
      h.spacing[a] = *x;
    }
    if (const auto v = field(offset[a])) {
      const auto x = parse_number(*v);
      if (!x || !fits_float(*x)) bad_value(source, offset[a], *v, "a number in float range");
      h.origin[a] = *x;
    }
    if (const auto v = field(rotation[a])) {
      const auto x = parse_number(*v);
      if (!x || !fits_float(*x)) bad_value(source, rotation[a], *v, "a number in float range");
      rotated = rotated || *x != 0.0;
    }
    if (const auto v = field(centre[a])) {
      const auto x = parse_int(*v);
      if (!x || *x < std::numeric_limits<int>::min() || *x > std::numeric_limits<int>::max())
        bad_value(source, centre[a], *v, "a whole number");
      centred = centred || *x != 0;
    }
  }
  if (rotated) h.notes.push_back("RX RY RZ (a rotation) not applied: the grid is read axis-aligned");
  if (centred) h.notes.push_back("XO YO ZO (an image centre in voxels) not applied");
  return h;
}

}  // namespace isomesh::detail
