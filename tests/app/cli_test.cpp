// The command line as a user meets it: exit codes, one-line errors, nothing half-written.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>
#include <limits>
#include <string>

#include "radiant/image/image_io.h"
#include "radiant/image/tonemap.h"
#include "support/cli_runner.h"

namespace fs = std::filesystem;

using Result = radiant::test::CliResult;
using Cli = radiant::test::CliTest;
using radiant::test::line_count;

namespace {
Result run(const std::string& args) { return radiant::test::run_radiant(args); }
}  // namespace

TEST_F(Cli, VersionAndHelp) {
  const Result v = run("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.output.find("radiant " RADIANT_VERSION), std::string::npos) << v.output;
  const Result h = run("render --help");
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.output.find("--shading"), std::string::npos);
}

TEST_F(Cli, RendersABuiltInSceneToPngAndExr) {
  for (const char* ext : {"png", "exr"}) {
    const std::string out = path(std::string("c.") + ext);
    const Result r = run("render cornell --size 64x48 -o " + out + " --shading gouraud");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(fs::exists(out));
    EXPECT_GT(fs::file_size(out), 100u);
  }
}

TEST_F(Cli, MalformedSceneIsOneLineNamingTheFileAndNothingIsWritten) {
  const std::string scene = write("broken.json", "{\n  \"camera\": {\"position\": [0, 0, 5],\n");
  const std::string out = path("out.png");
  const Result r = run("render " + scene + " -o " + out);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("broken.json"), std::string::npos) << r.output;
  EXPECT_EQ(line_count(r.output), 1) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(Cli, UnknownSceneNameListsTheBuiltIns) {
  const Result r = run("render no-such-scene -o " + path("x.png"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no-such-scene"), std::string::npos);
  EXPECT_NE(r.output.find("cornell"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

TEST_F(Cli, AbsurdImageSizesAreRefused) {
  for (const char* size : {"0x10", "-5x10", "100000x100000", "12", "10x10x10", "axb"}) {
    const Result r = run(std::string("render cornell --size ") + size + " -o " + path("s.png"));
    EXPECT_NE(r.exit_code, 0) << size;
    EXPECT_NE(r.output.find("--size"), std::string::npos) << size << ": " << r.output;
    EXPECT_FALSE(fs::exists(path("s.png"))) << size;
  }
}

TEST_F(Cli, UnknownOutputFormatIsRefusedBeforeRendering) {
  const Result r = run("render cornell --size 16x16 -o " + path("x.bmp"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("x.bmp"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("x.bmp")));
}

TEST_F(Cli, AFailedWriteKeepsTheOldImage) {
  const std::string out = path("keep.png");
  ASSERT_EQ(run("render cornell --size 16x16 -o " + out).exit_code, 0);
  const auto before = fs::file_size(out);
  // A scene error after the old file exists must leave it untouched.
  const std::string scene = write("bad.json", "{\"objects\": 5}");
  EXPECT_NE(run("render " + scene + " -o " + out).exit_code, 0);
  EXPECT_EQ(fs::file_size(out), before);
}

// The library reports what an import changed; the command says it, one warning line per
// report line, naming the file.
TEST_F(Cli, ImportWarningsArePrintedOnceNamingTheFile) {
  const std::string mesh = std::string(RADIANT_TEST_DATA) + "/scene/with_degenerate.obj";
  const Result r = run("render " + mesh + " --size 16x16 -q -o " + path("m.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(line_count(r.output), 1) << r.output;
  EXPECT_EQ(r.output.rfind("radiant: warning: " + mesh + ": removed ", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("degenerate"), std::string::npos) << r.output;
}

// Nonsense values are refused with one line naming the option, before any work.
TEST_F(Cli, NonsenseOptionValuesAreRefusedInOneLine) {
  const struct {
    const char* args;
    const char* says;
  } cases[] = {
      {"--exposure nan", "--exposure: must be a finite number"},
      {"--ambient nan", "--ambient: must be a finite number"},
      {"--renderer path --time nan", "--time: must be a finite number"},
      {"--renderer path --time inf", "--time: must be a finite number"},
      {"--seed 99999999999999999999999", "--seed: must be at most 18446744073709551615"},
      {"--threads -1", "--threads: Value -1 not in range 0 to 4096"},
      {"--renderer path --spp 0", "--spp 0 means no limit on samples, and needs --time"},
      {"--checkpoint c.ckpt", "--checkpoint does nothing with --renderer raster"},
      {"--renderer path --load-solution " RADIANT_TEST_DATA "/scene/tetra.ply", "--load-solution does nothing"},
  };
  for (const auto& c : cases) {
    const Result r = run(std::string("render cornell --size 8x8 -o ") + path("n.png") + " " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.says), std::string::npos) << c.args << ": " << r.output;
    EXPECT_LE(line_count(r.output), 2) << c.args << ": " << r.output;  // CLI11 adds "Run with --help"
    EXPECT_FALSE(fs::exists(path("n.png"))) << c.args;
  }
}

// An option the renderer does not use is said, not silently dropped.
TEST_F(Cli, AnOptionTheRendererDoesNotUseIsAWarning) {
  const Result r = run("render cornell --renderer path --spp 1 --size 8x8 -q --shadows off -o " + path("w.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "radiant: warning: --shadows does nothing with --renderer path (ignored)\n");
}

// An option that does nothing with another's value is said too.
TEST_F(Cli, AnOptionThatAnotherMakesUselessIsAWarning) {
  const Result r = run("render cornell --size 8x8 -q --shadows off --shadow-map-res 64 -o " + path("s.png"));
  EXPECT_EQ(r.output, "radiant: warning: --shadow-map-res does nothing with --shadows off (ignored)\n");
  const Result m = run("render cornell --size 8x8 -q --supersample 1 --sample-shading on -o " + path("m.png"));
  EXPECT_EQ(m.output, "radiant: warning: --sample-shading does nothing with --supersample 1 (ignored)\n");
  const Result off = run("render cornell --size 8x8 -q --supersample 1 --sample-shading off -o " + path("o.png"));
  EXPECT_EQ(off.output, "") << "off is what --supersample 1 does anyway";
  const Result t = run("render cornell --renderer path --spp 1 --size 8x8 -q --checkpoint-interval 5 -o " + path("t.png"));
  EXPECT_EQ(t.output, "radiant: warning: --checkpoint-interval does nothing without --checkpoint (ignored)\n");
  const Result h = run("render cornell --renderer radiosity --solver progressive --converge 0.5 --element-size 150 --size 8x8 -q --visibility-rays 4 "
                       "--refine-levels 2 -o " + path("h.png"));
  EXPECT_NE(h.output.find("--visibility-rays does nothing with --form-factors hemicube"), std::string::npos) << h.output;
  EXPECT_NE(h.output.find("--refine-levels does nothing without --refine N"), std::string::npos) << h.output;
}

// The hierarchical solver: its own meshing and links, and the options it has no use for.
TEST_F(Cli, TheHierarchicalSolverRunsAndSaysWhatItIgnores) {
  const Result r = run("render cornell --renderer radiosity --solver hierarchical --element-size 150 --size 8x8 "
                       "--form-factors hemicube -o " + path("h.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--form-factors does nothing with --solver hierarchical"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ray-cast form factors, hierarchical"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" links"), std::string::npos) << r.output;
  const Result refine = run("render cornell --renderer radiosity --solver hierarchical --refine 2 --size 8x8 -q -o " + path("r.png"));
  EXPECT_NE(refine.exit_code, 0);
  EXPECT_NE(refine.output.find("--refine is for the progressive and gauss-seidel solvers"), std::string::npos) << refine.output;
  EXPECT_FALSE(std::filesystem::exists(path("r.png")));
  const Result tolerance = run("render cornell --renderer radiosity --solver progressive --converge 0.5 --element-size 150 --link-tolerance 0.1 --size 8x8 -q -o " + path("t.png"));
  EXPECT_NE(tolerance.output.find("--link-tolerance does nothing without --solver hierarchical"), std::string::npos) << tolerance.output;
  EXPECT_EQ(run("render cornell --renderer radiosity --solver hierarchical --element-size 150 --display links --size 8x8 -q -o " +
                path("l.png")).exit_code, 0);
  EXPECT_TRUE(std::filesystem::exists(path("l.png")));
  // A scene no area light lights: nothing to link, and the links display still draws.
  const std::string dark = write("dark.json", R"({"camera": {"position": [0, 1, 3], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}}, "objects": [{"shape": "quad", "size": 2, "normal": [0, 1, 0], "material": "m"}]})");
  const Result unlit = run("render " + dark + " --renderer radiosity --display links --size 8x8 -q -o " + path("d.png"));
  EXPECT_EQ(unlit.exit_code, 0) << unlit.output;
  const Result links = run("render cornell --renderer radiosity --solver gauss-seidel --display links --size 8x8 -q -o " + path("m.png"));
  EXPECT_NE(links.exit_code, 0);
  EXPECT_NE(links.output.find("--display links shows the links of a hierarchical solve"), std::string::npos) << links.output;
}

// The default solver, auto: hierarchical for the Cornell box; progressive where --refine or
// --form-factors asks for the classic solvers, or where the scene has more input triangles than
// the hierarchical solver links (a note says so).
TEST_F(Cli, TheAutoSolverPicksWhatTheSceneAndOptionsNeed) {
  const Result box = run("render cornell --renderer radiosity --element-size 150 --size 8x8 -o " + path("a.png"));
  EXPECT_EQ(box.exit_code, 0) << box.output;
  EXPECT_NE(box.output.find("ray-cast form factors, hierarchical"), std::string::npos) << box.output;
  const Result refined = run("render cornell --renderer radiosity --converge 0.5 --element-size 150 --refine 1 --size 8x8 -o " + path("b.png"));
  EXPECT_EQ(refined.exit_code, 0) << refined.output;
  EXPECT_NE(refined.output.find("hemicube form factors, progressive"), std::string::npos) << refined.output;
  const Result big = run("render shading --renderer radiosity --converge 0.5 --element-size 10 --max-elements 20000 --size 8x8 -o " + path("c.png"));
  EXPECT_EQ(big.exit_code, 0) << big.output;
  // 16250 input triangles: more than the 2048 that pairing every two allowed, clusters link them.
  EXPECT_NE(big.output.find(", hierarchical,"), std::string::npos) << big.output;
  EXPECT_EQ(big.output.find("radiant: note:"), std::string::npos) << big.output;
}

// More threads than cores: one line of Radiant's, not oneTBB's own warnings.
TEST_F(Cli, MoreThreadsThanCoresIsOneWarning) {
  const Result r = run("render cornell --renderer path --spp 1 --size 8x8 -q --threads 4096 -o " + path("t.png"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("radiant: warning: --threads 4096 is more than the"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("TBB"), std::string::npos) << r.output;
  EXPECT_EQ(line_count(r.output), 1) << r.output;
}

// Within radiosity, what the display mode or a loaded solution does not use is said too.
TEST_F(Cli, ARadiosityOptionTheDisplayDoesNotUseIsAWarning) {
  const Result gouraud = run("render cornell --renderer radiosity --converge 0.5 --element-size 150 --display gouraud --spp 4 --size 8x8 -q -o " + path("g.png"));
  EXPECT_EQ(gouraud.exit_code, 0) << gouraud.output;
  EXPECT_EQ(gouraud.output, "radiant: warning: --spp does nothing with --display gouraud (only gather traces rays) (ignored)\n");
  const std::string solution = path("s.sol");
  ASSERT_EQ(run("render cornell --renderer radiosity --solver progressive --converge 0.5 --element-size 150 --size 8x8 -q --save-solution " + solution + " -o " + path("a.png")).exit_code, 0);
  const Result loaded = run("render cornell --renderer radiosity --display gather --supersample 2 --element-size 150 --solver gauss-seidel --converge 0.1 --load-solution " +
                            solution + " --size 8x8 -q -o " + path("b.png"));
  EXPECT_EQ(loaded.exit_code, 0) << loaded.output;
  EXPECT_NE(loaded.output.find("--supersample does nothing with --display gather"), std::string::npos) << loaded.output;
  // --solver decides the meshing the solution must match: not called useless.
  EXPECT_EQ(loaded.output.find("--solver does nothing"), std::string::npos) << loaded.output;
  EXPECT_NE(loaded.output.find("--converge does nothing with --load-solution"), std::string::npos) << loaded.output;
  EXPECT_EQ(line_count(loaded.output), 2) << loaded.output;
}

// A mesh path that is a folder or a device says so (it used to say "not found", or read for ever).
TEST_F(Cli, AMeshThatIsNotARegularFileSaysSo) {
  for (const std::string& mesh : {dir_.string(), std::string("/dev/zero")}) {
    const std::string scene = write("m.json", R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
        "materials": {"m": {"type": "lambert"}}, "objects": [{"shape": "mesh", "file": ")" + mesh +
                                                  R"(", "material": "m"}]})");
    const Result r = run("render " + scene + " --size 8x8 -o " + path("m.png"));
    EXPECT_NE(r.exit_code, 0) << mesh;
    EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << mesh << ": " << r.output;
    EXPECT_EQ(line_count(r.output), 1) << r.output;
  }
}

// A scene reaching out of its folder says so in one warning; --confine-to-scene-dir refuses it,
// naming the reference, before the mesh is opened.
TEST_F(Cli, FilesOutsideTheSceneFolderAreListedOrRefused) {
  fs::create_directories(dir_ / "scene");
  write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string scene = write("scene/s.json", R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}}, "objects": [{"shape": "mesh", "file": "../tri.obj", "material": "m"}]})");
  const Result open = run("render " + scene + " --size 8x8 -q -o " + path("o.png"));
  EXPECT_EQ(open.exit_code, 0) << open.output;
  EXPECT_NE(open.output.find("radiant: warning: " + scene + ": read 1 file(s) from outside its folder: "), std::string::npos)
      << open.output;
  EXPECT_EQ(line_count(open.output), 1) << open.output;
  const Result confined = run("render " + scene + " --confine-to-scene-dir --size 8x8 -q -o " + path("c.png"));
  EXPECT_EQ(confined.exit_code, 1) << confined.output;
  EXPECT_NE(confined.output.find(scene + ": /objects/0/file: "), std::string::npos) << confined.output;
  EXPECT_NE(confined.output.find("refused: outside"), std::string::npos) << confined.output;
  EXPECT_EQ(line_count(confined.output), 1) << confined.output;
  EXPECT_FALSE(fs::exists(path("c.png")));
}

// A scene path that loops or is absurdly long is one line naming the problem, not the
// library's raw "filesystem error" with the whole path.
TEST_F(Cli, ASceneThatIsASymlinkLoopOrAHugeNameIsOneShortLine) {
  fs::create_symlink(path("loop-b"), path("loop-a"));
  fs::create_symlink(path("loop-a"), path("loop-b"));
  const Result loop = run("render " + path("loop-a") + " -o " + path("l.png"));
  EXPECT_EQ(loop.exit_code, 1);
  EXPECT_NE(loop.output.find("Too many levels of symbolic links"), std::string::npos) << loop.output;
  EXPECT_EQ(loop.output.find("filesystem error"), std::string::npos) << loop.output;
  EXPECT_EQ(line_count(loop.output), 1) << loop.output;
  const Result huge = run("render " + std::string(4000, 'n') + " -o " + path("h.png"));
  EXPECT_EQ(huge.exit_code, 1);
  EXPECT_LT(huge.output.size(), 400u) << huge.output.size();
  EXPECT_EQ(line_count(huge.output), 1);
}

// `compare` on an image holding NaN names it and fails, instead of printing "rmse nan".
TEST_F(Cli, CompareRefusesImagesHoldingNaN) {
  const std::string good = path("good.pfm"), bad = path("bad.pfm");
  ASSERT_EQ(run("render cornell --size 4x4 -q -o " + good).exit_code, 0);
  {
    std::ofstream out(bad, std::ios::binary);
    out << "PF\n4 4\n-1\n";
    for (int i = 0; i < 48; ++i) {
      const float v = i == 17 ? std::numeric_limits<float>::quiet_NaN() : 0.5f;
      out.write(reinterpret_cast<const char*>(&v), sizeof v);
    }
  }
  const Result r = run("compare " + bad + " " + good);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.pfm: 1 pixel is not finite"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rmse"), std::string::npos) << r.output;
}

// `compare --surfaces`: each surface's mean in both images. An image against itself is 1
// everywhere; against a copy with the left half doubled, the red wall (on the left) doubles
// and the green wall (on the right) does not.
TEST_F(Cli, CompareSurfacesGivesEachSurfacesMean) {
  const std::string a = path("a.pfm"), b = path("b.pfm");
  ASSERT_EQ(run("render cornell --size 32x32 -q -o " + a).exit_code, 0);
  const Result same = run("compare " + a + " " + a + " --surfaces cornell");
  EXPECT_EQ(same.exit_code, 0) << same.output;
  EXPECT_NE(same.output.find("surface 2 \"back wall\" pixels"), std::string::npos) << same.output;
  EXPECT_NE(same.output.find("ratio 1.00000"), std::string::npos) << same.output;
  EXPECT_EQ(same.output.find("ratio 0."), std::string::npos) << same.output;
  EXPECT_NE(same.output.find("surface 1 \"ceiling\" pixels 108 luminance 0 0 ratio -"), std::string::npos)
      << "the rasterizer's ceiling is black: no ratio" << same.output;
  {
    std::ifstream in(a, std::ios::binary);
    std::string header[3];
    for (auto& h : header) std::getline(in, h);
    std::vector<float> px(32 * 32 * 3);
    in.read(reinterpret_cast<char*>(px.data()), std::streamsize(px.size() * sizeof(float)));
    for (int y = 0; y < 32; ++y)
      for (int x = 0; x < 16; ++x)
        for (int c = 0; c < 3; ++c) px[std::size_t((y * 32 + x) * 3 + c)] *= 2;
    std::ofstream out(b, std::ios::binary);
    out << header[0] << "\n" << header[1] << "\n" << header[2] << "\n";
    out.write(reinterpret_cast<const char*>(px.data()), std::streamsize(px.size() * sizeof(float)));
  }
  const Result half = run("compare " + b + " " + a + " --surfaces cornell");
  EXPECT_NE(half.output.find("surface 4 \"red wall\" pixels"), std::string::npos) << half.output;
  const auto ratio_of = [&](const std::string& name) {
    const auto at = half.output.find("\"" + name + "\"");
    const auto r = half.output.find("ratio ", at);
    return std::stod(half.output.substr(r + 6));
  };
  EXPECT_NEAR(ratio_of("red wall"), 2, 1e-4);
  EXPECT_NEAR(ratio_of("green wall"), 1, 1e-4);
}

// A triangle repeated in the scene is left out of radiosity, and said so; the image is finite.
TEST_F(Cli, RadiosityLeavesRepeatedTrianglesOutAndSaysSo) {
  const std::string scene = path("repeats.json");
  {
    std::ofstream out(scene);
    out << R"({"camera": {"position": [0, 1, 3], "look_at": [0, 1, 0]},
      "materials": {"grey": {"type": "lambert", "albedo": 0.5}},
      "objects": [
        {"name": "floor", "shape": "quad", "center": [0, 0, 0], "size": 4, "normal": [0, 1, 0], "material": "grey"},
        {"name": "plate", "shape": "triangles", "material": "grey",
         "positions": [[-0.5, 0.5, 0], [0.5, 0.5, 0], [0, 1.2, 0]],
         "indices": [[0, 1, 2], [0, 1, 2], [1, 2, 0], [0, 1, 2]]},
        {"name": "lamp", "shape": "quad", "center": [0, 2, 0], "size": 1, "normal": [0, -1, 0], "material": "grey",
         "emission": [5, 5, 5]}]})";
  }
  const Result r = run("render " + scene + " --renderer radiosity --size 16x16 -o " + path("r.pfm"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("radiant: warning: 3 triangles repeat another exactly"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("not finite"), std::string::npos) << r.output;
}

// --tonemap changes how a PNG shows radiance and leaves linear files alone: each PNG pixel is
// the EXR's pixel through the curve (to the 8-bit step), and an unknown curve is refused.
TEST_F(Cli, TheToneCurveShapesPngsAndLeavesExrLinear) {
  const std::string args = "render cornell --size 40x30 --exposure 2 --shading gouraud ";
  ASSERT_EQ(run(args + "-o " + path("plain.exr")).exit_code, 0);
  ASSERT_EQ(run(args + "--tonemap aces -o " + path("aces.exr")).exit_code, 0);
  ASSERT_EQ(run(args + "--tonemap aces -o " + path("aces.png")).exit_code, 0);
  const radiant::Film plain = radiant::read_image(path("plain.exr")), aces_exr = radiant::read_image(path("aces.exr"));
  const radiant::Film aces_png = radiant::read_image(path("aces.png"));
  ASSERT_EQ(aces_png.pixels().size(), plain.pixels().size());
  int above_one = 0;
  for (std::size_t i = 0; i < plain.pixels().size(); ++i) {
    EXPECT_EQ(plain.pixels()[i], aces_exr.pixels()[i]) << i;
    const radiant::Rgb expected = radiant::tone_map(plain.pixels()[i], radiant::ToneCurve::kAcesFitted);
    for (int c = 0; c < 3; ++c)  // an sRGB byte step is at most 1.3% of the linear value above 0.05
      EXPECT_NEAR(aces_png.pixels()[i][c], expected[c], 0.002f + 0.014f * expected[c]) << i;
    above_one += plain.pixels()[i].g > 1;
  }
  EXPECT_GT(above_one, 10) << "the test needs highlights the curve rolls off";
  const Result bad = run(args + "--tonemap agx -o " + path("x.png"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--tonemap: agx not in {clamp,aces}"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(path("x.png")));
}

// --aov adds layers to an EXR, named as docs say; another format is refused before rendering.
TEST_F(Cli, AovsAreExtraExrLayers) {
  const std::string out = path("a.exr");
  const Result r = run("render cornell --size 24x20 -q --aov depth,albedo,material -o " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> names = radiant::exr_channel_names(out);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"B", "G", "R", "albedo.B", "albedo.G", "albedo.R", "depth.Z", "material.id"}));
  const std::vector<float> depth = radiant::read_exr_channel(out, "depth.Z"), id = radiant::read_exr_channel(out, "material.id");
  ASSERT_EQ(depth.size(), 24u * 20u);
  std::size_t seen = 0;
  for (std::size_t i = 0; i < depth.size(); ++i) {
    seen += depth[i] > 0;
    EXPECT_EQ(depth[i] > 0, id[i] >= 0) << i;  // a surface, or nothing (depth 0, id -1)
  }
  EXPECT_GT(seen, depth.size() * 3 / 4);  // the box fills most of the view
  const Result png = run("render cornell --size 24x20 --aov depth -o " + path("a.png"));
  EXPECT_NE(png.exit_code, 0);
  EXPECT_NE(png.output.find("--aov needs an .exr output"), std::string::npos) << png.output;
  EXPECT_FALSE(fs::exists(path("a.png")));
  EXPECT_NE(run("render cornell --aov beauty -o " + path("b.exr")).output.find("--aov: beauty not in"), std::string::npos);
}
