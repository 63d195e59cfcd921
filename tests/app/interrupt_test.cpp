// Ctrl-C on a long render: the program stops, writes the image it has, and exits cleanly.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>
#include <sys/wait.h>
#include <unistd.h>

#include "radiant/image/image_io.h"

namespace fs = std::filesystem;

TEST(CliInterrupt, SigintWritesTheImageRenderedSoFar) {
  const fs::path dir = fs::temp_directory_path() / ("radiant-sigint-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "partial.exr").string();
  const std::string checkpoint = (dir / "partial.ckpt").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execl(RADIANT_BINARY, RADIANT_BINARY, "render", "cornell", "--renderer", "path", "--size", "64x64", "--spp",
            "1000000", "-q", "-o", out.c_str(), "--checkpoint", checkpoint.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by a signal instead of stopping cleanly";
  EXPECT_EQ(WEXITSTATUS(status), 0);
  ASSERT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(checkpoint));
  const radiant::Film film = radiant::read_image(out);
  EXPECT_EQ(film.width(), 64);
  double sum = 0;
  for (const auto& p : film.pixels()) sum += p.g;
  EXPECT_GT(sum, 0);
  for (const auto& entry : fs::directory_iterator(dir))  // no temporary left behind
    EXPECT_TRUE(entry.path() == out || entry.path() == checkpoint) << entry.path();
  fs::remove_all(dir);
}
