#include "isomesh/field/scene.h"

#include "isomesh/core/error.h"
#include "isomesh/field/shapes.h"

#include "field_test_support.h"

#include <filesystem>
#include <fstream>

using namespace isomesh;
using isomesh::test::PointSampler;

namespace {

// Points just outside a box: on its faces pushed out by `gap`, plus farther out.
void expect_outside_beyond_bounds(const Scene& s, const Box3& b, const std::string& what) {
  PointSampler rng(60);
  const double gap = 1e-6 * std::max({b.size().x, b.size().y, b.size().z});
  for (int i = 0; i < 4000; ++i) {
    Vec3 p = rng.in(b);
    const int axis = i % 3;
    const double out = gap + (i % 4 == 0 ? 0.5 * rng.uniform() * b.size()[axis] : 0.0);
    p[axis] = (i / 3) % 2 == 0 ? b.lo[axis] - out : b.hi[axis] + out;
    ASSERT_LT(s.field->value(p), s.iso) << what << " at " << p.x << " " << p.y << " " << p.z;
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_scene_json(text, "scene.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(BuiltinScenes, EveryNameLoads) {
  const auto names = builtin_scene_names();
  ASSERT_GE(names.size(), 9u);
  for (const char* required :
       {"sphere", "torus", "box", "gyroid", "double-torus", "marschner-lobb", "noisy-sphere", "fire", "cloud"})
    EXPECT_TRUE(is_builtin_scene(required)) << required;
  for (const auto& name : names) {
    const Scene s = builtin_scene(name);
    EXPECT_EQ(s.name, name);
    EXPECT_FALSE(s.description.empty());
    EXPECT_EQ(s.description.find('\n'), std::string::npos);
    ASSERT_TRUE(s.field);
    EXPECT_TRUE(is_finite_box(s.bounds)) << name;
    // Something inside: the surface exists within the bounds.
    PointSampler rng(61);
    bool inside = false, outside = false;
    for (int i = 0; i < 20000 && !(inside && outside); ++i) {
      const double v = s.field->value(rng.in(test::grown(s.bounds, 0.1)));
      inside = inside || v >= s.iso;
      outside = outside || v < s.iso;
    }
    EXPECT_TRUE(inside && outside) << name;
  }
  EXPECT_FALSE(is_builtin_scene("sphre"));
}

TEST(BuiltinScenes, ParametersAsDocumented) {
  const Scene sphere = builtin_scene("sphere");
  EXPECT_EQ(sphere.iso, 0.0);
  EXPECT_DOUBLE_EQ(sphere.field->value(Vec3(0.0)), 0.6);
  EXPECT_DOUBLE_EQ(sphere.bounds.hi.x, 0.6);
  EXPECT_EQ(builtin_scene("marschner-lobb").iso, 0.5);
  EXPECT_DOUBLE_EQ(builtin_scene("torus").field->value(Vec3(0.5, 0, 0)), 0.2);
  EXPECT_DOUBLE_EQ(builtin_scene("noisy-sphere").bounds.hi.x, 0.6 + 0.08 * 1.875);
  EXPECT_GT(builtin_scene("fire").iso, 0.0);
  EXPECT_EQ(builtin_scene("cloud").iso, 0.5);
}

TEST(BuiltinScenes, OutsideTheBoundsIsOutside) {
  for (const auto& name : builtin_scene_names()) {
    const Scene s = builtin_scene(name);
    expect_outside_beyond_bounds(s, s.bounds, name);
  }
}

TEST(BuiltinScenes, UnknownNameListsTheKnownOnes) {
  try {
    builtin_scene("xyz");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unknown scene 'xyz'"), std::string::npos) << m;
    EXPECT_NE(m.find("built-in scenes: sphere, torus"), std::string::npos) << m;
    EXPECT_NE(m.find("cloud"), std::string::npos) << m;
  }
}

TEST(SceneJson, TheDesignExampleLoads) {
  const Scene s = parse_scene_json(
      R"({"iso": 0, "field": {"type": "difference", "a": {"type": "sphere", "radius": 0.6},
          "b": {"type": "translate", "offset": [0.3,0,0], "child": {"type":"box","half_extents":[0.2,0.2,0.2]}}}})",
      "example.json");
  EXPECT_EQ(s.name, "example.json");
  EXPECT_EQ(s.iso, 0.0);
  EXPECT_DOUBLE_EQ(s.field->value(Vec3(-0.3, 0, 0)), 0.3);         // in the sphere, far from the box
  EXPECT_LT(s.field->value(Vec3(0.3, 0, 0)), 0.0);                  // the box is cut out
  EXPECT_DOUBLE_EQ(s.field->value(Vec3(0.3, 0, 0)), -0.2);
  EXPECT_DOUBLE_EQ(s.bounds.hi.x, 0.6);
}

