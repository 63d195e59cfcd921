// Scenes the loader must refuse: each gives a SceneError whose message names the file and the
// JSON pointer of the offending value ("bad.json: /materials/red/albdo: unknown key ...").

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using nlohmann::json;
using radiant::test::kSceneData;

namespace {

// A valid scene using every section; each error case changes one value in it.
json valid_scene() {
  return json::parse(R"({
    "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
    "render": {"width": 64, "height": 32},
    "materials": {"red": {"type": "lambert", "albedo": [0.5, 0.1, 0.1]},
                  "shiny": {"type": "phong", "kd": 0.5, "ks": 0.3, "exponent": 10}},
    "lights": [{"type": "point", "position": [0, 5, 0], "intensity": 10},
               {"type": "distant", "direction": [0, -1, 0], "irradiance": 1}],
    "objects": [{"shape": "triangles", "material": "red", "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],
                 "indices": [[0, 1, 2]], "transform": [{"translate": [0, 0, 0]}]},
                {"shape": "quad", "material": "shiny", "emission": [1, 1, 1]},
                {"shape": "mesh", "file": "cube_quads.obj", "material": "red"}]
  })");
}

std::string error_of(const std::string& text) {
  try {
    load_scene_json(text, "bad.json", kSceneData);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

struct ErrorCase {
  std::string pointer;  // the value to change
  std::string value;    // its new value as JSON text; empty removes it
  std::string place;    // the JSON pointer the message must name
  std::string what;     // and a phrase it must contain
};

void PrintTo(const ErrorCase& c, std::ostream* os) {
  *os << c.pointer << " = " << (c.value.empty() ? "(removed)" : c.value);
}

class SceneErrors : public ::testing::TestWithParam<ErrorCase> {};

}  // namespace

TEST(SceneErrorsFixture, TheUnchangedSceneLoads) {
  EXPECT_NO_THROW(load_scene_json(valid_scene().dump(), "good.json", kSceneData));
}

TEST_P(SceneErrors, MessageNamesFileAndPlace) {
  const ErrorCase& c = GetParam();
  json doc = valid_scene();
  const json::json_pointer ptr(c.pointer);
  if (!c.value.empty()) doc[ptr] = json::parse(c.value);
  else doc[ptr.parent_pointer()].erase(ptr.back());
  const std::string message = error_of(doc.dump(2));
  EXPECT_EQ(message.rfind("bad.json: " + c.place + ": ", 0), 0u) << message;
  EXPECT_NE(message.find(c.what), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;  // one line
}

const ErrorCase kUnknownKeys[] = {
    {"/materials/red/albdo", "0.5", "/materials/red/albdo", "unknown key"},
    {"/colour", "1", "/colour", "unknown key"},
    {"/camera/zoom", "2", "/camera/zoom", "unknown key"},
    {"/render/samples", "16", "/render/samples", "unknown key"},
    {"/lights/0/color", "1", "/lights/0/color", "unknown key"},
    {"/lights/1/position", "[0, 1, 0]", "/lights/1/position", "unknown key"},
    {"/materials/shiny/albedo", "0.5", "/materials/shiny/albedo", "unknown key"},
    {"/objects/0/colour", "1", "/objects/0/colour", "unknown key"},
    {"/objects/1/radius", "1", "/objects/1/radius", "unknown key"},
    {"/objects/0/transform/0", R"({"skew": 1})", "/objects/0/transform/0/skew", "unknown key"},
    {"/objects/0/transform/0/rotate", "1", "/objects/0/transform/0", "exactly one key"},
    {"/objects/0/transform/0", R"({"rotate": {"axis": [0, 1, 0], "angle": 5, "pivot": 0}})",
     "/objects/0/transform/0/rotate/pivot", "unknown key"},
};
INSTANTIATE_TEST_SUITE_P(UnknownKeys, SceneErrors, ::testing::ValuesIn(kUnknownKeys));

const ErrorCase kUnknownNames[] = {
    {"/materials/red/type", R"("glass")", "/materials/red/type", "unknown value \"glass\""},
    {"/objects/0/material", R"("blue")", "/objects/0/material", "unknown material \"blue\""},
    {"/objects/0/shape", R"("klein_bottle")", "/objects/0/shape", "unknown value"},
    {"/lights/0/type", R"("laser")", "/lights/0/type", "unknown value"},
    {"/render/shading", R"("smooth")", "/render/shading", "unknown value"},
    {"/materials/shiny/lobe", R"("ward")", "/materials/shiny/lobe", "unknown value"},
    {"/objects/3", R"({"shape": "sphere", "material": "red", "kind": "cube"})", "/objects/3/kind", "unknown value"},
};
INSTANTIATE_TEST_SUITE_P(UnknownNames, SceneErrors, ::testing::ValuesIn(kUnknownNames));

const ErrorCase kMissingKeys[] = {
    {"/camera", "", "/camera", "missing required key"},
    {"/objects", "", "/objects", "missing required key"},
    {"/camera/position", "", "/camera/position", "missing required key"},
    {"/camera/look_at", "", "/camera/look_at", "missing required key"},
    {"/lights/0/intensity", "", "/lights/0/intensity", "missing required key"},
    {"/lights/0/position", "", "/lights/0/position", "missing required key"},
    {"/lights/1/direction", "", "/lights/1/direction", "missing required key"},
    {"/lights/1/irradiance", "", "/lights/1/irradiance", "missing required key"},
    {"/materials/red/type", "", "/materials/red/type", "missing required key"},
    {"/objects/0/shape", "", "/objects/0/shape", "missing required key"},
    {"/objects/0/material", "", "/objects/0/material", "missing required key"},
    {"/objects/0/indices", "", "/objects/0/indices", "missing required key"},
    {"/objects/2/file", "", "/objects/2/file", "missing required key"},
};
INSTANTIATE_TEST_SUITE_P(MissingKeys, SceneErrors, ::testing::ValuesIn(kMissingKeys));

const ErrorCase kWrongTypes[] = {
    {"/render/width", R"("64")", "/render/width", "expected an integer, got string"},
    {"/camera/position", "[1, 2]", "/camera/position", "array of 3 elements"},
    {"/materials/red/albedo", R"("red")", "/materials/red/albedo", "no texture named 'red'"},  // a string names a texture
    {"/materials", "[]", "/materials", "expected an object"},
    {"/lights", "{}", "/lights", "expected an array"},
    {"/objects/0/indices/0/1", "1.5", "/objects/0/indices/0/1", "expected an integer"},
    {"/materials/red/two_sided", "1", "/materials/red/two_sided", "expected true or false"},
    {"/camera/fov", R"("wide")", "/camera/fov", "expected a number"},
    {"/objects/0/name", "3", "/objects/0/name", "expected a string"},
    {"/objects/0/normals", "[[0, 0, 1]]", "/objects/0/normals", "array of 3 elements"},
    {"/objects/0/transform", R"({"translate": [1, 2, 3]})", "/objects/0/transform", "expected an array"},
};
INSTANTIATE_TEST_SUITE_P(WrongTypes, SceneErrors, ::testing::ValuesIn(kWrongTypes));

const ErrorCase kBadValues[] = {
    // Non-finite: JSON has no NaN, but a finite double can still overflow a float.
    {"/lights/0/position/1", "1e300", "/lights/0/position/1", "not finite"},
    {"/camera/fov", "1e39", "/camera/fov", "not finite"},
    {"/materials/red/albedo/1", "1.5", "/materials/red/albedo/1", "must be in [0, 1]"},
    {"/materials/red/albedo", "-0.1", "/materials/red/albedo", "must be in [0, 1]"},
    {"/materials/shiny/ks", "0.6", "/materials/shiny", "exceeds 1"},
    {"/materials/shiny/kd", "[0.5, 0.8, 0.5]", "/materials/shiny", "channel g"},
    {"/materials/shiny/exponent", "-1", "/materials/shiny/exponent", "must be >= 0"},
    {"/lights/0/intensity", "-1", "/lights/0/intensity", "must be >= 0"},
    {"/lights/1/irradiance", "[1, 1, -1]", "/lights/1/irradiance/2", "must be >= 0"},
    {"/objects/1/emission", "[-1, 0, 0]", "/objects/1/emission/0", "must be >= 0"},
    {"/lights/1/direction", "[0, 0, 0]", "/lights/1/direction", "zero vector"},
    {"/camera/look_at", "[0, 0, 5]", "/camera/look_at", "equals the camera position"},
    {"/camera/up", "[0, 0, 1]", "/camera/up", "parallel"},
    {"/camera/up", "[0, 0, 0]", "/camera/up", "zero"},
    {"/render/width", "0", "/render/width", "must be in [1, 16384]"},
    {"/render/width", "1.5", "/render/width", "expected an integer"},
    {"/render/width", "16385", "/render/width", "must be in [1, 16384]"},
    {"/render/height", "-3", "/render/height", "must be in [1, 16384]"},
    {"/render/height", "18446744073709551615", "/render/height", "must be in [1, 16384]"},
    {"/camera/fov", "0", "/camera/fov", "must be in (0, 180)"},
    {"/camera/fov", "180", "/camera/fov", "must be in (0, 180)"},
    {"/camera/fov", "-5", "/camera/fov", "must be in (0, 180)"},
    {"/camera/near", "0", "/camera/near", "must be > 0"},
    {"/camera/far", "0.001", "/camera/far", "greater than near"},
    {"/render/ambient", "-0.5", "/render/ambient", "must be >= 0"},
    {"/objects/2/file", R"("missing.obj")", "/objects/2/file", "missing.obj: cannot open mesh file: no such file"},
    {"/objects/0/indices/0/2", "3", "/objects/0/indices/0/2", "must be in [0, 2]"},
    {"/objects/0/indices", "[]", "/objects/0/indices", "at least one triangle"},
    {"/objects/0/indices/0", "[0, 1, 1]", "/objects/0/indices", "every triangle is degenerate"},
    {"/objects/0/transform/0", R"({"scale": 0})", "/objects/0/transform/0/scale", "zero"},
    {"/objects/0/transform/0", R"({"scale": [1, 0, 1]})", "/objects/0/transform/0/scale", "zero"},
    {"/objects/0/transform/0", R"({"rotate": {"axis": [0, 0, 0], "angle": 5}})",
     "/objects/0/transform/0/rotate/axis", "zero vector"},
    {"/objects/0/transform/0", R"({"matrix": [1,0,0,0, 0,1,0,0, 0,0,0,0, 0,0,0,1]})",
     "/objects/0/transform/0/matrix", "singular"},
    {"/objects/0/transform/0", R"({"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,1,1]})",
     "/objects/0/transform/0/matrix", "affine"},
    {"/objects/0/two_sided_emission", "true", "/objects/0/two_sided_emission", "without emission"},
    {"/objects/1/corners", "[[0, 0, 0], [1, 0, 0], [1, 1, 0]]", "/objects/1/corners", "4 elements"},
    {"/objects/1/size", "0", "/objects/1/size", "must be > 0"},
    {"/objects/1/normal", "[0, 0, 0]", "/objects/1/normal", "zero vector"},
    {"/objects/3", R"({"shape": "box", "material": "red", "min": [1, 1, 1], "max": [0, 2, 2]})",
     "/objects/3/max", "max must exceed min"},
    {"/objects/3", R"({"shape": "sphere", "material": "red", "radius": 0})", "/objects/3/radius", "must be > 0"},
    {"/objects/3", R"({"shape": "sphere", "material": "red", "kind": "ico", "resolution": 9})",
     "/objects/3/resolution", "must be in [0, 8]"},
    {"/objects/3", R"({"shape": "sphere", "material": "red", "resolution": 2})",
     "/objects/3/resolution", "must be in [3, 4096]"},
    {"/objects/3", R"({"shape": "quad", "material": "red", "center": [0, 0, 0],
                      "corners": [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]})",
     "/objects/3/center", "not both"},
    {"/objects/0/transform", R"([{"scale": 1e30}, {"scale": 1e30}])", "/objects/0/transform", "beyond the float range"},
    // Keys with "/" or "~" are escaped in the pointer as RFC 6901 says.
    {"/materials/a~1b~0c", R"({"type": "lambert", "albedo": 2})", "/materials/a~1b~0c/albedo", "must be in [0, 1]"},
};
INSTANTIATE_TEST_SUITE_P(BadValues, SceneErrors, ::testing::ValuesIn(kBadValues));

