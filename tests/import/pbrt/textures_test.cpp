// pbrt-v4 textures: the Texture directive's classes, texture-valued material parameters,
// normal maps, displacement as a bump map, and shape alpha as an opacity mask.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "radiant/image/image_io.h"
#include "radiant/import/pbrt/importer.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

namespace radiant {
namespace {

const std::string kQuad =
    "Shape \"trianglemesh\" \"point3 P\" [0 0 0  1 0 0  1 1 0  0 1 0] \"integer indices\" [0 1 2 0 2 3]"
    " \"point2 uv\" [0 0 1 0 1 1 0 1]\n";

const Material& material_of(const Scene& s, std::size_t mesh) { return s.materials.at(s.meshes.at(mesh).face_material[0]); }

TEST(PbrtTextures, ClassesBecomeSceneTextures) {
  test::TempDir dir;
  Film image(2, 1);
  image.at(0, 0) = Rgb(0.25f);
  image.at(1, 0) = Rgb(0.75f);
  write_image(image, (std::filesystem::path(dir.path()) / "two.exr").string(), {.exr_half = false});
  const PbrtImport p = import_pbrt(
      "Camera \"perspective\"\nWorldBegin\n"
      "Texture \"pic\" \"spectrum\" \"imagemap\" \"string filename\" \"two.exr\" \"string filter\" \"point\"\n"
      "Texture \"checks\" \"spectrum\" \"checkerboard\" \"rgb tex1\" [0.9 0.1 0.1] \"float tex2\" 0.2"
      " \"float uscale\" 4 \"float vscale\" 2\n"
      "Texture \"half\" \"float\" \"constant\" \"float value\" 0.5\n"
      "Texture \"dim\" \"spectrum\" \"scale\" \"texture tex\" \"pic\" \"texture scale\" \"half\"\n"
      "Texture \"blend\" \"spectrum\" \"mix\" \"texture tex1\" \"pic\" \"rgb tex2\" [1 1 1] \"float amount\" 0.25\n"
      "Material \"diffuse\" \"texture reflectance\" \"pic\"\n" + kQuad +
      "Material \"diffuse\" \"texture reflectance\" \"checks\"\n" + kQuad +
      "Material \"diffuse\" \"texture reflectance\" \"dim\"\n" + kQuad +
      "Material \"diffuse\" \"texture reflectance\" \"blend\"\n" + kQuad,
      "t.pbrt", dir.path());
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  auto at = [&](std::size_t mesh, Vec2 uv) {
    const int slot = material_of(p.scene, mesh).maps.reflectance;
    EXPECT_GE(slot, 0);
    return slot < 0 ? Rgb(-1) : eval_texture(p.scene.textures[std::size_t(slot)], uv);
  };
  EXPECT_EQ(at(0, {0.25f, 0.5f}), Rgb(0.25f));
  EXPECT_EQ(at(0, {0.75f, 0.5f}), Rgb(0.75f));
  // pbrt's checks are 1 wide in (s, t) = (4u, 2v), tex1 where floor s + floor t is even.
  EXPECT_EQ(at(1, {0.1f, 0.1f}), Rgb(0.9f, 0.1f, 0.1f));
  EXPECT_EQ(at(1, {0.3f, 0.1f}), Rgb(0.2f));
  EXPECT_EQ(at(1, {0.3f, 0.6f}), Rgb(0.9f, 0.1f, 0.1f));
  EXPECT_EQ(at(2, {0.75f, 0.5f}), Rgb(0.375f));
  EXPECT_EQ(at(3, {0.25f, 0.5f}), Rgb(0.25f * 0.75f + 0.25f));
  // The stand-in colour is the texture's mean.
  EXPECT_FLOAT_EQ(std::get<Lambert>(material_of(p.scene, 0).bsdf).reflectance.g, 0.5f);
}

TEST(PbrtTextures, RoughnessNormalMapDisplacementAndAlpha) {
  test::TempDir dir;
  Film flat(1, 1);
  flat.at(0, 0) = Rgb(0.5f, 0.5f, 1);
  write_image(flat, (std::filesystem::path(dir.path()) / "n.exr").string(), {.exr_half = false});
  const PbrtImport p = import_pbrt(
      "Camera \"perspective\"\nWorldBegin\n"
      "Texture \"rough\" \"float\" \"constant\" \"float value\" 0.09\n"
      "Texture \"height\" \"float\" \"checkerboard\" \"float uscale\" 8 \"float vscale\" 8\n"
      "Texture \"leaf\" \"float\" \"checkerboard\"\n"
      "Material \"conductor\" \"texture roughness\" \"rough\" \"string normalmap\" \"n.exr\""
      " \"texture displacement\" \"height\"\n" + kQuad +
      "AttributeBegin\nShape \"trianglemesh\" \"point3 P\" [0 0 0  1 0 0  1 1 0] \"integer indices\" [0 1 2]"
      " \"texture alpha\" \"leaf\"\nAttributeEnd\n"
      "Shape \"trianglemesh\" \"point3 P\" [0 0 1  1 0 1  1 1 1] \"integer indices\" [0 1 2] \"float alpha\" 0.3\n"
      "Shape \"trianglemesh\" \"point3 P\" [0 0 2  1 0 2  1 1 2] \"integer indices\" [0 1 2] \"float alpha\" 1\n",
      "t.pbrt", dir.path());
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  const Material& metal = material_of(p.scene, 0);
  ASSERT_GE(metal.maps.roughness, 0);
  EXPECT_EQ(metal.maps.roughness_map, RoughnessMap::kSqrt);
  EXPECT_NEAR(std::get<Conductor>(metal.bsdf).roughness, 0.3f, 1e-6f);  // remapped: sqrt(0.09)
  ASSERT_GE(metal.maps.normal, 0);
  EXPECT_EQ(eval_texture(p.scene.textures[std::size_t(metal.maps.normal)], {0.5f, 0.5f}), Rgb(0.5f, 0.5f, 1));
  EXPECT_GE(metal.maps.bump, 0);
  EXPECT_FLOAT_EQ(metal.maps.bump_scale, 1);
  const Material& leaf = material_of(p.scene, 1);
  ASSERT_GE(leaf.maps.opacity, 0);
  EXPECT_TRUE(std::holds_alternative<CheckerTexture>(p.scene.textures[std::size_t(leaf.maps.opacity)]));
  EXPECT_EQ(leaf.maps.normal, metal.maps.normal);  // the same material, masked
  const Material& faint = material_of(p.scene, 2);
  ASSERT_GE(faint.maps.opacity, 0);
  EXPECT_EQ(eval_texture(p.scene.textures[std::size_t(faint.maps.opacity)], {0, 0}), Rgb(0.3f));
  EXPECT_EQ(material_of(p.scene, 3).maps.opacity, -1);  // alpha 1 is opaque
}

TEST(PbrtTextures, BadTexturesAreErrorsNamingTheParameter) {
  auto error = [](const std::string& body) {
    try {
      import_pbrt("Camera \"perspective\"\nWorldBegin\n" + body, "t.pbrt", "");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string missing = error("Material \"diffuse\" \"texture reflectance\" \"nope\"\n" + kQuad);
  EXPECT_NE(missing.find("t.pbrt:3"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no spectrum texture named \"nope\""), std::string::npos) << missing;
  const std::string no_file = error("Texture \"t\" \"spectrum\" \"imagemap\" \"string filename\" \"gone.png\"\n");
  EXPECT_NE(no_file.find("gone.png"), std::string::npos) << no_file;
  EXPECT_NE(no_file.find("t.pbrt:3"), std::string::npos) << no_file;
  const std::string kind = error("Texture \"f\" \"float\" \"constant\"\nMaterial \"diffuse\" \"texture reflectance\" \"f\"\n" + kQuad);
  EXPECT_NE(kind.find("is a float texture"), std::string::npos) << kind;
  const std::string alpha = error("Shape \"trianglemesh\" \"point3 P\" [0 0 0  1 0 0  1 1 0] \"integer indices\" [0 1 2] \"float alpha\" 2\n");
  EXPECT_NE(alpha.find("must be in [0, 1]"), std::string::npos) << alpha;
}

// As pbrt-v4: a texture parameter of a scale, mix (or any) texture naming no texture, or the
// texture being defined, is an error naming the parameter's place, as a Material's is; so is a
// second definition of a name, and a negative amount (as the JSON loader's parts). A bad filter
// is listed. A texture of a class Radiant does not read stands in as its constant.
TEST(PbrtTextures, TexturesNamingNoTextureAndRedefinitionsAreErrors) {
  auto error = [](const std::string& body) {
    try {
      import_pbrt("Camera \"perspective\"\nWorldBegin\n" + body, "t.pbrt", "");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  struct Case { std::string body, place, message; };
  const Case cases[] = {
      {"Texture \"t\" \"spectrum\" \"scale\" \"texture tex\" \"nope\" \"rgb scale\" [1 0 0]\n", "t.pbrt:3:",
       "parameter \"texture tex\": no spectrum texture named \"nope\""},
      {"Texture \"m\" \"spectrum\" \"mix\" \"rgb tex1\" [1 1 1]\n  \"texture tex2\" \"nope2\"\n", "t.pbrt:4:",
       "parameter \"texture tex2\": no spectrum texture named \"nope2\""},
      {"Texture \"m\" \"spectrum\" \"mix\" \"texture amount\" \"gone\"\n", "t.pbrt:3:",
       "parameter \"texture amount\": no float texture named \"gone\""},
      {"Texture \"s\" \"spectrum\" \"scale\" \"texture tex\" \"s\"\n", "t.pbrt:3:",
       "no spectrum texture named \"s\" (a texture cannot be made of itself)"},
      {"Texture \"c\" \"spectrum\" \"checkerboard\" \"texture tex1\" \"nope\"\n", "t.pbrt:3:", "no spectrum texture named"},
      {"Texture \"a\" \"float\" \"constant\"\nTexture \"a\" \"float\" \"constant\" \"float value\" 2\n", "t.pbrt:4:",
       "Texture \"a\": redefining a float texture"},
      {"Texture \"m\" \"spectrum\" \"mix\" \"float amount\" -3\n", "t.pbrt:3:", "parameter \"float amount\": must be non-negative"},
      {"Texture \"k\" \"spectrum\" \"scale\" \"float scale\" 1e39\n", "t.pbrt:3:", "not finite"},
  };
  for (const Case& c : cases) {
    const std::string e = error(c.body);
    EXPECT_EQ(e.rfind(c.place, 0), 0u) << c.body << ": " << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.body << ": " << e;
  }
  // A float and a spectrum texture may share a name (pbrt keeps the two kinds apart).
  EXPECT_EQ(error("Texture \"a\" \"float\" \"constant\"\nTexture \"a\" \"spectrum\" \"constant\"\n"), "");
  test::TempDir dir;
  write_image(Film(2, 2), (std::filesystem::path(dir.path()) / "two.exr").string());
  const PbrtImport p = import_pbrt(
      "Camera \"perspective\"\nWorldBegin\n"
      "Texture \"pic\" \"spectrum\" \"imagemap\" \"string filename\" \"two.exr\" \"string filter\" \"bogus\"\n"
      "Texture \"noise\" \"spectrum\" \"fbm\"\n"
      "Texture \"dim\" \"spectrum\" \"scale\" \"texture tex\" \"noise\" \"rgb scale\" [0.5 0.5 0.5]\n"
      "Material \"diffuse\" \"texture reflectance\" \"dim\"\n" + kQuad +
      "Material \"diffuse\" \"texture reflectance\" \"noise\"\n" + kQuad,
      "t.pbrt", dir.path());
  ASSERT_EQ(p.report.warnings().size(), 1u);
  const std::string& w = p.report.warnings()[0];
  EXPECT_NE(w.find("Texture \"imagemap\" filter \"bogus\" (trilinear used)"), std::string::npos) << w;
  EXPECT_NE(w.find("Texture \"fbm\""), std::string::npos) << w;
  EXPECT_EQ(eval_texture(p.scene.textures.at(std::size_t(material_of(p.scene, 0).maps.reflectance)), {0.5f, 0.5f}), Rgb(0.5f));
  EXPECT_EQ(material_of(p.scene, 1).maps.reflectance, -1);  // the fbm texture: the constant stands in
}

// A projection light casts its image (nearest texels) through a frustum of fov across the
// image's shorter side, upright: its first row towards the light's +y, first column to -x.
TEST(PbrtTextures, ProjectionLightCastsItsImage) {
  test::TempDir dir;
  Film image(4, 2);
  for (int x = 0; x < 4; ++x) {
    image.at(x, 0) = Rgb(1, 0, 0) * float(x + 1);  // top row: red, brighter to the right
    image.at(x, 1) = Rgb(0, 0, 1) * float(x + 1);  // bottom row: blue
  }
  write_image(image, (std::filesystem::path(dir.path()) / "slide.exr").string(), {.exr_half = false});
  const PbrtImport p = import_pbrt(
      "Camera \"perspective\"\nWorldBegin\n"
      "LightSource \"projection\" \"string filename\" \"slide.exr\" \"float fov\" 60 \"float scale\" 3\n",
      "t.pbrt", dir.path());
  EXPECT_TRUE(p.report.empty()) << p.report.warnings()[0];
  ASSERT_EQ(p.scene.lights.size(), 1u);
  const auto& l = std::get<SpotLight>(p.scene.lights[0]);
  ASSERT_TRUE(l.pattern);
  const float t = std::tan(radians(30));
  EXPECT_NEAR(l.pattern.tan_y, t, 1e-6f);
  EXPECT_NEAR(l.pattern.tan_x, 2 * t, 1e-6f);
  // At unit distance along direction + s tan_x x_axis + u tan_y y_axis.
  auto cast = [&](float s, float u) {
    const Vec3 w = l.direction + l.pattern.x_axis * (s * l.pattern.tan_x) + l.pattern.y_axis * (u * l.pattern.tan_y);
    const Vec3 receiver = l.position + w;
    return l.sample_li(receiver).value * length_squared(w);  // the intensity I(w)
  };
  auto near = [](Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b) < 1e-4f; };
  EXPECT_TRUE(near(cast(-0.9f, 0.5f), Rgb(3, 0, 0)));   // top left
  EXPECT_TRUE(near(cast(0.9f, 0.5f), Rgb(12, 0, 0)));   // top right
  EXPECT_TRUE(near(cast(-0.4f, -0.5f), Rgb(0, 0, 6)));  // bottom, second column
  EXPECT_EQ(cast(0, 1.1f), Rgb(0));                     // beyond the image
  EXPECT_THROW(import_pbrt("WorldBegin\nLightSource \"projection\" \"float fov\" 30\n", "t.pbrt", dir.path()),
               SceneError);
}

}  // namespace
}  // namespace radiant
