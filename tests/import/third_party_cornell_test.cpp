// Bitterli's Cornell box comes in pbrt-v4 and Mitsuba 3 versions, written independently of each
// other: one with triangle meshes, the other with rectangles and cubes under matrices. Both
// importers must make the same scene of them, and the path tracer the same image.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>

#include "radiant/import/mitsuba/loader.h"
#include "radiant/import/pbrt/loader.h"
#include "radiant/render/trace/trace_renderer.h"

using namespace radiant;

namespace {

const std::string kData = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-bitterli";

// Surface area by diffuse albedo (the green channel to 3 decimals names the material).
std::map<int, double> area_by_albedo(const Scene& s) {
  std::map<int, double> out;
  for (const TriangleMesh& m : s.meshes)
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
      const Rgb a = albedo(s.materials[m.face_material[f]].bsdf, {0, 0, 1});
      out[int(std::lround(a.g * 1000))] += 0.5 * double(length(m.face_normal(f)));
    }
  return out;
}

// Mean of one quadrant (0 top left, 1 top right, 2 bottom left, 3 bottom right): a mirrored
// or flipped image has the same overall mean, but not the same quadrants.
Rgb quadrant_mean(const Film& film, int q) {
  const int w = film.width() / 2, h = film.height() / 2, x0 = (q % 2) * w, y0 = (q / 2) * h;
  Rgb sum(0);
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) sum += film.at(x, y);
  return sum / float(w * h);
}

}  // namespace

TEST(ThirdPartyCornell, PbrtAndMitsubaVersionsMakeTheSameScene) {
  ASSERT_TRUE(std::filesystem::exists(kData)) << "missing test data: " << kData;
  const Scene pbrt = load_pbrt_file(kData + "/pbrt-v4/scene-v4.pbrt");
  const Scene mitsuba = load_mitsuba_file(kData + "/mitsuba3/scene_v3.xml");
  EXPECT_LT(length(pbrt.camera.position - mitsuba.camera.position), 1e-4f);
  EXPECT_GT(dot(normalize(pbrt.camera.look_at - pbrt.camera.position),
                normalize(mitsuba.camera.look_at - mitsuba.camera.position)), 0.999999f);
  EXPECT_GT(dot(pbrt.camera.up, mitsuba.camera.up), 0.9999f);
  EXPECT_NEAR(pbrt.camera.vfov, mitsuba.camera.vfov, 1e-5f);
  EXPECT_EQ(pbrt.settings.width, mitsuba.settings.width);
  // Both files say 65, but they count differently: pbrt's maxdepth counts bounces, as Radiant
  // does; Mitsuba's max_depth counts path segments (1: only emitters seen directly).
  EXPECT_EQ(pbrt.settings.max_depth, 65);
  EXPECT_EQ(mitsuba.settings.max_depth, 64);

  const auto a = area_by_albedo(pbrt), b = area_by_albedo(mitsuba);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [albedo, area] : a) EXPECT_NEAR(b.at(albedo), area, 1e-4 * area) << "albedo.g " << albedo;
  ASSERT_EQ(pbrt.lights.size(), 1u);
  ASSERT_EQ(mitsuba.lights.size(), 1u);
  const Rgb pa = light_power(pbrt.lights[0]), pb = light_power(mitsuba.lights[0]);
  EXPECT_NEAR(pa.r, pb.r, 1e-4f * pb.r);
  EXPECT_NEAR(pa.b, pb.b, 1e-4f * pb.b);
}

TEST(ThirdPartyCornell, PbrtAndMitsubaVersionsRenderTheSameImage) {
  ASSERT_TRUE(std::filesystem::exists(kData)) << "missing test data: " << kData;
  trace::TraceOptions t;
  t.width = t.height = 48;
  t.spp = 256;
  t.progress = false;
  const Film a = trace::render(load_pbrt_file(kData + "/pbrt-v4/scene-v4.pbrt"), t);
  const Film b = trace::render(load_mitsuba_file(kData + "/mitsuba3/scene_v3.xml"), t);
  // 147k paths per quadrant: the noise of a quadrant's mean is about 0.5%.
  for (int q = 0; q < 4; ++q)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(quadrant_mean(a, q)[c] / quadrant_mean(b, q)[c], 1.0f, 0.02f) << "quadrant " << q << " channel " << c;
  // The red wall is on the left, the green one on the right.
  const Rgb left = quadrant_mean(a, 2), right = quadrant_mean(a, 3);
  EXPECT_GT(left.r / left.g, 1.5f * right.r / right.g);
}
