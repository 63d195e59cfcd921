// `radiant render --texture-cache MB` (image/texture_cache.h): the same image under a limit
// that forces eviction as without one, in every renderer; bad values and a backing file that
// cannot be made or written are one line, with nothing written.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "radiant/image/image_io.h"
#include "radiant/math/rng.h"
#include "support/cli_runner.h"
#include "support/small_disk.h"

namespace fs = std::filesystem;

using Result = radiant::test::CliResult;
using TextureCacheCli = radiant::test::CliTest;
using radiant::test::file_text;
using radiant::test::line_count;

namespace {

// A quad filling the view with a 700 x 500 noise image (every texel differs), bilinear, and a
// second one receding to the horizon, trilinear, so lookups read many levels.
std::string write_scene(const std::string& folder) {
  radiant::Film noise(700, 500);
  radiant::Rng rng(5);
  for (radiant::Rgb& p : noise.pixels()) p = radiant::Rgb(rng.next_float(), rng.next_float(), rng.next_float());
  radiant::write_image(noise, (fs::path(folder) / "noise.png").string());
  const std::string scene = (fs::path(folder) / "s.json").string();
  std::FILE* f = std::fopen(scene.c_str(), "w");
  std::fputs(R"({"camera": {"position": [0, 1, 3], "look_at": [0, 0.5, 0], "fov": 50},
    "textures": {"sharp": {"type": "image", "file": "noise.png", "filter": "bilinear"},
                 "far": {"type": "image", "file": "noise.png", "scale": 8}},
    "materials": {"wall": {"type": "lambert", "albedo": "sharp"}, "floor": {"type": "lambert", "albedo": "far"}},
    "lights": [{"type": "point", "position": [0, 2, 2], "intensity": 5}, {"type": "sky", "radiance": 0.3}],
    "objects": [{"shape": "quad", "center": [0, 0.8, -1], "size": [2, 1.2], "normal": [0, 0, 1], "material": "wall"},
                {"shape": "quad", "center": [0, 0, -20], "size": 50, "normal": [0, 1, 0], "material": "floor"}]})",
             f);
  std::fclose(f);
  return scene;
}

}  // namespace

TEST_F(TextureCacheCli, ALimitThatEvictsGivesTheSameImageInEveryRenderer) {
  const std::string scene = write_scene(path(""));
  for (const std::string renderer : {"raster", "path", "radiosity --display gather"}) {
    const std::string common = "render " + scene + " -q --size 96x64 --spp 2 --renderer " + renderer;
    // 1 MiB holds 21 tiles; the image's finest level alone has 96.
    const Result limited = radiant::test::run_radiant(common + " --texture-cache 1 -o " + path("limited.pfm"));
    const Result unlimited = radiant::test::run_radiant(common + " -o " + path("unlimited.pfm"));
    ASSERT_EQ(limited.exit_code, 0) << renderer << ": " << limited.output;
    ASSERT_EQ(unlimited.exit_code, 0) << renderer << ": " << unlimited.output;
    EXPECT_EQ(file_text(path("limited.pfm")), file_text(path("unlimited.pfm"))) << renderer;
  }
}

TEST_F(TextureCacheCli, BadValuesAreRefusedInOneLine) {
  for (const char* value : {"-5", "0", "abc", "99999999999"}) {
    const Result r = radiant::test::run_radiant("render cornell --size 8x8 -o " + path("n.png") + " --texture-cache " + value);
    EXPECT_NE(r.exit_code, 0) << value;
    EXPECT_NE(r.output.find("--texture-cache: Value " + std::string(value) + " not in range 1 to 1048576"), std::string::npos)
        << r.output;
    EXPECT_LE(line_count(r.output), 2) << r.output;  // CLI11 adds "Run with --help"
    EXPECT_FALSE(fs::exists(path("n.png")));
  }
}

// The backing file goes to $TMPDIR: a folder that does not exist, or a disk too small for the
// tiles (a 64 KiB tmpfs where the test may mount one), fails the load in one line naming the
// scene, the texture and the reason.
TEST_F(TextureCacheCli, ABackingFileThatCannotBeMadeOrWrittenIsOneLineNamingTheTexture) {
  const std::string scene = write_scene(path(""));
  const std::string args = "render " + scene + " -q --size 16x16 --texture-cache 1 -o " + path("out.png");
  const Result missing = radiant::test::run_radiant_after("export TMPDIR=" + path("missing"), args);
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(line_count(missing.output), 1) << missing.output;
  EXPECT_NE(missing.output.find("s.json: /textures/"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("noise.png': cannot make the texture cache's file in"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("No such file or directory"), std::string::npos) << missing.output;
  const radiant::test::SmallDisk disk(64 * 1024);
  if (disk.mounted()) {
    const Result full = radiant::test::run_radiant_after("export TMPDIR=" + disk.path().string(), args);
    EXPECT_EQ(full.exit_code, 1);
    EXPECT_EQ(line_count(full.output), 1) << full.output;
    EXPECT_NE(full.output.find("noise.png': cannot write to the texture cache's file"), std::string::npos) << full.output;
    EXPECT_NE(full.output.find("No space left on device"), std::string::npos) << full.output;
  }
  EXPECT_FALSE(fs::exists(path("out.png")));
}
