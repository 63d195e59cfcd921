// Mitsuba shapes, BSDFs, emitters, sensors and integrators as Radiant meshes, materials,
// lights and settings; the mirrored sensor; the one warning line of unsupported features.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "radiant/image/image_io.h"
#include "radiant/material/conductor_ior.h"
#include "radiant/import/mitsuba/context.h"
#include "radiant/import/mitsuba/loader.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

Scene load(const std::string& body) {
  return load_mitsuba_text("<scene version=\"3.0.0\">" + body + "</scene>", "t.xml", "");
}

// The warnings loading reports, one line each.
std::string warnings_of(const std::string& body) {
  ImportReport report;
  load_mitsuba_text("<scene version=\"3.0.0\">" + body + "</scene>", "t.xml", "", &report);
  std::string lines;
  for (const std::string& w : report.warnings()) lines += w + "\n";
  return lines;
}

double total_area(const TriangleMesh& m) {
  double a = 0;
  for (std::size_t f = 0; f < m.triangle_count(); ++f) a += 0.5 * double(length(m.face_normal(f)));
  return a;
}

TEST(MitsubaObjects, AnalyticShapesHaveTheirAreas) {
  const Scene s = load(R"(
      <shape type="rectangle"/>
      <shape type="cube"><transform name="to_world"><scale value="0.5"/></transform></shape>
      <shape type="sphere"><float name="radius" value="2"/><point name="center" x="1" y="0" z="0"/></shape>
      <shape type="disk"/>
      <shape type="cylinder"><point name="p0" value="0,0,0"/><point name="p1" value="3,0,4"/><float name="radius" value="0.5"/></shape>)");
  ASSERT_EQ(s.meshes.size(), 5u);
  EXPECT_NEAR(total_area(s.meshes[0]), 4, 1e-5);
  EXPECT_NEAR(total_area(s.meshes[1]), 6, 1e-5);  // [-0.5, 0.5]^3
  EXPECT_NEAR(total_area(s.meshes[2]), 4 * kPi * 4, 4 * kPi * 4 * 2e-3);
  EXPECT_NEAR(total_area(s.meshes[3]), kPi, kPi * 2e-3);
  EXPECT_NEAR(total_area(s.meshes[4]), 2 * kPi * 0.5 * 5, 2 * kPi * 0.5 * 5 * 2e-3);  // open: no caps
  // Rectangle faces +z; the sphere is centred at (1, 0, 0); the cylinder runs from p0 to p1.
  test::expect_near(normalize(s.meshes[0].face_normal(0)), {0, 0, 1});
  for (const Vec3& p : s.meshes[2].positions) EXPECT_NEAR(length(p - Vec3{1, 0, 0}), 2, 1e-4f);
  for (const Vec3& p : s.meshes[4].positions) {
    const Vec3 axis{0.6f, 0, 0.8f};
    const float along = dot(p, axis);
    EXPECT_NEAR(length(p - axis * along), 0.5f, 1e-4f);
    EXPECT_GE(along, -1e-4f);
    EXPECT_LE(along, 5 + 1e-4f);
  }
  // Outward normals on the sphere.
  for (std::size_t f = 0; f < s.meshes[2].triangle_count(); f += 97)
    EXPECT_GT(dot(s.meshes[2].face_normal(f), s.meshes[2].vertex(f, 0) - Vec3{1, 0, 0}), 0);
}

TEST(MitsubaObjects, InstancesPlaceTheShapesOfAShapegroup) {
  const Scene s = load(R"(
      <shape type="shapegroup" id="g">
        <shape type="rectangle"><transform name="to_world"><translate z="1"/></transform>
          <bsdf type="diffuse" id="d"/></shape>
      </shape>
      <shape type="instance"><ref id="g"/><transform name="to_world"><scale value="2"/></transform></shape>
      <shape type="instance"><ref id="g"/><transform name="to_world"><translate x="10"/></transform></shape>)");
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_NEAR(total_area(s.meshes[0]), 16, 1e-5);  // the member's move, then the instance's scale
  for (const Vec3& p : s.meshes[0].positions) EXPECT_FLOAT_EQ(p.z, 2);
  for (const Vec3& p : s.meshes[1].positions) {
    EXPECT_FLOAT_EQ(p.z, 1);
    EXPECT_NEAR(p.x, 10, 1 + 1e-5f);
  }
  EXPECT_EQ(s.meshes[0].face_material[0], s.meshes[1].face_material[0]);
  EXPECT_EQ(s.materials.size(), 1u);
  EXPECT_THROW(load(R"(<shape type="instance"><ref id="x"/></shape><bsdf type="diffuse" id="x"/>)"), SceneError);
}

