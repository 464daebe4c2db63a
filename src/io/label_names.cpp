#include "isomesh/io/label_names.h"

#include "isomesh/core/error.h"
#include "isomesh/io/volume_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string_view>
#include <system_error>

namespace fs = std::filesystem;

namespace isomesh {

namespace {

// A label table is a few kilobytes; this bound keeps a wrong file (a volume
// passed as --names) from being read whole.
constexpr std::uintmax_t kMaxTableBytes = std::uintmax_t(16) << 20;
constexpr std::size_t kMaxNrrdHeader = std::size_t(1) << 20;
constexpr std::size_t kLutBytes = 768;

[[noreturn]] void fail(const fs::path& file, const std::string& problem) {
  throw InputError(file.string() + ": " + problem);
}

[[noreturn]] void fail_line(const fs::path& file, std::size_t line, const std::string& problem) {
  throw InputError(file.string() + ":" + std::to_string(line) + ": " + problem);
}

// The text shown for a field in a message: quoted, cut short.
std::string shown(std::string_view text) {
  constexpr std::size_t kMax = 40;
  std::string out = "\"";
  out += text.substr(0, kMax);
  if (text.size() > kMax) out += "...";
  out += '"';
  return out;
}

std::ifstream open_binary(const fs::path& file) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) fail(file, "is a directory");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(file, "cannot open (" + std::generic_category().message(errno ? errno : ENOENT) + ")");
  return in;
}

// The whole file, at most `limit` bytes (more: "too large").
std::string read_all(const fs::path& file, std::uintmax_t limit, const char* what) {
  std::ifstream in = open_binary(file);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) fail(file, "cannot read the file size (" + ec.message() + ")");
  if (size > limit) fail(file, "too large for " + std::string(what) + " (" + std::to_string(size) + " bytes)");
  std::string bytes(std::size_t(size), '\0');
  in.read(bytes.data(), std::streamsize(bytes.size()));
  if (std::size_t(in.gcount()) != bytes.size()) fail(file, "cannot read the file (it changed while reading?)");
  return bytes;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// Integers as written: an optional sign and digits, nothing else.
enum class IntParse { ok, not_integer, out_of_range };

IntParse parse_int(std::string_view s, std::int64_t& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return IntParse::not_integer;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (end != s.data() + s.size()) return IntParse::not_integer;
  if (ec == std::errc::result_out_of_range) return IntParse::out_of_range;
  if (ec != std::errc()) return IntParse::not_integer;
  return IntParse::ok;
}

// Whether a first field is meant as a number at all (a header's "Value" or
// "#No." is not; "1.5" and "-x2" are, and are then reported as bad values).
bool looks_numeric(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  if (!s.empty() && s.front() == '.') s.remove_prefix(1);
  return !s.empty() && s.front() >= '0' && s.front() <= '9';
}

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(out);
}

std::optional<std::uint8_t> color_channel(std::string_view s) {
  std::int64_t v = 0;
  if (parse_int(s, v) != IntParse::ok || v < 0 || v > 255) return std::nullopt;
  return std::uint8_t(v);
}

struct TableField {
  std::string_view text;
  bool quoted = false;
};

// Splits a line at spaces and tabs; "..." is one field (quotes dropped).
// Returns false for an unterminated quote.
bool split_fields(std::string_view line, std::vector<TableField>& fields) {
  fields.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    if (is_blank(line[i])) {
      ++i;
      continue;
    }
    if (line[i] == '"') {
      const std::size_t close = line.find('"', i + 1);
      if (close == std::string_view::npos) return false;
      fields.push_back({line.substr(i + 1, close - i - 1), true});
      i = close + 1;
      continue;
    }
    std::size_t end = i;
    while (end < line.size() && !is_blank(line[end])) ++end;
    fields.push_back({line.substr(i, end - i), false});
    i = end;
  }
  return true;
}

// Three colour channels at fields[first..first+2], if all are integers 0..255.
std::optional<std::array<std::uint8_t, 3>> color_at(const std::vector<TableField>& fields, std::size_t first) {
  if (first + 3 > fields.size()) return std::nullopt;
  std::array<std::uint8_t, 3> rgb{};
  for (std::size_t c = 0; c < 3; ++c) {
    if (fields[first + c].quoted) return std::nullopt;
    const auto channel = color_channel(fields[first + c].text);
    if (!channel) return std::nullopt;
    rgb[c] = *channel;
  }
  return rgb;
}

std::string to_lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