TEST(SceneJson, EveryTypeAndOptionalKeys) {
  const Scene s = parse_scene_json(R"({
    "name": "all", "description": "every type", "iso": 0.1,
    "bounds": [[-2, -2, -2], [2, 2, 2]],
    "field": {"type": "union", "children": [
      {"type": "sphere", "center": [1, 0, 0], "radius": 0.3},
      {"type": "torus", "major_radius": 0.4, "minor_radius": 0.1},
      {"type": "box", "center": [0, 1, 0], "half_extents": [0.1, 0.2, 0.3]},
      {"type": "gyroid", "size": 0.5, "cells": 1},
      {"type": "marschner-lobb", "fm": 5, "alpha": 0.3},
      {"type": "double-torus", "offset": 0.2},
      {"type": "intersection", "children": [{"type": "noise", "seed": 3, "frequency": 2},
                                           {"type": "box"}]},
      {"type": "intersection", "children": [{"type": "fbm", "octaves": 3}, {"type": "sphere"}]},
      {"type": "intersection", "children": [{"type": "turbulence"}, {"type": "sphere"}]},
      {"type": "displace", "base": {"type": "sphere"}, "noise": {"type": "fbm"}, "amplitude": 0.05},
      {"type": "hypertexture", "inner_radius": 0.1, "outer_radius": 0.5, "noise": {"type": "noise"},
       "amplitude": 0.3, "bias": 0.4, "gain": 0.6},
      {"type": "fire", "radius": 0.5, "seed": 2, "frequency": 3, "octaves": 4, "amplitude": 0.5},
      {"type": "bias-gain", "child": {"type": "fire"}, "bias": 0.3, "gain": 0.7},
      {"type": "difference", "a": {"type": "sphere"}, "b": {"type": "sphere", "radius": 0.2}, "threshold": 0},
      {"type": "scale", "factor": 2, "scale_values": false, "child": {"type": "sphere"}},
      {"type": "rotate", "axis": [0, 1, 0], "degrees": 30, "child": {"type": "box"}}
    ]}})",
                                   "all.json");
  EXPECT_EQ(s.name, "all");
  EXPECT_EQ(s.description, "every type");
  EXPECT_DOUBLE_EQ(s.iso, 0.1);
  EXPECT_EQ(s.bounds.lo, Vec3(-2.0));
  EXPECT_GE(s.field->value(Vec3(1.0, 0, 0)), 0.3);  // the sphere at (1, 0, 0) or more
}

