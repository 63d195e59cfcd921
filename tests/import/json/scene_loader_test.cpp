// Scenes the loader must accept, and what it makes of them.

#include "radiant/import/scene_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <variant>
#include <vector>

#include "radiant/image/image_io.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::expect_near;
using radiant::test::kSceneData;
using radiant::test::TempDir;

namespace {

const char* kCamera = R"("camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]})";

// A scene of the given materials, lights and objects (JSON fragments without brackets).
Scene load(const std::string& materials, const std::string& lights, const std::string& objects,
           const std::string& base_dir = "") {
  const std::string text = std::string("{") + kCamera + R"(, "materials": {)" + materials +
                           R"(}, "lights": [)" + lights + R"(], "objects": [)" + objects + "]}";
  return load_scene_json(text, "test.json", base_dir);
}

const char* kWhite = R"("white": {"type": "lambert"})";

// One triangle with a corner at (1,0,0), the given transform list applied.
Scene triangle_transformed(const std::string& transform) {
  return load(kWhite, "", R"({"shape": "triangles", "material": "white",
      "positions": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "indices": [[0, 1, 2]],
      "transform": )" + transform + "}");
}

}  // namespace

TEST(SceneLoader, MinimalSceneGetsDocumentedDefaults) {
  const Scene s = load_scene_json(std::string("{") + kCamera + R"(, "objects": []})", "min.json", "");
  EXPECT_EQ(s.source, "min.json");
  EXPECT_TRUE(s.meshes.empty());
  EXPECT_EQ(s.settings.width, 512);
  EXPECT_EQ(s.settings.height, 512);
  EXPECT_EQ(s.settings.shading, ShadingMode::kPhong);
  EXPECT_EQ(s.settings.ambient, Rgb(0));
  EXPECT_EQ(s.camera.up, Vec3(0, 1, 0));
  EXPECT_NEAR(s.camera.vfov, radians(40), 1e-6);
  EXPECT_FLOAT_EQ(s.camera.near, 0.01f);
  EXPECT_TRUE(std::isinf(s.camera.far));
}

TEST(SceneLoader, CameraAndRenderSettings) {
  const Scene s = load_scene_json(R"({
      "camera": {"position": [1, 2, 3], "look_at": [1, 2, 0], "up": [0, 0.5, 0], "fov": 30,
                 "near": 0.5, "far": 70},
      "render": {"width": 320, "height": 200, "shading": "gouraud", "ambient": [0.1, 0.2, 0.3],
                 "exposure": -1.5, "tonemap": "aces", "spp": 100, "max_depth": 7},
      "objects": []})", "cam.json", "");
  EXPECT_EQ(s.camera.position, Vec3(1, 2, 3));
  EXPECT_EQ(s.camera.look_at, Vec3(1, 2, 0));
  EXPECT_NEAR(s.camera.vfov, radians(30), 1e-6);
  EXPECT_FLOAT_EQ(s.camera.near, 0.5f);
  EXPECT_FLOAT_EQ(s.camera.far, 70);
  EXPECT_EQ(s.settings.width, 320);
  EXPECT_EQ(s.settings.height, 200);
  EXPECT_EQ(s.settings.shading, ShadingMode::kGouraud);
  EXPECT_EQ(s.settings.ambient, Rgb(0.1f, 0.2f, 0.3f));
  EXPECT_FLOAT_EQ(s.settings.exposure, -1.5f);
  EXPECT_EQ(s.settings.tone_curve, ToneCurve::kAcesFitted);
  EXPECT_EQ(s.settings.spp, 100);
  EXPECT_EQ(s.settings.max_depth, 7);
}

