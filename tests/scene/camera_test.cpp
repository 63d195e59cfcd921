// The camera's projections (scene/camera.h, scene/camera_rays.h): perspective and orthographic
// views, and the thin lens.

#include "radiant/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "radiant/scene/camera_rays.h"

namespace radiant {
namespace {

Camera looking_down_z(Projection projection) {
  Camera c;
  c.position = {1, 2, 10};
  c.look_at = {1, 2, 0};
  c.projection = projection;
  c.ortho_height = 4;
  c.near = 0.1f;
  return c;
}

TEST(Camera, OrthographicRaysAreParallelAndSpanTheViewHeight) {
  const Camera c = looking_down_z(Projection::kOrthographic);
  const CameraRays rays(c, 200, 100);
  for (float px : {0.f, 50.f, 200.f})
    for (float py : {0.f, 70.f, 100.f}) {
      const Ray r = rays.ray(px, py);
      EXPECT_EQ(r.direction, Vec3(0, 0, -1));
      EXPECT_NEAR(r.origin.z, 10, 1e-6f);
    }
  // Corner to corner: 4 units high, 8 wide (the aspect), centred on the view axis.
  EXPECT_NEAR(rays.ray(0, 0).origin.x, 1 - 4, 1e-5f);
  EXPECT_NEAR(rays.ray(0, 0).origin.y, 2 + 2, 1e-5f);
  EXPECT_NEAR(rays.ray(200, 100).origin.x, 1 + 4, 1e-5f);
  EXPECT_NEAR(rays.ray(200, 100).origin.y, 2 - 2, 1e-5f);
}

TEST(Camera, ProjectionAndRaysAgreeForBothViews) {
  for (Projection projection : {Projection::kPerspective, Projection::kOrthographic}) {
    const Camera c = looking_down_z(projection);
    const CameraRays rays(c, 64, 48);
    for (float px : {3.5f, 32.f, 60.25f})
      for (float py : {1.f, 24.5f, 47.f}) {
        const Ray r = rays.ray(px, py);
        const Vec3 p = r.origin + r.direction * 7.5f;
        const Vec2 back = c.project_to_raster(p, 64, 48);
        EXPECT_NEAR(back.x, px, 2e-3f);
        EXPECT_NEAR(back.y, py, 2e-3f);
      }
  }
}

// An object's size in the image does not change with its distance from an orthographic camera.
TEST(Camera, OrthographicSizeDoesNotChangeWithDistance) {
  const Camera c = looking_down_z(Projection::kOrthographic);
  for (float z : {5.f, 0.f, -50.f}) {
    const Vec2 a = c.project_to_raster({1, 2, z}, 100, 100), b = c.project_to_raster({2, 2, z}, 100, 100);
    EXPECT_NEAR(b.x - a.x, 25, 1e-3f) << z;  // 1 unit of a 4-unit view on 100 pixels
  }
}

// Every ray a thin lens sends through one pixel meets the pinhole ray on the plane in focus.
TEST(Camera, ThinLensRaysThroughAPixelMeetOnTheFocalPlane) {
  Camera c = looking_down_z(Projection::kPerspective);
  c.lens_radius = 0.5f;
  c.focus_distance = 6;
  const CameraRays rays(c, 64, 64);
  ASSERT_TRUE(rays.has_lens());
  const Ray pinhole = rays.ray(10.5f, 40.25f);
  const Vec3 focus = pinhole.origin + pinhole.direction * (6 / -pinhole.direction.z);
  float widest = 0;
  for (float u : {0.05f, 0.3f, 0.5f, 0.9f})
    for (float v : {0.1f, 0.5f, 0.95f}) {
      const Ray r = rays.ray(10.5f, 40.25f, {u, v});
      EXPECT_NEAR(r.origin.z, 10, 1e-6f);  // on the lens plane
      widest = std::max(widest, length(r.origin - c.position));
      EXPECT_LE(length(r.origin - c.position), 0.5f + 1e-6f);
      const Vec3 at_focus = r.origin + r.direction * (6 / -r.direction.z);
      EXPECT_NEAR(length(at_focus - focus), 0, 1e-4f);
    }
  EXPECT_GT(widest, 0.4f);  // the lens is used, not only its centre
  // Without focus_distance, look_at's distance is in focus.
  c.focus_distance = 0;
  EXPECT_EQ(c.focal_plane_distance(), 10);
}

}  // namespace
}  // namespace radiant