TEST(MitsubaObjects, FlipNormalsTurnsTheFront) {
  const Scene s = load(R"(<shape type="rectangle"><boolean name="flip_normals" value="true"/></shape>)");
  test::expect_near(normalize(s.meshes[0].face_normal(0)), {0, 0, -1});
  test::expect_near(s.meshes[0].normals[0], {0, 0, -1});
}

TEST(MitsubaObjects, MeshFilesResolveAgainstTheSceneThenTheIncludingFile) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path() + "/meshes");
  std::filesystem::create_directories(dir.path() + "/parts");
  // A unit square in z = 0 facing +z, and a PLY triangle of area 2 facing +y (1/2 |e1 x e2|).
  dir.write("meshes/square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  dir.write("parts/tri.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n0 0 2\n2 0 0\n3 0 1 2\n");
  dir.write("parts/shapes.xml", R"(<scene version="3.0.0">
      <shape type="obj"><string name="filename" value="meshes/square.obj"/><boolean name="flip_normals" value="true"/>
        <boolean name="face_normals" value="true"/></shape>
      <shape type="ply" id="triangle"><string name="filename" value="tri.ply"/></shape>
    </scene>)");
  const std::string scene = dir.write("scene.xml", R"(<scene version="3.0.0"><include filename="parts/shapes.xml"/></scene>)");
  const Scene s = load_mitsuba_file(scene);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_NEAR(total_area(s.meshes[0]), 1, 1e-6);
  for (std::size_t f = 0; f < s.meshes[0].triangle_count(); ++f)
    test::expect_near(normalize(s.meshes[0].face_normal(f)), {0, 0, -1});  // flipped
  for (const Vec3& n : s.meshes[0].normals) test::expect_near(n, {0, 0, -1});
  EXPECT_EQ(s.meshes[1].name, "triangle");
  EXPECT_NEAR(total_area(s.meshes[1]), 2, 1e-6);
  test::expect_near(normalize(s.meshes[1].face_normal(0)), {0, 1, 0});
  // Devices are refused rather than read forever.
  EXPECT_THROW(load(R"(<shape type="obj"><string name="filename" value="/dev/zero"/></shape>)"), SceneError);
  EXPECT_THROW(load(R"(<include filename="/dev/zero"/>)"), SceneError);
}

// tests/data/mitsuba/features.xml uses one of each supported shape, BSDF and light: it loads
// with no warning at all.
TEST(MitsubaObjects, FeatureSceneLoadsWithoutWarnings) {
  ImportReport report;
  const Scene s = load_mitsuba_file(std::string(RADIANT_TEST_DATA) + "/mitsuba/features.xml", &report);
  EXPECT_TRUE(report.empty()) << (report.warnings().empty() ? "" : report.warnings().front());
  EXPECT_EQ(s.meshes.size(), 7u);
  EXPECT_EQ(s.materials.size(), 7u);  // 4 by id, 2 nested, Mitsuba's default for the lamp
  ASSERT_EQ(s.lights.size(), 5u);
  EXPECT_TRUE(std::holds_alternative<AreaLight>(s.lights[0]));
  EXPECT_TRUE(std::holds_alternative<SpotLight>(s.lights[1]));
  EXPECT_TRUE(std::holds_alternative<DistantLight>(s.lights[2]));
  EXPECT_TRUE(std::holds_alternative<PointLight>(s.lights[3]));
  EXPECT_TRUE(std::holds_alternative<EnvironmentLight>(s.lights[4]));
  EXPECT_EQ(s.settings.spp, 16);
  EXPECT_EQ(s.settings.max_depth, 7);
  EXPECT_EQ(s.settings.width, 480);
  // The floor faces up after its turn about x.
  test::expect_near(normalize(s.meshes[0].face_normal(0)), {0, 1, 0});
}

