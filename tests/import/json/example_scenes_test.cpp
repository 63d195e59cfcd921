// The example scenes shipped in scenes/ must load, and the Cornell one must be the built-in.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "radiant/import/builtin_scenes.h"
#include "radiant/import/scene_loader.h"

using namespace radiant;

namespace {
const std::filesystem::path kScenes = std::filesystem::path(RADIANT_SOURCE_DIR) / "scenes";
}

TEST(ExampleScenes, EveryJsonFileLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenes)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    const Scene s = load_scene_file(entry.path().string());
    EXPECT_FALSE(s.meshes.empty()) << entry.path();
    EXPECT_FALSE(s.lights.empty()) << entry.path();
    for (const TriangleMesh& m : s.meshes) {
      EXPECT_EQ(m.normals.size(), m.positions.size()) << entry.path() << " " << m.name;
      EXPECT_EQ(m.face_material.size(), m.triangle_count()) << entry.path() << " " << m.name;
    }
  }
  EXPECT_GE(count, 3);
}

TEST(ExampleScenes, CornellFileIsTheBuiltinCornell) {
  const Scene file = load_scene_file((kScenes / "builtin" / "cornell.json").string());
  const Scene builtin = *builtin_scene("cornell");
  ASSERT_EQ(file.meshes.size(), builtin.meshes.size());
  for (std::size_t i = 0; i < file.meshes.size(); ++i) {
    EXPECT_EQ(file.meshes[i].name, builtin.meshes[i].name);
    EXPECT_EQ(file.meshes[i].positions, builtin.meshes[i].positions) << file.meshes[i].name;
    EXPECT_EQ(file.meshes[i].triangles, builtin.meshes[i].triangles) << file.meshes[i].name;
  }
  EXPECT_EQ(file.lights.size(), builtin.lights.size());
  EXPECT_EQ(file.camera.position, builtin.camera.position);
}

TEST(ExampleScenes, TorusMeshFacesOutOfItsTube) {
  const Scene s = load_scene_file((kScenes / "mesh-on-floor.json").string());
  const TriangleMesh& torus = s.meshes[0];
  ASSERT_EQ(torus.name, "torus");
  EXPECT_EQ(torus.triangle_count(), 2u * 24 * 12);
  // Undo the placement (rotate 30 about x, scale 1.2, lift 1.26) to find each face's tube centre.
  for (std::size_t f = 0; f < torus.triangle_count(); ++f) {
    const Vec3 c = (torus.vertex(f, 0) + torus.vertex(f, 1) + torus.vertex(f, 2)) / 3;
    const Vec3 local = (c - Vec3(0, 1.26f, 0)) / 1.2f;
    const float a = radians(-30);
    const Vec3 unrotated{local.x, std::cos(a) * local.y - std::sin(a) * local.z,
                         std::sin(a) * local.y + std::cos(a) * local.z};
    const Vec3 ring = normalize(Vec3(unrotated.x, 0, unrotated.z));  // the tube's centre line
    const Vec3 away_local = unrotated - ring;
    const Vec3 away{away_local.x, std::cos(-a) * away_local.y - std::sin(-a) * away_local.z,
                    std::sin(-a) * away_local.y + std::cos(-a) * away_local.z};
    EXPECT_GT(dot(torus.face_normal(f), away), 0) << f;
  }
}

TEST(ExampleScenes, TheFormatDocumentsExampleLoads) {
  // The complete example in docs/scene-format.md must stay valid as the format evolves.
  std::ifstream in(std::filesystem::path(RADIANT_SOURCE_DIR) / "docs" / "scene-format.md");
  ASSERT_TRUE(in) << "docs/scene-format.md not found";
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::string start_marker = "## A complete example\n\n```json\n";
  const auto start = text.find(start_marker);
  ASSERT_NE(start, std::string::npos);
  const auto body = start + start_marker.size();
  const auto end = text.find("```", body);
  ASSERT_NE(end, std::string::npos);
  // It names meshes/torus.obj, which scenes/ has.
  const Scene s = load_scene_json(text.substr(body, end - body), "scene-format.md", kScenes.string());
  EXPECT_EQ(s.meshes.size(), 4u);
  EXPECT_EQ(s.lights.size(), 3u);
}
