// `radiant view` on a display of its own (Xvfb, started here): a scripted session switches
// renderer, moves the camera, changes an albedo and saves; what it saves is what the command
// line renders of the same state, and its screenshot shows that image pixel for pixel.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <string>

#include "radiant/color/srgb.h"
#include "radiant/image/false_colour.h"
#include "radiant/image/image_io.h"
#include "radiant/image/png_io.h"
#include "support/cli_runner.h"

using Viewer = radiant::test::CliTest;

namespace {

// An X server on a free display, for as long as this lives. The display is chosen here, not
// by Xvfb's -displayfd, which races when tests start servers side by side: a number whose lock
// file is free is tried, and the next one if that server dies before its socket appears.
class VirtualDisplay {
 public:
  VirtualDisplay() {
    for (int n = 100 + int(getpid() % 400), tries = 0; tries < 20 && display_.empty(); ++n, ++tries) {
      const std::string lock = "/tmp/.X" + std::to_string(n) + "-lock", socket = "/tmp/.X11-unix/X" + std::to_string(n);
      if (std::filesystem::exists(lock) || std::filesystem::exists(socket)) continue;
      const std::string name = ":" + std::to_string(n);  // before fork: the child only execs
      pid_ = fork();
      if (pid_ == 0) {
        prctl(PR_SET_PDEATHSIG, SIGTERM);  // no orphaned server if the test is killed
        execlp("Xvfb", "Xvfb", name.c_str(), "-screen", "0", "1024x768x24", "-nolisten", "tcp", static_cast<char*>(nullptr));
        _exit(127);
      }
      for (int wait = 0; wait < 200; ++wait) {  // up to 10 s
        if (waitpid(pid_, nullptr, WNOHANG) == pid_) {
          pid_ = -1;  // it died (the display was taken after all): the next number
          break;
        }
        // Ours once its lock file names it (a server of a test beside this one could own the socket).
        if (std::filesystem::exists(socket) && lock_pid(lock) == pid_) {
          display_ = name;
          break;
        }
        usleep(50000);
      }
    }
  }
  ~VirtualDisplay() {
    if (pid_ > 0) {
      kill(pid_, SIGTERM);
      waitpid(pid_, nullptr, 0);
    }
  }
  const std::string& display() const { return display_; }

 private:
  static pid_t lock_pid(const std::string& lock) {
    std::ifstream in(lock);
    long pid = -1;
    in >> pid;
    return pid_t(pid);
  }

 public:

 private:
  pid_t pid_ = -1;
  std::string display_;
};

double rmse(const radiant::Film& a, const radiant::Film& b, int width, int height) {
  double sum = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::pow(double(a.at(x, y)[c]) - double(b.at(x, y)[c]), 2);
  return std::sqrt(sum / (3.0 * width * height));
}

}  // namespace

TEST_F(Viewer, AScriptedSessionSavesWhatTheCommandLineRenders) {
  const VirtualDisplay xvfb;
  ASSERT_FALSE(xvfb.display().empty()) << "Xvfb did not start (scripts/install-deps installs xvfb)";
  const std::string script = write("session.txt", "wait\nsave " + path("raster.png") + "\nscreenshot " + path("shot.png") +
                                                      "\nrenderer path\nspp 4\nwait\nsave " + path("path.png") +
                                                      "\nrenderer raster\nalbedo red 0.05 0.05 0.63\nwait\nsave " +
                                                      path("blue.png") + "\norbit 25 10\nwait\nsave " + path("orbit.png") + "\nquit\n");
  const std::string size = " --size 96x72 --threads 2 ";
  // A session that never ends is a failure, not a hung test.
  const auto r = radiant::test::run_radiant_after("export DISPLAY=" + xvfb.display() + "; timeout 120 \\", "view cornell" + size + "--script " + script);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(radiant::test::run_radiant("render cornell -q" + size + "-o " + path("cli_raster.png")).exit_code, 0);
  ASSERT_EQ(radiant::test::run_radiant("render cornell -q --renderer path --spp 4" + size + "-o " + path("cli_path.png")).exit_code, 0);
  const radiant::Film raster = radiant::read_image(path("raster.png")), cli_raster = radiant::read_image(path("cli_raster.png"));
  const radiant::Film traced = radiant::read_image(path("path.png")), cli_path = radiant::read_image(path("cli_path.png"));
  ASSERT_EQ(raster.width(), 96);
  EXPECT_EQ(rmse(raster, cli_raster, 96, 72), 0) << "the viewer's rasterizer is not the command line's";
  EXPECT_EQ(rmse(traced, cli_path, 96, 72), 0) << "the viewer's path tracer is not the command line's";
  // The screenshot: the window, whose top left corner is the image, pixel for pixel.
  const radiant::Film shot = radiant::read_image(path("shot.png"));
  ASSERT_GE(shot.width(), 96 + 300);
  EXPECT_LT(rmse(shot, raster, 96, 72), 1e-6);
  // The albedo: the red wall turned blue (the left third of the image, where the wall is).
  const radiant::Film blue = radiant::read_image(path("blue.png"));
  double red_before = 0, blue_before = 0, blue_after = 0, red_after = 0;
  for (int y = 20; y < 52; ++y)
    for (int x = 8; x < 20; ++x) {
      red_before += raster.at(x, y).r, blue_before += raster.at(x, y).b;
      red_after += blue.at(x, y).r, blue_after += blue.at(x, y).b;
    }
  EXPECT_GT(red_before, 4 * blue_before);
  EXPECT_LT(red_after, 0.2 * red_before);
  EXPECT_GT(blue_after, 1.5 * red_after);  // under the light's warm colour
  // The orbit moved the view.
  EXPECT_GT(rmse(radiant::read_image(path("orbit.png")), blue, 96, 72), 0.02);
}