TEST(MitsubaObjects, BsdfsMapToRadiantModels) {
  const Scene s = load(R"(
      <bsdf type="conductor" id="gold"><string name="material" value="Au"/></bsdf>
      <bsdf type="roughconductor" id="rough"><float name="alpha" value="0.3"/><rgb name="eta" value="0.2, 0.3, 0.4"/>
        <rgb name="k" value="3, 2, 1"/><string name="distribution" value="ggx"/></bsdf>
      <bsdf type="conductor" id="mirror"/>
      <bsdf type="dielectric" id="glass"><string name="int_ior" value="bk7"/><float name="ext_ior" value="1.333"/></bsdf>
      <bsdf type="roughplastic" id="plastic"><rgb name="diffuse_reflectance" value="0.1, 0.2, 0.3"/>
        <float name="alpha" value="0.2"/><string name="distribution" value="ggx"/></bsdf>
      <bsdf type="twosided" id="two"><bsdf type="diffuse"><float name="reflectance" value="0.25"/></bsdf></bsdf>
      <shape type="cube"><ref id="gold"/></shape> <shape type="cube"><ref id="rough"/></shape>
      <shape type="cube"><ref id="mirror"/></shape> <shape type="cube"><ref id="glass"/></shape>
      <shape type="cube"><ref id="plastic"/></shape> <shape type="cube"><ref id="two"/></shape>
      <shape type="cube"><ref id="two"/></shape> <shape type="cube"/>)");
  ASSERT_EQ(s.materials.size(), 7u);  // "two" is converted once; the last cube gets Mitsuba's default
  const auto& gold = std::get<Conductor>(s.materials[0].bsdf);
  EXPECT_EQ(gold.eta, find_conductor_ior("gold")->eta);
  EXPECT_EQ(gold.roughness, 0);
  const auto& rough = std::get<Conductor>(s.materials[1].bsdf);
  EXPECT_FLOAT_EQ(rough.roughness, 0.3f);
  EXPECT_EQ(rough.k, Rgb(3, 2, 1));
  EXPECT_EQ(std::get<Mirror>(s.materials[2].bsdf).reflectance, Rgb(1));
  EXPECT_FLOAT_EQ(std::get<Dielectric>(s.materials[3].bsdf).eta, 1.5046f / 1.333f);
  const auto& plastic = std::get<CoatedPlastic>(s.materials[4].bsdf);  // Mitsuba's own model
  EXPECT_EQ(plastic.diffuse, Rgb(0.1f, 0.2f, 0.3f));
  EXPECT_FLOAT_EQ(plastic.alpha(), 0.2f);
  EXPECT_FALSE(plastic.rough->beckmann);
  EXPECT_FLOAT_EQ(plastic.eta, 1.49f / 1.000277f);
  EXPECT_FALSE(plastic.nonlinear);
  EXPECT_EQ(std::get<Lambert>(s.materials[5].bsdf).reflectance, Rgb(0.25f));
  EXPECT_TRUE(s.materials[5].two_sided);
  EXPECT_FALSE(s.materials[0].two_sided);
  EXPECT_EQ(s.meshes[5].face_material[0], s.meshes[6].face_material[0]);
  EXPECT_EQ(std::get<Lambert>(s.materials[6].bsdf).reflectance, Rgb(0.5f));
  EXPECT_FALSE(s.materials[6].two_sided);
}

TEST(MitsubaObjects, EmittersMapToRadiantLights) {
  const Scene s = load(R"(
      <emitter type="point"><point name="position" value="1, 2, 3"/><rgb name="intensity" value="4, 5, 6"/></emitter>
      <emitter type="spot"><transform name="to_world"><lookat origin="0,5,0" target="0,0,0" up="0,0,1"/></transform>
        <float name="cutoff_angle" value="30"/><float name="beam_width" value="10"/><float name="intensity" value="7"/></emitter>
      <emitter type="directional"><vector name="direction" value="0, 0, -2"/><float name="irradiance" value="3"/></emitter>
      <emitter type="constant"><rgb name="radiance" value="0.5, 0.25, 1"/></emitter>
      <shape type="sphere"><emitter type="area"><rgb name="radiance" value="2, 2, 2"/></emitter></shape>)");
  ASSERT_EQ(s.lights.size(), 5u);
  const auto& point = std::get<PointLight>(s.lights[0]);
  test::expect_near(point.position, {1, 2, 3});
  EXPECT_EQ(point.intensity, Rgb(4, 5, 6));
  const auto& spot = std::get<SpotLight>(s.lights[1]);
  test::expect_near(spot.position, {0, 5, 0});
  test::expect_near(spot.direction, {0, -1, 0});
  EXPECT_NEAR(spot.cos_outer, std::cos(radians(30)), 1e-6f);
  EXPECT_NEAR(spot.cos_inner, std::cos(radians(10)), 1e-6f);
  const auto& sun = std::get<DistantLight>(s.lights[2]);
  test::expect_near(sun.direction, {0, 0, -1});
  EXPECT_EQ(sun.irradiance, Rgb(3));
  const auto& sky = std::get<EnvironmentLight>(s.lights[3]);
  for (const Vec3 w : {Vec3{0, 1, 0}, Vec3{0.6f, 0, -0.8f}, Vec3{0, -1, 0}}) EXPECT_EQ(sky.le(w), Rgb(0.5f, 0.25f, 1));
  const auto& area = std::get<AreaLight>(s.lights[4]);
  ASSERT_TRUE(area.sphere.has_value());  // sampled as the exact sphere
  EXPECT_NEAR(area.sphere->radius, 1, 1e-5f);
  EXPECT_EQ(s.meshes[0].area_light, 4);
}

