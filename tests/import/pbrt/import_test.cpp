// Importing pbrt-v4 text: transforms, camera handedness and field of view, materials, lights,
// shapes, orientation, includes, instances, render settings, warnings and errors.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>

#include "radiant/import/pbrt/importer.h"
#include "radiant/import/pbrt/loader.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

using test::expect_near;

// A camera whose transform mirrors (det < 0): pbrt's image matches Radiant's look-at camera
// with no world mirroring, so positions come out exactly as the file's transforms say.
const std::string kPlainCamera = "Scale -1 1 1\nCamera \"perspective\"\nWorldBegin\n";

PbrtImport import(const std::string& text, const std::string& base_dir = "") {
  return import_pbrt(text, "test.pbrt", base_dir);
}

// How often the import counted an unsupported feature (0: never).
int count_of(const PbrtImport& r, const std::string& feature) {
  const auto it = r.report.counts().find(feature);
  return it == r.report.counts().end() ? 0 : it->second;
}

std::string error_of(const std::string& text, const std::string& base_dir = "") {
  try {
    import(text, base_dir);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

const std::string kUnitTriangle =
    "Shape \"trianglemesh\" \"point3 P\" [1 0 0  0 1 0  0 0 1] \"integer indices\" [0 1 2]\n";

TEST(PbrtImport, TransformsComposeInTheOrderWritten) {
  // M = T(1,2,3) R_z(90) S(2,1,1): S first, then R, then T, applied to each vertex.
  const auto s = import(kPlainCamera + "Translate 1 2 3\nRotate 90 0 0 1\nScale 2 1 1\n" + kUnitTriangle).scene;
  ASSERT_EQ(s.meshes.size(), 1u);
  const auto& m = s.meshes[0];
  ASSERT_EQ(m.triangle_count(), 1u);
  // (1,0,0) -S-> (2,0,0) -R-> (0,2,0) -T-> (1,4,3); (0,1,0) -> (0,1,0) -> (-1,0,0) -> (0,2,3);
  // (0,0,1) -> (0,0,1) -> (0,0,1) -> (1,2,4).
  expect_near(m.vertex(0, 0), {1, 4, 3});
  expect_near(m.vertex(0, 1), {0, 2, 3});
  expect_near(m.vertex(0, 2), {1, 2, 4});
}

TEST(PbrtImport, MatricesAreColumnMajor) {
  // The translation is the last four numbers; ConcatTransform multiplies on the right.
  const auto s = import(kPlainCamera +
                        "Translate 10 0 0\n"
                        "ConcatTransform [2 0 0 0  0 1 0 0  0 0 1 0  5 6 7 1]\n" +
                        kUnitTriangle)
                     .scene;
  // T(10) * [scale x 2, translate (5,6,7)]: (1,0,0) -> (2+5, 6, 7) -> (17, 6, 7).
  expect_near(s.meshes[0].vertex(0, 0), {17, 6, 7});
  expect_near(s.meshes[0].vertex(0, 1), {15, 7, 7});
  // Transform replaces what was there.
  const auto r = import(kPlainCamera + "Translate 10 0 0\nTransform [1 0 0 0 0 1 0 0 0 0 1 0 0 0 -1 1]\n" + kUnitTriangle)
                     .scene;
  expect_near(r.meshes[0].vertex(0, 0), {1, 0, -1});
}

TEST(PbrtImport, AttributesAndNamedCoordinateSystems) {
  const auto s = import(kPlainCamera +
                        "Translate 0 5 0\nCoordinateSystem \"up5\"\n"
                        "AttributeBegin\n  Translate 100 0 0\n" + kUnitTriangle +
                        "AttributeEnd\n" + kUnitTriangle +
                        "Identity\nCoordSysTransform \"up5\"\n" + kUnitTriangle)
                     .scene;
  ASSERT_EQ(s.meshes.size(), 3u);
  expect_near(s.meshes[0].vertex(0, 0), {101, 5, 0});
  expect_near(s.meshes[1].vertex(0, 0), {1, 5, 0});
  expect_near(s.meshes[2].vertex(0, 0), {1, 5, 0});
}

TEST(PbrtImport, LookAtCameraWithoutMirrorMirrorsTheWorld) {
  // A bare LookAt is a rotation (det > 0): pbrt's image right is up x dir = y x -z = -x, so a
  // triangle at world x = +2 is on the image's left. The importer mirrors the world so that
  // Radiant's camera (right = dir x up = +x) shows it there too.
  const std::string geometry = "Shape \"trianglemesh\" \"point3 P\" [2 0 0  2.2 0 0  2 0.2 0]\n";
  const auto s = import("LookAt 0 0 5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 60\n"
                        "Film \"rgb\" \"integer xresolution\" 200 \"integer yresolution\" 100\nWorldBegin\n" +
                        geometry)
                     .scene;
  expect_near(s.camera.position, {0, 0, 5});
  expect_near(normalize(s.camera.look_at - s.camera.position), {0, 0, -1});
  const Vec2 px = s.camera.project_to_raster(s.meshes[0].vertex(0, 0), 200, 100);
  EXPECT_LT(px.x, 100.0f);
  // The same with pbrt's usual handedness fix in front: now x = +2 is on the right, unmirrored.
  const auto f = import("Scale -1 1 1\nLookAt 0 0 5  0 0 0  0 1 0\nCamera \"perspective\" \"float fov\" 60\n"
                        "Film \"rgb\" \"integer xresolution\" 200 \"integer yresolution\" 100\nWorldBegin\n" +
                        geometry)
                     .scene;
  expect_near(f.meshes[0].vertex(0, 0), {2, 0, 0});
  EXPECT_GT(f.camera.project_to_raster(f.meshes[0].vertex(0, 0), 200, 100).x, 100.0f);
  // Mirrored or not, the triangle is the same distance from the image centre.
  EXPECT_NEAR(px.x - 100, -(f.camera.project_to_raster(f.meshes[0].vertex(0, 0), 200, 100).x - 100), 1e-3f);
}

TEST(PbrtImport, FovIsTheShorterSide) {
  const auto wide = import("Scale -1 1 1\nCamera \"perspective\" \"float fov\" 30\n"
                           "Film \"rgb\" \"integer xresolution\" 400 \"integer yresolution\" 200\n")
                        .scene;
  EXPECT_NEAR(wide.camera.vfov, radians(30), 1e-6f);
  EXPECT_EQ(wide.settings.width, 400);
  EXPECT_EQ(wide.settings.height, 200);
  const auto tall = import("Scale -1 1 1\nCamera \"perspective\" \"float fov\" 30\n"
                           "Film \"rgb\" \"integer xresolution\" 100 \"integer yresolution\" 200\n")
                        .scene;
  // The 30 degrees span the width; the height is twice as long: tan(v/2) = 2 tan(15 deg).
  EXPECT_NEAR(std::tan(tall.camera.vfov / 2), 2 * std::tan(radians(15)), 1e-6f);
}

TEST(PbrtImport, RenderSettings) {
  const auto s = import("Integrator \"path\" \"integer maxdepth\" 7\nSampler \"stratified\" \"integer xsamples\" 2 "
                        "\"integer ysamples\" 3\n")
                     .scene;
  EXPECT_EQ(s.settings.max_depth, 7);
  EXPECT_EQ(s.settings.spp, 6);
  const auto d = import("Sampler \"zsobol\" \"integer pixelsamples\" 128\n").scene;
  EXPECT_EQ(d.settings.spp, 128);
  EXPECT_EQ(d.settings.max_depth, 5);  // pbrt's default
  EXPECT_EQ(d.settings.width, 1280);
  EXPECT_EQ(d.settings.height, 720);
}

const Bsdf& only_bsdf(const Scene& s) {
  EXPECT_EQ(s.materials.size(), 1u);
  return s.materials.at(0).bsdf;
}

TEST(PbrtImport, Materials) {
  {
    const auto s = import(kPlainCamera + "Material \"diffuse\" \"rgb reflectance\" [0.1 0.2 0.3]\n" + kUnitTriangle).scene;
    const auto& l = std::get<Lambert>(only_bsdf(s));
    EXPECT_EQ(l.reflectance, Rgb(0.1f, 0.2f, 0.3f));
    EXPECT_TRUE(s.materials[0].two_sided);
    EXPECT_EQ(s.meshes[0].face_material[0], 0u);
  }
  {
    // Named metal spectra map to the presets; roughness 0.01 remaps to alpha sqrt(0.01) = 0.1.
    const auto s = import(kPlainCamera +
                          "Material \"conductor\" \"spectrum eta\" \"metal-Au-eta\" \"spectrum k\" \"metal-Au-k\" "
                          "\"float roughness\" 0.01\n")
                       .scene;
    const auto& c = std::get<Conductor>(only_bsdf(s));
    const ConductorIor gold = *find_conductor_ior("gold");
    EXPECT_EQ(c.eta, gold.eta);
    EXPECT_EQ(c.k, gold.k);
    EXPECT_NEAR(c.roughness, 0.1f, 1e-7f);
  }
  {
    const auto s = import(kPlainCamera +
                          "Material \"conductor\" \"rgb eta\" [0.2 0.3 0.4] \"rgb k\" [3 2 1] \"float roughness\" 0.04 "
                          "\"bool remaproughness\" false\n")
                       .scene;
    const auto& c = std::get<Conductor>(only_bsdf(s));
    EXPECT_EQ(c.eta, Rgb(0.2f, 0.3f, 0.4f));
    EXPECT_EQ(c.k, Rgb(3, 2, 1));
    EXPECT_NEAR(c.roughness, 0.04f, 1e-7f);
  }
  {
    // A rough dielectric (roughness 0.04 remaps to alpha 0.2); without roughness, smooth glass.
    const auto s = import(kPlainCamera + "Material \"dielectric\" \"float eta\" 1.33 \"float roughness\" 0.04\n" + kUnitTriangle).scene;
    const auto& g = std::get<RoughDielectric>(only_bsdf(s));
    EXPECT_NEAR(g.roughness, 0.2f, 1e-6f);
    EXPECT_FLOAT_EQ(g.eta, 1.33f);
    EXPECT_TRUE(std::holds_alternative<Dielectric>(only_bsdf(import(kPlainCamera + "Material \"dielectric\"\n" + kUnitTriangle).scene)));
  }
  {
    // pbrt's default conductor is copper.
    const auto s = import(kPlainCamera + "Material \"conductor\"\n").scene;
    EXPECT_EQ(std::get<Conductor>(only_bsdf(s)).eta, find_conductor_ior("copper")->eta);
  }
  {
    const auto s = import(kPlainCamera + "Material \"dielectric\" \"spectrum eta\" \"glass-BK7\"\n").scene;
    EXPECT_NEAR(std::get<Dielectric>(only_bsdf(s)).eta, 1.5168f, 1e-6f);
    const auto f = import(kPlainCamera + "Material \"dielectric\" \"float eta\" 1.33\n").scene;
    EXPECT_NEAR(std::get<Dielectric>(only_bsdf(f)).eta, 1.33f, 1e-6f);
  }
}

TEST(PbrtImport, PbrtV3MaterialNames) {
  {
    const auto s = import(kPlainCamera + "Material \"matte\" \"rgb Kd\" [0.3 0.4 0.5] \"float sigma\" 20\n").scene;
    const auto& o = std::get<OrenNayar>(only_bsdf(s));
    EXPECT_EQ(o.reflectance, Rgb(0.3f, 0.4f, 0.5f));
    EXPECT_NEAR(o.sigma, radians(20), 1e-6f);
    EXPECT_EQ(std::get<Lambert>(only_bsdf(import(kPlainCamera + "Material \"matte\"\n").scene)).reflectance, Rgb(0.5f));
  }
  {
    // pbrt-v3's metal: roughness 0.01 by default, remapped by v3's quartic in x = ln(roughness).
    const auto s = import(kPlainCamera + "Material \"metal\" \"spectrum eta\" \"spds/metals/Au.eta.spd\" "
                                         "\"spectrum k\" \"spds/metals/Au.k.spd\"\n").scene;
    const auto& c = std::get<Conductor>(only_bsdf(s));
    EXPECT_EQ(c.eta, find_conductor_ior("gold")->eta);
    EXPECT_EQ(c.k, find_conductor_ior("gold")->k);
    const double x = std::log(0.01);
    const double alpha = 1.62142 + 0.819955 * x + 0.1734 * x * x + 0.0171201 * x * x * x + 0.000640711 * x * x * x * x;
    EXPECT_NEAR(c.roughness, alpha, 1e-6);
  }
  {
    const auto s = import(kPlainCamera + "Material \"glass\" \"float index\" 1.33\n");
    EXPECT_NEAR(std::get<Dielectric>(only_bsdf(s.scene)).eta, 1.33f, 1e-6f);
    EXPECT_TRUE(s.report.warnings().empty());
    EXPECT_EQ(std::get<Mirror>(only_bsdf(import(kPlainCamera + "Material \"mirror\" \"rgb Kr\" [0.8 0.7 0.6]\n").scene))
                  .reflectance,
              Rgb(0.8f, 0.7f, 0.6f));
  }
  {
    const auto r = import(kPlainCamera + "Material \"plastic\" \"rgb Kd\" [0.2 0.3 0.4] \"float roughness\" 0\n");
    const auto& p = std::get<Plastic>(only_bsdf(r.scene));
    EXPECT_EQ(p.diffuse, Rgb(0.2f, 0.3f, 0.4f));
    EXPECT_EQ(p.roughness, 0.0f);
    EXPECT_NE(r.report.warnings().at(0).find("Material \"plastic\" (pbrt-v3; Ks ignored"), std::string::npos);
  }
}

TEST(PbrtImport, NamedMaterialsAndAttributeScope) {
  const auto s = import(kPlainCamera +
                        "MakeNamedMaterial \"red\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.8 0 0]\n"
                        "AttributeBegin\nNamedMaterial \"red\"\n" + kUnitTriangle + "AttributeEnd\n" + kUnitTriangle)
                     .scene;
  ASSERT_EQ(s.meshes.size(), 2u);
  const auto& red = s.materials.at(s.meshes[0].face_material[0]);
  EXPECT_EQ(red.name, "red");
  EXPECT_EQ(std::get<Lambert>(red.bsdf).reflectance, Rgb(0.8f, 0, 0));
  // Outside the attribute block pbrt's default diffuse 0.5 applies again.
  EXPECT_EQ(std::get<Lambert>(s.materials.at(s.meshes[1].face_material[0]).bsdf).reflectance, Rgb(0.5f));
}

TEST(PbrtImport, PointSpotAndDistantLights) {
  const auto s = import(kPlainCamera +
                        "Translate 1 0 0\n"
                        "LightSource \"point\" \"rgb I\" [1 2 3] \"float scale\" 2 \"point3 from\" [0 4 0]\n"
                        "LightSource \"spot\" \"rgb I\" [5 5 5] \"point3 from\" [0 3 0] \"point3 to\" [0 0 0] "
                        "\"float coneangle\" 40 \"float conedelta\" 10\n"
                        "LightSource \"distant\" \"rgb L\" [3 3 3] \"point3 from\" [0 0 0] \"point3 to\" [0 -1 -1]\n")
                     .scene;
  ASSERT_EQ(s.lights.size(), 3u);
  const auto& p = std::get<PointLight>(s.lights[0]);
  expect_near(p.position, {1, 4, 0});
  EXPECT_EQ(p.intensity, Rgb(2, 4, 6));
  const auto& sp = std::get<SpotLight>(s.lights[1]);
  expect_near(sp.position, {1, 3, 0});
  expect_near(sp.direction, {0, -1, 0});
  EXPECT_NEAR(sp.cos_outer, std::cos(radians(40)), 1e-6f);
  EXPECT_NEAR(sp.cos_inner, std::cos(radians(30)), 1e-6f);
  const auto& d = std::get<DistantLight>(s.lights[2]);
  expect_near(d.direction, normalize(Vec3(0, -1, -1)));
  EXPECT_EQ(d.irradiance, Rgb(3));
}

TEST(PbrtImport, BlackbodyLightsHaveLuminanceOneTimesScale) {
  const auto s = import(kPlainCamera + "LightSource \"point\" \"blackbody I\" 3000 \"float scale\" 5\n").scene;
  const auto& p = std::get<PointLight>(s.lights.at(0));
  EXPECT_NEAR(p.intensity.luminance(), 5, 0.01f);
  EXPECT_GT(p.intensity.r, p.intensity.b);  // 3000 K is warm
  EXPECT_TRUE(import(kPlainCamera + "LightSource \"point\" \"blackbody I\" 3000\n").report.empty());
}

TEST(PbrtImport, AreaLightEmitsTowardsItsNormals) {
  // Wound counter-clockwise seen from above (+y), but its normals point down: pbrt emits
  // towards the normals, so the importer turns the winding round to make -y the front.
  const std::string quad =
      "AttributeBegin\nAreaLightSource \"diffuse\" \"rgb L\" [2 3 4] \"float scale\" 0.5\n"
      "Shape \"trianglemesh\" \"point3 P\" [0 1 0  0 1 1  1 1 1  1 1 0] \"normal N\" [0 -1 0 0 -1 0 0 -1 0 0 -1 0] "
      "\"integer indices\" [0 1 2 0 2 3]\nAttributeEnd\n";
  const auto s = import(kPlainCamera + quad).scene;
  ASSERT_EQ(s.lights.size(), 1u);
  const auto& a = std::get<AreaLight>(s.lights[0]);
  EXPECT_EQ(a.radiance, Rgb(1, 1.5f, 2));
  EXPECT_FALSE(a.two_sided);
  EXPECT_NEAR(a.area, 1, 1e-6f);
  expect_near(a.mean_normal, {0, -1, 0});
  EXPECT_EQ(s.meshes[0].area_light, 0);
  // Power: pi L A.
  EXPECT_NEAR(a.power().b, kPi * 2 * 1, 1e-5f);
  // ReverseOrientation flips the normals, and the emitting side with them.
  const auto r = import(kPlainCamera + "ReverseOrientation\n" + quad).scene;
  expect_near(std::get<AreaLight>(r.lights[0]).mean_normal, {0, 1, 0});
  // Without normals the winding decides: counter-clockwise from above is +y.
  const auto w = import(kPlainCamera +
                        "AreaLightSource \"diffuse\" \"bool twosided\" true\n"
                        "Shape \"trianglemesh\" \"point3 P\" [0 1 0  0 1 1  1 1 1]\n")
                     .scene;
  const auto& wl = std::get<AreaLight>(w.lights[0]);
  expect_near(wl.mean_normal, {0, 1, 0});
  EXPECT_TRUE(wl.two_sided);
  EXPECT_EQ(wl.radiance, Rgb(1));  // pbrt's default L: the colour space's white
}

TEST(PbrtImport, QuadricShapes) {
  const auto s = import(kPlainCamera + "Translate 0 0 3\nShape \"sphere\" \"float radius\" 2\n"
                                       "Shape \"disk\" \"float radius\" 1 \"float height\" 1\n")
                     .scene;
  ASSERT_EQ(s.meshes.size(), 2u);
  for (const Vec3& p : s.meshes[0].positions) EXPECT_NEAR(length(p - Vec3(0, 0, 3)), 2, 1e-5f);
  // The disk lies in z = height (then moved by 3) and faces +z; its area tends to pi.
  for (const Vec3& p : s.meshes[1].positions) EXPECT_NEAR(p.z, 4, 1e-6f);
  EXPECT_NEAR(s.meshes[1].area(), kPi, 0.01f);
  EXPECT_GT(s.meshes[1].face_normal(0).z, 0);
}

TEST(PbrtImport, PlyMeshIsFoundBesideTheSceneAndFollowsItsNormals) {
  // quad-down.ply winds counter-clockwise seen from above but its normals point down.
  const Scene s = load_pbrt_file(std::string(RADIANT_TEST_DATA) + "/pbrt/ply-light.pbrt");
  ASSERT_EQ(s.meshes.size(), 1u);
  ASSERT_EQ(s.lights.size(), 1u);
  const auto& a = std::get<AreaLight>(s.lights[0]);
  EXPECT_NEAR(a.area, 1, 1e-6f);
  expect_near(a.mean_normal, {0, -1, 0});
  expect_near(a.centroid, {0.5f, 1.5f, 0.5f});
  EXPECT_EQ(a.radiance, Rgb(4));
}

TEST(PbrtImport, MirroredQuadricsFlipTheirFront) {
  // pbrt orients a quadric's normal in object space and negates it when the transform
  // mirrors: a disk (facing +z) under Scale -1 1 1 emits towards -z.
  const std::string disk = "AreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\nShape \"disk\"\n";
  expect_near(std::get<AreaLight>(import(kPlainCamera + disk).scene.lights[0]).mean_normal, {0, 0, 1});
  expect_near(std::get<AreaLight>(import(kPlainCamera + "Scale -1 1 1\n" + disk).scene.lights[0]).mean_normal,
              {0, 0, -1});
  // A triangle mesh keeps its front through the same mirror.
  const std::string tri = "AreaLightSource \"diffuse\"\nShape \"trianglemesh\" \"point3 P\" [0 0 0  1 0 0  0 1 0]\n";
  expect_near(std::get<AreaLight>(import(kPlainCamera + "Scale -1 1 1\n" + tri).scene.lights[0]).mean_normal,
              {0, 0, 1});
}

TEST(PbrtImport, ConstantInfiniteLightIsUniform) {
  const auto s = import(kPlainCamera + "LightSource \"infinite\" \"rgb L\" [0.5 1 2] \"float scale\" 2\n").scene;
  ASSERT_EQ(s.lights.size(), 1u);
  const auto& env = std::get<EnvironmentLight>(s.lights[0]);
  for (const Vec3 w : {Vec3(0, 1, 0), Vec3(0, -1, 0), Vec3(1, 0, 0), normalize(Vec3(-1, 2, -3))})
    EXPECT_EQ(env.le(w), Rgb(1, 2, 4));
  // Image maps (pbrt-v4's "filename", pbrt-v3's "mapname") are read (environment_map_test.cpp):
  // a missing one is an error naming it.
  EXPECT_THROW(import(kPlainCamera + "LightSource \"infinite\" \"string mapname\" \"sky.exr\"\n"), SceneError);
  EXPECT_THROW(import(kPlainCamera + "LightSource \"infinite\" \"string filename\" \"sky.exr\"\n"), SceneError);
}

TEST(PbrtImport, SphereEmittersAreSampledAsSpheres) {
  const std::string light = "AreaLightSource \"diffuse\" \"rgb L\" [1 1 1]\n";
  const auto s = import(kPlainCamera + "Translate 1 2 3\nScale 2 2 2\n" + light + "Shape \"sphere\" \"float radius\" 0.5\n").scene;
  const auto& a = std::get<AreaLight>(s.lights.at(0));
  ASSERT_TRUE(a.sphere.has_value());
  expect_near(a.sphere->center, {1, 2, 3});
  EXPECT_NEAR(a.sphere->radius, 1, 1e-5f);
  // Stretched, it is no longer a sphere; turned inside out, the cone would see its back.
  EXPECT_FALSE(std::get<AreaLight>(import(kPlainCamera + "Scale 1 2 1\n" + light + "Shape \"sphere\"\n")
                                       .scene.lights.at(0)).sphere.has_value());
  EXPECT_FALSE(std::get<AreaLight>(import(kPlainCamera + "ReverseOrientation\n" + light + "Shape \"sphere\"\n")
                                       .scene.lights.at(0)).sphere.has_value());
}

TEST(PbrtImport, IncludeIsRelativeToTheSceneFolder) {
  test::TempDir dir;
  dir.write("geometry.pbrt", kUnitTriangle);
  const auto s = import(kPlainCamera + "Include \"geometry.pbrt\"\n" + kUnitTriangle, dir.path()).scene;
  EXPECT_EQ(s.meshes.size(), 2u);
  // A file that includes itself stops at the depth limit with an error, not a hang.
  dir.write("loop.pbrt", "Include \"loop.pbrt\"\n");
  EXPECT_NE(error_of("Include \"loop.pbrt\"\n", dir.path()).find("nests deeper than"), std::string::npos);
  EXPECT_EQ(error_of("Include \"missing.pbrt\"\n", dir.path()).rfind("test.pbrt:1:1: cannot open included file", 0), 0u);
}

TEST(PbrtImport, ObjectInstancesAreBaked) {
  const auto s = import(kPlainCamera + "ObjectBegin \"tri\"\n" + kUnitTriangle +
                        "ObjectEnd\nTranslate 0 10 0\nObjectInstance \"tri\"\nTranslate 0 10 0\nObjectInstance \"tri\"\n")
                     .scene;
  ASSERT_EQ(s.meshes.size(), 2u);
  expect_near(s.meshes[0].vertex(0, 0), {1, 10, 0});
  expect_near(s.meshes[1].vertex(0, 0), {1, 20, 0});
}

TEST(PbrtImport, DegenerateTrianglesAreDropped) {
  const auto r = import(kPlainCamera +
                        "Shape \"trianglemesh\" \"point3 P\" [0 0 0  1 0 0  0 1 0  2 0 0] "
                        "\"integer indices\" [0 1 2  0 1 3  0 0 2]\n");
  ASSERT_EQ(r.scene.meshes.size(), 1u);
  EXPECT_EQ(r.scene.meshes[0].triangle_count(), 1u);
  ASSERT_EQ(r.report.warnings().size(), 1u);
  EXPECT_EQ(r.report.warnings()[0], "test.pbrt: dropped 2 degenerate triangle(s)");
}

TEST(PbrtImport, UnsupportedFeaturesAreListedWithCounts) {
  const auto r = import("Scale -1 1 1\nCamera \"realistic\" \"float lensradius\" 0.1\nWorldBegin\n"
                        "Texture \"noise\" \"spectrum\" \"fbm\"\n"
                        "Texture \"checks\" \"spectrum\" \"checkerboard\"\n"
                        "Material \"hair\"\n"
                        "Material \"diffuse\" \"texture reflectance\" \"checks\" \"float sigma\" 3\n"
                        "Material \"conductor\" \"texture reflectance\" \"checks\"\n"
                        "Shape \"curve\" \"point3 P\" [0 0 0 1 1 1 2 2 2 3 3 3]\n"
                        "Shape \"curve\" \"point3 P\" [0 0 0 1 1 1 2 2 2 3 3 3]\n"
                        "LightSource \"goniometric\"\n" + kUnitTriangle);
  ASSERT_EQ(r.report.warnings().size(), 1u);
  const std::string& w = r.report.warnings()[0];
  EXPECT_EQ(w.rfind("test.pbrt: unsupported pbrt-v4 features", 0), 0u) << w;
  for (const auto& [feature, n] : std::vector<std::pair<std::string, int>>{
           {"Camera \"realistic\" (a perspective camera stands in)", 1}, {"Texture \"fbm\"", 1},
           {"Material \"hair\" (grey diffuse used)", 1},
           {"Material \"conductor\" texture-valued \"reflectance\" (no such parameter in Radiant's model)", 1},
           {"Material \"diffuse\" parameter \"float sigma\"", 1}, {"Shape \"curve\"", 2},
           {"LightSource \"goniometric\"", 1}}) {
    EXPECT_EQ(count_of(r, feature), n) << feature << " in: " << w;
    EXPECT_NE(w.find(n > 1 ? feature + " (x" + std::to_string(n) + ")" : feature), std::string::npos) << feature;
  }
  // The rest of the scene still loads: a grey diffuse for the hair, the triangle.
  EXPECT_EQ(r.scene.meshes.size(), 1u);
  EXPECT_TRUE(r.scene.lights.empty());
}

TEST(PbrtImport, MixIsABlendOfItsTwoMaterials) {
  const std::string defs = "MakeNamedMaterial \"a\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.1 0.1 0.1]\n"
                           "MakeNamedMaterial \"b\" \"string type\" \"diffuse\" \"rgb reflectance\" [0.9 0.9 0.9]\n";
  // (albedo of the first part, of the second, the second's weight)
  auto blend_with = [&](const std::string& mix) {
    const auto r = import(kPlainCamera + defs + mix + kUnitTriangle);
    EXPECT_TRUE(r.report.empty()) << r.report.warnings()[0];
    const Material& m = r.scene.materials.at(r.scene.meshes.at(0).face_material[0]);
    EXPECT_EQ(m.parts.kind, MaterialParts::Kind::kBlend);
    auto albedo_of = [&](int i) { return std::get<Lambert>(r.scene.materials.at(std::size_t(i)).bsdf).reflectance.r; };
    return std::array<float, 3>{albedo_of(m.parts.a), albedo_of(m.parts.b), m.parts.weight};
  };
  // "amount" is the chance of the second material.
  EXPECT_EQ(blend_with("Material \"mix\" \"string materials\" [\"a\" \"b\"] \"float amount\" 0.8\n"),
            (std::array<float, 3>{0.1f, 0.9f, 0.8f}));
  EXPECT_EQ(blend_with("MakeNamedMaterial \"m\" \"string type\" \"mix\" \"string materials\" [\"b\" \"a\"]\n"
                       "NamedMaterial \"m\"\n"),
            (std::array<float, 3>{0.9f, 0.1f, 0.5f}));
  EXPECT_EQ(error_of("WorldBegin\nMaterial \"mix\" \"string materials\" [\"x\" \"y\"]"),
            "test.pbrt:2:16: Material \"mix\": no material named \"x\"");
}

TEST(PbrtImport, InterfaceShapesAreLeftOut) {
  // pbrt's "interface" has no surface: its shapes are invisible there, so they are not drawn.
  const auto r = import(kPlainCamera + "AttributeBegin\nMaterial \"interface\"\n" + kUnitTriangle + "AttributeEnd\n" +
                        "MakeNamedMaterial \"air\" \"string type\" \"interface\"\nNamedMaterial \"air\"\n" +
                        kUnitTriangle + "Material \"diffuse\"\n" + kUnitTriangle);
  EXPECT_EQ(r.scene.meshes.size(), 1u);
  ASSERT_EQ(r.report.warnings().size(), 1u);
  EXPECT_EQ(count_of(r, "Shape with Material \"interface\" (left out: invisible in pbrt)"), 2) << r.report.warnings()[0];
}

TEST(PbrtImport, MalformedInputNamesFileLineAndColumn) {
  EXPECT_EQ(error_of("WorldBegin\nShape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0]\n  \"integer indices\" [0 1 5]"),
            "test.pbrt:3:3: parameter \"integer indices\": index 5 is out of range (3 vertices)");
  EXPECT_EQ(error_of("WorldBegin\nFrobnicate 1"), "test.pbrt:2:1: unknown directive 'Frobnicate'");
  EXPECT_EQ(error_of("WorldBegin\nAttributeEnd"), "test.pbrt:2:1: AttributeEnd without a matching AttributeBegin");
  EXPECT_EQ(error_of("Translate 1 2"), "test.pbrt:1:1: Translate: expected 3 numbers");
  EXPECT_EQ(error_of("Translate 1 2 \"x\""), "test.pbrt:1:15: Translate: expected 3 numbers, got string \"x\"");
  EXPECT_EQ(error_of("Scale 1 0 1"), "test.pbrt:1:1: Scale: scale factor is zero");
  EXPECT_EQ(error_of("Shape \"sphere\""), "test.pbrt:1:1: Shape is only allowed after WorldBegin");
  EXPECT_EQ(error_of("WorldBegin\nShape \"sphere\" \"float radius\" [1"),
            "test.pbrt:2:31: parameter \"float radius\": '[' is never closed");
  EXPECT_EQ(error_of("WorldBegin\nShape \"sphere\" \"floaty radius\" 1"),
            "test.pbrt:2:16: unknown parameter type \"floaty\"");
  EXPECT_EQ(error_of("WorldBegin\nShape \"sphere\" \"float radius\" \"big\""),
            "test.pbrt:2:16: parameter \"float radius\": values do not fit type \"float\"");
  EXPECT_EQ(error_of("WorldBegin\nShape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1 0 1 1 1]"),
            "test.pbrt:2:1: Shape \"trianglemesh\" without \"indices\" must have exactly 3 vertices");
  EXPECT_EQ(error_of("WorldBegin\nNamedMaterial \"nope\""), "test.pbrt:2:1: NamedMaterial: no material named \"nope\"");
  EXPECT_EQ(error_of("WorldBegin\nMaterial \"diffuse\" \"rgb reflectance\" [2 0 0]"),
            "test.pbrt:2:20: parameter \"rgb reflectance\": reflectance must be in [0, 1]");
  EXPECT_EQ(error_of("LookAt 0 0 0  0 0 0  0 1 0"), "test.pbrt:1:1: LookAt: the eye and the look-at point coincide");
  EXPECT_EQ(error_of("WorldBegin\nShape \"trianglemesh\" \"point3 P\" [0 0 0 1 0 0 0 1]"),
            "test.pbrt:2:22: parameter \"point3 P\": values do not fit type \"point3\"");
  EXPECT_EQ(error_of("Film \"rgb\" \"integer xresolution\" 0"),
            "test.pbrt:1:12: parameter \"integer xresolution\": value 0 is outside [1, 16384]");
  EXPECT_EQ(error_of("Scale 1 1 1e30\nScale 1 1 1e30\nWorldBegin\nLookAt 0 0 0 0 0 1 0 1 0\nCamera \"perspective\""),
            "test.pbrt:2:1: Scale: the transform overflows the float range");
}

}  // namespace
}  // namespace radiant