bool regular_file_exists(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

LabelNames read_label_names(const fs::path& file) {
  const std::string text = read_all(file, kMaxTableBytes, "a label table");
  if (text.empty()) fail(file, "empty file (no labels)");
  if (text.find('\0') != std::string::npos) fail(file, "not a text table (it holds binary bytes)");

  std::string_view rest(text);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);  // UTF-8 byte-order mark

  LabelNames names;
  std::map<std::int32_t, std::size_t> first_line;  // for "listed twice" messages
  std::vector<TableField> fields;
  bool seen_content = false;
  for (std::size_t number = 1; !rest.empty(); ++number) {
    const std::size_t newline = rest.find('\n');
    const std::string_view line = trim(rest.substr(0, newline));
    rest.remove_prefix(newline == std::string_view::npos ? rest.size() : newline + 1);
    if (line.empty() || line.front() == '#') continue;
    if (!split_fields(line, fields)) fail_line(file, number, "unterminated quote");

    const bool first = !seen_content;
    seen_content = true;
    if (first && (fields[0].quoted || !looks_numeric(fields[0].text))) continue;  // a header line

    std::int64_t value = 0;
    const IntParse parsed = fields[0].quoted ? IntParse::not_integer : parse_int(fields[0].text, value);
    if (parsed == IntParse::not_integer) fail_line(file, number, "label value " + shown(fields[0].text) + " is not an integer");
    if (parsed == IntParse::out_of_range || value < std::numeric_limits<std::int32_t>::min() ||
        value > std::numeric_limits<std::int32_t>::max())
      fail_line(file, number, "label value " + std::string(fields[0].text) + " is out of range (32-bit integers)");
    const auto label = std::int32_t(value);
    if (fields.size() < 2) fail_line(file, number, "label " + std::to_string(label) + " has no name");

    // The name is the second field, unless that is a number and a quoted
    // field follows (ITK-SNAP: the colour first, the quoted name last).
    std::size_t name_at = 1;
    std::int64_t number_after = 0;
    if (!fields[1].quoted && parse_int(fields[1].text, number_after) == IntParse::ok)
      for (std::size_t f = 2; f < fields.size(); ++f)
        if (fields[f].quoted) {
          name_at = f;
          break;
        }
    LabelStyle style;
    style.name = std::string(fields[name_at].text);
    if (trim(style.name).empty()) fail_line(file, number, "label " + std::to_string(label) + " has an empty name");
    if (name_at == 1)
      style.color = color_at(fields, 2);
    else if (name_at >= 4)
      style.color = color_at(fields, 1);

    const auto [it, inserted] = first_line.emplace(label, number);
    if (!inserted)
      fail_line(file, number, "label " + std::to_string(label) + " is listed twice (first on line " +
                                  std::to_string(it->second) + ")");
    names.emplace(label, std::move(style));
  }
  if (names.empty()) fail(file, "no labels in the table");
  return names;
}

void read_mricron_lut(const fs::path& file, LabelNames& names) {
  const std::string bytes = read_all(file, std::uintmax_t(1) << 20, "an MRIcron colour table");
  if (bytes.size() != kLutBytes)
    fail(file, "not an MRIcron colour table (" + std::to_string(kLutBytes) + " bytes expected, " +
                   std::to_string(bytes.size()) + " found)");
  // Planar: the 256 reds, then the greens, then the blues (checked on
  // mricron-data's aal.nii.lut: so read, the left and right halves of each
  // AAL region share a colour; read as RGB triples they do not).
  auto rgb = [&](int v) {
    return std::array<std::uint8_t, 3>{std::uint8_t(bytes[std::size_t(v)]), std::uint8_t(bytes[std::size_t(256 + v)]),
                                       std::uint8_t(bytes[std::size_t(512 + v)])};
  };
  if (names.empty()) {
    for (int v = 0; v < 256; ++v) names[v].color = rgb(v);
    return;
  }
  for (auto& [label, style] : names)
    if (label >= 0 && label < 256) style.color = rgb(label);
}

