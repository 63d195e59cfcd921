// Mitsuba emitters that cast images: the projector and the textured spot.

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/import/mitsuba/loader.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

Scene load(const std::string& body) {
  return load_mitsuba_text("<scene version=\"3.0.0\">" + body + "</scene>", "t.xml", "");
}

// Mitsuba's projector lights the plane its image lies in evenly, pi scale irradiance at unit
// distance (I / cos^3 along each direction), with nothing outside the image; its image's
// first row is cast up and its first column to the left, as its camera would see them.
TEST(MitsubaEmitters, ProjectorAndTexturedSpot) {
  const Scene s = load(R"(
      <emitter type="projector"><transform name="to_world"><lookat origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
        <float name="fov" value="60"/><float name="scale" value="2"/><rgb name="irradiance" value="0.5"/></emitter>
      <emitter type="spot"><transform name="to_world"><lookat origin="0,5,0" target="0,0,0" up="0,0,1"/></transform>
        <float name="cutoff_angle" value="30"/><texture type="checkerboard" name="texture"/></emitter>)");
  ASSERT_EQ(s.lights.size(), 2u);
  const auto& p = std::get<SpotLight>(s.lights[0]);
  ASSERT_TRUE(p.pattern);
  EXPECT_NEAR(p.pattern.tan_x, std::tan(radians(30)), 1e-6f);
  EXPECT_NEAR(p.pattern.tan_y, std::tan(radians(30)), 1e-6f);
  test::expect_near(p.pattern.x_axis, {1, 0, 0});  // uv u grows to the right seen from behind
  test::expect_near(p.pattern.y_axis, {0, -1, 0}); // uv v grows downwards: v = 0 is the top row
  for (const Vec3 receiver : {Vec3{0, 0, 0}, Vec3{2, 1, 0}, Vec3{-2.5f, -2.5f, 0}}) {
    const LightSample ls = p.sample_li(receiver);
    EXPECT_NEAR(ls.value.g * ls.wi.z, kPi * 2 * 0.5f / 25, 1e-5f) << receiver.x << ", " << receiver.y;
  }
  EXPECT_EQ(p.sample_li({3, 0, 0}).value.g, 0);  // beyond tan(30) * 5 = 2.89
  const auto& spot = std::get<SpotLight>(s.lights[1]);
  ASSERT_TRUE(spot.pattern);
  EXPECT_FALSE(spot.pattern.dark_outside);
  EXPECT_NEAR(spot.pattern.tan_x, std::tan(radians(30)), 1e-6f);
  EXPECT_NEAR(dot(spot.pattern.x_axis, spot.direction), 0, 1e-6f);
}

TEST(MitsubaEmitters, AProjectorNeedsItsIrradiance) {
  EXPECT_THROW(load(R"(<emitter type="projector"><float name="fov" value="60"/></emitter>)"), std::runtime_error);
}

// Scaling the projector's frame, as Mitsuba maps receivers through the inverse of to_world:
// x by 3 casts the image 3 times as wide; all axes by 2 leaves its frustum and doubles its
// intensity (the normal Mitsuba divides by is to_world's unnormalised +z). A scale that
// overflows is an error.
TEST(MitsubaEmitters, AProjectorsToWorldScaleWidensAndBrightens) {
  const Scene s = load(R"(
      <emitter type="projector"><transform name="to_world"><scale value="3, 1, 1"/><lookat origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
        <float name="fov" value="60"/><rgb name="irradiance" value="1"/></emitter>
      <emitter type="projector"><transform name="to_world"><scale value="2"/><lookat origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
        <float name="fov" value="60"/><rgb name="irradiance" value="1"/></emitter>)");
  const auto& wide = std::get<SpotLight>(s.lights[0]);
  EXPECT_NEAR(wide.pattern.tan_x, 3 * std::tan(radians(30)), 1e-5f);
  EXPECT_NEAR(wide.pattern.tan_y, std::tan(radians(30)), 1e-5f);
  EXPECT_NEAR(wide.intensity.g, kPi, 1e-5f);
  const auto& bright = std::get<SpotLight>(s.lights[1]);
  EXPECT_NEAR(bright.pattern.tan_x, std::tan(radians(30)), 1e-5f);
  EXPECT_NEAR(bright.intensity.g, 2 * kPi, 1e-5f);
  EXPECT_THROW(load(R"(<emitter type="projector"><float name="scale" value="3e38"/><rgb name="irradiance" value="1"/></emitter>)"),
               std::runtime_error);
}

}  // namespace
}  // namespace radiant
