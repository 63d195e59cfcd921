// Files read from outside the scene's folder (issue 14): every format's way of naming another
// file is listed in one warning, and refused before it is opened when the import is confined.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "radiant/import/scene_loader.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

namespace fs = std::filesystem;

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

std::string json_scene_with_mesh(const std::string& file) {
  return R"({"camera": {"position": [0, 0, 3], "look_at": [0, 0, 0], "fov": 40},
             "materials": {"m": {"type": "lambert"}},
             "lights": [{"type": "point", "position": [0, 0, 3], "intensity": [1, 1, 1]}],
             "objects": [{"shape": "mesh", "file": ")" + file + R"(", "material": "m"}]})";
}

// A scene folder `scene/` with a sibling `shared/` it reaches into.
class FilesOutside : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::create_directories(fs::path(dir_.path()) / "scene");
    fs::create_directories(fs::path(dir_.path()) / "shared");
  }
  std::string write(const std::string& name, const std::string& text) const { return dir_.write(name, text); }

  // Loads `scene`, returning the warnings joined by newlines; confined: refuses what lies outside.
  std::string warnings_loading(const std::string& scene, bool confined) {
    ImportReport report;
    if (confined) report.set_access(FileAccess::confined_to(folder_of_scene(scene).string()));
    load_scene_file(scene, &report);
    std::string all;
    for (const std::string& w : report.warnings()) all += w + "\n";
    return all;
  }
  // The message of the SceneError loading `scene` confined throws, or "" if none.
  std::string refusal_loading(const std::string& scene) {
    try {
      warnings_loading(scene, true);
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  }

  test::TempDir dir_;
};

TEST_F(FilesOutside, AJsonMeshOutsideIsListedOnceAndRefusedWhenConfined) {
  const std::string mesh = write("shared/tri.obj", kTriangleObj);
  const std::string scene = write("scene/s.json", json_scene_with_mesh("../shared/tri.obj"));
  const std::string warnings = warnings_loading(scene, false);
  EXPECT_NE(warnings.find("s.json: read 1 file(s) from outside its folder: "), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("shared/tri.obj"), std::string::npos) << warnings;
  const std::string refused = refusal_loading(scene);
  EXPECT_NE(refused.find("s.json: /objects/0/file:"), std::string::npos) << refused;
  EXPECT_NE(refused.find("outside"), std::string::npos) << refused;
}

TEST_F(FilesOutside, FilesInsideTheFolderNeedNoWarning) {
  write("scene/tri.obj", kTriangleObj);
  const std::string scene = write("scene/s.json", json_scene_with_mesh("tri.obj"));
  EXPECT_EQ(warnings_loading(scene, false), "");
  EXPECT_EQ(warnings_loading(scene, true), "");
}

TEST_F(FilesOutside, AnMtlLibraryOutsideIsRefusedWhenConfinedNamingTheLibrary) {
  write("shared/m.mtl", "newmtl red\nKd 0.8 0.1 0.1\n");
  const std::string obj = write("scene/m.obj", "mtllib ../shared/m.mtl\nusemtl red\n" + kTriangleObj);
  EXPECT_NE(warnings_loading(obj, false).find("shared/m.mtl"), std::string::npos);
  const std::string refused = refusal_loading(obj);
  EXPECT_NE(refused.find("m.obj: cannot open "), std::string::npos) << refused;
  EXPECT_NE(refused.find("shared/m.mtl: refused: outside"), std::string::npos) << refused;
}

// assimp puts the mesh's folder before an absolute mtllib ("scene//abs/x.mtl"): the absolute
// file is the one meant, listed, and refused when confined (it was taken for a missing file).
TEST_F(FilesOutside, AnAbsoluteMtlLibraryIsTheFileItNames) {
  const std::string mtl = write("shared/abs.mtl", "newmtl red\nKd 0.8 0.1 0.1\n");
  const std::string obj = write("scene/m.obj", "mtllib " + mtl + "\nusemtl red\n" + kTriangleObj);
  EXPECT_NE(warnings_loading(obj, false).find("from outside its folder: " + mtl), std::string::npos) << warnings_loading(obj, false);
  EXPECT_NE(refusal_loading(obj).find(mtl + ": refused: outside"), std::string::npos) << refusal_loading(obj);
}

TEST_F(FilesOutside, AnMtlLibraryThatIsAFolderIsNamed) {
  const std::string obj = write("scene/m.obj", "mtllib ../\nusemtl red\n" + kTriangleObj);
  try {
    warnings_loading(obj, false);
    FAIL() << "a folder as MTL library was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("m.obj: cannot open "), std::string::npos) << e.what();
  }
}

