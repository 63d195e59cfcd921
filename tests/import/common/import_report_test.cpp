// import/common/import_report.h: one warning per note, features counted into one line.

#include "radiant/import/common/import_report.h"

#include <gtest/gtest.h>

using namespace radiant;

TEST(ImportReport, WarningsNameTheirFileInOrder) {
  ImportReport r;
  EXPECT_TRUE(r.empty());
  r.warn("a.json", "/objects/1: removed 2 degenerate triangle(s)");
  r.warn("b.obj", "removed 1 duplicate triangle(s)");
  ASSERT_EQ(r.warnings().size(), 2u);
  EXPECT_EQ(r.warnings()[0], "a.json: /objects/1: removed 2 degenerate triangle(s)");
  EXPECT_EQ(r.warnings()[1], "b.obj: removed 1 duplicate triangle(s)");
  EXPECT_FALSE(r.empty());
}

TEST(ImportReport, FeaturesAreCountedIntoOneAlphabeticalLine) {
  ImportReport r;
  r.summarize("s.pbrt", "unsupported");  // nothing counted: nothing said
  EXPECT_TRUE(r.warnings().empty());
  for (int i = 0; i < 3; ++i) r.count("Texture");
  r.count("Attribute");
  EXPECT_FALSE(r.empty());
  EXPECT_EQ(r.counts().at("Texture"), 3);
  r.summarize("s.pbrt", "unsupported");
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_EQ(r.warnings()[0], "s.pbrt: unsupported: Attribute, Texture (x3)");
}

TEST(ImportReport, AppendKeepsOrderAndAddsCounts) {
  ImportReport a, b;
  a.warn("a", "one");
  a.count("X");
  b.warn("b", "two");
  b.count("X");
  b.count("Y");
  a.append(b);
  ASSERT_EQ(a.warnings().size(), 2u);
  EXPECT_EQ(a.warnings()[1], "b: two");
  EXPECT_EQ(a.counts().at("X"), 2);
  EXPECT_EQ(a.counts().at("Y"), 1);
}
