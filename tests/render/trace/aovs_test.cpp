// The AOV layers: their channels, and what each says about a scene whose answers are known.

#include "radiant/render/trace/aovs.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/geometry/shapes.h"
#include "trace_test_scenes.h"

using namespace radiant;

namespace {

// A camera at the origin looking down -z (60 degrees high) at a Lambertian quad at z = -5
// covering x < 0 (the image's left half), and a mirror quad at z = -8 covering x > 0 up to
// y < 0 (the lower right quarter); the rest is empty.
Scene half_planes() {
  Scene s;
  const auto wall = test::add_material(s, {"wall", Lambert{Rgb(0.3f, 0.5f, 0.7f)}, true});
  const auto mirror = test::add_material(s, {"mirror", Mirror{Rgb(0.9f)}, true});
  test::add_mesh(s, make_quad({-100, -100, -5}, {0, -100, -5}, {0, 100, -5}, {-100, 100, -5}), wall);
  test::add_mesh(s, make_quad({0, -100, -8}, {100, -100, -8}, {100, 0, -8}, {0, 0, -8}), mirror);
  s.camera = test::camera_at({0, 0, 0}, {0, 0, -1}, 60);
  return s;
}

}  // namespace

TEST(Aovs, EachLayerSaysWhatTheCameraSeesAtEachPixel) {
  const Scene s = half_planes();
  constexpr int kWidth = 16, kHeight = 12;
  const trace::Aov asked[] = {trace::Aov::kAlbedo, trace::Aov::kNormal, trace::Aov::kDepth, trace::Aov::kPosition,
                              trace::Aov::kMaterial, trace::Aov::kDepth};  // the repeat is dropped
  const std::vector<ExtraChannel> layers = trace::render_aovs(s, kWidth, kHeight, asked);
  const char* names[] = {"albedo.R", "albedo.G", "albedo.B", "normal.X", "normal.Y", "normal.Z", "depth.Z",
                         "position.X", "position.Y", "position.Z", "material.id"};
  ASSERT_EQ(layers.size(), std::size(names));
  for (std::size_t c = 0; c < layers.size(); ++c) {
    EXPECT_EQ(layers[c].name, names[c]);
    ASSERT_EQ(layers[c].values.size(), std::size_t(kWidth * kHeight));
  }
  const float half_height = std::tan(radians(30.0f));
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t i = std::size_t(y * kWidth + x);
      auto at = [&](int c) { return layers[std::size_t(c)].values[i]; };
      // The pixel centre's ray direction, (px, py, -1) before normalising.
      const float px = (2 * (float(x) + 0.5f) / float(kWidth) - 1) * half_height * float(kWidth) / float(kHeight);
      const float py = (1 - 2 * (float(y) + 0.5f) / float(kHeight)) * half_height;
      if (x < kWidth / 2) {  // the wall
        EXPECT_FLOAT_EQ(at(0), 0.3f);
        EXPECT_FLOAT_EQ(at(1), 0.5f);
        EXPECT_FLOAT_EQ(at(2), 0.7f);
        EXPECT_EQ(Vec3(at(3), at(4), at(5)), Vec3(0, 0, 1));
        EXPECT_NEAR(at(6), 5, 1e-5f);
        EXPECT_NEAR(at(7), 5 * px, 1e-4f);
        EXPECT_NEAR(at(8), 5 * py, 1e-4f);
        EXPECT_NEAR(at(9), -5, 1e-5f);
        EXPECT_EQ(at(10), 0);
      } else if (y >= kHeight / 2) {  // the mirror, seen beyond the wall's edge
        EXPECT_NEAR(at(0), 0.9f, 1e-6f);
        EXPECT_NEAR(at(6), 8, 1e-5f);
        EXPECT_NEAR(at(7), 8 * px, 1e-4f);
        EXPECT_NEAR(at(8), 8 * py, 1e-4f);
        EXPECT_EQ(at(10), 1);
      } else {  // nothing
        for (int c = 0; c < 10; ++c) EXPECT_EQ(at(c), 0) << c;
        EXPECT_EQ(at(10), -1);
      }
    }
}

TEST(Aovs, Names) {
  for (const char* name : {"albedo", "normal", "depth", "position", "material"})
    EXPECT_EQ(trace::aov_name(*trace::aov_named(name)), name);
  EXPECT_FALSE(trace::aov_named("beauty"));
}