// Loads `scene` (confined or not) in a child that an alarm ends after 20 s, and exits 0 if
// the load is refused with a message holding `expected` (2: another message, 3: loaded).
[[noreturn]] void refused_within_20_s(const std::string& scene, bool confined, const std::string& expected) {
  ::alarm(20);  // opening a FIFO would wait for a writer for ever
  try {
    ImportReport report;
    if (confined) report.set_access(FileAccess::confined_to(folder_of_scene(scene).string()));
    load_scene_file(scene, &report);
  } catch (const SceneError& e) {
    std::_Exit(std::string(e.what()).find(expected) != std::string::npos ? 0 : 2);
  }
  std::_Exit(3);
}

// A FIFO named as an MTL library or a glTF buffer is refused by its status, never opened (it
// would wait for a writer for ever); confined, a file outside is refused before it is opened.
TEST_F(FilesOutside, AFifoIsRefusedWithoutBeingOpened) {
  const std::string fifo = (fs::path(dir_.path()) / "scene" / "f.mtl").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string obj = write("scene/m.obj", "mtllib f.mtl\nusemtl red\n" + kTriangleObj);
  EXPECT_EXIT(refused_within_20_s(obj, false, "f.mtl: not a regular file"), ::testing::ExitedWithCode(0), "");
  const std::string outside = (fs::path(dir_.path()) / "shared" / "f.bin").string();
  ASSERT_EQ(::mkfifo(outside.c_str(), 0600), 0);
  const std::string gltf = write("scene/t.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"uri": "../shared/f.bin", "byteLength": 36}], "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]}]})");
  EXPECT_EXIT(refused_within_20_s(gltf, true, "f.bin: refused: outside"), ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(refused_within_20_s(gltf, false, "f.bin: not a regular file"), ::testing::ExitedWithCode(0), "");
}

TEST_F(FilesOutside, AMissingMtlLibraryIsAWarningNamingIt) {
  const std::string obj = write("scene/m.obj", "mtllib nowhere.mtl\nusemtl red\n" + kTriangleObj);
  const std::string warnings = warnings_loading(obj, false);
  EXPECT_NE(warnings.find("names file(s) that do not exist"), std::string::npos) << warnings;
  EXPECT_NE(warnings.find("nowhere.mtl"), std::string::npos) << warnings;
}

TEST_F(FilesOutside, AGltfBufferOutsideIsRefusedWhenConfined) {
  // One triangle whose positions live in a buffer file beside the scene folder.
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::string bin = (fs::path(dir_.path()) / "shared" / "tri.bin").string();
  std::ofstream(bin, std::ios::binary).write(reinterpret_cast<const char*>(positions), sizeof positions);
  const std::string gltf = write("scene/tri.gltf", R"({"asset": {"version": "2.0"}, "scene": 0,
    "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "buffers": [{"uri": "../shared/tri.bin", "byteLength": 36}],
    "bufferViews": [{"buffer": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}]})");
  EXPECT_NE(warnings_loading(gltf, false).find("tri.bin"), std::string::npos);
  const std::string refused = refusal_loading(gltf);
  EXPECT_NE(refused.find("tri.bin: refused: outside"), std::string::npos) << refused;
}

TEST_F(FilesOutside, APbrtIncludeOutsideIsRefusedAtItsLine) {
  write("shared/camera.pbrt", "LookAt 0 0 3  0 0 0  0 1 0\n");
  const std::string scene = write("scene/s.pbrt", "\nInclude \"../shared/camera.pbrt\"\nCamera \"perspective\"\nWorldBegin\n"
                                                  "Shape \"sphere\"\n");
  EXPECT_NE(warnings_loading(scene, false).find("shared/camera.pbrt"), std::string::npos);
  const std::string refused = refusal_loading(scene);
  EXPECT_NE(refused.find("s.pbrt:2:"), std::string::npos) << refused;
  EXPECT_NE(refused.find("refused: outside"), std::string::npos) << refused;
}

TEST_F(FilesOutside, AMitsubaIncludeOutsideIsRefusedAtItsElement) {
  write("shared/part.xml", R"(<scene version="3.0.0"><shape type="sphere"/></scene>)");
  const std::string scene = write("scene/s.xml", R"(<scene version="3.0.0">
  <include filename="../shared/part.xml"/>
</scene>)");
  EXPECT_NE(warnings_loading(scene, false).find("shared/part.xml"), std::string::npos);
  const std::string refused = refusal_loading(scene);
  EXPECT_NE(refused.find("s.xml:2:"), std::string::npos) << refused;
  EXPECT_NE(refused.find("refused: outside"), std::string::npos) << refused;
}

TEST_F(FilesOutside, AMeshFileLargerThanTheLimitIsRefusedBeforeItIsRead) {
  // Sparse: 2 GiB of holes, which assimp's STL reader would hold whole.
  const std::string stl = write("scene/huge.stl", "");
  fs::resize_file(stl, std::uintmax_t(2) << 30);
  try {
    warnings_loading(stl, false);
    FAIL() << "a 2 GiB mesh file was read";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("2048 MiB; meshes are read from files of at most 1024 MiB"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace radiant
