// Mesh files with materials: MTL Kd/Ks/Ns/Ke mapped onto Radiant materials and area lights,
// per-material meshes, duplicate faces, and the scene a bare file becomes (mesh_scene.h).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "radiant/image/image_io.h"
#include "radiant/import/mesh/mesh_file.h"
#include "radiant/import/mesh/mesh_scene.h"
#include "radiant/import/mesh/mtl_materials.h"
#include "radiant/import/scene_loader.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::expect_near;
using radiant::test::kSceneData;

namespace {

const TriangleMesh& mesh_named(const Scene& s, const std::string& name) {
  for (const TriangleMesh& m : s.meshes)
    if (m.name == name) return m;
  ADD_FAILURE() << "no mesh named " << name;
  return s.meshes.at(0);
}

void expect_rgb(Rgb a, Rgb b, float tol = 1e-6f) {
  EXPECT_NEAR(a.r, b.r, tol);
  EXPECT_NEAR(a.g, b.g, tol);
  EXPECT_NEAR(a.b, b.b, tol);
}

}  // namespace

TEST(MtlImport, MaterialsAreReadAndFacesKeepTheirs) {
  const LoadedMesh loaded = load_mesh_file(kSceneData + "/mtl_room.obj");
  // The floor quad listed a second time is dropped: two triangles.
  EXPECT_EQ(loaded.duplicate_triangles_removed, 2u);
  EXPECT_EQ(removal_summary(loaded), "removed 2 duplicate triangle(s)");
  EXPECT_EQ(loaded.mesh.triangle_count(), 12u);
  std::map<std::string, const FileMaterial*> by_name;
  for (const FileMaterial& m : loaded.materials) by_name[m.name] = &m;
  ASSERT_TRUE(by_name.count("white") && by_name.count("shiny") && by_name.count("lamp"));
  expect_rgb(by_name["white"]->diffuse, Rgb(0.7f));
  expect_rgb(by_name["shiny"]->specular, {0.6f, 0.3f, 0.2f});
  EXPECT_FLOAT_EQ(by_name["shiny"]->shininess, 50);
  expect_rgb(by_name["lamp"]->emission, {10, 8, 6});
  EXPECT_TRUE(by_name["lamp"]->from_file);
  std::map<std::string, int> faces;
  for (std::uint32_t f : loaded.mesh.face_material) ++faces[loaded.materials.at(f).name];
  EXPECT_EQ(faces["white"], 8);
  EXPECT_EQ(faces["shiny"], 2);
  EXPECT_EQ(faces["lamp"], 2);
}

TEST(MtlImport, KdAloneIsLambert) {
  ImportReport report;
  const Material m = material_from_file({"paint", {0.2f, 0.4f, 0.6f}, Rgb(0), 10, Rgb(0), true, 1, {}, {}, {}}, "m.obj", report);
  ASSERT_TRUE(std::holds_alternative<Lambert>(m.bsdf));
  expect_rgb(std::get<Lambert>(m.bsdf).reflectance, {0.2f, 0.4f, 0.6f});
  EXPECT_EQ(m.name, "paint");
  EXPECT_TRUE(report.warnings().empty());
}

TEST(MtlImport, KsAndNsMakePhong) {
  ImportReport report;
  const Material m = material_from_file({"gloss", Rgb(0.5f), Rgb(0.25f), 80, Rgb(0), true, 1, {}, {}, {}}, "m.obj", report);
  ASSERT_TRUE(std::holds_alternative<Phong>(m.bsdf));
  const Phong& p = std::get<Phong>(m.bsdf);
  expect_rgb(p.kd, Rgb(0.5f));
  expect_rgb(p.ks, Rgb(0.25f));
  EXPECT_FLOAT_EQ(p.exponent, 80);
  EXPECT_TRUE(report.warnings().empty());
}

