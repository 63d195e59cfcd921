#include "radiant/import/common/file_access.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "radiant/import/common/import_report.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

namespace fs = std::filesystem;

TEST(FileAccess, InsideIsJudgedByWholeComponentsAfterDotDot) {
  test::TempDir dir;
  const fs::path root = fs::canonical(dir.path());
  fs::create_directories(root / "scene" / "meshes");
  fs::create_directories(root / "scene-other");
  const fs::path scene = root / "scene";
  EXPECT_TRUE(lies_inside((scene / "meshes" / "a.obj").string(), scene));
  EXPECT_TRUE(lies_inside((scene / "not-yet-there.obj").string(), scene));
  EXPECT_FALSE(lies_inside((root / "scene-other" / "a.obj").string(), scene));  // a prefix of the name only
  EXPECT_FALSE(lies_inside((scene / ".." / "a.obj").string(), scene));
  EXPECT_FALSE(lies_inside((scene / "meshes" / ".." / ".." / "scene-other" / "a.obj").string(), scene));
  EXPECT_FALSE(lies_inside("/etc/passwd", scene));
}

TEST(FileAccess, ASymbolicLinkOutOfTheFolderLiesOutside) {
  test::TempDir dir;
  const fs::path root = fs::canonical(dir.path());
  fs::create_directories(root / "scene");
  fs::create_directories(root / "elsewhere");
  fs::create_directory_symlink(root / "elsewhere", root / "scene" / "link");
  EXPECT_FALSE(lies_inside((root / "scene" / "link" / "a.obj").string(), root / "scene"));
}

TEST(FileAccess, OnlyAConfinedAccessRefuses) {
  test::TempDir dir;
  const std::string inside = dir.write("a.obj", "");
  EXPECT_NO_THROW(FileAccess().check("/etc/passwd"));
  const FileAccess confined = FileAccess::confined_to(dir.path());
  EXPECT_TRUE(confined.confined());
  EXPECT_NO_THROW(confined.check(inside));
  try {
    confined.check("/etc/passwd");
    FAIL() << "not refused";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("outside " + fs::canonical(dir.path()).string()), std::string::npos) << e.what();
  }
}

TEST(FileAccess, TheReportRefusesBeforeRecordingAndListsWhatLiesOutside) {
  test::TempDir dir;
  ImportReport report;
  report.read_file("/etc/hostname");
  report.read_file(dir.write("a.obj", ""));
  report.read_file("/etc/hostname");
  const auto outside = report.files_read_outside(fs::canonical(dir.path()));
  ASSERT_EQ(outside.size(), 1u);
  EXPECT_EQ(outside[0], "/etc/hostname");

  ImportReport confined;
  confined.set_access(FileAccess::confined_to(dir.path()));
  EXPECT_THROW(confined.read_file("/etc/hostname"), SceneError);
  EXPECT_TRUE(confined.files_read().empty());
}

}  // namespace
}  // namespace radiant
