// Bitterli's Cornell box in pbrt-v4 form (tests/data/third_party/cornell-box-bitterli): the camera the
// file describes, the image's orientation, each material's area against the file's own vertex
// data (read here independently of the importer), and the light's power.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "radiant/import/pbrt/importer.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

const std::string kScene = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-bitterli/pbrt-v4/scene-v4.pbrt";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The numbers between the '[' after `key` (searched from `from`) and the next ']'.
std::vector<double> numbers_after(const std::string& text, const std::string& key, std::size_t from) {
  const auto k = text.find(key, from);
  const auto open = text.find('[', k), close = text.find(']', open);
  std::istringstream in(text.substr(open + 1, close - open - 1));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

// Area of every mesh in the file, by the NamedMaterial in force before it, in double precision.
std::map<std::string, double> areas_from_file(const std::string& text) {
  std::map<std::string, double> out;
  const std::string marker = "NamedMaterial \"";
  for (auto at = text.find(marker); at != std::string::npos; at = text.find(marker, at + 1)) {
    if (at >= 4 && text.compare(at - 4, 4, "Make") == 0) continue;  // a definition, not a use
    const auto name_end = text.find('"', at + marker.size());
    const std::string name = text.substr(at + marker.size(), name_end - at - marker.size());
    const auto p = numbers_after(text, "\"point3 P\"", at);
    const auto idx = numbers_after(text, "\"integer indices\"", at);
    double area = 0;
    for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
      double v[3][3];
      for (int c = 0; c < 3; ++c)
        for (int a = 0; a < 3; ++a) v[c][a] = p[std::size_t(3 * idx[t + std::size_t(c)] + a)];
      const double e1[3] = {v[1][0] - v[0][0], v[1][1] - v[0][1], v[1][2] - v[0][2]};
      const double e2[3] = {v[2][0] - v[0][0], v[2][1] - v[0][1], v[2][2] - v[0][2]};
      const double cx = e1[1] * e2[2] - e1[2] * e2[1], cy = e1[2] * e2[0] - e1[0] * e2[2],
                   cz = e1[0] * e2[1] - e1[1] * e2[0];
      area += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    }
    out[name] += area;
  }
  return out;
}

class PbrtBitterli : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(std::filesystem::exists(kScene)) << "missing test data: " << kScene;
    text_ = read_text(kScene);
    imported_ = import_pbrt(text_, kScene, "");
  }
  std::string text_;
  PbrtImport imported_;
};

TEST_F(PbrtBitterli, CameraIsWhereTheFileSays) {
  const Scene& s = imported_.scene;
  // Transform [1 0 0 0  0 1 0 0  0 0 -1 0  0 -1 6.8 1] is camera-from-world: the eye at
  // (0, 1, 6.8), pbrt's +z (forward) along world -z; det < 0, so no mirroring is needed.
  test::expect_near(s.camera.position, {0, 1, 6.8f});
  test::expect_near(normalize(s.camera.look_at - s.camera.position), {0, 0, -1});
  test::expect_near(s.camera.up, {0, 1, 0});
  EXPECT_NEAR(s.camera.vfov, radians(19.5f), 1e-6f);
  EXPECT_EQ(s.settings.width, 1024);
  EXPECT_EQ(s.settings.height, 1024);
  EXPECT_EQ(s.settings.spp, 64);
  EXPECT_EQ(s.settings.max_depth, 65);
  // The red wall (x = -1) is on the image's left, the green one (x = +1) on its right.
  const Vec2 red = s.camera.project_to_raster({-1, 1, 0}, 256, 256);
  const Vec2 green = s.camera.project_to_raster({1, 1, 0}, 256, 256);
  EXPECT_LT(red.x, 128.0f);
  EXPECT_GT(green.x, 128.0f);
  EXPECT_NEAR(red.x + green.x, 256.0f, 1e-3f);  // symmetric about the image centre
  // The ceiling (y = 2) is above the floor (y = 0): smaller raster y.
  EXPECT_LT(s.camera.project_to_raster({0, 2, 0}, 256, 256).y, s.camera.project_to_raster({0, 0, 0}, 256, 256).y);
}

TEST_F(PbrtBitterli, AreaPerMaterialMatchesTheFile) {
  const Scene& s = imported_.scene;
  const auto expected = areas_from_file(text_);
  ASSERT_EQ(expected.size(), 8u);
  EXPECT_NEAR(expected.at("Floor"), 4.0, 1e-5);  // the 2 x 2 floor, computed from the file
  std::map<std::string, double> got;
  for (const TriangleMesh& m : s.meshes) got[m.name] += m.area();
  for (const auto& [name, area] : expected) {
    ASSERT_TRUE(got.count(name)) << name;
    EXPECT_NEAR(got[name], area, 1e-5 * std::max(1.0, area)) << name;
  }
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_TRUE(imported_.report.warnings().empty()) << imported_.report.warnings().front();
}

TEST_F(PbrtBitterli, LightPowerIsPiLA) {
  const Scene& s = imported_.scene;
  ASSERT_EQ(s.lights.size(), 1u);
  const auto& light = std::get<AreaLight>(s.lights[0]);
  EXPECT_EQ(light.radiance, Rgb(17, 12, 4));
  EXPECT_FALSE(light.two_sided);
  const double area = areas_from_file(text_).at("Light");
  EXPECT_NEAR(area, 0.47 * 0.38, 1e-6);
  const Rgb power = light.power();
  EXPECT_NEAR(power.r, kPi * 17 * area, 1e-4);
  EXPECT_NEAR(power.g, kPi * 12 * area, 1e-4);
  EXPECT_NEAR(power.b, kPi * 4 * area, 1e-4);
  // It shines down into the box.
  test::expect_near(light.mean_normal, {0, -1, 0}, 1e-5f);
}

}  // namespace
}  // namespace radiant