// A 4 x 2 map whose first column (Mitsuba's u in [0, 1/4)) is red and the rest blue. Mitsuba
// looks direction d up at u = atan2(d.x, -d.z) / 2 pi, so d = (0.7, 0.1, -0.7) (u = 1/8) is red;
// turned by to_world = 90 degrees about +y, the red direction turns with it to (-0.7, 0.1, -0.7).
TEST(MitsubaObjects, EnvmapFollowsMitsubasMapping) {
  test::TempDir dir;
  std::string pfm = "PF\n4 2\n-1.0\n";
  for (int row = 0; row < 2; ++row)
    for (int x = 0; x < 4; ++x) {
      const float px[3] = {x == 0 ? 1.0f : 0.0f, 0, x == 0 ? 0.0f : 1.0f};
      pfm.append(reinterpret_cast<const char*>(px), sizeof px);
    }
  dir.write("sky.pfm", pfm);
  auto env = [&](const std::string& to_world) {
    const Scene s = load_mitsuba_text(R"(<scene version="3.0.0"><emitter type="envmap"><string name="filename" value="sky.pfm"/>
        <float name="scale" value="2"/>)" + to_world + "</emitter><shape type=\"cube\"/></scene>", "t.xml", dir.path());
    return std::get<EnvironmentLight>(s.lights.at(0));
  };
  const EnvironmentLight plain = env("");
  EXPECT_EQ(plain.le(normalize(Vec3{0.7f, 0.1f, -0.7f})), Rgb(2, 0, 0));
  EXPECT_EQ(plain.le(normalize(Vec3{-0.7f, 0.1f, -0.7f})), Rgb(0, 0, 2));
  const EnvironmentLight turned = env(R"(<transform name="to_world"><rotate y="1" angle="90"/></transform>)");
  EXPECT_EQ(turned.le(normalize(Vec3{-0.7f, 0.1f, -0.7f})), Rgb(2, 0, 0));
  EXPECT_EQ(turned.le(normalize(Vec3{0.7f, 0.1f, -0.7f})), Rgb(0, 0, 2));
}

