// Multisampling (RasterOptions::sample_shading = false): a pixel inside one triangle is shaded
// once, at its centre, as without anti-aliasing; a pixel on an edge mixes the triangles its
// samples see by how many see each; and the image agrees with shading every sample.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "radiant/import/builtin_scenes.h"
#include "radiant/render/raster/raster_renderer.h"

using namespace radiant;

namespace {

raster::RasterOptions options(int supersample, bool sample_shading) {
  raster::RasterOptions o;
  o.width = o.height = 64;
  o.supersample = supersample;
  o.sample_shading = sample_shading;
  o.shadows = true;
  o.shadow_map_resolution = 256;
  return o;
}

bool close(Rgb a, Rgb b, float tolerance) {
  const float scale = std::max({b.r, b.g, b.b, 1e-4f});
  return std::abs(a.r - b.r) <= tolerance * scale && std::abs(a.g - b.g) <= tolerance * scale &&
         std::abs(a.b - b.b) <= tolerance * scale;
}

}  // namespace

TEST(Multisampling, InsideATriangleAPixelIsShadedOnceAtItsCentre) {
  const Scene cornell = *builtin_scene("cornell");
  const Film single = raster::render(cornell, options(1, false));
  const Film multi = raster::render(cornell, options(2, false));
  const Film super = raster::render(cornell, options(2, true));
  const std::size_t n = single.pixels().size();
  std::size_t multi_same = 0, super_same = 0, edges = 0;
  for (std::size_t i = 0; i < n; ++i) {
    multi_same += close(multi.pixels()[i], single.pixels()[i], 1e-4f);
    super_same += close(super.pixels()[i], single.pixels()[i], 1e-4f);
    edges += !close(multi.pixels()[i], single.pixels()[i], 0.1f);
  }
  // Most pixels lie inside one triangle: the same shade as the single sample's.
  EXPECT_GT(multi_same, n * 8 / 10) << multi_same << " of " << n;
  // Shading every sample averages four different shades there instead (a check that the
  // comparison above can fail).
  EXPECT_LT(super_same, n / 2) << super_same << " of " << n;
  // And the edges are anti-aliased: there the mix differs from the one sample at the centre.
  EXPECT_GT(edges, 64u) << "edge pixels";
}

TEST(Multisampling, AgreesWithShadingEverySample) {
  const Scene cornell = *builtin_scene("cornell");
  const Film multi = raster::render(cornell, options(2, false));
  const Film super = raster::render(cornell, options(2, true));
  double sum_multi = 0, sum_super = 0, squared = 0;
  for (std::size_t i = 0; i < multi.pixels().size(); ++i) {
    const double a = multi.pixels()[i].luminance(), b = super.pixels()[i].luminance();
    sum_multi += a, sum_super += b, squared += (a - b) * (a - b);
  }
  const double mean = sum_super / double(super.pixels().size());
  ASSERT_GT(mean, 0.01);
  EXPECT_NEAR(sum_multi / sum_super, 1, 0.01);
  EXPECT_LT(std::sqrt(squared / double(multi.pixels().size())), 0.05 * mean);
}
