// Importing the two Cornell boxes written for Mitsuba 3 (tests/data/third_party), checked against
// quantities computed here independently: the OBJ files' areas, the rectangles' matrices,
// pi L A for the emitters, and where the red wall lands in the image.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "radiant/import/mitsuba/loader.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

const std::string kCbox = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-mitsuba-cbox/cbox-rgb.xml";
const std::string kBitterli = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-bitterli/mitsuba3/scene_v3.xml";

#define REQUIRE_FILE(file) \
  ASSERT_TRUE(std::filesystem::exists(file)) << "missing test data: " << (file)

double triangle_area(Vec3 a, Vec3 b, Vec3 c) { return 0.5 * double(length(cross(b - a, c - a))); }

// The area of an OBJ file's faces, fan-triangulated from their first corner, read here with a
// few lines of parsing rather than through the loader under test.
double obj_area(const std::string& path) {
  std::ifstream in(path);
  std::vector<Vec3> v;
  double area = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream s(line);
    std::string key;
    s >> key;
    if (key == "v") {
      Vec3 p;
      s >> p.x >> p.y >> p.z;
      v.push_back(p);
    } else if (key == "f") {
      std::vector<Vec3> corners;
      for (std::string token; s >> token;) corners.push_back(v.at(std::stoul(token.substr(0, token.find('/'))) - 1));
      for (std::size_t i = 2; i < corners.size(); ++i) area += triangle_area(corners[0], corners[i - 1], corners[i]);
    }
  }
  return area;
}

std::map<std::string, double> area_by_material(const Scene& s) {
  std::map<std::string, double> out;
  for (const TriangleMesh& m : s.meshes)
    for (std::size_t f = 0; f < m.triangle_count(); ++f)
      out[s.materials.at(m.face_material[f]).name] += 0.5 * double(length(m.face_normal(f)));
  return out;
}

// Area-weighted centroid of the faces wearing a material.
Vec3 centroid_of(const Scene& s, const std::string& material) {
  Vec3 sum{0, 0, 0};
  float area = 0;
  for (const TriangleMesh& m : s.meshes)
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
      if (s.materials.at(m.face_material[f]).name != material) continue;
      const float a = 0.5f * length(m.face_normal(f));
      sum = sum + (m.vertex(f, 0) + m.vertex(f, 1) + m.vertex(f, 2)) * (a / 3);
      area += a;
    }
  return sum / area;
}

TEST(MitsubaImport, CboxCameraLooksAlongPlusZWithTheRedWallOnTheLeft) {
  REQUIRE_FILE(kCbox);
  const Scene s = load_mitsuba_file(kCbox);
  test::expect_near(s.camera.position, {278, 273, -800}, 1e-3f);
  test::expect_near(normalize(s.camera.look_at - s.camera.position), {0, 0, 1});
  EXPECT_NEAR(s.camera.vfov, radians(39.3077f), 1e-5f);  // square film: "smaller" is either axis
  EXPECT_FLOAT_EQ(s.camera.near, 10);
  EXPECT_FLOAT_EQ(s.camera.far, 2800);
  EXPECT_EQ(s.settings.width, 256);
  EXPECT_EQ(s.settings.height, 256);
  EXPECT_EQ(s.settings.spp, 256);      // base.xml's default spp
  EXPECT_EQ(s.settings.max_depth, 5);  // Mitsuba's 6 segments = 5 bounces
  // The red wall (x ~ 552) is on the image's left, the green one (x = 0) on its right.
  const Vec2 red = s.camera.project_to_raster(centroid_of(s, "red"), 256, 256);
  const Vec2 green = s.camera.project_to_raster(centroid_of(s, "green"), 256, 256);
  EXPECT_LT(red.x, 128);
  EXPECT_GT(green.x, 128);
  EXPECT_GT(centroid_of(s, "red").x, 500);
}

TEST(MitsubaImport, CboxAreasPerMaterialMatchTheObjFiles) {
  REQUIRE_FILE(kCbox);
  const Scene s = load_mitsuba_file(kCbox);
  const std::string dir = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-mitsuba-cbox/meshes/";
  const std::map<std::string, double> expected{
      {"white", obj_area(dir + "cbox_floor.obj") + obj_area(dir + "cbox_ceiling.obj") + obj_area(dir + "cbox_back.obj")},
      {"red", obj_area(dir + "cbox_redwall.obj")},
      {"green", obj_area(dir + "cbox_greenwall.obj")},
      {"box", obj_area(dir + "cbox_smallbox.obj") + obj_area(dir + "cbox_largebox.obj")},
      {"light", obj_area(dir + "cbox_luminaire.obj")}};
  const auto got = area_by_material(s);
  ASSERT_EQ(got.size(), expected.size());
  for (const auto& [name, area] : expected) {
    ASSERT_TRUE(got.count(name)) << name;
    EXPECT_NEAR(got.at(name), area, 1e-4 * area) << name;
  }
  EXPECT_NEAR(expected.at("light"), 130.0 * 105.0, 1e-6);
  // Plain Mitsuba BSDFs are one-sided.
  for (const Material& m : s.materials) EXPECT_FALSE(m.two_sided) << m.name;
}

