// The command line as a user meets it: exit codes, one-line errors, nothing half-written.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace {

struct Result {
  int exit_code;
  std::string output;  // stdout and stderr together
};

Result run(const std::string& args) {
  const std::string command = std::string(RADIANT_BINARY) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, ""};
  std::string out;
  std::array<char, 4096> buf;
  while (std::size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("radiant-cli-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  fs::path dir_;
};

int line_count(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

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
