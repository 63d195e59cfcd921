// Coverage, fill rule, depth, clipping and perspective-correct interpolation.

#include "radiant/render/raster/rasterize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "radiant/scene/camera.h"

using namespace radiant;
using namespace radiant::raster;

namespace {

// Clip-space vertex (w = 1) at screen position (sx, sy) of a width x height image, depth z.
Vec4 at_screen(float sx, float sy, int width, int height, float z = 0, float w = 1) {
  return Vec4((2 * sx / float(width) - 1) * w, (1 - 2 * sy / float(height)) * w, z * w, w);
}

struct Drawn {
  std::vector<Vec4> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

VisibilityBuffer draw(const Drawn& d, int width, int height) {
  const ClipSpaceMesh mesh{d.vertices, d.triangles, 0};
  return rasterize(std::span(&mesh, 1), width, height);
}

int count_id(const VisibilityBuffer& vis, std::uint32_t id) {
  int n = 0;
  for (auto p : vis.primitive) n += p == id;
  return n;
}

}  // namespace

TEST(FillRule, SquareSplitOnItsDiagonalGives15And10Pixels) {
  // A 5x5-pixel square whose diagonal runs through 5 pixel centres.
  const int w = 8, h = 8;
  Drawn d;
  d.vertices = {at_screen(1, 1, w, h), at_screen(6, 1, w, h), at_screen(6, 6, w, h), at_screen(1, 6, w, h)};
  d.triangles = {{0, 1, 2}, {0, 2, 3}};
  // Draw each triangle alone so double coverage would show.
  Drawn a = d, b = d;
  a.triangles = {d.triangles[0]};
  b.triangles = {d.triangles[1]};
  const VisibilityBuffer va = draw(a, w, h), vb = draw(b, w, h);
  const int na = count_id(va, 0), nb = count_id(vb, 0);
  EXPECT_EQ(na + nb, 25);
  EXPECT_TRUE((na == 15 && nb == 10) || (na == 10 && nb == 15)) << na << " + " << nb;
  for (std::size_t i = 0; i < va.primitive.size(); ++i)
    EXPECT_FALSE(va.primitive[i] == 0 && vb.primitive[i] == 0) << "pixel " << i << " drawn twice";
}

TEST(FillRule, FanAroundAVertexCoversEveryPixelOnce) {
  const int w = 40, h = 40;
  const float cx = 19.37f, cy = 20.61f;  // off the pixel grid
  const int n = 11;
  std::vector<Vec4> ring;
  for (int i = 0; i < n; ++i) {
    const float a = 2 * kPi * float(i) / n + 0.1f * std::sin(float(3 * i));
    ring.push_back(at_screen(cx + 15 * std::cos(a), cy + 15 * std::sin(a), w, h));
  }
  std::vector<int> coverage(w * h, 0);
  int total = 0;
  for (int i = 0; i < n; ++i) {
    Drawn d;
    d.vertices = {at_screen(cx, cy, w, h), ring[i], ring[(i + 1) % n]};
    d.triangles = {{0, 1, 2}};
    const VisibilityBuffer v = draw(d, w, h);
    for (std::size_t p = 0; p < v.primitive.size(); ++p)
      if (v.primitive[p] == 0) ++coverage[p], ++total;
  }
  int inner_pixels = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int c = coverage[y * w + x];
      EXPECT_LE(c, 1) << "pixel " << x << "," << y;
      const float dx = float(x) + 0.5f - cx, dy = float(y) + 0.5f - cy;
      if (dx * dx + dy * dy < 12 * 12) {  // well inside the fan's outline
        EXPECT_EQ(c, 1) << "crack at " << x << "," << y;
        ++inner_pixels;
      }
    }
  EXPECT_GT(inner_pixels, 400);
  EXPECT_GT(total, inner_pixels);
}

TEST(Depth, NearerTriangleWinsInEitherOrder) {
  const int w = 16, h = 16;
  const Vec4 near_tri[3] = {at_screen(0, 0, w, h, 0, 2), at_screen(16, 0, w, h, 0, 2), at_screen(0, 16, w, h, 0, 2)};
  const Vec4 far_tri[3] = {at_screen(16, 16, w, h, 0, 5), at_screen(0, 16, w, h, 0, 5), at_screen(16, 0, w, h, 0, 5)};
  for (int order = 0; order < 2; ++order) {
    Drawn d;
    for (int i = 0; i < 3; ++i) d.vertices.push_back(order == 0 ? near_tri[i] : far_tri[i]);
    for (int i = 0; i < 3; ++i) d.vertices.push_back(order == 0 ? far_tri[i] : near_tri[i]);
    d.triangles = {{0, 1, 2}, {3, 4, 5}};
    const VisibilityBuffer v = draw(d, w, h);
    const std::uint32_t near_id = order == 0 ? 0 : 1, far_id = 1 - near_id;
    // Pixel (2, 2) is covered by both; (14, 14) by the far one only.
    EXPECT_EQ(v.primitive[v.index(2, 2)], near_id) << "order " << order;
    EXPECT_EQ(v.primitive[v.index(14, 14)], far_id) << "order " << order;
    EXPECT_NEAR(v.inv_w[v.index(2, 2)], 0.5f, 1e-6);
  }
}

