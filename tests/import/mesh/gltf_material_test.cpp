// glTF 2.0 materials through assimp (gltf_materials.h, assimp_material.h, mesh_scene.cpp): the
// metallic-roughness model, the packed metallicRoughnessTexture as the roughness slot (green,
// perceptual, squared into the GGX alpha), samplers (wrap, filter), texCoord and occlusion in
// the one warning line.

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "radiant/color/srgb.h"
#include "radiant/image/image_io.h"
#include "radiant/import/scene_loader.h"
#include "radiant/material/textured_bsdf.h"
#include "radiant/scene/scene_error.h"
#include "support/scene_test_helpers.h"

using namespace radiant;
using radiant::test::TempDir;

namespace {

// A unit quad with uvs, its buffer in quad.bin, and `materials`, `textures`, `samplers` and
// `images` as given (JSON arrays' contents); the quad uses material 0.
std::string write_quad(const TempDir& dir, const std::string& materials, const std::string& textures,
                       const std::string& samplers, const std::string& images) {
  const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, uvs[8] = {0, 1, 1, 1, 1, 0, 0, 0};
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::string buffer(sizeof positions + sizeof uvs + sizeof indices, '\0');
  std::memcpy(buffer.data(), positions, sizeof positions);
  std::memcpy(buffer.data() + sizeof positions, uvs, sizeof uvs);
  std::memcpy(buffer.data() + sizeof positions + sizeof uvs, indices, sizeof indices);
  dir.write("quad.bin", buffer);
  return dir.write("quad.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "extensionsUsed": ["KHR_materials_transmission", "KHR_materials_ior", "KHR_materials_emissive_strength"],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "indices": 2, "material": 0}]}],
    "materials": [)" + materials + R"(], "textures": [)" + textures + R"(], "samplers": [)" + samplers +
                                       R"(], "images": [)" + images + R"(],
    "buffers": [{"byteLength": 92, "uri": "quad.bin"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 32},
                    {"buffer": 0, "byteOffset": 80, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC2"},
                  {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})");
}

// A 2 x 1 PNG whose texels hold exactly the 8-bit values given (written through sRGB, which
// turns each decoded value back into its byte).
void write_png(const TempDir& dir, const std::string& name, const std::array<std::uint8_t, 3>& left,
               const std::array<std::uint8_t, 3>& right) {
  Film image(2, 1);
  auto linear = [](const std::array<std::uint8_t, 3>& v) {
    return Rgb(srgb_decode(float(v[0]) / 255), srgb_decode(float(v[1]) / 255), srgb_decode(float(v[2]) / 255));
  };
  image.at(0, 0) = linear(left);
  image.at(1, 0) = linear(right);
  write_image(image, (std::filesystem::path(dir.path()) / name).string());
}

const Material& quad_material(const Scene& s) { return s.materials.at(s.meshes.at(0).face_material.at(0)); }

std::string warnings_of(const ImportReport& report) {
  std::string all;
  for (const std::string& w : report.warnings()) all += w + "\n";
  return all;
}

}  // namespace

// Roughness is the green channel times roughnessFactor (perceptual: the principled model
// squares it), metalness the blue one times metallicFactor; red varies against both, so a
// mean of the channels or the wrong one would show. The sampler is nearest, so each half of
// the quad sees its texel exactly.
TEST(GltfMaterial, TheMetallicRoughnessTextureGivesRoughnessAndMetalnessPerTexel) {
  const TempDir dir;
  write_png(dir, "mr.png", {0, 51, 255}, {255, 204, 0});
  const std::string gltf = write_quad(dir,
      R"({"name": "rough", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 0.25, 0.125, 1], "metallicFactor": 0.5,
          "roughnessFactor": 0.5, "metallicRoughnessTexture": {"index": 0}}})",
      R"({"source": 0, "sampler": 0})", R"({"magFilter": 9728, "minFilter": 9728})", R"({"uri": "mr.png"})");
  ImportReport report;
  const Scene s = load_scene_file(gltf, &report);
  const Material& m = quad_material(s);
  ASSERT_TRUE(std::holds_alternative<Principled>(m.bsdf)) << warnings_of(report);
  EXPECT_EQ(std::get<Principled>(m.bsdf).base_color, Rgb(0.5f, 0.25f, 0.125f));
  ASSERT_GE(m.maps.roughness, 0) << warnings_of(report);
  ASSERT_GE(m.maps.metallic, 0) << warnings_of(report);
  EXPECT_EQ(m.maps.roughness_map, RoughnessMap::kAlpha);
  auto at = [&](Vec2 uv) { return std::get<Principled>(bsdf_at(m, s.textures, uv, {})); };
  EXPECT_NEAR(at({0.25f, 0.5f}).roughness, 0.5f * 0.2f, 1e-6f);  // left texel: G = 51
  EXPECT_NEAR(at({0.75f, 0.5f}).roughness, 0.5f * 0.8f, 1e-6f);  // right texel: G = 204
  EXPECT_NEAR(at({0.25f, 0.5f}).metallic, 0.5f, 1e-6f);          // B = 255
  EXPECT_NEAR(at({0.75f, 0.5f}).metallic, 0, 1e-6f);             // B = 0
  // Where one value is needed: the means, 0.5 x 0.5 and 0.5 x 0.5.
  EXPECT_NEAR(std::get<Principled>(m.bsdf).roughness, 0.25f, 1e-6f);
  EXPECT_NEAR(std::get<Principled>(m.bsdf).metallic, 0.25f, 1e-6f);
  EXPECT_TRUE(report.warnings().empty()) << warnings_of(report);
}

