// The ray tracer under a texture cache (image/texture_cache.h): a tile that cannot be read back
// stops the render at its next tile, and no checkpoint of the wrong image is written.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>

#include "radiant/geometry/shapes.h"
#include "radiant/image/texture_cache.h"
#include "radiant/math/rng.h"
#include "radiant/render/trace/trace_renderer.h"
#include "support/faulty_file_ops.h"
#include "trace_test_scenes.h"

namespace radiant {
namespace {

TEST(TextureCacheRender, ATileThatCannotBeReadBackStopsTheRenderWithoutACheckpoint) {
  test::FaultyFileOps failing;
  failing.read_error = EIO;
  TextureCacheSettings cache;
  cache.limit_bytes = 1 << 20;
  cache.file_ops = &failing;
  set_texture_cache(cache);
  clear_texture_cache_failure();

  Film noise(300, 300);
  Rng rng(4);
  for (Rgb& p : noise.pixels()) p = Rgb(rng.next_float());
  ImageTexture t;
  t.image = std::make_shared<const MipMap>(noise, "noise.png");
  t.filter = TextureFilter::kBilinear;
  Scene s;
  s.textures.push_back(t);
  Material m{"textured", Lambert{Rgb(0.5f)}, true};
  m.maps.reflectance = 0;
  test::add_mesh(s, make_quad({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}), test::add_material(s, std::move(m)));
  DistantLight d;
  d.direction = {0, 0, -1};
  d.irradiance = Rgb(1);
  s.lights.push_back(d);
  s.camera = test::camera_at({0, 0, 3}, {0, 0, 0}, 30);

  const std::string checkpoint =
      (std::filesystem::temp_directory_path() / ("radiant-cache-" + std::to_string(::getpid()) + ".ckpt")).string();
  trace::TraceOptions o;
  o.width = o.height = 64;
  o.spp = 64;
  o.integrator.kind = trace::IntegratorKind::kDirect;
  o.checkpoint = checkpoint;
  o.checkpoint_interval = 0;  // at every pass, were it not for the failure
  o.progress = false;
  trace::TraceReport report;
  trace::render(s, o, &report);
  EXPECT_TRUE(texture_cache_failed());
  EXPECT_LT(report.samples, 64u * 64u);  // not even the first pass of one sample a pixel finished
  EXPECT_FALSE(std::filesystem::exists(checkpoint));
  std::filesystem::remove(checkpoint);
  set_texture_cache({});
  clear_texture_cache_failure();
}

}  // namespace
}  // namespace radiant