TEST(MitsubaObjects, SensorFovAxesAndIntegrator) {
  auto vfov = [](const std::string& fov_params, int w, int h) {
    const Scene s = load("<sensor type=\"perspective\">" + fov_params + "<film type=\"hdrfilm\"><integer name=\"width\" value=\"" +
                         std::to_string(w) + "\"/><integer name=\"height\" value=\"" + std::to_string(h) +
                         "\"/></film></sensor>");
    return s.camera.vfov;
  };
  const float t = std::tan(radians(30));  // fov 60 along the named axis
  auto expect_vfov = [](float got, float tan_half_vertical) { EXPECT_NEAR(got, 2 * std::atan(tan_half_vertical), 1e-6f); };
  expect_vfov(vfov(R"(<float name="fov" value="60"/>)", 400, 200), t / 2);  // x by default
  expect_vfov(vfov(R"(<float name="fov" value="60"/><string name="fov_axis" value="y"/>)", 400, 200), t);
  expect_vfov(vfov(R"(<float name="fov" value="60"/><string name="fov_axis" value="smaller"/>)", 400, 200), t);
  expect_vfov(vfov(R"(<float name="fov" value="60"/><string name="fov_axis" value="larger"/>)", 400, 200), t / 2);
  expect_vfov(vfov(R"(<float name="fov" value="60"/><string name="fov_axis" value="smaller"/>)", 200, 400), t * 2);  // x, the narrow side
  expect_vfov(vfov(R"(<float name="fov" value="60"/><string name="fov_axis" value="diagonal"/>)", 400, 300), t * 3 / 5);
  // 50 mm on a 36 x 24 mm frame: the diagonal half-extent is 21.63 mm.
  expect_vfov(vfov("", 360, 240), std::sqrt(36.0f * 36 + 24 * 24) / 100 * 240 / std::sqrt(360.0f * 360 + 240 * 240));

  EXPECT_EQ(radiant_max_depth(-1), 1024);
  EXPECT_EQ(radiant_max_depth(2), 1);  // direct light: 2 segments, 1 bounce
  EXPECT_EQ(radiant_max_depth(65), 64);
  EXPECT_EQ(radiant_max_depth(100000), 1024);
  const Scene s = load(R"(<integrator type="path"><integer name="max_depth" value="8"/></integrator>
      <sensor type="perspective"><sampler type="independent"><integer name="sample_count" value="12"/></sampler></sensor>)");
  EXPECT_EQ(s.settings.max_depth, 7);
  EXPECT_EQ(s.settings.spp, 12);
  EXPECT_EQ(s.settings.width, 768);  // Mitsuba's film default
}

// A diffuse or plastic colour given as a checkerboard or a bitmap (nested, or a <ref> to a
// top-level texture) becomes a texture of the scene, with Mitsuba's parameters.
TEST(MitsubaObjects, CheckerboardAndBitmapTexturesGiveTheDiffuseColour) {
  const test::TempDir dir;
  Film image(2, 1);
  image.at(0, 0) = Rgb(1, 0, 0);
  image.at(1, 0) = Rgb(0, 0, 1);
  write_image(image, (std::filesystem::path(dir.path()) / "two.png").string());
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0">
      <texture type="bitmap" id="picture"><string name="filename" value="two.png"/><string name="filter_type" value="nearest"/>
        <string name="wrap_mode" value="clamp"/></texture>
      <shape type="rectangle"><bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
        <rgb name="color0" value="0.8, 0.1, 0.1"/><float name="color1" value="0.3"/>
        <transform name="to_uv"><scale x="4" y="2"/></transform></texture></bsdf></shape>
      <shape type="rectangle"><bsdf type="plastic"><ref name="diffuse_reflectance" id="picture"/></bsdf></shape>
    </scene>)", "t.xml", dir.path());
  ASSERT_EQ(s.textures.size(), 2u);
  const auto* checks = std::get_if<CheckerTexture>(&s.textures[0]);
  ASSERT_NE(checks, nullptr);
  EXPECT_EQ(checks->color0, Rgb(0.8f, 0.1f, 0.1f));
  EXPECT_EQ(checks->color1, Rgb(0.3f));
  EXPECT_EQ(checks->to_uv.a, 4);
  EXPECT_EQ(checks->to_uv.e, 2);
  const auto* picture = std::get_if<ImageTexture>(&s.textures[1]);
  ASSERT_NE(picture, nullptr);
  EXPECT_EQ(picture->filter, TextureFilter::kNearest);
  EXPECT_EQ(picture->wrap, TextureWrap::kClamp);
  int textured = 0;
  for (const Material& m : s.materials) textured += m.maps.reflectance >= 0;
  EXPECT_EQ(textured, 2);
}

// A bitmap file named by several <texture> elements is decoded once (per decoding).
TEST(MitsubaObjects, ABitmapNamedByManyTexturesIsDecodedOnce) {
  const test::TempDir dir;
  write_image(Film(2, 2), (std::filesystem::path(dir.path()) / "two.png").string());
  const std::string bitmap = R"(<texture type="bitmap" name="reflectance"><string name="filename" value="two.png"/>)";
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0">
      <shape type="rectangle"><bsdf type="diffuse">)" + bitmap + R"(</texture></bsdf></shape>
      <shape type="rectangle"><bsdf type="diffuse">)" + bitmap + R"(</texture></bsdf></shape>
      <shape type="rectangle"><bsdf type="diffuse">)" + bitmap + R"(<boolean name="raw" value="true"/></texture></bsdf></shape>
    </scene>)", "t.xml", dir.path());
  ASSERT_EQ(s.textures.size(), 3u);
  const MipMap* first = std::get<ImageTexture>(s.textures[0]).image.get();
  EXPECT_EQ(std::get<ImageTexture>(s.textures[1]).image.get(), first);
  EXPECT_NE(std::get<ImageTexture>(s.textures[2]).image.get(), first);
}

