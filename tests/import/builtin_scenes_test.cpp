#include "radiant/import/builtin_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "radiant/import/mesh/mesh_file.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::expect_near;

namespace {

const TriangleMesh& mesh_named(const Scene& s, const std::string& name) {
  for (const TriangleMesh& m : s.meshes)
    if (m.name == name) return m;
  ADD_FAILURE() << "no mesh named " << name;
  return s.meshes.front();
}

Vec3 face_centroid(const TriangleMesh& m, std::size_t f) {
  return (m.vertex(f, 0) + m.vertex(f, 1) + m.vertex(f, 2)) / 3;
}

Vec3 vertex_mean(const TriangleMesh& m) {
  Vec3 c;
  for (const Vec3& p : m.positions) c += p;
  return c / float(m.positions.size());
}

Scene cornell() { return *builtin_scene("cornell"); }

}  // namespace

TEST(BuiltinScenes, NamesListEveryLoadableScene) {
  const auto names = builtin_scene_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "cornell"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "shading"), names.end());
  for (const std::string& n : names) {
    const auto s = builtin_scene(n);
    ASSERT_TRUE(s.has_value()) << n;
    EXPECT_FALSE(s->meshes.empty()) << n;
    EXPECT_FALSE(s->lights.empty()) << n;
    EXPECT_FALSE(builtin_scene_json(n).empty()) << n;
  }
  EXPECT_FALSE(builtin_scene("no such scene").has_value());
  EXPECT_TRUE(builtin_scene_json("no such scene").empty());
}

TEST(BuiltinCornell, CountsCameraAndSettings) {
  const Scene s = cornell();
  EXPECT_EQ(s.meshes.size(), 8u);
  EXPECT_EQ(s.triangle_count(), 5u * 2 + 2 * 12 + 2);
  EXPECT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.camera.position, Vec3(278, 273, -800));
  EXPECT_EQ(s.camera.look_at, Vec3(278, 273, -799));
  EXPECT_NEAR(s.camera.vfov, radians(39.3077f), 1e-6);
  EXPECT_FLOAT_EQ(s.camera.near, 10);
  EXPECT_FLOAT_EQ(s.camera.far, 2800);
  EXPECT_EQ(s.settings.width, 512);
  EXPECT_EQ(s.settings.height, 512);
  EXPECT_EQ(s.settings.shading, ShadingMode::kPhong);
}

TEST(BuiltinCornell, LightIsTheMeasuredQuadJustBelowTheCeiling) {
  const Scene s = cornell();
  ASSERT_TRUE(std::holds_alternative<AreaLight>(s.lights[0]));
  const auto& light = std::get<AreaLight>(s.lights[0]);
  ASSERT_GE(light.mesh, 0);
  const TriangleMesh& m = s.meshes[light.mesh];
  EXPECT_EQ(m.name, "light");
  EXPECT_EQ(m.area_light, 0);
  EXPECT_NEAR(light.area, 130.0f * 105.0f, 0.01f);
  expect_near(light.centroid, {278, 548.3f, 279.5f}, 1e-3f);
  expect_near(light.mean_normal, {0, -1, 0});
  EXPECT_FALSE(light.two_sided);
  EXPECT_EQ(light.radiance, Rgb(18.387f, 10.9873f, 2.75357f));
  const Material& mat = s.materials[m.face_material[0]];
  ASSERT_TRUE(std::holds_alternative<Lambert>(mat.bsdf));
  EXPECT_EQ(std::get<Lambert>(mat.bsdf).reflectance, Rgb(0.78f));
}

TEST(BuiltinCornell, WallsFaceTheInteriorAndBlocksFaceOutward) {
  const Scene s = cornell();
  const Vec3 box_centre{278, 274.4f, 279.6f};
  for (const char* wall : {"floor", "ceiling", "back wall", "green wall", "red wall"}) {
    const TriangleMesh& m = mesh_named(s, wall);
    EXPECT_EQ(m.triangle_count(), 2u) << wall;
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
      const Vec3 n = normalize(m.face_normal(f));
      EXPECT_GT(dot(n, normalize(box_centre - face_centroid(m, f))), 0.5f) << wall << " face " << f;
      for (int c = 0; c < 3; ++c) EXPECT_GT(dot(n, m.normals[m.triangles[f][c]]), 0.99f) << wall;
    }
  }
  for (const char* block : {"short block", "tall block"}) {
    const TriangleMesh& m = mesh_named(s, block);
    EXPECT_EQ(m.triangle_count(), 12u) << block;
    const Vec3 centre = vertex_mean(m);
    for (std::size_t f = 0; f < m.triangle_count(); ++f) {
      EXPECT_GT(dot(m.face_normal(f), face_centroid(m, f) - centre), 0) << block << " face " << f;
      for (int c = 0; c < 3; ++c)  // flat: faces do not share vertices
        EXPECT_GT(dot(normalize(m.face_normal(f)), m.normals[m.triangles[f][c]]), 0.999f) << block;
    }
  }
}