TEST(MtlImport, KdPlusKsAboveOneIsRescaledPerChannelWithAWarning) {
  ImportReport report;
  const Material m = material_from_file({"hot", {0.6f, 0.5f, 0.2f}, {0.6f, 0.3f, 0.2f}, 50, Rgb(0), true, 1, {}, {}, {}}, "m.obj", report);
  const Phong& p = std::get<Phong>(m.bsdf);
  expect_rgb(p.kd, {0.5f, 0.5f, 0.2f});  // red: 0.6 / 1.2; green and blue sum to <= 1, kept
  expect_rgb(p.ks, {0.5f, 0.3f, 0.2f});
  ASSERT_EQ(report.warnings().size(), 1u);
  EXPECT_NE(report.warnings()[0].find("hot"), std::string::npos);
  EXPECT_NE(report.warnings()[0].find("rescaled"), std::string::npos);
}

TEST(MtlImport, ReflectancesBeyondOneAreClamped) {
  ImportReport report;
  const Material m = material_from_file({"glow", {2, 0.5f, -1}, Rgb(0), 0, Rgb(0), true, 1, {}, {}, {}}, "m.obj", report);
  expect_rgb(std::get<Lambert>(m.bsdf).reflectance, {1, 0.5f, 0});
  EXPECT_EQ(report.warnings().size(), 1u);
}

TEST(MtlImport, BareRoomBecomesOneMeshPerMaterialLitByItsEmitter) {
  const Scene s = load_scene_file(kSceneData + "/mtl_room.obj");
  ASSERT_EQ(s.meshes.size(), 3u);
  ASSERT_EQ(s.materials.size(), 3u);
  const TriangleMesh& lamp = mesh_named(s, "mtl_room/lamp");
  const TriangleMesh& shiny = mesh_named(s, "mtl_room/shiny");
  EXPECT_EQ(mesh_named(s, "mtl_room/white").triangle_count(), 8u);
  EXPECT_TRUE(std::holds_alternative<Phong>(s.materials.at(shiny.face_material.at(0)).bsdf));
  // Exactly one light: the emitter's own, no default point light.
  ASSERT_EQ(s.lights.size(), 1u);
  ASSERT_GE(lamp.area_light, 0);
  const auto* light = std::get_if<AreaLight>(&s.lights.at(std::size_t(lamp.area_light)));
  ASSERT_NE(light, nullptr);
  EXPECT_EQ(&s.meshes.at(std::size_t(light->mesh)), &lamp);
  expect_rgb(light->radiance, {10, 8, 6});
  EXPECT_FALSE(light->two_sided);
  EXPECT_NEAR(light->area, 0.25f, 1e-6f);
  expect_near(light->mean_normal, {0, -1, 0});  // it shines down into the room
  for (const TriangleMesh& m : s.meshes)
    if (&m != &lamp) {
      EXPECT_EQ(m.area_light, -1);
    }
  // The camera looks in through the open side (+z), level, from outside the room.
  EXPECT_GT(s.camera.position.z, 1);
  expect_near(s.camera.look_at, {0, 1, 0});
  EXPECT_NEAR(s.camera.position.y, 1, 1e-5f);
  EXPECT_NEAR(s.camera.position.x, 0, 1e-5f);
}

TEST(MtlImport, OpenSideOfAClosedBoxIsNone) {
  const LoadedMesh cube = load_mesh_file(kSceneData + "/cube_quads.obj");
  EXPECT_FALSE(open_side({cube.mesh}).has_value());
}

TEST(MtlImport, McGuireCornellBox) {
  const std::string path = std::string(RADIANT_THIRD_PARTY_DATA) + "/cornell-box-mcguire/CornellBox-Original.obj";
  std::error_code ec;
  ASSERT_TRUE(std::filesystem::is_regular_file(path, ec)) << "missing test data: " << path;
  const LoadedMesh loaded = load_mesh_file(path);
  EXPECT_EQ(loaded.duplicate_triangles_removed, 4u);  // the two blocks' repeated "bottom" quads
  const Scene s = load_scene_file(path);
  EXPECT_EQ(s.meshes.size(), 8u);
  EXPECT_EQ(s.triangle_count(), 32u);
  ASSERT_EQ(s.lights.size(), 1u);
  const auto& light = std::get<AreaLight>(s.lights[0]);
  expect_rgb(light.radiance, {17, 12, 4});
  expect_near(light.mean_normal, {0, -1, 0});
  EXPECT_NEAR(light.area, 0.47f * 0.38f, 1e-4f);
  // Looking in through the open front (+z): the red left wall on the left of the image.
  EXPECT_GT(s.camera.position.z, 1);
  const TriangleMesh& red = mesh_named(s, "CornellBox-Original/leftWall");
  const Vec2 r = s.camera.project_to_raster(red.positions[0], s.settings.width, s.settings.height);
  EXPECT_LT(r.x, 0.5f * float(s.settings.width));
  const auto& red_bsdf = std::get<Lambert>(s.materials.at(red.face_material[0]).bsdf);
  expect_rgb(red_bsdf.reflectance, {0.63f, 0.065f, 0.05f});
  // The boxes keep sharp edges: every vertex normal is its face's.
  const TriangleMesh& tall = mesh_named(s, "CornellBox-Original/tallBox");
  for (std::size_t f = 0; f < tall.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c) expect_near(tall.normals[tall.triangles[f][c]], normalize(tall.face_normal(f)), 1e-4f);
}

