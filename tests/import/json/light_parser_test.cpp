// The "lights" section and emitting objects: every light type from JSON, and the errors
// for bad parameters (docs/scene-format.md, docs/lights.md).

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/image/image_io.h"
#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using namespace radiant::test;

namespace {

std::string scene_with(const std::string& lights, const std::string& objects = "") {
  return R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
             "materials": {"m": {"type": "lambert"}},
             "lights": [)" + lights + R"(], "objects": [)" + objects + "]}";
}

Scene load_lights(const std::string& lights, const std::string& objects = "", const std::string& dir = ".") {
  return load_scene_json(scene_with(lights, objects), "lights.json", dir);
}

std::string error_of(const std::string& lights) {
  try {
    load_lights(lights);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(LightParser, SpotLight) {
  const Scene s = load_lights(R"({"type": "spot", "position": [0, 3, 0], "direction": [0, -2, 0],
                                  "intensity": 5, "inner_angle": 20, "outer_angle": 30})");
  const auto& spot = std::get<SpotLight>(s.lights.at(0));
  expect_near(spot.direction, {0, -1, 0});  // normalised silently
  EXPECT_NEAR(spot.cos_inner, std::cos(radians(20)), 1e-6);
  EXPECT_NEAR(spot.cos_outer, std::cos(radians(30)), 1e-6);
  EXPECT_EQ(spot.intensity, Rgb(5));
}

TEST(LightParser, LineLight) {
  const Scene s = load_lights(R"({"type": "line", "start": [0, 1, -2], "end": [0, 1, 2], "intensity": [1, 2, 3]})");
  const auto& line = std::get<LineLight>(s.lights.at(0));
  EXPECT_FLOAT_EQ(line.length(), 4);
  EXPECT_EQ(line.intensity, Rgb(1, 2, 3));
}

TEST(LightParser, SkyLightAndTheSceneBoundsForPower) {
  const Scene s = load_lights(R"({"type": "sky", "radiance": 2, "model": "overcast", "up": [0, 0, 3]})",
                              R"({"shape": "box", "min": [-1, -1, -1], "max": [1, 1, 1], "material": "m"})");
  const auto& sky = std::get<SkyLight>(s.lights.at(0));
  EXPECT_EQ(sky.model, SkyModel::kOvercast);
  expect_near(sky.up, {0, 0, 1});
  EXPECT_NEAR(sky.bounds.radius, std::sqrt(3.0f), 1e-5);  // the box's bounding sphere
}

TEST(LightParser, EnvironmentMapFromAnExrFile) {
  TempDir dir;
  Film map(8, 4);
  for (Rgb& p : map.pixels()) p = Rgb(0.5f);
  write_image(map, dir.path() + "/sky.exr", {.exr_half = false});
  const Scene s = load_lights(R"({"type": "environment", "file": "sky.exr", "scale": 4, "rotate": 90})", "", dir.path());
  const auto& env = std::get<EnvironmentLight>(s.lights.at(0));
  EXPECT_EQ(env.image.width(), 8);
  EXPECT_FLOAT_EQ(env.le({0, 1, 0}).r, 2);
  EXPECT_NEAR(env.rotation, kPi / 2, 1e-6);
  const std::string missing = [&] {
    try {
      load_lights(R"({"type": "environment", "file": "nope.exr"})", "", dir.path());
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  }();
  EXPECT_NE(missing.find("/lights/0/file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("environment map"), std::string::npos) << missing;
}

TEST(LightParser, EmittingSphereIsSampledByItsCone) {
  const Scene s = load_lights("", R"({"shape": "sphere", "center": [1, 2, 3], "radius": 0.5, "material": "m",
                                      "emission": 2, "transform": [{"scale": 2}]})");
  const auto& area = std::get<AreaLight>(s.lights.at(0));
  ASSERT_TRUE(area.sphere.has_value());
  expect_near(area.sphere->center, {2, 4, 6});
  EXPECT_NEAR(area.sphere->radius, 1, 1e-5);
  // A squashed sphere is no sphere: area sampling.
  const Scene squashed = load_lights("", R"({"shape": "sphere", "material": "m", "emission": 2,
                                             "transform": [{"scale": [1, 0.5, 1]}]})");
  EXPECT_FALSE(std::get<AreaLight>(squashed.lights.at(0)).sphere.has_value());
}

TEST(LightParser, BadParametersGiveClearErrors) {
  struct Case { const char* json; const char* place; const char* message; };
  const Case cases[] = {
      {R"({"type": "point", "position": [0, 0, 0], "intensity": -1})", "/lights/0/intensity", ">= 0"},
      {R"({"type": "line", "start": [1, 1, 1], "end": [1, 1, 1], "intensity": 1})", "/lights/0/end", "zero length"},
      {R"({"type": "line", "start": [0, 0, 0], "end": [1, 0, 0], "intensity": 1e39})", "/lights/0/intensity", ""},
      {R"({"type": "spot", "position": [0, 0, 0], "direction": [0, 0, 0], "intensity": 1})", "/lights/0/direction", "zero vector"},
      {R"({"type": "spot", "position": [0, 0, 0], "direction": [0, -1, 0], "intensity": 1,
           "inner_angle": 40, "outer_angle": 30})", "/lights/0/inner_angle", "exceeds outer_angle"},
      {R"({"type": "sky", "radiance": 1, "model": "clear"})", "/lights/0/model", "unknown value"},
      {R"({"type": "sky", "radiance": -0.5})", "/lights/0/radiance", ">= 0"},
      {R"({"type": "distant", "direction": [0, -1, 0], "irradiance": 1, "color": 1})", "/lights/0", "color"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(c.json);
    EXPECT_NE(e.find("lights.json"), std::string::npos) << e;
    EXPECT_NE(e.find(c.place), std::string::npos) << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << e;
  }
}

namespace {

Scene load_patterned(const std::string& lights, const std::string& dir = ".") {
  return load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "textures": {"checks": {"type": "checkerboard", "scale": 4})" +
                         std::string(dir == "." ? "" : R"(, "slide": {"type": "image", "file": "slide.png"})") + R"(},
      "lights": [)" + lights + R"(], "objects": []})", "lights.json", dir);
}

std::string patterned_error(const std::string& lights) {
  try {
    load_patterned(lights);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

// A projector: a spot light without falloff whose image spans fov vertically and the image's
// aspect horizontally, x to the right and y up as seen from behind it.
TEST(LightParser, ProjectorCastsItsImageThroughItsFrustum) {
  const TempDir dir;
  Film slide(40, 20);
  write_image(slide, dir.path() + "/slide.png");
  const Scene s = load_patterned(R"({"type": "projector", "position": [0, 0, 4], "direction": [0, 0, -1],
                                     "image": "slide", "fov": 40, "intensity": 3})", dir.path());
  const auto& p = std::get<SpotLight>(s.lights.at(0));
  EXPECT_EQ(p.intensity, Rgb(3));
  EXPECT_LE(p.cos_inner, -1.0f);
  ASSERT_TRUE(p.pattern);
  EXPECT_TRUE(p.pattern.dark_outside);
  EXPECT_NEAR(p.pattern.tan_y, std::tan(radians(20)), 1e-6f);
  EXPECT_NEAR(p.pattern.tan_x, 2 * std::tan(radians(20)), 1e-6f);  // the image's aspect, 40 / 20
  expect_near(p.pattern.x_axis, {1, 0, 0});                        // looking along -z with +y up: right is +x
  expect_near(p.pattern.y_axis, {0, 1, 0});
  const Scene wide = load_patterned(R"({"type": "projector", "position": [0, 0, 4], "direction": [0, 0, -1],
                                        "image": "checks", "aspect": 1.5, "up": [1, 0, 0]})");
  const auto& w = std::get<SpotLight>(wide.lights.at(0));
  EXPECT_NEAR(w.pattern.tan_x, 1.5f * std::tan(radians(15)), 1e-6f);  // fov 30 by default
  expect_near(w.pattern.y_axis, {1, 0, 0});
  expect_near(w.pattern.x_axis, {0, -1, 0});
}

TEST(LightParser, SpotLightImageSpansItsOuterCone) {
  const Scene s = load_patterned(R"({"type": "spot", "position": [0, 3, 0], "direction": [0, -1, 0],
                                     "intensity": 5, "outer_angle": 25, "image": "checks"})");
  const auto& spot = std::get<SpotLight>(s.lights.at(0));
  ASSERT_TRUE(spot.pattern);
  EXPECT_FALSE(spot.pattern.dark_outside);
  EXPECT_NEAR(spot.pattern.tan_x, std::tan(radians(25)), 1e-6f);
  EXPECT_NEAR(dot(spot.pattern.x_axis, spot.direction), 0, 1e-6f);
  EXPECT_NEAR(dot(spot.pattern.y_axis, spot.direction), 0, 1e-6f);
}

