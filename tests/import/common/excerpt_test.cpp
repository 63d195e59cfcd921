// Messages quote at most a short excerpt of what a file holds (issue 14: an Include of an
// unrelated file echoed a 312-character "directive").

#include "radiant/import/common/excerpt.h"

#include <gtest/gtest.h>

#include <string>

#include "radiant/import/mitsuba/loader.h"
#include "radiant/import/pbrt/loader.h"
#include "radiant/import/scene_loader.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

TEST(Excerpt, KeepsShortTextAndCutsLongTextSayingItsLength) {
  EXPECT_EQ(excerpt("Shape"), "Shape");
  EXPECT_EQ(excerpt(std::string(56, 'a')), std::string(56, 'a'));  // cutting would not shorten it
  EXPECT_EQ(excerpt(std::string(312, 'x')), std::string(kExcerptBytes, 'x') + "... (312 bytes)");
  EXPECT_EQ(excerpt("a\nb\tc\x7f"), "a?b?c?");  // one line stays one line
}

// The message the load throws, which must be one short line whatever the file held.
template <class Load>
std::string message_of(Load&& load) {
  try {
    load();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Excerpt, LongNamesInEveryFormatAreCutInTheirMessages) {
  const std::string junk(400, 'x');
  const test::TempDir dir;
  dir.write("junk.txt", junk + "\n");
  const std::string messages[] = {
      message_of([&] { load_pbrt_text("WorldBegin\nInclude \"junk.txt\"\n", "s.pbrt", dir.path()); }),
      message_of([&] { load_pbrt_text("WorldBegin\n" + junk + "\n", "s.pbrt", ""); }),
      message_of([&] { load_pbrt_text("WorldBegin\nShape \"sphere\" \"" + junk + " r\" [1]\n", "s.pbrt", ""); }),
      message_of([&] { load_mitsuba_text("<scene version=\"3.0.0\"><shape type=\"obj\" id=\"" + junk + "\"/></scene>", "s.xml", ""); }),
      message_of([&] { load_scene_json(R"({"camera": {")" + junk + R"(": 1}})", "s.json", ""); }),
  };
  // A warning quotes no more than an error does.
  ImportReport report;
  load_mitsuba_text("<scene version=\"3.0.0\"><" + junk + "/></scene>", "s.xml", "", &report);
  ASSERT_EQ(report.warnings().size(), 1u);
  EXPECT_LT(report.warnings()[0].size(), 300u) << report.warnings()[0];
  for (const std::string& m : messages) {
    EXPECT_FALSE(m.empty());
    EXPECT_LT(m.size(), 200u) << m;
    EXPECT_NE(m.find("... (40"), std::string::npos) << m;  // "... (400 bytes)" or "... (402 bytes)"
  }
}

}  // namespace
}  // namespace radiant