// Without textures: the factors (metallicFactor 1, glTF's default), and the transmission and
// IOR extensions.
TEST(GltfMaterial, FactorsAndTheTransmissionAndIorExtensionsArePrincipled) {
  const TempDir dir;
  const std::string gltf = write_quad(dir,
      R"({"name": "gold", "pbrMetallicRoughness": {"baseColorFactor": [1, 0.75, 0.25, 1], "roughnessFactor": 0.3}})",
      "", "", "");
  ImportReport report;
  const Scene s = load_scene_file(gltf, &report);
  const Material& m = quad_material(s);
  ASSERT_TRUE(std::holds_alternative<Principled>(m.bsdf)) << warnings_of(report);
  const auto& gold = std::get<Principled>(m.bsdf);
  EXPECT_EQ(gold.base_color, Rgb(1, 0.75f, 0.25f));
  EXPECT_FLOAT_EQ(gold.roughness, 0.3f);
  EXPECT_FLOAT_EQ(gold.metallic, 1);
  EXPECT_FLOAT_EQ(gold.eta, 1.5f);
  EXPECT_EQ(gold.spec_trans, 0);
  EXPECT_EQ(m.maps.roughness, -1);
  EXPECT_TRUE(report.warnings().empty()) << warnings_of(report);
  const TempDir glass_dir;
  const Scene g = load_scene_file(write_quad(glass_dir,
      R"({"name": "glass", "pbrMetallicRoughness": {"metallicFactor": 0, "roughnessFactor": 0.1},
          "extensions": {"KHR_materials_transmission": {"transmissionFactor": 0.9}, "KHR_materials_ior": {"ior": 1.33}}})",
      "", "", ""));
  const auto& glass = std::get<Principled>(quad_material(g).bsdf);
  EXPECT_FLOAT_EQ(glass.spec_trans, 0.9f);
  EXPECT_FLOAT_EQ(glass.eta, 1.33f);
  EXPECT_FLOAT_EQ(glass.metallic, 0);
}

// A sampler's wrap modes and filters reach the texture: mirrored repeat turns u = 1.25 back
// onto the right texel (repeat would give the left one), clamp-to-edge holds the right one.
TEST(GltfMaterial, TheSamplerGivesTheTexturesWrapAndFilter) {
  const TempDir dir;
  write_png(dir, "two.png", {255, 0, 0}, {0, 0, 255});
  const std::string materials =
      R"({"name": "a", "pbrMetallicRoughness": {"metallicFactor": 0, "baseColorTexture": {"index": 0}}},
         {"name": "b", "pbrMetallicRoughness": {"metallicFactor": 0, "baseColorTexture": {"index": 1}}},
         {"name": "c", "pbrMetallicRoughness": {"metallicFactor": 0, "baseColorTexture": {"index": 2}}})";
  const std::string textures = R"({"source": 0, "sampler": 0}, {"source": 0, "sampler": 1}, {"source": 0})";
  const std::string samplers = R"({"wrapS": 33648, "wrapT": 33648, "magFilter": 9728, "minFilter": 9728},
                                  {"wrapS": 33071, "wrapT": 33071, "minFilter": 9729})";
  for (int material = 0; material < 3; ++material) {
    const TempDir quad_dir;
    write_png(quad_dir, "two.png", {255, 0, 0}, {0, 0, 255});
    std::string gltf = write_quad(quad_dir, materials, textures, samplers, R"({"uri": "two.png"})");
    // The quad uses material `material`.
    std::ifstream in(gltf);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    text.replace(text.find("\"material\": 0"), 13, "\"material\": " + std::to_string(material));
    gltf = quad_dir.write("quad.gltf", text);
    ImportReport report;
    const Scene s = load_scene_file(gltf, &report);
    const Material& m = quad_material(s);
    ASSERT_GE(m.maps.reflectance, 0) << warnings_of(report);
    const auto& image = std::get<ImageTexture>(s.textures.at(std::size_t(m.maps.reflectance)));
    const Rgb beyond = eval_texture(image, {1.25f, 0.5f});
    if (material == 0) {
      EXPECT_EQ(image.wrap, TextureWrap::kMirror);
      EXPECT_EQ(image.filter, TextureFilter::kNearest);
      EXPECT_EQ(beyond, Rgb(0, 0, 1));
    } else if (material == 1) {
      EXPECT_EQ(image.wrap, TextureWrap::kClamp);
      EXPECT_EQ(image.filter, TextureFilter::kBilinear);
      EXPECT_EQ(beyond, Rgb(0, 0, 1));
    } else {  // no sampler: glTF's default, repeat and filtered
      EXPECT_EQ(image.wrap, TextureWrap::kRepeat);
      EXPECT_EQ(image.filter, TextureFilter::kTrilinear);
      EXPECT_EQ(beyond, Rgb(1, 0, 0));
    }
    EXPECT_TRUE(report.warnings().empty()) << warnings_of(report);
  }
}