TEST(SceneSyntaxErrors, MalformedJsonGivesLineAndColumn) {
  // The second comma on line 2 (column 36) is the error.
  const std::string message = error_of("{\n  \"camera\": {\"position\": [0, 0, 5],,\n}");
  EXPECT_EQ(message.rfind("bad.json:2:36: invalid JSON", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  EXPECT_EQ(message.find("[json.exception"), std::string::npos) << message;  // our words only
}

TEST(SceneFiles, ADeviceOrAMissingFileIsRefusedNotRead) {
  EXPECT_THROW(load_scene_file("/dev/zero"), SceneError);  // would be read for ever
  EXPECT_THROW(load_scene_file("/no/such/scene.json"), SceneError);
  EXPECT_THROW(load_scene_file("/tmp"), SceneError);
}

TEST(SceneSyntaxErrors, AnErrorInTheFirstCharacterOfALongerFileIsAtLine1Column1) {
  const std::string message = error_of("x\n{}\n");
  EXPECT_EQ(message.rfind("bad.json:1:1: invalid JSON", 0), 0u) << message;
}

TEST(SceneSyntaxErrors, TruncatedJsonPointsAtTheEnd) {
  const std::string message = error_of("{\"camera\":\n[1, 2");
  EXPECT_EQ(message.rfind("bad.json:2:6: invalid JSON", 0), 0u) << message;
}

TEST(SceneSyntaxErrors, NumberBeyondDoubleRangeIsLocated) {
  // 1e999 cannot even be a double: the JSON parser itself refuses it.
  const std::string message = error_of("{\n\n  \"camera\": {\"fov\": 1e999}}");
  EXPECT_EQ(message.rfind("bad.json:3:21: invalid JSON", 0), 0u) << message;
  EXPECT_NE(message.find("1e999"), std::string::npos) << message;
}

TEST(SceneSyntaxErrors, TopLevelMustBeAnObject) {
  const std::string message = error_of("[1, 2, 3]");
  EXPECT_EQ(message.rfind("bad.json: expected an object", 0), 0u) << message;
}

TEST(SceneFileErrors, MissingSceneFileIsNamed) {
  const std::string path = kSceneData + "/no_such_scene.json";
  try {
    load_scene_file(path);
    FAIL() << "expected a SceneError";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}
