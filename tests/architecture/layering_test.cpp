// The folders of src/radiant/ form layers in data-flow order (docs/design.md): a folder may
// include its own headers and those of folders below it, never one above it or beside it.
// So a renderer cannot reach into an importer, and raster and trace stay independent.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Lower numbers lie lower. Folders of one number are siblings that must not include each other.
const std::map<std::string, int> kLayers = {
    {"math", 0},     {"util", 0},  {"color", 1},        {"image", 2},          {"geometry", 3},
    {"material", 4}, {"light", 5}, {"scene", 6},        {"import", 7},         {"render", 8},
    {"render/raster", 9},          {"render/trace", 9}, {"render/radiosity", 10}, {"live", 11}};

// The layer a path under src/radiant/ belongs to: its two-level folder if that is a layer
// (render/trace), else its first folder (import/pbrt belongs to import).
std::string layer_of(const std::string& path) {
  const auto first = path.find('/');
  if (first == std::string::npos) return "";
  const auto second = path.find('/', first + 1);
  if (second != std::string::npos && kLayers.count(path.substr(0, second))) return path.substr(0, second);
  return path.substr(0, first);
}

struct Include {
  std::string file;  // relative to src/radiant
  int line;
  std::string target;  // relative to src/radiant
};

std::vector<Include> radiant_includes(const fs::path& root) {
  static const std::regex include_line(R"(^\s*#\s*include\s*"radiant/([^"]+)\")");
  std::vector<Include> out;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string file = fs::relative(entry.path(), root).generic_string();
    std::ifstream in(entry.path());
    std::string text;
    int line = 0;
    while (std::getline(in, text)) {
      ++line;
      std::smatch m;
      if (std::regex_search(text, m, include_line)) out.push_back({file, line, m[1].str()});
    }
  }
  return out;
}

// Whether a file of layer `from` may include a header of layer `to`.
bool allowed(const std::string& from, const std::string& to) {
  if (from == to) return true;
  return kLayers.at(to) < kLayers.at(from);
}

TEST(Layering, EveryFolderOfTheSourceTreeIsALayer) {
  const fs::path root = fs::path(RADIANT_SOURCE_DIR) / "src/radiant";
  ASSERT_TRUE(fs::is_directory(root)) << root;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string file = fs::relative(entry.path(), root).generic_string();
    EXPECT_EQ(kLayers.count(layer_of(file)), 1u) << file << " lies in no known layer: add its folder to kLayers";
  }
}

TEST(Layering, NoFolderIncludesOneAboveOrBesideIt) {
  const auto includes = radiant_includes(fs::path(RADIANT_SOURCE_DIR) / "src/radiant");
  ASSERT_GT(includes.size(), 300u);  // the scan found the tree
  for (const Include& inc : includes) {
    const std::string from = layer_of(inc.file), to = layer_of(inc.target);
    ASSERT_TRUE(kLayers.count(from) && kLayers.count(to)) << inc.file << ":" << inc.line;
    EXPECT_TRUE(allowed(from, to)) << inc.file << ":" << inc.line << ": " << from << " includes " << inc.target;
  }
}

// One concept per file, files that stay short: a file past 500 lines holds more than one idea.
TEST(Layering, NoSourceFileIsLongerThan500Lines) {
  std::size_t files = 0;
  for (const char* folder : {"src", "app", "tests", "bench"}) {
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(RADIANT_SOURCE_DIR) / folder)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".h")) continue;
      std::ifstream in(entry.path());
      std::size_t lines = 0;
      for (std::string text; std::getline(in, text);) ++lines;
      EXPECT_LE(lines, 500u) << entry.path();
      ++files;
    }
  }
  EXPECT_GT(files, 300u);  // the scan found the tree
}

TEST(Layering, TheRuleCatchesAnUpwardInclude) {
  // The rule itself, on the cycles this layering ended: a light including the scene, geometry
  // including the scene, the rasterizer including the tracer.
  EXPECT_FALSE(allowed("light", "scene"));
  EXPECT_FALSE(allowed("geometry", "scene"));
  EXPECT_FALSE(allowed("render/raster", "render/trace"));
  EXPECT_TRUE(allowed("render/radiosity", "render/trace"));
  EXPECT_TRUE(allowed("import", "light"));
  EXPECT_EQ(layer_of("import/pbrt/builder.cpp"), "import");
  EXPECT_EQ(layer_of("render/trace/path_integrator.cpp"), "render/trace");
}

}  // namespace