TEST(SceneJson, ErrorsNameTheKeyPath) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"field": {"type": "difference", "a": {"type": "sphere", "radius": -1}, "b": {"type": "sphere"}}})",
       "scene.json: field.a.radius: expected a positive number, got -1"},
      {R"({"field": {"type": "sphre"}})", "scene.json: field.type: unknown field type 'sphre' (did you mean 'sphere'?)"},
      {"{\n  \"iso\": 0,\n  \"field\": {\"type\": \"sphere\",, }\n}", "scene.json: line 3, column "},
      {R"({"field": {"type": "sphere"}, "isovalue": 1})", "scene.json: isovalue: unknown key for a scene"},
      {R"({"field": {"type": "translate", "offset": [1,0,0], "child": {"type": "sphere", "radus": 1}}})",
       "field.child.radus: unknown key for a sphere (did you mean 'radius'?)"},
      {R"({"iso": 0})", "scene.json: field: missing required key"},
      {R"({"field": {"type": "translate", "offset": [1,0,0]}})", "field.child: missing required key for a translate"},
      {R"({"field": {"type": "union", "children": [{"type": "sphere"}, {"type": "sphere", "radius": "big"}]}})",
       "field.children[1].radius: expected a positive number, got \"big\""},
      {R"({"field": {"type": "union", "children": []}})", "field.children: expected a non-empty array"},
      {R"({"field": {"type": "hypertexture", "noise": {"type": "sphere"}}})",
       "field.noise.type: unknown noise type 'sphere'"},
      {R"({"field": {"type": "hypertexture", "noise": {"type": "fbm", "octaves": 0}}})",
       "field.noise.octaves: expected an integer from 1 to 30, got 0"},
      {R"({"field": {"type": "hypertexture", "inner_radius": 0.5, "outer_radius": 0.4, "noise": {"type": "fbm"}}})",
       "field.outer_radius: expected outer_radius > inner_radius"},
      {R"({"field": {"type": "hypertexture"}})", "field.noise: missing required key"},
      {R"({"field": {"type": "noise", "octaves": 3}})", "field.octaves: unknown key for a noise"},
      {R"({"field": {"type": "fbm"}})", "scene.json: field: the field is unbounded"},
      {R"({"field": {"type": "sphere"}, "bounds": [[0,0,0]]})", "scene.json: bounds: expected [[x0, y0, z0], [x1, y1, z1]]"},
      {R"({"field": {"type": "sphere"}, "bounds": [[0,0,0],[1,"a",1]]})", "scene.json: bounds[1]: expected an array of 3 numbers"},
      {R"({"field": {"type": "sphere"}, "bounds": [[0,0,0],[1,-1,1]]})", "scene.json: bounds: expected the first corner below"},
      {R"({"field": {"type": "sphere", "center": [1, 2]}})", "field.center: expected an array of 3 numbers, got [1,2]"},
      {R"({"field": {"type": "fire", "seed": -4}})", "field.seed: expected an integer >= 0, got -4"},
      {R"({"field": {"type": "fire", "seed": 1.5}})", "field.seed: expected an integer >= 0, got 1.5"},
      {R"({"field": {"type": "rotate", "axis": [0,0,0], "degrees": 3, "child": {"type": "box"}}})",
       "field.axis: expected a non-zero axis"},
      {R"({"field": {"type": "rotate", "axis": [0,0,1], "child": {"type": "box"}}})", "field.degrees: missing required key"},
      {R"({"field": {"type": "scale", "child": {"type": "box"}}})", "field.factor: missing required key"},
      {R"({"field": {"type": "scale", "factor": 2, "scale_values": 1, "child": {"type": "box"}}})",
       "field.scale_values: expected true or false, got 1"},
      {R"({"field": {"type": "box", "half_extents": [1, 0, 1]}})", "field.half_extents: expected 3 positive numbers"},
      {R"({"field": {"type": "bias-gain", "child": {"type": "fire"}, "gain": 1}})",
       "field.gain: expected a number in (0, 1), got 1"},
      {R"({"field": {"type": "intersection", "children": [{"type": "sphere", "center": [5,0,0]}, {"type": "sphere"}]}})",
       "field.children: the intersection is empty"},
      {R"({"field": {"type": "displace", "base": {"type": "fbm"}, "noise": {"type": "fbm"}}})",
       "field.base: the base of a displacement must be bounded"},
      {R"({"field": {"type": "sphere"}, "iso": "0"})", "scene.json: iso: expected a number, got \"0\""},
      {R"({"field": {"type": "sphere"}, "name": 3})", "scene.json: name: expected a string, got 3"},
      {R"({"field": [1, 2]})", "scene.json: field: expected a JSON object for field, got [1,2]"},
      {R"({"field": {"radius": 2}})", "scene.json: field.type: missing required key"},
      {R"({"field": {"type": 7}})", "scene.json: field.type: expected a string, got 7"},
      {R"([1, 2, 3])", "scene.json: expected a JSON object for a scene"},
      {"", "scene.json: line 1, column 1: syntax error"},
      // Found by fuzzing (nlohmann's out_of_range escaped as std::terminate).
      {R"({"field": {"type": "sphere"}, "iso": 1e999})", "scene.json: number overflow parsing '1e999'"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string message = error_of(text);
    EXPECT_NE(message.find(expected), std::string::npos) << "input: " << text << "\nmessage: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

TEST(SceneJson, SyntaxErrorsGiveLineAndColumn) {
  const std::string m = error_of("{\n  \"iso\": 0,\n  \"field\": {\"type\": \"sphere\",, }\n}");
  EXPECT_NE(m.find("scene.json: line 3, column 30: syntax error"), std::string::npos) << m;
}

TEST(SceneJson, DeepNestingIsRejected) {
  std::string text = R"({"field": )";
  for (int i = 0; i < 150; ++i) text += R"({"type": "translate", "offset": [0,0,0], "child": )";
  text += R"({"type": "sphere"})";
  for (int i = 0; i < 150; ++i) text += "}";
  text += "}";
  EXPECT_NE(error_of(text).find("nested deeper than"), std::string::npos);
}

TEST(SceneFile, MissingFileNamesThePath) {
  const std::filesystem::path missing = std::filesystem::temp_directory_path() / "isomesh-no-such-scene.json";
  try {
    load_scene_file(missing);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  try {
    load_scene_file(std::filesystem::temp_directory_path());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, LoadsAFileAndNamesItInErrors) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "isomesh-field-test-scene.json";
  {
    std::ofstream out(path);
    out << R"({"field": {"type": "torus", "minor_radius": -0.1}})";
  }
  try {
    load_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": field.minor_radius: expected a positive number"),
              std::string::npos)
        << e.what();
  }
  {
    std::ofstream out(path);
    out << R"({"field": {"type": "torus"}})";
  }
  const Scene s = load_scene_file(path);
  EXPECT_EQ(s.name, path.string());
  EXPECT_DOUBLE_EQ(s.field->value(Vec3(0.5, 0, 0)), 0.2);
  std::filesystem::remove(path);
}

TEST(SceneFile, DataScenesLoad) {
  const std::filesystem::path dir = std::filesystem::path(ISOMESH_DATA_DIR) / "scenes";
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    const Scene s = load_scene_file(entry.path());
    EXPECT_FALSE(s.description.empty()) << entry.path();
    EXPECT_TRUE(is_finite_box(s.bounds)) << entry.path();
    expect_outside_beyond_bounds(s, s.bounds, entry.path().string());
    test::expect_gradient_matches(*s.field, entry.path().filename().string(), 1000);
  }
  EXPECT_GE(count, 3);
}
