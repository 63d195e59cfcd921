// The pbrt tokenizer: token kinds, file:line:column positions, escapes and errors.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "radiant/import/pbrt/tokenizer.h"
#include "radiant/scene/scene_error.h"

namespace radiant {
namespace {

const std::string kFile = "t.pbrt";

std::vector<PbrtToken> tokens(const std::string& text) {
  PbrtTokenizer tk(text, &kFile);
  std::vector<PbrtToken> out;
  while (auto t = tk.next()) out.push_back(*t);
  return out;
}

std::string error_of(const std::string& text) {
  try {
    tokens(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(PbrtTokenizer, KindsAndPositions) {
  const auto t = tokens("Shape \"sphere\"\n  [ 1.5 -2 ]  # a comment [ \"x\"\n\"radius\" +3e2");
  ASSERT_EQ(t.size(), 8u);
  struct Want { PbrtTokenKind kind; const char* text; int line, column; };
  const Want want[] = {{PbrtTokenKind::kIdentifier, "Shape", 1, 1},  {PbrtTokenKind::kString, "sphere", 1, 7},
                       {PbrtTokenKind::kOpenBracket, "[", 2, 3},     {PbrtTokenKind::kNumber, "1.5", 2, 5},
                       {PbrtTokenKind::kNumber, "-2", 2, 9},         {PbrtTokenKind::kCloseBracket, "]", 2, 12},
                       {PbrtTokenKind::kString, "radius", 3, 1},     {PbrtTokenKind::kNumber, "+3e2", 3, 10}};
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(t[i].kind, want[i].kind) << i;
    EXPECT_EQ(t[i].text, want[i].text) << i;
    EXPECT_EQ(t[i].place.line, want[i].line) << i;
    EXPECT_EQ(t[i].place.column, want[i].column) << i;
  }
  EXPECT_DOUBLE_EQ(t[3].number, 1.5);
  EXPECT_DOUBLE_EQ(t[4].number, -2);
  EXPECT_DOUBLE_EQ(t[7].number, 300);
  EXPECT_EQ(t[7].place.str(), "t.pbrt:3:10");
}

TEST(PbrtTokenizer, BracketsNeedNoSpaces) {
  const auto t = tokens("[1 2]\"a\"[\"b\"]");
  ASSERT_EQ(t.size(), 8u);
  EXPECT_EQ(t[0].kind, PbrtTokenKind::kOpenBracket);
  EXPECT_DOUBLE_EQ(t[2].number, 2);
  EXPECT_EQ(t[3].kind, PbrtTokenKind::kCloseBracket);
  EXPECT_EQ(t[4].text, "a");
  EXPECT_EQ(t[6].text, "b");
}

TEST(PbrtTokenizer, StringEscapes) {
  const auto t = tokens(R"("a\"b\\c\td")");
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].text, "a\"b\\c\td");
}

TEST(PbrtTokenizer, ErrorsNameFileLineAndColumn) {
  EXPECT_EQ(error_of("Shape \"sphere"), "t.pbrt:1:7: unterminated string");
  EXPECT_EQ(error_of("Shape \"a\nb\""), "t.pbrt:1:7: unterminated string");
  EXPECT_EQ(error_of("\n  @"), "t.pbrt:2:3: unexpected character '@'");
  EXPECT_EQ(error_of("Scale 1.2.3 1 1"), "t.pbrt:1:7: invalid number '1.2.3'");
  EXPECT_EQ(error_of("Scale 1 1e999 1"), "t.pbrt:1:9: number 1e999 is out of range");
  EXPECT_EQ(error_of("Scale 1 1 1e39"), "t.pbrt:1:11: number 1e39 is not finite in single precision");
  EXPECT_EQ(error_of("Scale -nan 1 1"), "t.pbrt:1:7: number -nan is not finite in single precision");
  EXPECT_EQ(error_of("Scale -inf 1 1"), "t.pbrt:1:7: number -inf is not finite in single precision");
  EXPECT_EQ(error_of("\"a\\q\""), "t.pbrt:1:4: unknown escape sequence \\q in string");
}

}  // namespace
}  // namespace radiant
