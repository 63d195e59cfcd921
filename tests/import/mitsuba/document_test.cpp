// The XML layer of the Mitsuba importer: <default> and $name substitution, <include>, error
// positions, version, and the limits that keep hostile input harmless.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "radiant/import/mitsuba/loader.h"
#include "radiant/import/mitsuba/xml.h"
#include "radiant/material/texture.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

// The message of the SceneError that loading `text` throws ("" if none is thrown).
std::string load_error(const std::string& text, const std::string& name = "t.xml", const std::string& dir = "") {
  try {
    load_mitsuba_text(text, name, dir);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string load_error_file(const std::string& path) {
  try {
    load_mitsuba_file(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(MitsubaDocument, DefaultsAreSubstitutedAndTheFirstDefinitionWins) {
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0">
      <default name="w" value="320"/>
      <default name="w" value="999"/>
      <default name="h_1" value="200"/>
      <sensor type="perspective">
        <film type="hdrfilm">
          <integer name="width" value="$w"/>
          <integer name="height" value="$h_1"/>
        </film>
      </sensor>
    </scene>)", "t.xml", "");
  EXPECT_EQ(s.settings.width, 320);
  EXPECT_EQ(s.settings.height, 200);
}

TEST(MitsubaDocument, SubstitutionTakesTheLongestName) {
  const MitsubaDocument d = read_mitsuba_document(R"(<scene version="3.0.0">
      <default name="a" value="3"/>
      <default name="ab" value="7"/>
      <float name="x" value="$ab.5 $a $ cost$"/>
    </scene>)", "t.xml", "");
  ASSERT_EQ(d.root.children.size(), 1u);  // the defaults are gone
  EXPECT_EQ(d.root.children[0].attribute("value"), "7.5 3 $ cost$");
}

TEST(MitsubaDocument, UndefinedParameterNamesItAndItsLine) {
  const std::string e = load_error("<scene version=\"3.0.0\">\n  <integer name=\"w\" value=\"$nope\"/>\n</scene>");
  EXPECT_NE(e.find("t.xml:2:3"), std::string::npos) << e;
  EXPECT_NE(e.find("$nope"), std::string::npos) << e;
}

TEST(MitsubaDocument, MalformedXmlGivesFileLineColumn) {
  const std::string e = load_error("<scene version=\"3.0.0\">\n  <shape type=\"obj\">\n</scene>\n");
  // pugixml stops at the mismatched end tag on line 3.
  EXPECT_EQ(e.rfind("t.xml:3:", 0), 0u) << e;
  EXPECT_NE(e.find("invalid XML"), std::string::npos) << e;
  const std::string e2 = load_error("<scene version=\"3.0.0\">\n <float name=\"a\" value=\"1\"\n");
  EXPECT_EQ(e2.rfind("t.xml:", 0), 0u) << e2;
}

TEST(MitsubaDocument, PositionsCountLinesAndByteColumns) {
  EXPECT_EQ(mitsuba_text_position("f", "ab\ncd\nef", 0), "f:1:1");
  EXPECT_EQ(mitsuba_text_position("f", "ab\ncd\nef", 4), "f:2:2");
  EXPECT_EQ(mitsuba_text_position("f", "ab\ncd\nef", 6), "f:3:1");
  EXPECT_EQ(mitsuba_text_position("f", "ab", 99), "f:1:3");
}

TEST(MitsubaDocument, SemanticErrorsNameTheElementsPlace) {
  const std::string e = load_error(
      "<scene version=\"3.0.0\">\n  <sensor type=\"perspective\">\n    <float name=\"fov\" value=\"abc\"/>\n"
      "  </sensor>\n</scene>");
  EXPECT_EQ(e.rfind("t.xml:3:5: <float name=\"fov\">", 0), 0u) << e;
  EXPECT_NE(e.find("not a number"), std::string::npos) << e;
}

TEST(MitsubaDocument, NonFiniteNumbersAreErrors) {
  for (const char* v : {"nan", "inf", "-inf", "1e39", "1e999"}) {
    const std::string e = load_error(std::string("<scene version=\"3.0.0\"><sensor type=\"perspective\">"
                                                 "<float name=\"fov\" value=\"") + v + "\"/></sensor></scene>");
    EXPECT_NE(e.find("not finite"), std::string::npos) << v << ": " << e;
  }
}

TEST(MitsubaDocument, VersionIsRequiredAndChecked) {
  EXPECT_NE(load_error("<scene/>").find("version"), std::string::npos);
  EXPECT_NE(load_error("<scene version=\"three\"/>").find("not of the form"), std::string::npos);
  EXPECT_NE(load_error("<shape version=\"3.0.0\"/>").find("root element must be <scene>"), std::string::npos);
  EXPECT_NE(load_error("").find("invalid XML"), std::string::npos);
}

TEST(MitsubaDocument, OldVersionsGetSnakeCaseNames) {
  const MitsubaDocument d = read_mitsuba_document(R"(<scene version="0.6.0">
      <sensor type="perspective"><transform name="toWorld"><lookAt origin="0,0,0" target="0,0,1" up="0,1,0"/></transform>
        <float name="nearClip" value="1"/></sensor></scene>)", "t.xml", "");
  const MitsubaElement& sensor = d.root.children.at(0);
  EXPECT_EQ(sensor.children.at(0).name(), "to_world");
  EXPECT_EQ(sensor.children.at(0).children.at(0).tag, "lookat");
  EXPECT_EQ(sensor.children.at(1).name(), "near_clip");
  EXPECT_EQ(d.major_version, 0);
}

TEST(MitsubaDocument, IncludesAreSplicedRelativeToTheIncludingFile) {
  test::TempDir dir;
  dir.write("main.xml", R"(<scene version="3.0.0">
      <include filename="parts/materials.xml"/>
      <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="$res"/>
        <integer name="height" value="$res"/></film></sensor>
      <shape type="rectangle"><ref id="red"/></shape>
    </scene>)");
  std::filesystem::create_directories(dir.path() + "/parts");
  dir.write("parts/materials.xml", R"(<scene version="3.0.0">
      <default name="res" value="64"/>
      <include filename="more/colour.xml"/>
      <bsdf type="diffuse" id="red"><rgb name="reflectance" value="$red"/></bsdf>
    </scene>)");
  std::filesystem::create_directories(dir.path() + "/parts/more");
  dir.write("parts/more/colour.xml", R"(<scene version="3.0.0"><default name="red" value="0.8, 0.1, 0.1"/></scene>)");
  const Scene s = load_mitsuba_file(dir.path() + "/main.xml");
  EXPECT_EQ(s.settings.width, 64);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "red");
  const auto& lambert = std::get<Lambert>(s.materials[0].bsdf);
  EXPECT_FLOAT_EQ(lambert.reflectance.r, 0.8f);
  EXPECT_FLOAT_EQ(lambert.reflectance.b, 0.1f);
}

// Mitsuba's lookup: a relative name is tried in the main scene's folder, then in the <path>
// search folders, then beside the file that names it. A scene that keeps its parts, meshes and
// textures in a shared folder loads through one <path>.
TEST(MitsubaDocument, PathAddsSearchFoldersForIncludesMeshesAndTextures) {
  namespace fs = std::filesystem;
  test::TempDir dir;
  fs::create_directories(dir.path() + "/scene");
  fs::create_directories(dir.path() + "/shared/parts");
  fs::create_directories(dir.path() + "/shared/meshes");
  fs::create_directories(dir.path() + "/shared/textures");
  dir.write("scene/main.xml", R"(<scene version="3.0.0">
      <path value="../shared"/>
      <include filename="parts/objects.xml"/>
    </scene>)");
  // Included from the shared folder; its own include names a file that exists both in the
  // main scene's folder and beside it: the main folder's wins.
  dir.write("shared/parts/objects.xml", R"(<scene version="3.0.0">
      <include filename="colour.xml"/>
      <shape type="obj"><string name="filename" value="meshes/quad.obj"/>
        <bsdf type="diffuse"><texture type="bitmap" name="reflectance">
          <string name="filename" value="textures/grey.pfm"/></texture></bsdf></shape>
      <shape type="rectangle"><bsdf type="diffuse"><rgb name="reflectance" value="$red"/></bsdf></shape>
    </scene>)");
  dir.write("scene/colour.xml", R"(<scene version="3.0.0"><default name="red" value="0.9, 0.1, 0.1"/></scene>)");
  dir.write("shared/parts/colour.xml", R"(<scene version="3.0.0"><default name="red" value="0.1, 0.1, 0.9"/></scene>)");
  dir.write("shared/meshes/quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nf 1/1 2/2 3/3 4/4\n");
  dir.write("shared/textures/grey.pfm", std::string("PF\n1 1\n-1\n") + std::string("\0\0\0?\0\0\0?\0\0\0?", 12));
  const Scene s = load_mitsuba_file(dir.path() + "/scene/main.xml");
  ASSERT_EQ(s.meshes.size(), 2u);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_FLOAT_EQ(eval_texture(s.textures[0], {0.5f, 0.5f}).g, 0.5f);
  const auto& red = std::get<Lambert>(s.materials.at(s.meshes[1].face_material[0]).bsdf);
  EXPECT_FLOAT_EQ(red.reflectance.r, 0.9f);
  // Without the <path>, the mesh is not found: one line naming the file and the element.
  dir.write("scene/alone.xml", R"(<scene version="3.0.0">
      <shape type="obj"><string name="filename" value="meshes/quad.obj"/></shape></scene>)");
  const std::string missing = load_error_file(dir.path() + "/scene/alone.xml");
  EXPECT_NE(missing.find("alone.xml:2:"), std::string::npos) << missing;
  EXPECT_NE(missing.find("quad.obj: file not found"), std::string::npos) << missing;
  EXPECT_EQ(missing.find('\n'), std::string::npos) << missing;
  // A search folder that does not exist is an error naming the element.
  dir.write("scene/nowhere.xml", R"(<scene version="3.0.0"><path value="no/such/folder"/></scene>)");
  const std::string no_folder = load_error_file(dir.path() + "/scene/nowhere.xml");
  EXPECT_NE(no_folder.find("nowhere.xml:1:"), std::string::npos) << no_folder;
  EXPECT_NE(no_folder.find("search folder"), std::string::npos) << no_folder;
}

TEST(MitsubaDocument, IncludeCyclesAndMissingFilesAreErrors) {
  test::TempDir dir;
  const std::string a = dir.write("a.xml", R"(<scene version="3.0.0"><include filename="b.xml"/></scene>)");
  dir.write("b.xml", R"(<scene version="3.0.0">
  <include filename="a.xml"/></scene>)");
  try {
    load_mitsuba_file(a);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("b.xml:2:3"), std::string::npos) << m;
    EXPECT_NE(m.find("include cycle"), std::string::npos) << m;
  }
  const std::string self = dir.write("self.xml", R"(<scene version="3.0.0"><include filename="self.xml"/></scene>)");
  EXPECT_THROW(load_mitsuba_file(self), SceneError);
  const std::string missing = load_error(R"(<scene version="3.0.0"><include filename="nowhere.xml"/></scene>)",
                                         "t.xml", dir.path());
  EXPECT_NE(missing.find("cannot open included file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.xml"), std::string::npos) << missing;
}

TEST(MitsubaDocument, HostileInputFailsCleanly) {
  std::string deep = "<scene version=\"3.0.0\">";
  for (int i = 0; i < 5000; ++i) deep += "<bsdf type=\"twosided\">";
  for (int i = 0; i < 5000; ++i) deep += "</bsdf>";
  deep += "</scene>";
  EXPECT_NE(load_error(deep).find("nested more than"), std::string::npos);
  // A bsdf that contains a reference to itself.
  EXPECT_NE(load_error(R"(<scene version="3.0.0"><bsdf type="twosided" id="a"><ref id="a"/></bsdf>
      <shape type="cube"><ref id="a"/></shape></scene>)").find("nested more than"), std::string::npos);
  EXPECT_NE(load_error(R"(<scene version="3.0.0"><shape type="cube"><ref id="zz"/></shape></scene>)").find("no object has id"),
            std::string::npos);
  EXPECT_NE(load_error(R"(<scene version="3.0.0"><bsdf type="diffuse" id="a"/><bsdf type="diffuse" id="a"/></scene>)")
                .find("already used"), std::string::npos);
  EXPECT_NE(load_error(R"(<scene version="3.0.0"><sensor type="perspective"><film type="hdrfilm">
      <integer name="width" value="99999999999"/></film></sensor></scene>)").find("outside"), std::string::npos);
}

// A 400 KB <default> used 20000 times would expand to 8 GB: substitution stops at 64 MiB in
// all, with an error naming the parameter (the process stays small).
TEST(MitsubaDocument, SubstitutionCannotAmplifyASmallFile) {
  std::string doc = "<scene version=\"3.0.0\"><default name=\"big\" value=\"" + std::string(400000, 'x') + "\"/>";
  for (int i = 0; i < 20000; ++i) doc += "<float name=\"f\" value=\"$big\"/>";
  doc += "</scene>";
  const std::string e = load_error(doc);
  EXPECT_NE(e.find("$big"), std::string::npos) << e.substr(0, 200);
  EXPECT_NE(e.find("more than 64 MiB"), std::string::npos) << e.substr(0, 200);
}

}  // namespace
}  // namespace radiant