TEST(BuiltinCornell, MaterialsAreTheCornellReflectances) {
  const Scene s = cornell();
  auto albedo = [&](const char* mesh) {
    return std::get<Lambert>(s.materials[mesh_named(s, mesh).face_material[0]].bsdf).reflectance;
  };
  EXPECT_EQ(albedo("red wall"), Rgb(0.63f, 0.065f, 0.05f));
  EXPECT_EQ(albedo("green wall"), Rgb(0.14f, 0.45f, 0.091f));
  for (const char* white : {"floor", "ceiling", "back wall", "short block", "tall block"})
    EXPECT_EQ(albedo(white), Rgb(0.725f, 0.71f, 0.68f)) << white;
}

TEST(BuiltinCornell, RedWallIsOnTheLeftOfTheImage) {
  const Scene s = cornell();
  const float red_x = s.camera.project_to_raster(vertex_mean(mesh_named(s, "red wall")), 512, 512).x;
  const float green_x = s.camera.project_to_raster(vertex_mean(mesh_named(s, "green wall")), 512, 512).x;
  EXPECT_LT(red_x, 256);
  EXPECT_GT(green_x, 256);
}

TEST(BuiltinCornell, GeometryMatchesTheMeasuredData) {
  const std::string dir = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-mitsuba-cbox/meshes";
  std::error_code ec;
  ASSERT_TRUE(std::filesystem::is_directory(dir, ec)) << "missing test data: " << dir;
  const Scene s = cornell();
  const std::pair<const char*, const char*> pairs[] = {
      {"floor", "cbox_floor.obj"}, {"back wall", "cbox_back.obj"}, {"green wall", "cbox_greenwall.obj"},
      {"red wall", "cbox_redwall.obj"}, {"short block", "cbox_smallbox.obj"}, {"tall block", "cbox_largebox.obj"},
      {"ceiling", "cbox_ceiling.obj"}, {"light", "cbox_luminaire.obj"}};
  for (const auto& [name, file] : pairs) {
    const TriangleMesh& ours = mesh_named(s, name);
    const TriangleMesh theirs = load_mesh_file(dir + "/" + file).mesh;
    const float dy = std::string(name) == "light" ? -0.5f : 0;  // moved below the ceiling
    // Each of our corners is one of the measured vertices; the ceiling omits the second face.
    for (const Vec3& p : ours.positions) {
      const bool found = std::any_of(theirs.positions.begin(), theirs.positions.end(), [&](Vec3 q) {
        return length(p - (q + Vec3(0, dy, 0))) < 1e-3f;
      });
      EXPECT_TRUE(found) << name << " corner " << p.x << " " << p.y << " " << p.z;
    }
    const float expected_area = std::string(name) == "ceiling" ? theirs.area() - 13650 : theirs.area();
    EXPECT_NEAR(ours.area(), expected_area, 1e-3f * expected_area) << name;
  }
}

TEST(BuiltinShading, CoarseAndFineSpheresFramedSideBySide) {
  const Scene s = *builtin_scene("shading");
  EXPECT_EQ(s.settings.width, 800);
  EXPECT_EQ(s.settings.height, 400);
  ASSERT_EQ(s.meshes.size(), 3u);
  const TriangleMesh& coarse = mesh_named(s, "low-poly sphere");
  const TriangleMesh& fine = mesh_named(s, "smooth sphere");
  EXPECT_EQ(coarse.triangle_count(), 2u * 12 * 5);
  EXPECT_EQ(fine.triangle_count(), 2u * 128 * 63);
  EXPECT_EQ(s.triangle_count(), coarse.triangle_count() + fine.triangle_count() + 2);
  for (const TriangleMesh* m : {&coarse, &fine}) {
    for (const Vec3& p : m->positions) {  // wholly in the frame
      const Vec2 r = s.camera.project_to_raster(p, 800, 400);
      ASSERT_GT(r.x, 0);
      ASSERT_LT(r.x, 800);
      ASSERT_GT(r.y, 0);
      ASSERT_LT(r.y, 400);
    }
    const Material& mat = s.materials[m->face_material[0]];
    ASSERT_TRUE(std::holds_alternative<Blinn>(mat.bsdf));
    EXPECT_GT(std::get<Blinn>(mat.bsdf).ks.min_component(), 0.2f);
  }
  EXPECT_LT(s.camera.project_to_raster(vertex_mean(coarse), 800, 400).x, 400);
  ASSERT_EQ(s.lights.size(), 2u);
  ASSERT_TRUE(std::holds_alternative<PointLight>(s.lights[0]));
  const Vec3 key = std::get<PointLight>(s.lights[0]).position;
  EXPECT_LT(key.x, 0);  // up, left and in front
  EXPECT_GT(key.y, 2);
  EXPECT_GT(key.z, 0);
  EXPECT_TRUE(std::holds_alternative<DistantLight>(s.lights[1]));
}