// What is not imported is said in one line: a second uv set, an occlusion map, and wrap modes
// that differ between s and t.
TEST(GltfMaterial, TexCoordOcclusionAndUnequalWrapsAreListedInOneWarningLine) {
  const TempDir dir;
  write_png(dir, "two.png", {255, 0, 0}, {0, 0, 255});
  const std::string gltf = write_quad(dir,
      R"({"name": "m", "pbrMetallicRoughness": {"metallicFactor": 0, "baseColorTexture": {"index": 1, "texCoord": 1}},
          "occlusionTexture": {"index": 0}})",
      R"({"source": 0}, {"source": 0, "sampler": 0})", R"({"wrapS": 33071, "wrapT": 10497})", R"({"uri": "two.png"})");
  ImportReport report;
  const Scene s = load_scene_file(gltf, &report);
  ASSERT_EQ(report.warnings().size(), 1u) << warnings_of(report);
  const std::string& line = report.warnings()[0];
  EXPECT_NE(line.find("quad.gltf: material features not supported"), std::string::npos) << line;
  EXPECT_NE(line.find("baseColorTexture: texCoord 1 (TEXCOORD_0 used)"), std::string::npos) << line;
  EXPECT_NE(line.find("occlusionTexture (ignored)"), std::string::npos) << line;
  EXPECT_NE(line.find("baseColorTexture: different wrapS and wrapT (wrapS used)"), std::string::npos) << line;
  const Material& m = quad_material(s);
  ASSERT_GE(m.maps.reflectance, 0);  // still textured, by the first uv set, clamped as wrapS says
  EXPECT_EQ(std::get<ImageTexture>(s.textures.at(std::size_t(m.maps.reflectance))).wrap, TextureWrap::kClamp);
}