TEST(MtlImport, PlyGetsTheDefaultGreyAndAPointLight) {
  const std::string path = std::string(RADIANT_THIRD_PARTY_DATA) + "/meshes/mitsuba-data/bunny_lowres.ply";
  std::error_code ec;
  ASSERT_TRUE(std::filesystem::is_regular_file(path, ec)) << "missing test data: " << path;
  const Scene s = load_scene_file(path);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].name, "bunny_lowres");
  ASSERT_EQ(s.materials.size(), 1u);
  expect_rgb(std::get<Lambert>(s.materials[0].bsdf).reflectance, Rgb(0.8f));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<PointLight>(s.lights[0]));
}

// map_Kd gives the diffuse colour as an image texture, looked up by the OBJ's uvs; a missing
// image is a warning and Kd stands in.
TEST(MtlImport, MapKdBecomesAnImageTexture) {
  const radiant::test::TempDir dir;
  Film image(2, 1);
  image.at(0, 0) = Rgb(1, 0, 0);
  image.at(1, 0) = Rgb(0, 0, 1);
  write_image(image, (std::filesystem::path(dir.path()) / "two.png").string());
  dir.write("m.mtl", "newmtl painted\nKd 0.5 0.5 0.5\nmap_Kd two.png\nnewmtl lost\nKd 0.3 0.3 0.3\nmap_Kd gone.png\n");
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  const std::string obj = dir.write("m.obj", "mtllib m.mtl\n" + quad + "usemtl painted\nf 1/1 2/2 3/3 4/4\n" +
                                               "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nusemtl lost\nf 5/1 6/2 7/3 8/4\n");
  ImportReport report;
  const Scene s = load_scene_file(obj, &report);
  ASSERT_EQ(s.textures.size(), 1u);
  const Material& painted = s.materials.at(0);
  ASSERT_EQ(painted.maps.reflectance, 0);
  // The left texel at u = 0.25, the right one at u = 0.75 (point lookups).
  EXPECT_EQ(eval_texture(s.textures[0], {0.25f, 0.5f}), Rgb(1, 0, 0));
  EXPECT_EQ(eval_texture(s.textures[0], {0.75f, 0.5f}), Rgb(0, 0, 1));
  EXPECT_EQ(s.materials.at(1).maps.reflectance, -1);
  bool warned = false;
  for (const std::string& w : report.warnings()) warned = warned || w.find("material 'lost': map_Kd not used") != std::string::npos;
  EXPECT_TRUE(warned);
}