TEST(LightParser, LightImageErrorsNameThePlace) {
  EXPECT_NE(patterned_error(R"({"type": "projector", "position": [0, 0, 0], "direction": [0, 0, -1]})").find("/lights/0"),
            std::string::npos);
  EXPECT_NE(patterned_error(R"({"type": "projector", "position": [0, 0, 0], "direction": [0, 0, -1], "image": "nope"})")
                .find("no texture named 'nope'"),
            std::string::npos);
  EXPECT_NE(patterned_error(R"({"type": "projector", "position": [0, 0, 0], "direction": [0, 0, -1], "image": "checks",
                                "up": [0, 0, 2]})")
                .find("parallel"),
            std::string::npos);
  EXPECT_NE(patterned_error(R"({"type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1], "intensity": 1,
                                "up": [0, 1, 0]})")
                .find("has none"),
            std::string::npos);
  EXPECT_NE(patterned_error(R"({"type": "spot", "position": [0, 0, 0], "direction": [0, 0, -1], "intensity": 1,
                                "outer_angle": 100, "image": "checks"})")
                .find("outer_angle < 90"),
            std::string::npos);
  EXPECT_NE(patterned_error(R"({"type": "projector", "position": [0, 0, 0], "direction": [0, 0, -1], "image": "checks",
                                "fov": 180})")
                .find("fov"),
            std::string::npos);
}