namespace {

// A unit quad without uvs whose COLOR_0 is `colour` at every corner, with `material`.
std::string write_coloured_quad(const TempDir& dir, Rgb colour, const std::string& material) {
  const float positions[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  float colours[16];
  for (int v = 0; v < 4; ++v) {
    colours[4 * v] = colour.r;
    colours[4 * v + 1] = colour.g;
    colours[4 * v + 2] = colour.b;
    colours[4 * v + 3] = 1;
  }
  const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
  std::string buffer(sizeof positions + sizeof colours + sizeof indices, '\0');
  std::memcpy(buffer.data(), positions, sizeof positions);
  std::memcpy(buffer.data() + sizeof positions, colours, sizeof colours);
  std::memcpy(buffer.data() + sizeof positions + sizeof colours, indices, sizeof indices);
  dir.write("coloured.bin", buffer);
  return dir.write("coloured.gltf", R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
    "nodes": [{"mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "COLOR_0": 1}, "indices": 2, "material": 0}]}],
    "materials": [)" + material + R"(],
    "buffers": [{"byteLength": 124, "uri": "coloured.bin"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 64},
                    {"buffer": 0, "byteOffset": 112, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [0, 0, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5126, "count": 4, "type": "VEC4"},
                  {"bufferView": 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]})");
}

Rgb diffuse_of(const Bsdf& b) { return std::get<Principled>(b).base_color; }

}  // namespace

// glTF's base colour is baseColorFactor x baseColorTexture x COLOR_0 (the glTF 2.0 spec):
// with vertex colours the factor must not be dropped, in the tracer's lookup (bsdf_at), the
// rasterizer's and radiosity's (the reflectance slot times the vertex colour).
TEST(GltfMaterial, VertexColoursMultiplyTheBaseColorFactor) {
  const TempDir dir;
  const std::string gltf = write_coloured_quad(dir, Rgb(1, 0.5f, 1),
      R"({"name": "tinted", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 1, 0.25, 1], "metallicFactor": 0}})");
  ImportReport report;
  const Scene s = load_scene_file(gltf, &report);
  const Material& m = quad_material(s);
  ASSERT_TRUE(m.maps.vertex_colors) << warnings_of(report);
  ASSERT_EQ(s.meshes.at(0).colors.size(), s.meshes.at(0).positions.size());
  const Rgb vertex = s.meshes.at(0).colors.at(0);
  EXPECT_EQ(vertex, Rgb(1, 0.5f, 1));
  EXPECT_EQ(diffuse_of(bsdf_at(m, s.textures, {0.5f, 0.5f}, {}, &vertex)), Rgb(0.5f, 0.5f, 0.25f));
  ASSERT_GE(m.maps.reflectance, 0);
  EXPECT_EQ(eval_texture(s.textures.at(std::size_t(m.maps.reflectance)), {0.5f, 0.5f}) * vertex, Rgb(0.5f, 0.5f, 0.25f));
  // A white factor needs no texture: the vertex colour is the base colour.
  const TempDir white_dir;
  const Scene w = load_scene_file(write_coloured_quad(white_dir, Rgb(1, 0.5f, 1),
      R"({"name": "white", "pbrMetallicRoughness": {"metallicFactor": 0}})"));
  EXPECT_EQ(quad_material(w).maps.reflectance, -1);
  EXPECT_EQ(diffuse_of(bsdf_at(quad_material(w), w.textures, {0.5f, 0.5f}, {}, &vertex)), vertex);
}

// And the base colour texture is times the factor too (docs/textures.md).
TEST(GltfMaterial, TheBaseColourTextureIsTimesTheFactor) {
  const TempDir dir;
  write_png(dir, "two.png", {255, 255, 255}, {0, 0, 255});
  const std::string gltf = write_quad(dir,
      R"({"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [0.5, 1, 0.25, 1], "metallicFactor": 0,
          "baseColorTexture": {"index": 0}}})",
      R"({"source": 0, "sampler": 0})", R"({"magFilter": 9728, "minFilter": 9728})", R"({"uri": "two.png"})");
  ImportReport report;
  const Scene s = load_scene_file(gltf, &report);
  const Material& m = quad_material(s);
  ASSERT_GE(m.maps.reflectance, 0) << warnings_of(report);
  EXPECT_EQ(diffuse_of(bsdf_at(m, s.textures, {0.25f, 0.5f}, {})), Rgb(0.5f, 1, 0.25f));  // the white texel
  EXPECT_EQ(diffuse_of(bsdf_at(m, s.textures, {0.75f, 0.5f}, {})), Rgb(0, 0, 0.25f));     // the blue one
}

// KHR_materials_emissive_strength (which assimp 5.2 drops) multiplies emissiveFactor.
TEST(GltfMaterial, EmissiveStrengthMultipliesTheEmissiveFactor) {
  const TempDir dir;
  const Scene s = load_scene_file(write_quad(dir,
      R"({"name": "lamp", "emissiveFactor": [1, 0.5, 0.25], "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": 4}}})",
      "", "", ""));
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(std::get<AreaLight>(s.lights[0]).radiance, Rgb(4, 2, 1));
  // The same file as a .glb: after the 12-byte header its JSON chunk (padded to 4 bytes), and
  // the buffer as its binary chunk (92 bytes, no uri).
  auto read = [&](const char* name) {
    std::ifstream in(std::filesystem::path(dir.path()) / name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  std::string json = read("quad.gltf");
  const std::string bin = read("quad.bin");
  const std::string uri = R"(, "uri": "quad.bin")";
  ASSERT_NE(json.find(uri), std::string::npos);
  json.erase(json.find(uri), uri.size());
  json.resize((json.size() + 3) / 4 * 4, ' ');
  auto le32 = [](std::size_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
  const Scene b = load_scene_file(dir.write("quad.glb", "glTF" + le32(2) + le32(28 + json.size() + bin.size()) +
                                                        le32(json.size()) + "JSON" + json + le32(bin.size()) +
                                                        std::string("BIN\0", 4) + bin));
  ASSERT_EQ(b.lights.size(), 1u);
  EXPECT_EQ(std::get<AreaLight>(b.lights[0]).radiance, Rgb(4, 2, 1));
  const TempDir bad_dir;
  EXPECT_THROW(load_scene_file(write_quad(bad_dir,
      R"({"name": "lamp", "emissiveFactor": [1, 1, 1], "extensions": {"KHR_materials_emissive_strength": {"emissiveStrength": -2}}})",
      "", "", "")), SceneError);
}