// normalmap, bumpmap and mask wrap a bsdf and add their maps to its material; a roughness
// given as a texture becomes the roughness slot. A referenced bitmap is decoded once.
TEST(MitsubaObjects, NormalmapBumpmapAndMaskWrappersAddTheirMaps) {
  const test::TempDir dir;
  Film image(2, 1);
  image.at(0, 0) = Rgb(0.5f, 0.5f, 1);
  image.at(1, 0) = Rgb(0.25f);
  write_image(image, (std::filesystem::path(dir.path()) / "map.exr").string(), {.exr_half = false});
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0">
      <texture type="bitmap" id="map"><string name="filename" value="map.exr"/><boolean name="raw" value="true"/></texture>
      <shape type="rectangle"><bsdf type="normalmap"><ref name="normalmap" id="map"/>
        <bsdf type="diffuse"/></bsdf></shape>
      <shape type="rectangle"><bsdf type="bumpmap"><ref name="arbitrary" id="map"/><float name="scale" value="0.05"/>
        <bsdf type="roughconductor"><ref name="alpha" id="map"/></bsdf></bsdf></shape>
      <shape type="rectangle"><bsdf type="mask"><float name="opacity" value="0.3"/>
        <bsdf type="twosided"><bsdf type="diffuse"/></bsdf></bsdf></shape>
      <shape type="rectangle"><bsdf type="mask"><ref name="opacity" id="map"/><bsdf type="diffuse"/></bsdf></shape>
    </scene>)", "t.xml", dir.path());
  ASSERT_EQ(s.meshes.size(), 4u);
  auto material_of = [&](std::size_t mesh) -> const Material& { return s.materials.at(s.meshes[mesh].face_material[0]); };
  const int map = material_of(0).maps.normal;
  ASSERT_GE(map, 0);
  EXPECT_EQ(eval_texture(s.textures[std::size_t(map)], {0.25f, 0.5f}), Rgb(0.5f, 0.5f, 1));  // raw, bilinear
  EXPECT_EQ(material_of(1).maps.bump, map);
  EXPECT_FLOAT_EQ(material_of(1).maps.bump_scale, 0.05f);
  EXPECT_EQ(material_of(1).maps.roughness, map);
  ASSERT_TRUE(std::holds_alternative<Glossy>(material_of(1).bsdf));  // Mitsuba's default: material "none"
  const int faint = material_of(2).maps.opacity;
  ASSERT_GE(faint, 0);
  EXPECT_EQ(eval_texture(s.textures[std::size_t(faint)], {0.5f, 0.5f}), Rgb(0.3f));
  EXPECT_TRUE(material_of(2).two_sided);
  EXPECT_EQ(material_of(3).maps.opacity, map);
  EXPECT_EQ(std::count_if(s.textures.begin(), s.textures.end(),
                          [](const Texture& t) { return std::holds_alternative<ImageTexture>(t); }), 1);
}

