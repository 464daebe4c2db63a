// JSON scene files: parsing, validation with messages that name the key, and
// construction of the field tree. The format is documented in scene.h.
#include "isomesh/core/error.h"
#include "isomesh/field/bias_gain.h"
#include "isomesh/field/csg.h"
#include "isomesh/field/displace.h"
#include "isomesh/field/hypertexture.h"
#include "isomesh/field/noise_field.h"
#include "isomesh/field/scene.h"
#include "isomesh/field/shapes.h"
#include "isomesh/field/transform.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <numbers>
#include <optional>
#include <sstream>

namespace isomesh {

namespace {

using json = nlohmann::json;

constexpr int kMaxDepth = 100;
// Arrays and objects nested in the text. nlohmann's parser recurses once per
// level, and 87 000 levels overflow the stack; a valid scene (fields nested
// kMaxDepth deep, two or three levels each) stays far below this.
constexpr std::size_t kMaxJsonNesting = 512;

// A short, one-line rendering of a JSON value for messages.
std::string show(const json& j) {
  std::string s = j.dump(-1, ' ', false, json::error_handler_t::replace);
  if (s.size() > 40) s = s.substr(0, 37) + "...";
  return s;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// " (did you mean 'x'?)" when one known name is close to the given one.
std::string suggestion(const std::string& given, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = 3;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(given, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string child_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

class Parser;

// One JSON object being read: checks its keys against the allowed ones and
// reads typed values with messages naming "<source>: <path>.<key>".
class ObjectReader {
 public:
  ObjectReader(const Parser& parser, const json& j, std::string path, const std::string& what,
               const std::vector<std::string>& allowed);

  const json* find(const std::string& key) const {
    const auto it = j_.find(key);
    return it == j_.end() ? nullptr : &*it;
  }
  const json& require(const std::string& key) const;
  std::string path(const std::string& key) const { return child_path(path_, key); }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  double number(const std::string& key, double fallback) const;
  double positive(const std::string& key, double fallback) const;
  double non_negative(const std::string& key, double fallback) const;
  double open_unit(const std::string& key, double fallback) const;  // in (0, 1)
  double required_number(const std::string& key) const;
  int integer(const std::string& key, int fallback, int lo, int hi) const;
  std::uint64_t seed(const std::string& key) const;
  bool boolean(const std::string& key, bool fallback) const;
  Vec3 vec3(const std::string& key, const Vec3& fallback, bool required = false) const;
  Vec3 positive_vec3(const std::string& key, const Vec3& fallback) const;
  std::string string(const std::string& key) const;

 private:
  double as_number(const std::string& key, const json& v, const char* expected) const;

  const Parser& parser_;
  const json& j_;
  std::string path_;
  std::string what_;
};

class Parser {
 public:
  Parser(std::string source, double iso) : source_(std::move(source)), iso_(iso) {}

  [[noreturn]] void fail(const std::string& path, const std::string& problem) const {
    throw InputError(source_ + ": " + (path.empty() ? "" : path + ": ") + problem);
  }
  double iso() const { return iso_; }

  FieldPtr field(const json& j, const std::string& path, int depth) const;
  NoiseField noise(const json& j, const std::string& path) const;

 private:
  const std::string source_;
  const double iso_;
};

ObjectReader::ObjectReader(const Parser& parser, const json& j, std::string path, const std::string& what,
                           const std::vector<std::string>& allowed)
    : parser_(parser), j_(j), path_(std::move(path)), what_(what) {
  if (!j.is_object()) parser_.fail(path_, "expected a JSON object for " + what + ", got " + show(j));
  for (const auto& item : j.items()) {
    if (std::find(allowed.begin(), allowed.end(), item.key()) == allowed.end())
      parser_.fail(this->path(item.key()), "unknown key for " + what + suggestion(item.key(), allowed) +
                                               " (known: " + join(allowed) + ")");
  }
}

const json& ObjectReader::require(const std::string& key) const {
  const json* v = find(key);
  if (!v) parser_.fail(path(key), "missing required key for " + what_);
  return *v;
}

void ObjectReader::fail(const std::string& key, const std::string& problem) const {
  parser_.fail(path(key), problem);
}

double ObjectReader::as_number(const std::string& key, const json& v, const char* expected) const {
  if (!v.is_number()) fail(key, std::string("expected ") + expected + ", got " + show(v));
  return v.get<double>();
}

double ObjectReader::number(const std::string& key, double fallback) const {
  const json* v = find(key);
  return v ? as_number(key, *v, "a number") : fallback;
}

double ObjectReader::required_number(const std::string& key) const {
  return as_number(key, require(key), "a number");
}

double ObjectReader::positive(const std::string& key, double fallback) const {
  const json* v = find(key);
  if (!v) return fallback;
  const double x = as_number(key, *v, "a positive number");
  if (!(x > 0.0)) fail(key, "expected a positive number, got " + show(*v));
  return x;
}

double ObjectReader::non_negative(const std::string& key, double fallback) const {
  const json* v = find(key);
  if (!v) return fallback;
  const double x = as_number(key, *v, "a number >= 0");
  if (!(x >= 0.0)) fail(key, "expected a number >= 0, got " + show(*v));
  return x;
}

double ObjectReader::open_unit(const std::string& key, double fallback) const {
  const json* v = find(key);
  if (!v) return fallback;
  const double x = as_number(key, *v, "a number in (0, 1)");
  if (!(x > 0.0 && x < 1.0)) fail(key, "expected a number in (0, 1), got " + show(*v));
  return x;
}

int ObjectReader::integer(const std::string& key, int fallback, int lo, int hi) const {
  const json* v = find(key);
  if (!v) return fallback;
  const std::string expected = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (!v->is_number_integer()) fail(key, "expected " + expected + ", got " + show(*v));
  const auto x = v->get<std::int64_t>();
  if (v->is_number_unsigned() && v->get<std::uint64_t>() > std::uint64_t(hi)) fail(key, "expected " + expected + ", got " + show(*v));
  if (x < lo || x > hi) fail(key, "expected " + expected + ", got " + show(*v));
  return static_cast<int>(x);
}

std::uint64_t ObjectReader::seed(const std::string& key) const {
  const json* v = find(key);
  if (!v) return 0;
  if (v->is_number_unsigned()) return v->get<std::uint64_t>();
  fail(key, "expected an integer >= 0, got " + show(*v));
}

bool ObjectReader::boolean(const std::string& key, bool fallback) const {
  const json* v = find(key);
  if (!v) return fallback;
  if (!v->is_boolean()) fail(key, "expected true or false, got " + show(*v));
  return v->get<bool>();
}

Vec3 ObjectReader::vec3(const std::string& key, const Vec3& fallback, bool required) const {
  const json* v = required ? &require(key) : find(key);
  if (!v) return fallback;
  if (!v->is_array() || v->size() != 3 || !(*v)[0].is_number() || !(*v)[1].is_number() || !(*v)[2].is_number())
    fail(key, "expected an array of 3 numbers, got " + show(*v));
  return {(*v)[0].get<double>(), (*v)[1].get<double>(), (*v)[2].get<double>()};
}

Vec3 ObjectReader::positive_vec3(const std::string& key, const Vec3& fallback) const {
  const json* v = find(key);
  if (!v) return fallback;
  const Vec3 x = vec3(key, fallback);
  if (!(x.x > 0.0 && x.y > 0.0 && x.z > 0.0)) fail(key, "expected 3 positive numbers, got " + show(*v));
  return x;
}

std::string ObjectReader::string(const std::string& key) const {
  const json* v = find(key);
  if (!v) return {};
  if (!v->is_string()) fail(key, "expected a string, got " + show(*v));
  return v->get<std::string>();
}

// ---- field types -------------------------------------------------------------

using Builder = FieldPtr (*)(const Parser&, const ObjectReader&, int depth);

struct FieldType {
  const char* name;
  std::vector<std::string> keys;  // besides "type"
  Builder build;
};

const std::vector<std::string> kNoiseTypes = {"noise", "fbm", "turbulence"};

FieldPtr build_sphere(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<SphereField>(r.vec3("center", Vec3(0.0)), r.positive("radius", 0.5));
}

FieldPtr build_torus(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<TorusField>(r.vec3("center", Vec3(0.0)), r.positive("major_radius", 0.5),
                                      r.positive("minor_radius", 0.2));
}

FieldPtr build_box(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<BoxField>(r.vec3("center", Vec3(0.0)), r.positive_vec3("half_extents", Vec3(0.5)));
}

FieldPtr build_gyroid(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<GyroidField>(r.vec3("center", Vec3(0.0)), r.positive("size", 2.0),
                                       r.positive("cells", 2.0));
}

FieldPtr build_marschner_lobb(const Parser& p, const ObjectReader& r, int) {
  return std::make_shared<MarschnerLobbField>(r.positive("fm", 6.0), r.non_negative("alpha", 0.25),
                                              r.number("iso", p.iso()));
}

FieldPtr build_double_torus(const Parser&, const ObjectReader& r, int) {
  return make_double_torus(r.vec3("center", Vec3(0.0)), r.number("offset", 0.25),
                           r.positive("major_radius", 0.3), r.positive("minor_radius", 0.1));
}

NoiseField build_noise_of(NoiseKind kind, const ObjectReader& r) {
  const int octaves = kind == NoiseKind::perlin ? 1 : r.integer("octaves", 4, 1, 30);
  return NoiseField(kind, r.seed("seed"), r.positive("frequency", 1.0), octaves);
}

FieldPtr build_noise(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<NoiseField>(build_noise_of(NoiseKind::perlin, r));
}
FieldPtr build_fbm(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<NoiseField>(build_noise_of(NoiseKind::fbm, r));
}
FieldPtr build_turbulence(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<NoiseField>(build_noise_of(NoiseKind::turbulence, r));
}

FieldPtr build_displace(const Parser& p, const ObjectReader& r, int depth) {
  FieldPtr base = p.field(r.require("base"), r.path("base"), depth + 1);
  const NoiseField noise = p.noise(r.require("noise"), r.path("noise"));
  const double amplitude = r.number("amplitude", 0.1);
  if (!is_finite_box(base->bounds())) r.fail("base", "the base of a displacement must be bounded");
  return std::make_shared<DisplaceField>(std::move(base), noise, amplitude);
}

FieldPtr build_hypertexture(const Parser& p, const ObjectReader& r, int) {
  const Vec3 center = r.vec3("center", Vec3(0.0));
  const double inner = r.non_negative("inner_radius", 0.3);
  const double outer = r.positive("outer_radius", 1.0);
  if (!(outer > inner))
    r.fail("outer_radius", "expected outer_radius > inner_radius (" + show(json(inner)) + "), got " + show(json(outer)));
  const NoiseField noise = p.noise(r.require("noise"), r.path("noise"));
  return std::make_shared<HypertextureField>(center, inner, outer, noise, r.number("amplitude", 0.5),
                                             r.open_unit("bias", 0.5), r.open_unit("gain", 0.5));
}

FieldPtr build_fire(const Parser&, const ObjectReader& r, int) {
  return std::make_shared<FireField>(r.vec3("center", Vec3(0.0)), r.positive("radius", 1.0), r.seed("seed"),
                                     r.positive("frequency", 2.0), r.integer("octaves", 5, 1, 30),
                                     r.non_negative("amplitude", 1.0));
}

FieldPtr build_bias_gain(const Parser& p, const ObjectReader& r, int depth) {
  FieldPtr child = p.field(r.require("child"), r.path("child"), depth + 1);
  return std::make_shared<BiasGainField>(std::move(child), r.open_unit("bias", 0.5), r.open_unit("gain", 0.5));
}

std::vector<FieldPtr> build_children(const Parser& p, const ObjectReader& r, int depth) {
  const json& list = r.require("children");
  if (!list.is_array() || list.empty()) r.fail("children", "expected a non-empty array of fields, got " + show(list));
  std::vector<FieldPtr> children;
  for (std::size_t i = 0; i < list.size(); ++i)
    children.push_back(p.field(list[i], r.path("children") + "[" + std::to_string(i) + "]", depth + 1));
  return children;
}

FieldPtr build_union(const Parser& p, const ObjectReader& r, int depth) {
  return std::make_shared<UnionField>(build_children(p, r, depth));
}

FieldPtr build_intersection(const Parser& p, const ObjectReader& r, int depth) {
  auto field = std::make_shared<IntersectionField>(build_children(p, r, depth));
  if (field->bounds().empty()) r.fail("children", "the intersection is empty: the children's bounds do not overlap");
  return field;
}

FieldPtr build_difference(const Parser& p, const ObjectReader& r, int depth) {
  FieldPtr a = p.field(r.require("a"), r.path("a"), depth + 1);
  FieldPtr b = p.field(r.require("b"), r.path("b"), depth + 1);
  return std::make_shared<DifferenceField>(std::move(a), std::move(b), r.number("threshold", p.iso()));
}

FieldPtr build_translate(const Parser& p, const ObjectReader& r, int depth) {
  const Vec3 offset = r.vec3("offset", Vec3(0.0), true);
  return std::make_shared<TranslateField>(p.field(r.require("child"), r.path("child"), depth + 1), offset);
}

FieldPtr build_scale(const Parser& p, const ObjectReader& r, int depth) {
  r.require("factor");
  const double factor = r.positive("factor", 1.0);
  const bool scale_values = r.boolean("scale_values", true);
  return std::make_shared<ScaleField>(p.field(r.require("child"), r.path("child"), depth + 1), factor,
                                      scale_values);
}

FieldPtr build_rotate(const Parser& p, const ObjectReader& r, int depth) {
  const Vec3 axis = r.vec3("axis", Vec3(0.0), true);
  if (!(glm::length(axis) > 0.0)) r.fail("axis", "expected a non-zero axis, got " + show(r.require("axis")));
  const double degrees = r.required_number("degrees");
  return std::make_shared<RotateField>(p.field(r.require("child"), r.path("child"), depth + 1), axis,
                                       degrees * std::numbers::pi / 180.0);
}

const std::vector<FieldType>& field_types() {
  static const std::vector<FieldType> types = {
      {"sphere", {"center", "radius"}, build_sphere},
      {"torus", {"center", "major_radius", "minor_radius"}, build_torus},
      {"box", {"center", "half_extents"}, build_box},
      {"gyroid", {"center", "size", "cells"}, build_gyroid},
      {"marschner-lobb", {"fm", "alpha", "iso"}, build_marschner_lobb},
      {"double-torus", {"center", "offset", "major_radius", "minor_radius"}, build_double_torus},
      {"noise", {"seed", "frequency"}, build_noise},
      {"fbm", {"seed", "frequency", "octaves"}, build_fbm},
      {"turbulence", {"seed", "frequency", "octaves"}, build_turbulence},
      {"displace", {"base", "noise", "amplitude"}, build_displace},
      {"hypertexture",
       {"center", "inner_radius", "outer_radius", "noise", "amplitude", "bias", "gain"},
       build_hypertexture},
      {"fire", {"center", "radius", "seed", "frequency", "octaves", "amplitude"}, build_fire},
      {"bias-gain", {"child", "bias", "gain"}, build_bias_gain},
      {"union", {"children"}, build_union},
      {"intersection", {"children"}, build_intersection},
      {"difference", {"a", "b", "threshold"}, build_difference},
      {"translate", {"offset", "child"}, build_translate},
      {"scale", {"factor", "scale_values", "child"}, build_scale},
      {"rotate", {"axis", "degrees", "child"}, build_rotate},
  };
  return types;
}

std::vector<std::string> field_type_names() {
  std::vector<std::string> names;
  for (const auto& t : field_types()) names.emplace_back(t.name);
  return names;
}

// The "type" of a field object, checked against `known`.
std::string type_of(const Parser& p, const json& j, const std::string& path, const std::vector<std::string>& known,
                    const char* what) {
  if (!j.is_object()) p.fail(path, std::string("expected a JSON object for ") + what + ", got " + show(j));
  const auto it = j.find("type");
  if (it == j.end()) p.fail(child_path(path, "type"), std::string("missing required key (known: ") + join(known) + ")");
  if (!it->is_string()) p.fail(child_path(path, "type"), "expected a string, got " + show(*it));
  const std::string type = it->get<std::string>();
  if (std::find(known.begin(), known.end(), type) == known.end())
    p.fail(child_path(path, "type"), std::string("unknown ") + what + " type '" + type + "'" +
                                         suggestion(type, known) + " (known: " + join(known) + ")");
  return type;
}

FieldPtr Parser::field(const json& j, const std::string& path, int depth) const {
  if (depth > kMaxDepth) fail(path, "fields nested deeper than " + std::to_string(kMaxDepth));
  const std::string type = type_of(*this, j, path, field_type_names(), "field");
  for (const auto& t : field_types()) {
    if (type != t.name) continue;
    std::vector<std::string> allowed = t.keys;
    allowed.insert(allowed.begin(), "type");
    const ObjectReader reader(*this, j, path, std::string("a ") + t.name, allowed);
    return t.build(*this, reader, depth);
  }
  fail(path, "internal error: no builder for '" + type + "'");
}

NoiseField Parser::noise(const json& j, const std::string& path) const {
  const std::string type = type_of(*this, j, path, kNoiseTypes, "noise");
  const NoiseKind kind = type == "noise" ? NoiseKind::perlin : type == "fbm" ? NoiseKind::fbm : NoiseKind::turbulence;
  std::vector<std::string> allowed = {"type", "seed", "frequency"};
  if (kind != NoiseKind::perlin) allowed.push_back("octaves");
  const ObjectReader reader(*this, j, path, "a " + type, allowed);
  return build_noise_of(kind, reader);
}

// 1-based line and column of the byte at offset `byte` (0-based) of `text`.
std::pair<std::size_t, std::size_t> line_column(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte; ++i) {
    if (text[i] == '\n') ++line, column = 1;
    else ++column;
  }
  return {line, column};
}

// The offset of the first '[' or '{' that opens level kMaxJsonNesting + 1
// (outside strings), if any: checked before nlohmann's recursive parser sees
// the text. Malformed text is left for the parser to report.
std::optional<std::size_t> too_deep(const std::string& text) {
  std::size_t depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonNesting) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::nullopt;
}

}  // namespace

Scene parse_scene_json(const std::string& text, const std::string& source_name) {
  if (const auto at = too_deep(text)) {
    const auto [line, column] = line_column(text, *at);
    throw InputError(source_name + ": line " + std::to_string(line) + ", column " + std::to_string(column) +
                     ": arrays and objects nested deeper than " + std::to_string(kMaxJsonNesting) +
                     " levels (the limit for scene files)");
  }
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    // e.byte counts the bytes read, the offending one included.
    const auto [line, column] = line_column(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    what = pos == std::string::npos ? "syntax error: " + what : what.substr(pos);
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    throw InputError(source_name + ": line " + std::to_string(line) + ", column " + std::to_string(column) + ": " +
                     what);
  } catch (const json::exception& e) {
    // The parser's other errors, e.g. a number beyond double's range
    // (out_of_range 406): one line, without nlohmann's "[json.exception...]".
    std::string what = e.what();
    if (const auto end = what.find("] "); what.rfind("[json.exception", 0) == 0 && end != std::string::npos)
      what = what.substr(end + 2);
    if (what.size() > 120) what = what.substr(0, 120) + "...";
    for (char& c : what)
      if (static_cast<unsigned char>(c) < 32) c = ' ';
    throw InputError(source_name + ": " + what);
  }

  const Parser top(source_name, 0.0);
  const ObjectReader scene_reader(top, root, "", "a scene", {"name", "description", "iso", "field", "bounds"});
  const double iso = scene_reader.number("iso", 0.0);
  const Parser parser(source_name, iso);

  Scene scene;
  scene.name = scene_reader.string("name");
  if (scene.name.empty()) scene.name = source_name;
  scene.description = scene_reader.string("description");
  scene.iso = iso;
  scene.field = parser.field(scene_reader.require("field"), "field", 0);
  if (const json* b = scene_reader.find("bounds")) {
    if (!b->is_array() || b->size() != 2)
      top.fail("bounds", "expected [[x0, y0, z0], [x1, y1, z1]], got " + show(*b));
    auto corner = [&](std::size_t i) {
      const json& c = (*b)[i];
      if (!c.is_array() || c.size() != 3 || !c[0].is_number() || !c[1].is_number() || !c[2].is_number())
        top.fail("bounds[" + std::to_string(i) + "]", "expected an array of 3 numbers, got " + show(c));
      return Vec3(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
    };
    scene.bounds = {corner(0), corner(1)};
    if (!(scene.bounds.lo.x < scene.bounds.hi.x && scene.bounds.lo.y < scene.bounds.hi.y &&
          scene.bounds.lo.z < scene.bounds.hi.z))
      top.fail("bounds", "expected the first corner below the second on every axis, got " + show(*b));
  } else {
    scene.bounds = scene.field->bounds();
    if (!is_finite_box(scene.bounds))
      top.fail("field", scene.bounds.empty() ? "the field is empty (its bounds are empty)"
                                             : "the field is unbounded (noise fills all space): give \"bounds\"");
  }
  if (scene.description.empty()) scene.description = "scene file " + source_name;
  return scene;
}

Scene load_scene_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(name + ": is a directory, not a scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const bool exists = std::filesystem::exists(path, ec);
    throw InputError(name + (exists ? ": cannot read the file" : ": no such file"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(name + ": error while reading the file");
  return parse_scene_json(text.str(), name);
}

}  // namespace isomesh
