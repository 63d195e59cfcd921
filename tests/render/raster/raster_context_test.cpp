// A RasterContext reuses its buffers from frame to frame: every frame must be what a fresh
// render gives, whatever the frames before it drew (other sizes, modes, scenes, supersampling).

#include "radiant/render/raster/raster_context.h"

#include <gtest/gtest.h>

#include "radiant/import/builtin_scenes.h"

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
