// The built-in material scenes render as documented: the full moon is flat on the lunar
// sphere and darkens to the limb on the Lambertian one; the materials row shows every sphere.

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/render/raster/raster_renderer.h"
#include "radiant/import/builtin_scenes.h"

namespace radiant {
namespace {

TEST(MoonScene, LunarSphereIsFlatAndLambertianOneDarkensToTheLimb) {
  const auto scene = builtin_scene("moon");
  ASSERT_TRUE(scene);
  raster::RasterOptions o = raster::options_from(scene->settings);
  o.supersample = 1;
  const Film film = raster::render(*scene, o);
  // Disk centres and radii in pixels, from the projection of the sphere centres and of a
  // point on each sphere's silhouette (the camera is far, so the disk is nearly circular).
  const Vec2 left = scene->camera.project_to_raster({-1.2f, 0, 0}, o.width, o.height);
  const Vec2 right = scene->camera.project_to_raster({1.2f, 0, 0}, o.width, o.height);
  const float radius = scene->camera.project_to_raster({1.2f, 1, 0}, o.width, o.height).y - right.y;
  auto at = [&](Vec2 c, float r_fraction) {
    return film.at(int(c.x + std::abs(radius) * r_fraction), int(c.y)).g;
  };
  const float lambert_centre = at(left, 0), lunar_centre = at(right, 0);
  ASSERT_GT(lambert_centre, 0.05f);
  EXPECT_NEAR(lunar_centre / lambert_centre, 1, 0.03f);  // the scene matches their centres
  // Lambert: sqrt(1 - r^2), 0.6 at r = 0.8 (a little off from perspective and pixel centres).
  EXPECT_NEAR(at(left, 0.8f) / lambert_centre, 0.6f, 0.04f);
  EXPECT_NEAR(at(left, -0.5f) / lambert_centre, std::sqrt(0.75f), 0.03f);
  // Lommel-Seeliger: flat.
  EXPECT_NEAR(at(right, 0.8f) / lunar_centre, 1, 0.03f);
  EXPECT_NEAR(at(right, -0.9f) / lunar_centre, 1, 0.03f);
}

TEST(MaterialsScene, HasOneSphereOfEachMaterialAndAllAreVisible) {
  const auto scene = builtin_scene("materials");
  ASSERT_TRUE(scene);
  ASSERT_EQ(scene->meshes.size(), 19u);  // two rows of nine spheres and the floor
  raster::RasterOptions o = raster::options_from(scene->settings);
  o.supersample = 1;
  const Film film = raster::render(*scene, o);
  int delta = 0;
  for (std::size_t i = 0; i + 1 < scene->meshes.size(); ++i) {
    const TriangleMesh& m = scene->meshes[i];
    Vec3 centre;
    for (const Vec3& p : m.positions) centre += p / float(m.positions.size());
    const Vec2 px = scene->camera.project_to_raster(centre, o.width, o.height);
    const Rgb c = film.at(int(px.x), int(px.y));
    // Every sphere, delta lobes included (through the ambient term), is not black.
    EXPECT_GT(c.max_component(), 0.005f) << m.name;
    delta += is_delta(scene->materials[m.face_material[0]].bsdf);
  }
  EXPECT_EQ(delta, 2);  // the mirror and the glass
}

}  // namespace
}  // namespace radiant
