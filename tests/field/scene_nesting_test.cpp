// Scene files nested too deep are refused before the recursive JSON parser
// sees them: 100 000 levels used to overflow the stack (SIGSEGV).
#include "isomesh/field/scene.h"

#include "isomesh/core/error.h"

#include <gtest/gtest.h>

#include <string>

using namespace isomesh;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_scene_json(text, "deep.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A union nested `levels` deep around one sphere: two JSON levels per union.
std::string nested_unions(int levels) {
  std::string s = R"({"field": )";
  for (int i = 0; i < levels; ++i) s += R"({"type": "union", "children": [)";
  s += R"({"type": "sphere"})";
  for (int i = 0; i < levels; ++i) s += "]}";
  return s + "}";
}

}  // namespace

TEST(SceneNesting, HundredThousandBracketsAreAnErrorNotACrash) {
  const std::string e = error_of(std::string(100000, '[') + std::string(100000, ']'));
  EXPECT_NE(e.find("deep.json: line 1, column 513: arrays and objects nested deeper than 512 levels"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(SceneNesting, ObjectsCountAndTheLineIsTheOffendingOne) {
  const std::string e = error_of("{\"a\":\n" + std::string(600, '{'));
  EXPECT_NE(e.find("line 2, column 512: arrays and objects nested deeper than 512"), std::string::npos) << e;
}

TEST(SceneNesting, BracketsInsideStringsDoNotCount) {
  // 600 brackets in a string (with an escaped quote before them) are text, not nesting.
  const std::string text = R"({"name": "x\")" + std::string(600, '[') + R"(", "field": {"type": "sphere"}})";
  EXPECT_EQ(error_of(text), "(no error)");
}

TEST(SceneNesting, TheDeepestValidSceneStillLoads) {
  // Fields may nest 100 deep (the parser's own limit), far below the text's.
  EXPECT_EQ(error_of(nested_unions(100)), "(no error)");
  EXPECT_NE(error_of(nested_unions(102)).find("fields nested deeper than 100"), std::string::npos);
  EXPECT_NE(error_of(nested_unions(300)).find("nested deeper than 512 levels"), std::string::npos);
}