TEST(SceneLoader, OrthographicAndThinLensCameras) {
  auto camera = [](const std::string& keys) {
    return load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], )" + keys + R"(}, "objects": []})",
                           "cam.json", "")
        .camera;
  };
  const Camera ortho = camera(R"("type": "orthographic", "height": 3)");
  EXPECT_TRUE(ortho.orthographic());
  EXPECT_EQ(ortho.ortho_height, 3);
  const Camera lens = camera(R"("lens_radius": 0.1, "focus_distance": 4)");
  EXPECT_FALSE(lens.orthographic());
  EXPECT_EQ(lens.lens_radius, 0.1f);
  EXPECT_EQ(lens.focal_plane_distance(), 4);
  EXPECT_EQ(camera(R"("lens_radius": 0.1)").focal_plane_distance(), 5);  // look_at's distance
  const std::pair<const char*, const char*> refused[] = {
      {R"("type": "orthographic", "fov": 30)", "/camera/fov: an orthographic camera has no field of view"},
      {R"("height": 3)", "/camera/height: only an orthographic camera"},
      {R"("focus_distance": 4)", "/camera/focus_distance: focus_distance needs a lens_radius"},
      {R"("lens_radius": -1)", "/camera/lens_radius"},
      {R"("type": "fisheye")", "/camera/type"},
      // Origins this far out crashed the ray tracer (Embree's assertion on invalid rays).
      {R"("lens_radius": 1e30)", "/camera/lens_radius"},
      {R"("type": "orthographic", "height": 1e30)", "/camera/height"},
  };
  for (const auto& [keys, message] : refused) {
    try {
      camera(keys);
      ADD_FAILURE() << keys << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(SceneLoader, MaterialsAreParsedAndResolvedByName) {
  const Scene s = load(R"("matte": {"type": "lambert", "albedo": [0.2, 0.4, 0.6], "two_sided": false},
                          "shiny": {"type": "phong", "kd": 0.25, "ks": [0.5, 0.6, 0.7],
                                    "exponent": 100, "lobe": "blinn"})",
                       "",
                       R"({"shape": "box", "material": "shiny"}, {"shape": "quad", "material": "matte"})");
  ASSERT_EQ(s.materials.size(), 2u);
  ASSERT_EQ(s.meshes.size(), 2u);
  const Material& shiny = s.materials[s.meshes[0].face_material[0]];
  const Material& matte = s.materials[s.meshes[1].face_material[0]];
  EXPECT_EQ(shiny.name, "shiny");
  EXPECT_EQ(matte.name, "matte");
  ASSERT_TRUE(std::holds_alternative<Blinn>(shiny.bsdf));  // "lobe": "blinn"
  const Blinn& p = std::get<Blinn>(shiny.bsdf);
  EXPECT_EQ(p.kd, Rgb(0.25f));
  EXPECT_EQ(p.ks, Rgb(0.5f, 0.6f, 0.7f));
  EXPECT_FLOAT_EQ(p.exponent, 100);
  EXPECT_TRUE(shiny.two_sided);
  ASSERT_TRUE(std::holds_alternative<Lambert>(matte.bsdf));
  EXPECT_EQ(std::get<Lambert>(matte.bsdf).reflectance, Rgb(0.2f, 0.4f, 0.6f));
  EXPECT_FALSE(matte.two_sided);
  for (const TriangleMesh& m : s.meshes) {  // one material per object, on every face
    ASSERT_EQ(m.face_material.size(), m.triangle_count());
    for (auto f : m.face_material) EXPECT_EQ(f, m.face_material[0]);
  }
}

TEST(SceneLoader, PointAndDistantLights) {
  const Scene s = load("", R"({"type": "point", "position": [1, 2, 3], "intensity": [10, 20, 30]},
                              {"type": "distant", "direction": [0, -3, 4], "irradiance": 2})", "");
  ASSERT_EQ(s.lights.size(), 2u);
  ASSERT_TRUE(std::holds_alternative<PointLight>(s.lights[0]));
  const auto& point = std::get<PointLight>(s.lights[0]);
  EXPECT_EQ(point.position, Vec3(1, 2, 3));
  EXPECT_EQ(point.intensity, Rgb(10, 20, 30));
  EXPECT_FALSE(point.cosine_axis.has_value());
  ASSERT_TRUE(std::holds_alternative<DistantLight>(s.lights[1]));
  const auto& distant = std::get<DistantLight>(s.lights[1]);
  expect_near(distant.direction, {0, -0.6f, 0.8f});  // normalised silently
  EXPECT_EQ(distant.irradiance, Rgb(2));
}

TEST(SceneLoader, TransformStepsApplyInListOrder) {
  // Scale then translate: (1,0,0) -> (2,0,0) -> (3,0,0). The other order gives (4,0,0).
  expect_near(triangle_transformed(R"([{"scale": 2}, {"translate": [1, 0, 0]}])").meshes[0].positions[0], {3, 0, 0});
  expect_near(triangle_transformed(R"([{"translate": [1, 0, 0]}, {"scale": 2}])").meshes[0].positions[0], {4, 0, 0});
  // Rotate 90 degrees about z (right-handed) then translate.
  expect_near(triangle_transformed(R"([{"rotate": {"axis": [0, 0, 2], "angle": 90}}, {"translate": [0, 0, 5]}])")
                  .meshes[0].positions[0], {0, 1, 5});
  // A row-major matrix: translation in the last column.
  expect_near(triangle_transformed(R"([{"matrix": [1,0,0,7, 0,1,0,8, 0,0,1,9, 0,0,0,1]}])").meshes[0].positions[0],
              {8, 8, 9});
}

TEST(SceneLoader, NormalsUseTheInverseTransposeAndStayUnit) {
  // Non-uniform scale of a tilted triangle: the vertex normals must stay perpendicular to it.
  const Scene s = triangle_transformed(R"([{"scale": [4, 1, 0.5]}])");
  const TriangleMesh& m = s.meshes[0];
  const Vec3 face = normalize(m.face_normal(0));
  for (const Vec3& n : m.normals) {
    EXPECT_NEAR(length(n), 1, 1e-6);
    expect_near(n, face);
  }
}

TEST(SceneLoader, MirroringTransformKeepsWindingConsistentWithNormals) {
  const Scene s = load(kWhite, "", R"({"shape": "sphere", "kind": "ico", "resolution": 1, "material": "white",
                                       "transform": [{"scale": [-1, 1, 1]}, {"translate": [3, 0, 0]}]})");
  const TriangleMesh& m = s.meshes[0];
  for (std::size_t f = 0; f < m.triangle_count(); ++f) {
    const Vec3 c = (m.vertex(f, 0) + m.vertex(f, 1) + m.vertex(f, 2)) / 3;
    EXPECT_GT(dot(m.face_normal(f), c - Vec3(3, 0, 0)), 0) << f;  // still outward
    EXPECT_GT(dot(m.face_normal(f), m.normals[m.triangles[f][0]]), 0) << f;
  }
}