LabelNames segment_names_from_nrrd(const std::map<std::string, std::string>& fields, const std::string& source) {
  struct Segment {
    const std::string* name = nullptr;
    const std::string* color = nullptr;
    const std::string* label_value = nullptr;
    const std::string* layer = nullptr;
  };
  // Numbered in the file's order (Segment0_, Segment1_, ..., Segment10_).
  std::map<std::int64_t, Segment> segments;
  for (const auto& [key, value] : fields) {
    constexpr std::string_view prefix = "Segment";
    const std::string_view k(key);
    if (k.substr(0, prefix.size()) != prefix) continue;
    const std::size_t underscore = k.find('_', prefix.size());
    if (underscore == std::string_view::npos || underscore == prefix.size()) continue;
    std::int64_t n = 0;
    const std::string_view digits = k.substr(prefix.size(), underscore - prefix.size());
    if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) ||
        parse_int(digits, n) != IntParse::ok)
      continue;  // "Segmentation_MasterRepresentation" and the like
    const std::string_view attribute = k.substr(underscore + 1);
    Segment& s = segments[n];
    if (attribute == "Name")
      s.name = &value;
    else if (attribute == "Color")
      s.color = &value;
    else if (attribute == "LabelValue")
      s.label_value = &value;
    else if (attribute == "Layer")
      s.layer = &value;
    // ID, Extent, Tags, NameAutoGenerated, ColorAutoGenerated: not needed here.
  }

  LabelNames names;
  std::map<std::int32_t, std::int64_t> segment_of;  // label value -> segment number
  for (const auto& [n, s] : segments) {
    const std::string key = "Segment" + std::to_string(n) + "_";
    const std::string who = "segment " + std::to_string(n) + (s.name ? " (" + *s.name + ")" : std::string());
    if (s.layer) {
      std::int64_t layer = 0;
      if (parse_int(trim(*s.layer), layer) != IntParse::ok)
        fail(source, key + "Layer " + shown(*s.layer) + " is not an integer");
      if (layer != 0)
        fail(source, who + " is in layer " + std::to_string(layer) +
                         ": only one layer (0) is supported (segments in other layers overlap those in the first)");
    }
    std::int64_t value = n + 1;  // what the label is when Slicer wrote no LabelValue
    if (s.label_value) {
      const IntParse parsed = parse_int(trim(*s.label_value), value);
      if (parsed == IntParse::not_integer) fail(source, key + "LabelValue " + shown(*s.label_value) + " is not an integer");
      if (parsed == IntParse::out_of_range || value < std::numeric_limits<std::int32_t>::min() ||
          value > std::numeric_limits<std::int32_t>::max())
        fail(source, key + "LabelValue " + shown(*s.label_value) + " is out of range (32-bit integers)");
    }
    const auto label = std::int32_t(value);
    LabelStyle style;
    if (s.name) style.name = *s.name;
    if (s.color) {
      std::array<std::uint8_t, 3> rgb{};
      std::vector<TableField> parts;
      split_fields(*s.color, parts);
      bool ok = parts.size() == 3;
      for (std::size_t c = 0; ok && c < 3; ++c) {
        double x = 0.0;
        ok = !parts[c].quoted && parse_double(parts[c].text, x) && x >= 0.0 && x <= 1.0;
        rgb[c] = std::uint8_t(std::lround(x * 255.0));
      }
      if (!ok) fail(source, key + "Color " + shown(*s.color) + " is not three numbers in [0, 1]");
      style.color = rgb;
    }
    const auto [it, inserted] = segment_of.emplace(label, n);
    if (!inserted) {
      const Segment& other = segments.at(it->second);
      fail(source, "segments " + std::to_string(it->second) + (other.name ? " (" + *other.name + ")" : std::string()) +
                       " and " + std::to_string(n) + (s.name ? " (" + *s.name + ")" : std::string()) +
                       " have the same label value " + std::to_string(label));
    }
    names.emplace(label, std::move(style));
  }
  return names;
}

std::map<std::string, std::string> nrrd_key_values(const fs::path& file) {
  std::ifstream in = open_binary(file);
  std::map<std::string, std::string> out;
  std::string line;
  std::size_t consumed = 0;
  bool first = true;
  // Byte by byte up to the blank line: the data after it (gzip, raw) is not read.
  for (;;) {
    line.clear();
    int c = 0;
    bool any = false;
    while ((c = in.get()) != std::char_traits<char>::eof()) {
      any = true;
      if (++consumed > kMaxNrrdHeader) fail(file, "NRRD header longer than 1 MiB (no blank line ends it)");
      if (c == '\n') break;
      line += char(c);
    }
    if (!any) break;  // end of a detached header (.nhdr)
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (first) {
      if (line.size() != 8 || line.compare(0, 7, "NRRD000") != 0) fail(file, "not an NRRD file (no NRRD magic)");
      first = false;
      continue;
    }
    if (trim(line).empty()) break;
    if (line[0] == '#') continue;
    // A key/value pair's first colon is that of ":="; a field's ("type:
    // uint8", "content: a:=b") comes before any ":=" in its text.
    const std::size_t sep = line.find(':');
    if (sep == std::string::npos || sep + 1 >= line.size() || line[sep + 1] != '=') continue;
    std::string value;
    for (std::size_t i = sep + 2; i < line.size(); ++i) {
      if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == 'n' || line[i + 1] == '\\')) {
        value += line[i + 1] == 'n' ? '\n' : '\\';
        ++i;
      } else {
        value += line[i];
      }
    }
    out[line.substr(0, sep)] = std::move(value);
  }
  if (first) fail(file, "empty file (not an NRRD file)");
  return out;
}

