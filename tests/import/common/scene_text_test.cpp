// import/common/scene_text.h: a scene file is read whole, and what is not a readable regular
// file is one clear error naming it (a FIFO would otherwise be waited on for ever).

#include "radiant/import/common/scene_text.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

#include "radiant/scene/scene_error.h"

using namespace radiant;
namespace fs = std::filesystem;

namespace {

std::string error_of(const std::string& path) {
  try {
    read_scene_text(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

class SceneText : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("radiant-scene-text-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

}  // namespace

TEST_F(SceneText, ReadsTheWholeFileByteForByte) {
  const std::string text = std::string("{\"a\": 1}\n\0\r\n", 12) + std::string(100000, 'x');
  std::ofstream(dir_ / "s.json", std::ios::binary) << text;
  EXPECT_EQ(read_scene_text((dir_ / "s.json").string()), text);
}

TEST_F(SceneText, MissingFoldersAndFifosAreErrorsNamingThePath) {
  const std::string missing = (dir_ / "none.json").string();
  EXPECT_EQ(error_of(missing), missing + ": cannot open scene file: no such file");
  EXPECT_EQ(error_of(dir_.string()), dir_.string() + ": cannot open scene file: not a regular file");
  const std::string fifo = (dir_ / "pipe.pbrt").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of(fifo), fifo + ": cannot open scene file: not a regular file");
}

// A 2 GB sparse file used to be read whole (4-6 GB of memory) and then fail to parse; now its
// size is the error, at once. The file takes no disk space: it is a hole.
TEST_F(SceneText, AFileBeyondTheLimitIsRefusedBySizeWithoutReadingIt) {
  const std::string huge = (dir_ / "huge.json").string();
  { std::ofstream(huge) << "{"; }
  std::filesystem::resize_file(huge, kMaxSceneTextBytes + 1);
  const std::string e = error_of(huge);
  EXPECT_NE(e.find(huge), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(kMaxSceneTextBytes + 1) + " bytes"), std::string::npos) << e;
  EXPECT_NE(e.find("512 MiB"), std::string::npos) << e;
}