// Images land where Mitsuba puts them: its bitmaps are looked up with v running down the
// image, OBJ uvs are turned over (flip_tex_coords, on by default) and spheres are parametrised
// z up, v = theta / pi.
TEST(MitsubaObjects, TexturesFollowMitsubasUvConventions) {
  const test::TempDir dir;
  Film image(1, 2);
  image.at(0, 0) = Rgb(1, 0, 0);  // the top row
  image.at(0, 1) = Rgb(0, 0, 1);
  write_image(image, (std::filesystem::path(dir.path()) / "rows.exr").string(), {.exr_half = false});
  dir.write("quad.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf 1/1 2/2 3/3\n");
  const Scene s = load_mitsuba_text(R"(<scene version="3.0.0">
      <texture type="bitmap" id="rows"><string name="filename" value="rows.exr"/><string name="filter_type" value="nearest"/></texture>
      <shape type="obj"><string name="filename" value="quad.obj"/></shape>
      <shape type="obj"><string name="filename" value="quad.obj"/><boolean name="flip_tex_coords" value="false"/></shape>
      <shape type="sphere"><bsdf type="diffuse"><ref name="reflectance" id="rows"/></bsdf></shape>
    </scene>)", "t.xml", dir.path());
  ASSERT_EQ(s.textures.size(), 1u);
  // Mitsuba's uv (u, 0.25) is in the image's top half.
  EXPECT_EQ(eval_texture(s.textures[0], {0.5f, 0.25f}), Rgb(1, 0, 0));
  EXPECT_EQ(eval_texture(s.textures[0], {0.5f, 0.75f}), Rgb(0, 0, 1));
  EXPECT_EQ(s.meshes[0].uvs.at(0), Vec2(0, 1));  // vt (0, 0) turned over
  EXPECT_EQ(s.meshes[1].uvs.at(0), Vec2(0, 0));
  // The sphere's north pole (+z) has v = 0, its south pole v = 1; u = 1/4 lies toward +y.
  const TriangleMesh& sphere = s.meshes[2];
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    const Vec3 p = sphere.positions[i];
    const Vec2 uv = sphere.uvs[i];
    ASSERT_NEAR(uv.y, std::acos(std::clamp(p.z, -1.0f, 1.0f)) / kPi, 1e-4f);
    if (std::abs(uv.x - 0.25f) < 1e-6f && uv.y > 0.1f && uv.y < 0.9f) {
      ASSERT_GT(p.y, 0);
    }
  }
}

TEST(MitsubaObjects, OrthographicAndThinLensSensors) {
  // x in [-1, 1] across the width, scaled by to_world: 6 units wide, 3 high on a 2:1 film.
  const Scene ortho = load(R"(<sensor type="orthographic"><transform name="to_world"><scale value="3"/>
      <lookat origin="0,0,5" target="0,0,0" up="0,1,0"/></transform>
      <film type="hdrfilm"><integer name="width" value="200"/><integer name="height" value="100"/></film></sensor>)");
  EXPECT_TRUE(ortho.camera.orthographic());
  EXPECT_NEAR(ortho.camera.ortho_height, 3, 1e-5f);
  const Scene lens = load(R"(<sensor type="thinlens"><float name="aperture_radius" value="0.2"/>
      <float name="focus_distance" value="4"/><float name="fov" value="30"/></sensor>)");
  EXPECT_FLOAT_EQ(lens.camera.lens_radius, 0.2f);
  EXPECT_FLOAT_EQ(lens.camera.focal_plane_distance(), 4);
  EXPECT_EQ(warnings_of(R"(<sensor type="thinlens"><float name="aperture_radius" value="0.2"/>
      <float name="focus_distance" value="4"/></sensor><shape type="sphere"/>)"), "");
  EXPECT_THROW(load(R"(<sensor type="thinlens"><float name="focus_distance" value="4"/></sensor>)"), SceneError);
}

// A sensor whose to_world mirrors (scale x by -1 after the look-at) sees world +x on the image's
// right: Mitsuba's camera +x, image left, is world -x. The importer mirrors the world instead of
// the camera, keeping faces that looked at the camera looking at it.
TEST(MitsubaObjects, MirroredSensorMirrorsTheWorld) {
  const std::string sensor = R"(<sensor type="perspective"><float name="fov" value="60"/>
      <transform name="to_world"><lookat origin="0,0,0" target="0,0,1" up="0,1,0"/>%MIRROR%</transform></sensor>
      <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><rotate y="1" angle="180"/>
        <translate x="1" y="0.5" z="5"/></transform></shape>
      <emitter type="point"><point name="position" value="1, 0.5, 4"/></emitter>)";
  auto with = [&](const std::string& mirror) {
    std::string text = sensor;
    text.replace(text.find("%MIRROR%"), 8, mirror);
    return load(text);
  };
  const Scene plain = with(""), mirrored = with(R"(<scale x="-1"/>)");
  auto centre = [](const Scene& s) {
    const TriangleMesh& m = s.meshes.at(0);
    return (m.vertex(0, 0) + m.vertex(0, 1) + m.vertex(0, 2)) / 3;
  };
  // Unmirrored: Mitsuba's +x (world +x) is the image's left.
  EXPECT_LT(plain.camera.project_to_raster(centre(plain), 768, 576).x, 384);
  const Vec2 p = mirrored.camera.project_to_raster(centre(mirrored), 768, 576);
  EXPECT_GT(p.x, 384);
  EXPECT_LT(p.y, 288);  // still above the middle
  // The rectangle faced the camera (-z) before; it still does.
  const TriangleMesh& m = mirrored.meshes[0];
  EXPECT_GT(dot(m.face_normal(0), mirrored.camera.position - m.vertex(0, 0)), 0);
  EXPECT_GT(dot(m.normals[0], mirrored.camera.position - m.vertex(0, 0)), 0);
  // The light moved with the world: still in front of the rectangle, between it and the camera.
  const Vec3 light = std::get<PointLight>(mirrored.lights[0]).position;
  EXPECT_NEAR(length(light - centre(mirrored)), 1, 0.05f);
}