TEST(SceneLoader, EmissionMakesAnAreaLight) {
  const Scene s = load(kWhite, R"({"type": "point", "position": [0, 9, 0], "intensity": 1})",
                       R"({"shape": "quad", "material": "white"},
                          {"shape": "quad", "material": "white", "center": [1, 2, 3], "size": [2, 3],
                           "normal": [0, -1, 0], "emission": [1, 2, 3]},
                          {"shape": "box", "material": "white", "emission": 0.5, "two_sided_emission": true})");
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.meshes[0].area_light, -1);
  ASSERT_EQ(s.meshes[1].area_light, 1);  // after the one point light
  ASSERT_TRUE(std::holds_alternative<AreaLight>(s.lights[1]));
  const auto& quad = std::get<AreaLight>(s.lights[1]);
  EXPECT_EQ(quad.mesh, 1);
  EXPECT_EQ(quad.radiance, Rgb(1, 2, 3));
  EXPECT_FALSE(quad.two_sided);
  EXPECT_NEAR(quad.area, 6, 1e-5);
  expect_near(quad.centroid, {1, 2, 3});
  expect_near(quad.mean_normal, {0, -1, 0});
  EXPECT_NEAR(quad.power().g, kPi * 2 * 6, 1e-4);  // pi L A
  ASSERT_EQ(s.meshes[2].area_light, 2);
  const auto& box = std::get<AreaLight>(s.lights[2]);
  EXPECT_TRUE(box.two_sided);
  EXPECT_NEAR(box.area, 6, 1e-5);
  EXPECT_NEAR(box.power().r, 2 * kPi * 0.5f * 6, 1e-4);
}

TEST(SceneLoader, TrianglesWithNormalsUvsAndWithout) {
  const Scene s = load(kWhite, "", R"(
      {"shape": "triangles", "material": "white", "name": "given",
       "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]],
       "normals": [[0, 0, 2], [0, 0, 1], [0, 0, 1]], "uvs": [[0, 0], [1, 0], [0, 1]]},
      {"shape": "triangles", "material": "white",
       "positions": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], "indices": [[0, 2, 1], [0, 0, 3]]})");
  EXPECT_EQ(s.meshes[0].name, "given");
  expect_near(s.meshes[0].normals[0], {0, 0, 1});  // renormalised
  ASSERT_EQ(s.meshes[0].uvs.size(), 3u);
  EXPECT_EQ(s.meshes[1].triangle_count(), 1u);  // the degenerate one is dropped
  expect_near(s.meshes[1].normals[0], {0, 0, -1});  // computed, following the winding
}