// The teaching views: raster left of the wipe and the path tracer right of it, each the command
// line's image there; then the raster image as false-colour luminance, pixel for pixel the
// ramp of the command line's linear image (a PFM: floats, as the viewer has them).
TEST_F(Viewer, ASplitShowsTwoRenderersAndFalseColourShowsLuminance) {
  const VirtualDisplay xvfb;
  ASSERT_FALSE(xvfb.display().empty());
  const std::string script = write("split.txt", "split path\nspp 4\nwipe 0.25\nwait\nscreenshot " + path("split.png") +
                                                    "\nsplit off\nshow luminance\nwait\nscreenshot " + path("lum.png") + "\nquit\n");
  const std::string size = " --size 96x72 --threads 2 ";
  const auto r = radiant::test::run_radiant_after("export DISPLAY=" + xvfb.display() + "; timeout 120 \\", "view cornell" + size + "--script " + script);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(radiant::test::run_radiant("render cornell -q" + size + "-o " + path("raster.pfm")).exit_code, 0);
  ASSERT_EQ(radiant::test::run_radiant("render cornell -q --renderer path --spp 4" + size + "-o " + path("path.png")).exit_code, 0);
  ASSERT_EQ(radiant::test::run_radiant("render cornell -q" + size + "-o " + path("raster.png")).exit_code, 0);
  const radiant::Film split = radiant::read_image(path("split.png")), raster = radiant::read_image(path("raster.png"));
  const radiant::Film traced = radiant::read_image(path("path.png"));
  double left = 0, right = 0;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x)
      for (int c = 0; c < 3; ++c) (x < 24 ? left : right) += std::abs(split.at(x, y)[c] - (x < 24 ? raster : traced).at(x, y)[c]);
  EXPECT_LT(left, 1e-4) << "left of the wipe is not the rasterizer's image";
  EXPECT_LT(right, 1e-4) << "right of the wipe is not the path tracer's image";
  // The ramp of the linear image, encoded as the PNG writer encodes it.
  const radiant::Film ramp = radiant::false_colour_luminance(radiant::read_image(path("raster.pfm")), 1e-3f, 10);
  const std::vector<std::uint8_t> expected = radiant::encode_srgb8(ramp);
  const radiant::Film lum = radiant::read_image(path("lum.png"));
  int off = 0;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x)
      for (int c = 0; c < 3; ++c)
        off += radiant::srgb_encode_8bit(lum.at(x, y)[c]) != expected[(std::size_t(y) * 96 + std::size_t(x)) * 3 + std::size_t(c)];
  EXPECT_EQ(off, 0);
}

TEST_F(Viewer, ABadScriptIsOneLineNamingItsLine) {
  const std::string script = write("bad.txt", "wait\nfly 3\n");
  const VirtualDisplay xvfb;
  ASSERT_FALSE(xvfb.display().empty());
  const auto r = radiant::test::run_radiant_after("export DISPLAY=" + xvfb.display(), "view cornell --size 32x24 --script " + script);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(script + ":2: unknown action 'fly'"), std::string::npos) << r.output;
  EXPECT_EQ(radiant::test::line_count(r.output), 1) << r.output;
}

TEST_F(Viewer, WithoutADisplayItSaysSo) {
  const auto r = radiant::test::run_radiant_after("unset DISPLAY WAYLAND_DISPLAY", "view cornell --size 32x24");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("cannot open a window"), std::string::npos) << r.output;
}