LabelNames names_beside(const fs::path& volume, std::vector<fs::path>* found) {
  if (found) found->clear();
  fs::path v = volume;
  if (v.filename().empty()) v = v.parent_path();  // "series/": a DICOM folder
  const std::string ext = volume_file_extension(v);
  if (ext == ".nrrd" || ext == ".nhdr") {
    LabelNames segments = segment_names_from_nrrd(nrrd_key_values(v), v.string());
    if (!segments.empty()) {
      if (found) found->push_back(v);
      return segments;
    }
  }

  // "aal.nii.gz": "aal.nii" (MRIcron's own naming, the name less .gz) and then "aal".
  const std::string filename = v.filename().string();
  std::vector<std::string> bases;
  const std::string lower = to_lower(filename);
  if (lower.size() > 3 && lower.compare(lower.size() - 3, 3, ".gz") == 0)
    bases.push_back(filename.substr(0, filename.size() - 3));
  else
    bases.push_back(filename);
  if (!ext.empty() && filename.size() > ext.size()) {
    const std::string stem = filename.substr(0, filename.size() - ext.size());
    if (stem != bases.front()) bases.push_back(stem);
  }
  const fs::path folder = v.parent_path();
  auto first_of = [&](const char* suffix) -> std::optional<fs::path> {
    for (const std::string& base : bases) {
      const fs::path candidate = folder / (base + suffix);
      if (regular_file_exists(candidate)) return candidate;
    }
    return std::nullopt;
  };

  LabelNames names;
  if (const auto table = first_of(".txt")) {
    names = read_label_names(*table);
    if (found) found->push_back(*table);
  }
  if (const auto lut = first_of(".lut")) {
    read_mricron_lut(*lut, names);
    if (found) found->push_back(*lut);
  }
  return names;
}

std::string file_name_part(const std::string& name) {
  constexpr std::size_t kMaxBytes = 64;
  std::string out;
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                      c == '_' || c == '.';
    if (keep)
      out += char(c);
    else if (out.empty() || out.back() != '_')
      out += '_';  // a run of other bytes, one '_'
  }
  auto drop_ends = [](std::string& s) {
    const std::size_t begin = s.find_first_not_of("_.");
    if (begin == std::string::npos) {
      s.clear();
      return;
    }
    const std::size_t end = s.find_last_not_of('_');
    s = s.substr(begin, end - begin + 1);
  };
  drop_ends(out);
  if (out.size() > kMaxBytes) {
    out.resize(kMaxBytes);
    drop_ends(out);
  }
  return out.empty() ? std::string("label") : out;
}

std::array<std::uint8_t, 3> palette_color(std::int32_t label) {
  // Hue walks by the golden ratio (neighbours about 137.5 degrees apart);
  // saturation and value follow the plastic-number sequence (R2), so that
  // values whose hues come close (those a Fibonacci number apart) differ in
  // them. Ranges keep every colour clearly coloured: brightness >= 0.6,
  // saturation >= 0.45.
  constexpr double kGolden = 0.6180339887498949;
  constexpr double kPlastic = 1.3247179572447460;
  const double u = double(static_cast<std::uint32_t>(label));
  const double hue = std::fmod(u * kGolden, 1.0) * 6.0;
  const double sat = 0.45 + 0.45 * std::fmod(u / (kPlastic * kPlastic), 1.0);
  const double val = 0.60 + 0.35 * std::fmod(u / kPlastic, 1.0);
  const int sector = std::min(int(hue), 5);
  const double f = hue - sector;
  const double p = val * (1.0 - sat), q = val * (1.0 - sat * f), t = val * (1.0 - sat * (1.0 - f));
  double r = 0, g = 0, b = 0;
  switch (sector) {
    case 0: r = val, g = t, b = p; break;
    case 1: r = q, g = val, b = p; break;
    case 2: r = p, g = val, b = t; break;
    case 3: r = p, g = q, b = val; break;
    case 4: r = t, g = p, b = val; break;
    default: r = val, g = p, b = q; break;
  }
  auto byte = [](double x) { return std::uint8_t(std::lround(std::clamp(x, 0.0, 1.0) * 255.0)); };
  return {byte(r), byte(g), byte(b)};
}

}  // namespace isomesh