TEST(Interpolation, PerspectiveCorrectMidpointIsAQuarter) {
  // PHYSICS.md: a segment from view depth 1 to 3 with attribute 0 -> 1 has 0.25 at the screen
  // midpoint (affine interpolation would give 0.5). Vertical fov 90 deg: ndc = x / depth.
  const int w = 101, h = 101;  // pixel 50's centre is at ndc 0
  Camera cam;
  cam.position = {0, 0, 0};
  cam.look_at = {0, 0, -1};
  cam.vfov = radians(90);
  cam.near = 0.1f;
  const Mat4 vp = cam.view_projection(1);
  auto clip = [&](Vec3 p) { return vp * Vec4(p.x, p.y, p.z, 1); };
  // Vertices 0 and 1 at depth 1 (attribute 0), vertex 2 at depth 3 (attribute 1).
  Drawn d;
  d.vertices = {clip({-0.5f, -0.5f, -1}), clip({-0.5f, 0.5f, -1}), clip({1.5f, 0, -3})};
  d.triangles = {{0, 1, 2}};
  const VisibilityBuffer v = draw(d, w, h);
  const std::size_t i = v.index(50, 50);
  ASSERT_EQ(v.primitive[i], 0u);
  EXPECT_NEAR(v.weights[i].y, 0.25f, 1e-4);  // weight of vertex 2 = the attribute
  EXPECT_NEAR(1 / v.inv_w[i], 1.5f, 1e-4);   // view depth at the midpoint: 1 + 2 * 0.25
}

TEST(Clipping, TriangleCrossingTheNearPlaneShowsOnlyItsVisiblePart) {
  // A floor y = -1 that reaches far behind the camera: below the horizon every pixel sees it,
  // at the point where the pixel's ray meets the plane.
  const int w = 64, h = 48;
  Camera cam;
  cam.position = {0, 0, 0};
  cam.look_at = {0, 0, -1};
  cam.vfov = radians(60);
  cam.near = 0.05f;
  const Mat4 vp = cam.view_projection(float(w) / float(h));
  const Vec3 p[3] = {{-500, -1, 100}, {500, -1, 100}, {0, -1, -1000}};
  Drawn d;
  for (const Vec3& q : p) d.vertices.push_back(vp * Vec4(q.x, q.y, q.z, 1));
  d.triangles = {{0, 1, 2}};
  const VisibilityBuffer v = draw(d, w, h);
  int checked = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Vec3 dir = cam.ray_direction(float(x) + 0.5f, float(y) + 0.5f, w, h);
      const std::size_t i = v.index(x, y);
      if (dir.y >= 0) {
        EXPECT_EQ(v.primitive[i], kNoPrimitive) << x << "," << y;
        continue;
      }
      const float t = -1 / dir.y;
      const Vec3 hit = dir * t;
      if (hit.z < -900) continue;  // near the far vertex, outside the triangle
      ASSERT_EQ(v.primitive[i], 0u) << "hole at " << x << "," << y;
      // Near the horizon a 1/256-pixel vertex snap moves the hit far along the floor: compare
      // positions only where a pixel spans less than 1% of the depth.
      if (hit.z < -20) continue;
      const Vec2 wt = v.weights[i];
      const Vec3 q = p[0] * (1 - wt.x - wt.y) + p[1] * wt.x + p[2] * wt.y;
      EXPECT_NEAR(q.x, hit.x, 1e-3f * (1 + std::abs(hit.x)));
      EXPECT_NEAR(q.z, hit.z, 1e-3f * (1 + std::abs(hit.z)));
      ++checked;
    }
  EXPECT_GT(checked, w * h / 3);
}

TEST(Clipping, TriangleWhollyBehindTheCameraDrawsNothing) {
  const int w = 16, h = 16;
  Camera cam;
  cam.position = {0, 0, 0};
  cam.look_at = {0, 0, -1};
  const Mat4 vp = cam.view_projection(1);
  Drawn d;
  for (Vec3 q : {Vec3(-1, -1, 1), Vec3(1, -1, 1), Vec3(0, 1, 1)}) d.vertices.push_back(vp * Vec4(q.x, q.y, q.z, 1));
  d.triangles = {{0, 1, 2}};
  EXPECT_EQ(count_id(draw(d, w, h), 0), 0);
}

TEST(Projection, KnownPointsLandOnKnownPixels) {
  // Hand-computed: fov 90 deg, 100 x 100, camera at the origin looking down -z.
  Camera cam;
  cam.position = {0, 0, 0};
  cam.look_at = {0, 0, -1};
  cam.vfov = radians(90);
  const Vec2 a = cam.project_to_raster({0.5f, 0.25f, -1}, 100, 100);
  EXPECT_NEAR(a.x, 75, 1e-4);
  EXPECT_NEAR(a.y, 37.5f, 1e-4);

  // The Cornell camera: (278, 273, -800) looking down +z, fov 2 atan(12.5 / 35). The far
  // top-left corner of the box (x = 556, the red wall, is on the left), 512 x 512.
  Camera cornell;
  cornell.position = {278, 273, -800};
  cornell.look_at = {278, 273, -799};
  cornell.vfov = 2 * std::atan(12.5f / 35);
  const Vec3 corner{556, 548.8f, 559.2f};
  const float depth = 559.2f + 800, t = 12.5f / 35;
  const float expect_x = (1 - (556 - 278) / depth / t) * 256;  // right of the image is -x
  const float expect_y = (1 - (548.8f - 273) / depth / t) * 256;
  const Vec2 c = cornell.project_to_raster(corner, 512, 512);
  EXPECT_NEAR(c.x, expect_x, 1e-2);
  EXPECT_NEAR(c.y, expect_y, 1e-2);
  EXPECT_LT(c.x, 256);  // the red side is on the left
}