TEST(SceneLoader, SphereKindsAndResolution) {
  const Scene s = load(kWhite, "", R"({"shape": "sphere", "material": "white", "resolution": 10},
                                      {"shape": "sphere", "material": "white", "kind": "ico", "resolution": 2,
                                       "center": [1, 1, 1], "radius": 2})");
  EXPECT_EQ(s.meshes[0].triangle_count(), 2u * 10 * 4);  // 10 segments, 5 rings
  EXPECT_EQ(s.meshes[1].triangle_count(), 320u);
  for (const Vec3& p : s.meshes[1].positions) EXPECT_NEAR(length(p - Vec3(1, 1, 1)), 2, 1e-5);
}

TEST(SceneLoader, MeshFileIsFoundRelativeToTheSceneFile) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() + "/meshes");
  std::filesystem::copy_file(kSceneData + "/cube_quads.obj", dir.path() + "/meshes/cube.obj");
  const std::string path = dir.write("scene.json", std::string("{") + kCamera + R"(,
      "materials": {"white": {"type": "lambert"}},
      "objects": [{"shape": "mesh", "file": "meshes/cube.obj", "material": "white",
                   "transform": [{"translate": [10, 0, 0]}]}]})");
  const Scene s = load_scene_file(path);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].name, "cube");
  EXPECT_EQ(s.meshes[0].triangle_count(), 12u);
  for (const Vec3& p : s.meshes[0].positions) EXPECT_GE(p.x, 10);
  EXPECT_EQ(s.source, path);
}

TEST(SceneLoader, BareMeshFileGetsAFramingCameraAndALight) {
  const Scene s = load_scene_file(kSceneData + "/cube_quads.obj");
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].triangle_count(), 12u);
  ASSERT_EQ(s.materials.size(), 1u);
  EXPECT_EQ(s.meshes[0].face_material, std::vector<std::uint32_t>(12, 0));
  ASSERT_EQ(s.lights.size(), 1u);
  expect_near(s.camera.look_at, {0.5f, 0.5f, 0.5f});
  for (const Vec3& p : s.meshes[0].positions) {  // in view and within the clipping range
    const Vec2 r = s.camera.project_to_raster(p, s.settings.width, s.settings.height);
    EXPECT_GT(r.x, 0);
    EXPECT_LT(r.x, float(s.settings.width));
    EXPECT_GT(r.y, 0);
    EXPECT_LT(r.y, float(s.settings.height));
    const float depth = -s.camera.world_to_camera().point(p).z;
    EXPECT_GT(depth, s.camera.near);
    EXPECT_LT(depth, s.camera.far);
  }
}

// Each image file is decoded once, however many textures name it (per decoding: raw and sRGB
// are two), so a scene that uses one map on many materials holds it once, also in the
// texture cache.
TEST(SceneLoader, AnImageNamedByManyTexturesIsDecodedOnce) {
  TempDir dir;
  Film image(4, 4);
  write_image(image, dir.path() + "/map.png");
  const std::string path = dir.write("scene.json", std::string("{") + kCamera + R"(,
      "textures": {"a": {"type": "image", "file": "map.png"}, "b": {"type": "image", "file": "map.png", "scale": 2},
                   "c": {"type": "image", "file": "map.png", "raw": true}},
      "materials": {"m": {"type": "lambert", "albedo": "a"}, "n": {"type": "lambert", "albedo": "b"},
                    "o": {"type": "lambert", "albedo": "c"}},
      "objects": [{"shape": "quad", "material": "m"}, {"shape": "quad", "material": "n"}, {"shape": "quad", "material": "o"}]})");
  const Scene s = load_scene_file(path);
  std::vector<const MipMap*> images;
  for (const Texture& t : s.textures)
    if (const auto* i = std::get_if<ImageTexture>(&t)) images.push_back(i->image.get());
  ASSERT_EQ(images.size(), 3u);
  EXPECT_EQ(images[0], images[1]);
  EXPECT_NE(images[0], images[2]);
}