// map_Ks, map_Ns, bump (with -bm), norm and map_d fill their slots; the scalar maps are read
// raw and multiplied by their constants (Ks, Ns, d) as the MTL format says; d alone is a
// constant opacity. Each image is read once per decoding.
TEST(MtlImport, EveryMapFillsItsSlot) {
  const radiant::test::TempDir dir;
  Film grey(1, 1);
  grey.at(0, 0) = Rgb(0.5f);  // written sRGB-encoded: the byte 188 (0.737 raw)
  write_image(grey, (std::filesystem::path(dir.path()) / "grey.png").string());
  dir.write("m.mtl",
            "newmtl shiny\nKd 0.4 0.4 0.4\nKs 0.5 0.5 0.5\nNs 100\nd 0.8\nmap_Ks grey.png\nmap_Ns grey.png\n"
            "bump -bm 0.25 grey.png\nnorm grey.png\nmap_d grey.png\n"
            "newmtl faint\nKd 0.5 0.5 0.5\nd 0.3\n");
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  const std::string obj = dir.write("m.obj", "mtllib m.mtl\n" + quad + "usemtl shiny\nf 1/1 2/2 3/3 4/4\n" +
                                               "v 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nusemtl faint\nf 5/1 6/2 7/3 8/4\n");
  ImportReport report;
  const Scene s = load_scene_file(obj, &report);
  const Material& shiny = s.materials.at(0);
  ASSERT_TRUE(std::holds_alternative<Phong>(shiny.bsdf));
  const TextureSlots& m = shiny.maps;
  ASSERT_GE(m.specular, 0);
  ASSERT_GE(m.exponent, 0);
  ASSERT_GE(m.bump, 0);
  ASSERT_GE(m.normal, 0);
  ASSERT_GE(m.opacity, 0);
  EXPECT_EQ(m.reflectance, -1);
  auto value = [&](int slot) { return eval_texture(s.textures.at(std::size_t(slot)), {0.5f, 0.5f}).g; };
  const float raw = 188.0f / 255, srgb = std::pow((raw + 0.055f) / 1.055f, 2.4f);
  EXPECT_NEAR(value(m.specular), 0.5f * srgb, 1e-4f);
  EXPECT_NEAR(value(m.exponent), 100 * raw, 1e-3f);
  EXPECT_NEAR(value(m.bump), raw, 1e-5f);
  EXPECT_FLOAT_EQ(m.bump_scale, 0.25f);
  EXPECT_NEAR(value(m.normal), raw, 1e-5f);
  EXPECT_NEAR(value(m.opacity), 0.8f * raw, 1e-5f);
  // The raw maps share one decoded image.
  EXPECT_EQ(std::get<ImageTexture>(s.textures[std::size_t(m.bump)]).image,
            std::get<ImageTexture>(s.textures[std::size_t(m.normal)]).image);
  const Material& faint = s.materials.at(1);
  ASSERT_GE(faint.maps.opacity, 0);
  EXPECT_FLOAT_EQ(value(faint.maps.opacity), 0.3f);
  EXPECT_TRUE(report.warnings().empty());
}

// MTL's PBR extension (Pr, Pm, Ps, Pc, Pcr, aniso, Ni) makes a principled material.
TEST(MtlImport, PbrExtensionIsPrincipled) {
  const radiant::test::TempDir dir;
  dir.write("p.mtl", "newmtl brushed\nKd 0.5 0.4 0.3\nPr 0.3\nPm 0.8\nPs 0.2\nPc 0.5\nPcr 0.1\nNi 1.45\n");
  const std::string obj = dir.write("p.obj", "mtllib p.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl brushed\nf 1 2 3\n");
  ImportReport report;
  const Scene s = load_scene_file(obj, &report);
  const auto& p = std::get<Principled>(s.materials.at(s.meshes.at(0).face_material[0]).bsdf);
  EXPECT_EQ(p.base_color, Rgb(0.5f, 0.4f, 0.3f));
  EXPECT_FLOAT_EQ(p.roughness, 0.3f);
  EXPECT_FLOAT_EQ(p.metallic, 0.8f);
  EXPECT_FLOAT_EQ(p.sheen, 0.2f);
  EXPECT_FLOAT_EQ(p.clearcoat, 0.5f);
  EXPECT_FLOAT_EQ(p.clearcoat_gloss, 0.9f);
  EXPECT_FLOAT_EQ(p.eta, 1.45f);
  // Without Pr or Pm the classic model stays.
  dir.write("k.mtl", "newmtl plain\nKd 0.5 0.4 0.3\nNi 1.45\n");
  const std::string plain = dir.write("k.obj", "mtllib k.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl plain\nf 1 2 3\n");
  EXPECT_TRUE(std::holds_alternative<Lambert>(load_scene_file(plain).materials.at(0).bsdf));
}
