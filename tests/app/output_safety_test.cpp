// The command line never loses a file (docs/reliability.md): outputs are checked before any
// work, may not be inputs or each other, a full disk fails loudly and keeps the old image, and
// a side file that fails at the end does not cost the image.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/cli_runner.h"
#include "support/small_disk.h"

namespace fs = std::filesystem;

using Result = radiant::test::CliResult;
using OutputSafety = radiant::test::CliTest;
using radiant::test::file_text;

namespace {
Result run(const std::string& args) { return radiant::test::run_radiant(args); }
}  // namespace

TEST_F(OutputSafety, ACheckpointOrImageOverTheSceneIsRefusedAndTheSceneKept) {
  const std::string scene = path("s.json");
  ASSERT_EQ(run("show-scene cornell > " + scene).exit_code, 0);
  const std::string before = file_text(scene);
  // By another spelling of the same file, too: compared as files, not as strings.
  const std::string other_spelling = (dir_ / "." / "s.json").string();
  for (const std::string& args : {"--renderer path --spp 1 --checkpoint " + other_spelling + " -o " + path("a.png"),
                                  "--renderer path -o " + other_spelling + ".png --checkpoint " + scene}) {
    const Result r = run("render " + scene + " --size 8x8 " + args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find("is the scene"), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(file_text(scene), before) << args;
  }
  EXPECT_NE(run("render " + scene + " --size 8x8 -o " + scene).exit_code, 0);  // not an image format either
  EXPECT_EQ(file_text(scene), before);
}

TEST_F(OutputSafety, TwoOutputsInOneFileAreRefusedBeforeWork) {
  const Result r = run("render cornell --renderer path --size 8x8 --checkpoint " + path("x.exr") + " -o " + path("x.exr"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("each output needs its own file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(path("x.exr")));
}

TEST_F(OutputSafety, SideFilesInMissingFoldersAreRefusedBeforeWork) {
  for (const std::string& args : {"--renderer path --checkpoint " + path("nodir/c.ckpt"),
                                  "--renderer radiosity --save-solution " + path("nodir/s.sol"),
                                  std::string("-o ") + path("nodir/a.png")}) {
    const Result r = run("render cornell --size 8x8 " + args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find("no such folder"), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(r.output.find("radiant: builtin:cornell"), std::string::npos) << "rendered anyway: " << r.output;
  }
  const Result empty = run("render cornell --size 8x8 -o ''");
  EXPECT_NE(empty.exit_code, 0);
  EXPECT_NE(empty.output.find("empty file name"), std::string::npos) << empty.output;
  EXPECT_FALSE(fs::exists("cornell.png.tmp"));
}

TEST_F(OutputSafety, ACompareDifferenceOverAnInputIsRefused) {
  const std::string a = path("a.pfm");
  ASSERT_EQ(run("render cornell --size 8x8 -q -o " + a).exit_code, 0);
  const std::string before = file_text(a);
  const Result r = run("compare " + a + " " + a + " -d " + a);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("refusing to write over an input"), std::string::npos) << r.output;
  EXPECT_EQ(file_text(a), before);
}

// On an 8 KiB disk holding a good image, a 64x64 render cannot fit: the command fails, names
// the reason, and the old image is untouched (it used to exit 0 with a.png emptied). Where the
// test may not mount a tmpfs, the writer's own tests (tests/image) cover the case through
// FaultyFileOps; here the same command runs on an ordinary folder and must succeed.
TEST_F(OutputSafety, AFullDiskFailsTheRenderAndKeepsTheOldImage) {
  radiant::test::SmallDisk disk(8192);
  const std::string target = disk.mounted() ? disk.file("a.png") : path("a.png");
  ASSERT_EQ(run("render cornell --size 8x8 -q -o " + target).exit_code, 0);
  const std::string before = file_text(target);
  const Result r = run("render cornell --size 64x64 -q -o " + target);
  if (disk.mounted()) {
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
    EXPECT_EQ(file_text(target), before);
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(disk.path())) ++entries;
    EXPECT_EQ(entries, 1u);  // no temporary left
  } else {
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(file_text(target), before);
  }
}

// When the disk fills under both the image and a checkpoint, both failures are said (the
// checkpoint's used to be lost behind the image's).
TEST_F(OutputSafety, WhenTheImageAndASideFileBothFailBothAreSaid) {
  // No file may grow past 8 KiB (any user may set that limit); writes beyond it fail with EFBIG
  // as on a full disk, once SIGXFSZ (which would end the program) is ignored.
  const Result r = radiant::test::run_radiant_after(
      "trap '' XFSZ; ulimit -f 8", "render cornell --renderer path --spp 1 --size 64x64 -q --checkpoint " + path("c.ckpt") +
                                      " -o " + path("a.pfm"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("c.ckpt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("a.pfm"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("the image was written"), std::string::npos) << r.output;
  EXPECT_EQ(radiant::test::line_count(r.output), 2) << r.output;
}

namespace {

// The estimate a refused render names, in GiB ("needs about 1.6 GiB"), or -1.
double estimated_gib(const std::string& output) {
  const auto at = output.find("needs about ");
  return at == std::string::npos ? -1 : std::stod(output.substr(at + 12));
}

// Peak resident memory, in GiB, of `radiant ARGS` run to the end (exit status in *code).
double peak_gib(const std::vector<std::string>& args, int* code) {
  const pid_t child = ::fork();
  if (child == 0) {
    std::vector<char*> argv{const_cast<char*>(RADIANT_BINARY)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(RADIANT_BINARY, argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  ::wait4(child, &status, 0, &usage);
  *code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return double(usage.ru_maxrss) / (1 << 20);  // ru_maxrss is in KiB
}

}  // namespace

// A render too large for the memory it may use is refused before it allocates, naming what it
// needs and --max-memory (a 16384^2 raster used to pass 8 GB within 14 s, and shadow maps of
// 8192 texels took gigabytes even for a 16x16 image).
TEST_F(OutputSafety, ARenderThatWouldNotFitIsRefusedBeforeItAllocates) {
  for (const std::string& args : {std::string("--size 4096x4096 --renderer path --max-memory 0.5"),
                                  std::string("--size 16x16 --shadow-map-res 8192 --max-memory 1"),
                                  std::string("--size 8192x8192 --supersample 8 --max-memory 4")}) {
    const Result r = run("render cornell -q -o " + path("m.png") + " " + args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find("more than --max-memory"), std::string::npos) << args << ": " << r.output;
    EXPECT_GT(estimated_gib(r.output), 0.5) << args << ": " << r.output;
    EXPECT_FALSE(fs::exists(path("m.png"))) << args;
  }
}

// The estimate is an upper bound of what the render really takes (less the program itself):
// measured peaks of a shadow-mapped raster render and a path-traced one stay under it.
// The sky's 16 distant sources make 16 maps, and the one being drawn has its visibility
// buffer beside them (the estimate missed it: 1.0 GiB estimated, 1.26 GiB peak).
TEST_F(OutputSafety, TheMemoryEstimateBoundsTheRealPeak) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"cornell", "--size", "16x16", "--shadow-map-res", "2048"},
        std::vector<std::string>{"sky", "--size", "8x8", "--shadow-map-res", "2048", "--light-samples", "16"},
        std::vector<std::string>{"cornell", "--size", "2048x2048", "--renderer", "path", "--spp", "1"}}) {
    std::string joined;
    for (const std::string& a : args) joined += a + " ";
    const double estimate = estimated_gib(run("render -q --max-memory 0.01 -o " + path("e.png") + " " + joined).output);
    ASSERT_GT(estimate, 0.1) << joined;
    std::vector<std::string> full{"render", "-q", "-o", path("e.png")};
    full.insert(full.end(), args.begin(), args.end());
    int code = -1;
    const double peak = peak_gib(full, &code);
    EXPECT_EQ(code, 0) << joined;
    EXPECT_LT(peak, estimate + 0.15) << joined << ": estimate " << estimate << " GiB, peak " << peak << " GiB";
    EXPECT_GT(peak, 0.5 * estimate) << joined << ": the estimate is far too pessimistic";
  }
}

// An existing output that is a FIFO or a device would be replaced by the finished file's
// rename: refused before work (`--checkpoint /dev/null` as root would have replaced /dev/null).
TEST_F(OutputSafety, AnOutputThatIsAFifoIsRefused) {
  const std::string fifo = path("out.png");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const Result r = run("render cornell --size 8x8 -o " + fifo);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("not a regular file"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_fifo(fifo));
  // Reading one is refused too, instead of waiting for ever.
  const Result c = run("compare " + fifo + " " + fifo);
  EXPECT_NE(c.exit_code, 0);
  EXPECT_NE(c.output.find("not a regular file"), std::string::npos) << c.output;
}

// The temporary's name is short and its own: an output name near the 255-byte limit still
// works (".tmp-PID-N" appended to it used to overflow the limit, after the render).
TEST_F(OutputSafety, AnOutputNameNearTheLengthLimitIsWritten) {
  const std::string name = std::string(250, 'a') + ".png";
  const Result r = run("render cornell --size 8x8 -q -o " + path(name));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(path(name)));
}

// The files a scene reads are inputs too: its meshes and the files it includes may not be
// written over (a --checkpoint on a scene's mesh used to replace the mesh, exit 0).
TEST_F(OutputSafety, TheScenesOwnFilesAreNotWrittenOver) {
  const std::string mesh = write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const std::string json = write("s.json", R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"m": {"type": "lambert"}}, "objects": [{"shape": "mesh", "file": "tri.obj", "material": "m"}],
      "lights": [{"type": "point", "position": [0, 0, 3], "intensity": 1}]})");
  write("part.pbrt", "Shape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0] \"integer indices\" [0 1 2]\n");
  const std::string pbrt = write("s.pbrt", "LookAt 0 0 5  0 0 0  0 1 0\nCamera \"perspective\"\nWorldBegin\n"
                                           "LightSource \"point\" \"point3 from\" [0 0 3]\nInclude \"part.pbrt\"\n");
  for (const auto& [scene, victim] : {std::pair{json, mesh}, std::pair{pbrt, path("part.pbrt")}}) {
    const std::string before = file_text(victim);
    const Result r = run("render " + scene + " --renderer path --spp 1 --size 8x8 -o " + path("o.png") + " --checkpoint " + victim);
    EXPECT_NE(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("a file the scene reads"), std::string::npos) << r.output;
    EXPECT_EQ(file_text(victim), before) << victim;
  }
}
