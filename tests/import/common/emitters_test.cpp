// import/common/emitters.h: emitting meshes become area lights the same way from every
// format; spheres are recognised only while they are still spheres facing out.

#include "radiant/import/common/emitters.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "radiant/geometry/shapes.h"
#include "radiant/import/common/bake.h"

using namespace radiant;

TEST(Emitters, AnEmittingMeshPointsAtItsLightAndTheLightAtIt) {
  std::vector<Light> lights(2, PointLight{});
  TriangleMesh quad = make_quad({0, 0, 0}, {2, 3}, {0, 0, 1});
  ASSERT_TRUE(attach_area_light(quad, 5, {.radiance = Rgb(2, 1, 0.5f), .two_sided = true}, lights));
  ASSERT_EQ(lights.size(), 3u);
  EXPECT_EQ(quad.area_light, 2);
  const AreaLight& a = std::get<AreaLight>(lights[2]);
  EXPECT_EQ(a.mesh, 5);
  EXPECT_TRUE(a.two_sided);
  EXPECT_NEAR(a.area, 6, 1e-5f);
  // Flux pi L A, twice for two sides (PHYSICS.md): catches a lost factor of pi or of two.
  EXPECT_NEAR(a.power().r, 2 * kPi * 2 * 6, 1e-3f);
}

TEST(Emitters, BlackMakesNoLightAndNoAreaIsAnError) {
  std::vector<Light> lights;
  TriangleMesh quad = make_quad({0, 0, 0}, {1, 1}, {0, 0, 1});
  EXPECT_FALSE(attach_area_light(quad, 0, {.radiance = Rgb(0)}, lights));
  EXPECT_TRUE(lights.empty());
  EXPECT_EQ(quad.area_light, -1);
  TriangleMesh flat = quad;
  for (Vec3& p : flat.positions) p = {p.x, 0, 0};  // every triangle collapsed onto a line
  EXPECT_THROW(attach_area_light(flat, 0, {.radiance = Rgb(1)}, lights), std::invalid_argument);
  EXPECT_TRUE(lights.empty());
}

TEST(Emitters, ExactSphereOnlyWhileItIsOneFacingOut) {
  const Vec3 c{1, 2, 3};
  TriangleMesh s = make_uv_sphere(c, 2, 24, 12);
  const auto sphere = exact_sphere(s, c);
  ASSERT_TRUE(sphere);
  EXPECT_NEAR(sphere->radius, 2, 1e-5f);
  EXPECT_FALSE(exact_sphere(s, c + Vec3(0.1f, 0, 0)));  // the wrong centre

  TriangleMesh inward = s;
  flip(inward);
  EXPECT_FALSE(exact_sphere(inward, c));  // emits inwards: the cone would aim at its back

  TriangleMesh squashed = make_uv_sphere({0, 0, 0}, 2, 24, 12);
  ASSERT_TRUE(bake(squashed, Transform::scale({1, 0.5f, 1})));
  EXPECT_FALSE(exact_sphere(squashed, {0, 0, 0}));
  EXPECT_FALSE(exact_sphere(TriangleMesh{}, c));
}

TEST(Emitters, ASphereIsSampledByItsCone) {
  std::vector<Light> lights;
  const Vec3 c{0, 0, 0};
  TriangleMesh s = make_uv_sphere(c, 1, 24, 12);
  ASSERT_TRUE(attach_area_light(s, 0, {.radiance = Rgb(1), .two_sided = false, .sphere = exact_sphere(s, c)}, lights));
  const AreaLight& a = std::get<AreaLight>(lights[0]);
  ASSERT_TRUE(a.sphere);
  // From distance d the cone's density is 1 / (2 pi (1 - cos theta_max)), cos theta_max = sqrt(1 - 1/d^2).
  const float d = 3, pdf = a.pdf_li({0, 0, d}, EmitterPoint{{0, 0, 1}, {0, 0, 1}});
  EXPECT_NEAR(pdf, 1 / (2 * kPi * (1 - std::sqrt(1 - 1 / (d * d)))), 1e-3f * pdf);
}
