// Stopping a long render from outside (util/interrupt.h, docs/reliability.md): the program
// stops, writes the image it has, leaves no temporary, and exits with kInterruptedExitCode.

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>
#include <sys/wait.h>
#include <unistd.h>

#include "radiant/image/image_io.h"
#include "radiant/util/interrupt.h"

namespace fs = std::filesystem;

namespace {

struct Outcome {
  bool exited = false;  // rather than killed by a signal
  int code = -1;
  fs::path dir, image, checkpoint;
};

// Starts an endless path-traced render, sends `signals` (each after its delay in ms), and
// waits for the program to end.
Outcome interrupt_render(const std::string& name, const std::vector<std::pair<int, int>>& signals) {
  Outcome o;
  o.dir = fs::temp_directory_path() / ("radiant-" + name + "-" + std::to_string(::getpid()));
  fs::create_directories(o.dir);
  o.image = o.dir / "partial.exr";
  o.checkpoint = o.dir / "partial.ckpt";
  const pid_t child = ::fork();
  if (child < 0) return o;
  if (child == 0) {
    ::execl(RADIANT_BINARY, RADIANT_BINARY, "render", "cornell", "--renderer", "path", "--size", "64x64", "--spp",
            "1000000", "-q", "-o", o.image.c_str(), "--checkpoint", o.checkpoint.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  for (const auto& [signal, delay_ms] : signals) {
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    ::kill(child, signal);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  o.exited = WIFEXITED(status);
  o.code = o.exited ? WEXITSTATUS(status) : -1;
  return o;
}

void expect_partial_image_and_nothing_else(const Outcome& o) {
  ASSERT_TRUE(fs::exists(o.image));
  EXPECT_TRUE(fs::exists(o.checkpoint));
  const radiant::Film film = radiant::read_image(o.image.string());
  EXPECT_EQ(film.width(), 64);
  double sum = 0;
  for (const auto& p : film.pixels()) sum += p.g;
  EXPECT_GT(sum, 0);
  for (const auto& entry : fs::directory_iterator(o.dir))  // no temporary left behind
    EXPECT_TRUE(entry.path() == o.image || entry.path() == o.checkpoint) << entry.path();
}

}  // namespace

TEST(CliInterrupt, SigintWritesTheImageRenderedSoFarAndSaysItWasInterrupted) {
  const Outcome o = interrupt_render("sigint", {{SIGINT, 1500}});
  ASSERT_TRUE(o.exited) << "killed by a signal instead of stopping cleanly";
  EXPECT_EQ(o.code, radiant::kInterruptedExitCode);
  expect_partial_image_and_nothing_else(o);
  fs::remove_all(o.dir);
}

// `timeout` signals the command and its process group: two SIGTERMs at once. Before, the
// second one ended the program before it wrote anything.
TEST(CliInterrupt, TwoSigtermsAtOnceStillWriteTheImage) {
  const Outcome o = interrupt_render("sigterm", {{SIGTERM, 1500}, {SIGTERM, 0}});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.code, radiant::kInterruptedExitCode);
  expect_partial_image_and_nothing_else(o);
  fs::remove_all(o.dir);
}

// A second Ctrl-C well after the first ends the program at once, and leaves no temporary.
TEST(CliInterrupt, ASecondCtrlCEndsAtOnceWithoutLeavingATemporary) {
  const Outcome o = interrupt_render("twice", {{SIGINT, 1500}, {SIGINT, 400}});
  ASSERT_TRUE(o.exited);
  EXPECT_EQ(o.code, radiant::kInterruptedExitCode);
  for (const auto& entry : fs::directory_iterator(o.dir))
    EXPECT_EQ(entry.path().string().find(".radiant-"), std::string::npos) << entry.path();
  fs::remove_all(o.dir);
}

// The rasterizer does not stop early, but a signal no longer kills it: it finishes, writes the
// image whole, leaves no temporary, and says it was interrupted.
TEST(CliInterrupt, ASignalDuringARasterRenderStillWritesTheWholeImage) {
  const fs::path dir = fs::temp_directory_path() / ("radiant-raster-signal-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "r.pfm").string();
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execl(RADIANT_BINARY, RADIANT_BINARY, "render", "cornell", "--size", "1536x1536", "-q", "-o", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal";
  EXPECT_EQ(WEXITSTATUS(status), radiant::kInterruptedExitCode);
  ASSERT_TRUE(fs::exists(out));
  EXPECT_EQ(radiant::read_image(out).width(), 1536);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(dir);
}

// A signal while the scene loads (3 s of a million copies of one triangle) stops the command
// once the load is done: nothing is rendered or written, and it exits 130 (it used to render
// the scene and write the image as if the signal had come during the render).
TEST(CliInterrupt, ASignalWhileLoadingRendersNothing) {
  const fs::path dir = fs::temp_directory_path() / ("radiant-load-interrupt-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path mesh = dir / "copies.obj", image = dir / "never.png";
  {
    std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    for (int i = 0; i < 1'000'000; ++i) obj += "f 1 2 3\n";
    std::ofstream(mesh) << obj;
  }
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::execl(RADIANT_BINARY, RADIANT_BINARY, "render", mesh.c_str(), "--size", "8x8", "-q", "-o", image.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), radiant::kInterruptedExitCode);
  EXPECT_FALSE(fs::exists(image));
  fs::remove_all(dir);
}