TEST(MitsubaObjects, UnsupportedFeaturesAreListedInOneWarning) {
  const std::string w = warnings_of(R"(
      <bsdf type="principled" id="p"><float name="roughness" value="0.5"/><float name="clearcoat_sampling_rate" value="2"/></bsdf>
      <shape type="serialized"><string name="filename" value="x.serialized"/></shape>
      <shape type="cube"><ref id="p"/></shape>
      <shape type="cube"><bsdf type="hair"/></shape>
      <shape type="cube"><bsdf type="diffuse"><texture type="mesh_attribute" name="reflectance"><string name="name" value="vertex_color"/></texture></bsdf></shape>
      <shape type="cube"><bsdf type="diffuse"><texture type="mesh_attribute" name="reflectance"/></bsdf><float name="wobble" value="1"/></shape>
      <medium type="homogeneous" id="fog"/>
      <emitter type="area"><rgb name="radiance" value="1,1,1"/></emitter>
      <bsdf type="pplastic" id="g"/><shape type="disk"><ref id="g"/></shape>)");
  EXPECT_EQ(std::count(w.begin(), w.end(), '\n'), 1) << w;
  EXPECT_EQ(w.rfind("t.xml: Mitsuba features not supported", 0), 0u) << w;
  for (const char* what : {"bsdf 'principled': clearcoat_sampling_rate other than 1", "bsdf 'hair' (a grey diffuse stands in)", "shape 'serialized' (skipped)",
                           "bsdf 'diffuse': textured 'reflectance'", "shape 'cube': parameter 'wobble'",
                           "top-level <medium type='homogeneous'> (ignored)", "emitter 'area' not attached to a shape",
                           "bsdf 'pplastic' (a grey diffuse stands in)", "no sensor"})
    EXPECT_NE(w.find(what), std::string::npos) << what << "\nin: " << w;
  EXPECT_EQ(warnings_of(R"(<sensor type="perspective"/><shape type="cube"/>)"), "");
}

TEST(MitsubaObjects, BadValuesAreErrorsNamingThePlace) {
  auto error_of = [](const std::string& body) {
    try {
      load(body);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of(R"(<shape type="sphere"><float name="radius" value="-1"/></shape>)").find("radius must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<shape type="obj"><string name="filename" value="missing.obj"/></shape>)").find("missing.obj"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<shape type="cube"><emitter type="area"><rgb name="radiance" value="-1,0,0"/></emitter></shape>)")
                .find("must not be negative"), std::string::npos);
  EXPECT_NE(error_of(R"(<bsdf type="dielectric" id="x"><string name="int_ior" value="unobtainium"/></bsdf>
      <shape type="cube"><ref id="x"/></shape>)").find("unknown material"), std::string::npos);
  EXPECT_NE(error_of(R"(<sensor type="perspective"><float name="fov" value="180"/></sensor>)").find("fov must be"),
            std::string::npos);
  EXPECT_NE(error_of(R"(<shape type="cube"><bsdf type="roughconductor"><float name="alpha_u" value="-1"/></bsdf></shape>)")
                .find("alpha must be >= 0"), std::string::npos);
  EXPECT_NE(error_of(R"(<sensor type="perspective"><string name="fov_axis" value="z"/><float name="fov" value="30"/></sensor>)")
                .find("fov_axis \"z\""), std::string::npos);
  EXPECT_NE(error_of(R"(<shape type="cube"><emitter type="area"><rgb name="radiance" value="1, 2"/></emitter></shape>)")
                .find("expected 3 numbers"), std::string::npos);
  EXPECT_NE(error_of(R"(<shape type="cube"><integer name="flip_normals" value="1"/></shape>)").find("expected <boolean>"),
            std::string::npos);
}

}  // namespace
}  // namespace radiant

