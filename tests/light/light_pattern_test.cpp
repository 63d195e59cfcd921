// Spot lights that cast an image (light/light_pattern.h): projectors and textured spots.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "radiant/image/mipmap.h"
#include "radiant/light/spot_light.h"

using namespace radiant;

namespace {

// A projector at the origin shining along -z, its image's x along +x and y along +y.
SpotLight projector(Texture image, float tan_x, float tan_y, bool even_on_plane) {
  SpotLight l{{0, 0, 0}, {0, 0, -1}, Rgb(6), -1, -2};
  l.pattern.image = std::make_shared<const Texture>(std::move(image));
  l.pattern.x_axis = {1, 0, 0};
  l.pattern.y_axis = {0, 1, 0};
  l.pattern.tan_x = tan_x;
  l.pattern.tan_y = tan_y;
  l.pattern.dark_outside = true;
  l.pattern.even_on_plane = even_on_plane;
  return l;
}

// The irradiance on the plane z = -d facing the light, at (x, y).
float plane_irradiance(const SpotLight& l, float x, float y, float d) {
  const LightSample s = l.sample_li({x, y, -d}, {0, 0, 1});
  return s.value.g * std::max(0.0f, s.wi.z);
}

}  // namespace

// Mitsuba's projector: a constant image lights a plane facing it evenly, I / d^2 (dw =
// cos^3 dA), out to the image's edges and not beyond.
TEST(Projector, EvenOnThePlaneItFacesInsideTheImageDarkOutside) {
  const SpotLight l = projector(ConstantTexture{Rgb(1)}, 0.5f, 0.25f, true);
  const float d = 3;
  for (const float x : {0.0f, 0.7f, -1.4f})
    for (const float y : {0.0f, 0.5f, -0.7f}) EXPECT_NEAR(plane_irradiance(l, x, y, d), 6 / (d * d), 1e-5f) << x << ", " << y;
  EXPECT_EQ(plane_irradiance(l, 1.6f, 0, d), 0);   // beyond tan_x d = 1.5
  EXPECT_EQ(plane_irradiance(l, 0, -0.8f, d), 0);  // beyond tan_y d = 0.75
  EXPECT_EQ(l.sample_li({0, 0, 2}).value.g, 0);     // behind the light
  // Without the cos^3 correction (pbrt's), the plane darkens off the axis as cos^3.
  const SpotLight p = projector(ConstantTexture{Rgb(1)}, 0.5f, 0.25f, false);
  const float c = d / std::sqrt(d * d + 1.2f * 1.2f);
  EXPECT_NEAR(plane_irradiance(p, 1.2f, 0, d), 6 / (d * d) * c * c * c, 1e-5f);
}

// Image uv (0, 0) is cast towards -x_axis -y_axis, (1, 1) towards +x_axis +y_axis.
TEST(Projector, CastsEachQuarterOfItsImageWhereItsAxesSay) {
  Film image(2, 2);  // stored top row first: uv v = 1 is the top row
  image.at(0, 0) = Rgb(1, 0, 0);  // top left
  image.at(1, 0) = Rgb(0, 1, 0);  // top right
  image.at(0, 1) = Rgb(0, 0, 1);  // bottom left
  image.at(1, 1) = Rgb(1, 1, 1);  // bottom right
  ImageTexture t;
  t.image = std::make_shared<const MipMap>(image);
  t.filter = TextureFilter::kNearest;
  const SpotLight l = projector(t, 1, 1, false);
  auto colour = [&](float x, float y) { return l.sample_li({x, y, -1}).value * (1.0f / 6); };
  auto near = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) < 1e-3f; };
  // Normalise away the distance: compare the colour's direction only.
  auto hue = [](Rgb c) { const float m = std::max({c.r, c.g, c.b}); return m > 0 ? c * (1 / m) : c; };
  EXPECT_TRUE(near(hue(colour(-0.5f, 0.5f)), Rgb(1, 0, 0)));
  EXPECT_TRUE(near(hue(colour(0.5f, 0.5f)), Rgb(0, 1, 0)));
  EXPECT_TRUE(near(hue(colour(-0.5f, -0.5f)), Rgb(0, 0, 1)));
  EXPECT_TRUE(near(hue(colour(0.5f, -0.5f)), Rgb(1, 1, 1)));
}

// Power is the integral of the intensity over the directions: summed over the image plane
// z = 1 (dw = cos^3 dA) on a fine grid, with and without the cos^3 correction.
TEST(Projector, PowerIsTheIntegralOfItsIntensity) {
  for (const bool even : {true, false}) {
    const SpotLight l = projector(ConstantTexture{Rgb(1)}, 0.8f, 0.6f, even);
    const int n = 800;
    double sum = 0;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const float x = 0.8f * (2 * (float(i) + 0.5f) / float(n) - 1), y = 0.6f * (2 * (float(j) + 0.5f) / float(n) - 1);
        const Vec3 w = normalize(Vec3{x, y, -1});
        const double cos3 = std::pow(double(-w.z), 3);
        // I(w) = value * r^2 at unit distance along w.
        sum += double(l.sample_li(w).value.g) * cos3 * (1.6 / n) * (1.2 / n);
      }
    EXPECT_NEAR(l.power().g, sum, 1e-3 * sum) << "even " << even;
  }
}

// A spot light's pattern scales its intensity, inside its cone, by the image's value.
TEST(SpotLightPattern, ScalesTheConeByTheImage) {
  SpotLight plain{{0, 0, 0}, {0, 0, -1}, Rgb(4), std::cos(radians(20)), std::cos(radians(30))};
  SpotLight patterned = plain;
  patterned.pattern.image = std::make_shared<const Texture>(CheckerTexture{Rgb(0.25f), Rgb(1), {}});
  patterned.pattern.x_axis = {1, 0, 0};
  patterned.pattern.y_axis = {0, 1, 0};
  patterned.pattern.tan_x = patterned.pattern.tan_y = std::tan(radians(30));
  patterned.pattern.dark_outside = false;
  for (const Vec3 receiver : {Vec3{0.1f, 0.2f, -2}, Vec3{-0.5f, 0.4f, -2}, Vec3{0.9f, -0.1f, -2}}) {
    const Vec3 w = normalize(receiver);
    const float s = w.x / (-w.z * std::tan(radians(30))), t = w.y / (-w.z * std::tan(radians(30)));
    const Rgb factor = eval_texture(*patterned.pattern.image, {0.5f * (s + 1), 0.5f * (t + 1)});
    EXPECT_NEAR(patterned.sample_li(receiver).value.g, plain.sample_li(receiver).value.g * factor.g, 1e-6f);
  }
  EXPECT_NEAR(patterned.power().g, plain.power().g * texture_mean(*patterned.pattern.image).g, 1e-5f);
}
