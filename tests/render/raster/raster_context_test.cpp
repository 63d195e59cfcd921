// A RasterContext reuses its buffers from frame to frame: every frame must be what a fresh
// render gives, whatever the frames before it drew (other sizes, modes, scenes, supersampling).

#include "radiant/render/raster/raster_context.h"

#include <gtest/gtest.h>

#include "radiant/import/builtin_scenes.h"
#include "radiant/geometry/shapes.h"
#include "radiant/import/common/bake.h"
#include "radiant/render/raster/closed_mesh.h"

using namespace radiant;

namespace {

raster::RasterOptions options(int w, int h, ShadingMode mode, int supersample = 1) {
  raster::RasterOptions o;
  o.width = w;
  o.height = h;
  o.shading = mode;
  o.supersample = supersample;
  o.ambient = Rgb(0.05f);
  return o;
}

void expect_same(const Film& a, const Film& b, const char* what) {
  ASSERT_EQ(a.width(), b.width()) << what;
  ASSERT_EQ(a.height(), b.height()) << what;
  std::size_t different = 0;
  for (std::size_t i = 0; i < a.pixels().size(); ++i) different += !(a.pixels()[i] == b.pixels()[i]);
  EXPECT_EQ(different, 0u) << what;
}

}  // namespace

TEST(RasterContext, EveryFrameIsWhatAFreshRenderGives) {
  const Scene cornell = *builtin_scene("cornell");
  const Scene shading = *builtin_scene("shading");
  raster::RasterContext context;
  struct Frame {
    const Scene* scene;
    raster::RasterOptions o;
    const char* what;
  };
  const Frame frames[] = {
      {&cornell, options(96, 96, ShadingMode::kPhong), "first frame"},
      {&cornell, options(96, 96, ShadingMode::kPhong), "the same again"},
      {&cornell, options(64, 40, ShadingMode::kGouraud), "smaller"},
      {&shading, options(64, 40, ShadingMode::kGouraud), "the same size, another scene: no pixel of the last stays"},
      {&cornell, options(120, 80, ShadingMode::kFlat), "larger, flat"},
      {&cornell, options(48, 48, ShadingMode::kGouraud, 2), "supersampled"},
      {&shading, options(64, 40, ShadingMode::kGouraud), "back to the second scene"},
  };
  for (const Frame& f : frames) {
    const Film& drawn = context.render(*f.scene, f.o);
    expect_same(drawn, raster::render(*f.scene, f.o), f.what);
  }
  // A frame with something in it: not every pixel black.
  const Film& last = context.render(cornell, options(32, 32, ShadingMode::kPhong));
  double sum = 0;
  for (const Rgb& p : last.pixels()) sum += p.luminance();
  EXPECT_GT(sum, 0);
}

// From its second frame a context skips the back faces of meshes that bound volumes from
// outside; the image must not change: a closed sphere, a box, and an open quad (never
// culled) under every shading mode, compared with a fresh render pixel for pixel.
TEST(RasterContext, CullingTheBackFacesOfClosedMeshesChangesNothing) {
  const Scene cornell = *builtin_scene("cornell");  // its blocks are closed boxes, its walls open
  const Scene shading = *builtin_scene("shading");  // spheres
  for (const Scene* scene : {&cornell, &shading})
    for (const ShadingMode mode : {ShadingMode::kFlat, ShadingMode::kGouraud, ShadingMode::kPhong}) {
      raster::RasterContext context;
      const raster::RasterOptions o = options(80, 60, mode);
      context.render(*scene, o);
      const Film& culled = context.render(*scene, o);  // the second frame culls
      expect_same(culled, raster::render(*scene, o), shading_mode_name(mode));
    }
}

TEST(RasterContext, ClosedMeshesAreRecognised) {
  EXPECT_TRUE(raster::bounds_volumes_from_outside(make_uv_sphere({0, 0, 0}, 1, 24, 12)));  // seam and poles welded
  EXPECT_TRUE(raster::bounds_volumes_from_outside(make_ico_sphere({0, 0, 0}, 1, 2)));
  TriangleMesh inward = make_ico_sphere({0, 0, 0}, 1, 1);
  flip(inward);
  EXPECT_FALSE(raster::bounds_volumes_from_outside(inward)) << "a room seen from outside shows its backs";
  EXPECT_FALSE(raster::bounds_volumes_from_outside(make_quad({0, 0, 0}, {1, 1}, {0, 0, 1})));
  TriangleMesh open = make_ico_sphere({0, 0, 0}, 1, 1);
  open.triangles.pop_back();
  open.face_material.pop_back();
  EXPECT_FALSE(raster::bounds_volumes_from_outside(open)) << "a hole";
  // Far from the origin, the volume's sign is not rounding (float products of coordinates near
  // 1000 made an inside-out sphere look outward).
  TriangleMesh far = make_uv_sphere({1000, 700, -300}, 1, 64, 32);
  EXPECT_TRUE(raster::bounds_volumes_from_outside(far));
  flip(far);
  EXPECT_FALSE(raster::bounds_volumes_from_outside(far)) << "inside out, far from the origin";
  // A small inside-out shell touching an outward one at a vertex is a part of its own.
  TriangleMesh outer = make_ico_sphere({0, 0, 0}, 1, 1), inner = make_ico_sphere({0, 0, 0}, 0.2f, 1);
  flip(inner);
  const Vec3 shift = outer.positions[0] - inner.positions[0];
  for (Vec3& p : inner.positions) p = p + shift;  // they share a vertex
  const auto offset = std::uint32_t(outer.positions.size());
  for (const Vec3& p : inner.positions) outer.positions.push_back(p);
  for (const auto& t : inner.triangles) outer.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  outer.face_material.resize(outer.triangles.size(), 0);
  outer.normals.clear();
  EXPECT_FALSE(raster::bounds_volumes_from_outside(outer)) << "an inside-out part touching at a vertex";
}

// take() leaves the context able to draw the next frame (a moved film kept its size and no
// pixels, and the next same-size frame wrote past them).
TEST(RasterContext, TakeThenDrawAgain) {
  const Scene cornell = *builtin_scene("cornell");
  raster::RasterContext context;
  const raster::RasterOptions o = options(40, 30, ShadingMode::kGouraud);
  context.render(cornell, o);
  const Film first = context.take();
  expect_same(context.render(cornell, o), first, "after take()");
}