TEST(MitsubaImport, CboxEmitterIsTheLuminaireWithPowerPiLA) {
  REQUIRE_FILE(kCbox);
  const Scene s = load_mitsuba_file(kCbox);
  ASSERT_EQ(s.lights.size(), 1u);
  const auto& light = std::get<AreaLight>(s.lights[0]);
  const TriangleMesh& mesh = s.meshes.at(std::size_t(light.mesh));
  EXPECT_EQ(mesh.area_light, 0);
  const Rgb radiance{18.387f, 10.9873f, 2.75357f};
  const double area = 130.0 * 105.0;
  const Rgb power = light_power(s.lights[0]);
  EXPECT_NEAR(power.r, kPi * radiance.r * area, 1e-4 * power.r);
  EXPECT_NEAR(power.g, kPi * radiance.g * area, 1e-4 * power.g);
  EXPECT_NEAR(power.b, kPi * radiance.b * area, 1e-4 * power.b);
  // Moved 0.5 down from the ceiling, facing down into the room.
  EXPECT_NEAR(light.centroid.y, 548.3f, 1e-3f);
  test::expect_near(light.mean_normal, {0, -1, 0}, 1e-5f);
}

// The rectangles and cubes of Bitterli's scene: Mitsuba's rectangle is [-1,1]^2, so its area
// is 4 |c0 x c1| for the matrix columns c0, c1; a cube's is 8 (|c0 x c1| + |c1 x c2| + |c2 x c0|).
struct Columns {
  Vec3 c0, c1, c2;
};
Columns columns(const float m[12]) { return {{m[0], m[4], m[8]}, {m[1], m[5], m[9]}, {m[2], m[6], m[10]}}; }
double rectangle_area(const float m[12]) {
  const Columns c = columns(m);
  return 4.0 * double(length(cross(c.c0, c.c1)));
}
double cube_area(const float m[12]) {
  const Columns c = columns(m);
  return 8.0 * double(length(cross(c.c0, c.c1)) + length(cross(c.c1, c.c2)) + length(cross(c.c2, c.c0)));
}

TEST(MitsubaImport, BitterliCameraAreasAndLight) {
  REQUIRE_FILE(kBitterli);
  const Scene s = load_mitsuba_file(kBitterli);
  // to_world = diag(-1, 1, -1) + (0, 1, 6.8): det > 0, looking along -z.
  test::expect_near(s.camera.position, {0, 1, 6.8f});
  test::expect_near(normalize(s.camera.look_at - s.camera.position), {0, 0, -1});
  test::expect_near(normalize(s.camera.up), {0, 1, 0});
  EXPECT_NEAR(s.camera.vfov, radians(19.5f), 1e-6f);
  EXPECT_EQ(s.settings.width, 1024);
  EXPECT_EQ(s.settings.spp, 64);
  EXPECT_EQ(s.settings.max_depth, 64);
  // The red (left) wall at x = -1 is on the image's left.
  EXPECT_LT(s.camera.project_to_raster(centroid_of(s, "LeftWallBSDF"), 1024, 1024).x, 512);
  EXPECT_GT(s.camera.project_to_raster(centroid_of(s, "RightWallBSDF"), 1024, 1024).x, 512);

  const float floor[12] = {-4.37114e-008f, 1, 4.37114e-008f, 0, 0, -8.74228e-008f, 2, 0, 1, 4.37114e-008f, 1.91069e-015f, 0};
  const float light_m[12] = {0.235f, -1.66103e-008f, -7.80685e-009f, -0.005f, -2.05444e-008f, 3.90343e-009f, -0.0893f, 1.98f,
                             2.05444e-008f, 0.19f, 8.30516e-009f, -0.03f};
  const float short_box[12] = {0.0851643f, 0.289542f, 1.31134e-008f, 0.328631f, 3.72265e-009f, 1.26563e-008f, -0.3f, 0.3f,
                               -0.284951f, 0.0865363f, 5.73206e-016f, 0.374592f};
  const auto areas = area_by_material(s);
  EXPECT_NEAR(areas.at("FloorBSDF"), rectangle_area(floor), 1e-5);
  EXPECT_NEAR(areas.at("LightBSDF"), rectangle_area(light_m), 1e-6);
  EXPECT_NEAR(areas.at("ShortBoxBSDF"), cube_area(short_box), 1e-5);
  for (const Material& m : s.materials) EXPECT_TRUE(m.two_sided) << m.name;  // all wrapped in twosided

  ASSERT_EQ(s.lights.size(), 1u);
  const Rgb power = light_power(s.lights[0]);
  const double a = rectangle_area(light_m);
  EXPECT_NEAR(power.r, kPi * 17 * a, 1e-5 * power.r);
  EXPECT_NEAR(power.g, kPi * 12 * a, 1e-5 * power.g);
  EXPECT_NEAR(power.b, kPi * 4 * a, 1e-5 * power.b);
  // The light faces down (its normal is the matrix's third column, (0, -0.0893, 0)).
  test::expect_near(std::get<AreaLight>(s.lights[0]).mean_normal, {0, -1, 0}, 1e-5f);
}

}  // namespace
}  // namespace radiant