// A projector's frustum must be bounded and not degenerate, and the error names the key that
// makes it so: the fov, whether or not "aspect" is given (it is optional), or the aspect where
// it is given and the fov alone is fine.
TEST(LightParser, ProjectorFrustumErrorsNameTheKeyAtFault) {
  const std::string head = R"({"type": "projector", "position": [0, 0, 0], "direction": [0, 0, -1], "image": "checks", )";
  struct Case { std::string rest, place, message; };
  const Case cases[] = {
      {R"("fov": 179.9999})", "/lights/0/fov: value 179.9999 is too close to 180", "unbounded"},
      {R"("fov": 179.9999, "aspect": 1})", "/lights/0/fov: value 179.9999 is too close to 180", "unbounded"},
      {R"("fov": 1e-5})", "/lights/0/fov: value 1e-05 is too small", "degenerate"},
      {R"("fov": 179.99, "aspect": 9000})", "/lights/0/aspect: the image is too wide", "fov 179.99"},
      {R"("fov": 1e-3, "aspect": 1e-3})", "/lights/0/aspect: value 0.001 is too small", "degenerate"},
  };
  for (const Case& c : cases) {
    const std::string e = patterned_error(head + c.rest);
    EXPECT_NE(e.find(c.place), std::string::npos) << c.rest << ": " << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.rest << ": " << e;
    EXPECT_EQ(e.find("missing required key"), std::string::npos) << e;
  }
  // Just inside the bounds: loads.
  EXPECT_EQ(patterned_error(head + R"("fov": 179.999})"), "no error");
}
