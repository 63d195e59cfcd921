// The "textures" section and the material keys that name textures: parameters (albedo, ks,
// exponent, roughness), surface detail (normal_map, bump_map, bump_scale, opacity), and
// textures made of others (scale, mix), in any order, with the errors of bad references.

#include <gtest/gtest.h>

#include <string>

#include "radiant/import/scene_loader.h"
#include "radiant/scene/scene_error.h"

using namespace radiant;

namespace {

Scene load(const std::string& textures, const std::string& material) {
  return load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, "textures": )" + textures +
                             R"(, "materials": {"m": )" + material + R"(}, "objects": [{"shape": "quad", "material": "m"}]})",
                         "t.json", "");
}

std::string error_of(const std::string& textures, const std::string& material) {
  try {
    load(textures, material);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

Rgb at(const Scene& s, int slot, Vec2 uv = {0.25f, 0.25f}) {
  EXPECT_GE(slot, 0);
  return slot < 0 ? Rgb(-1) : eval_texture(s.textures[std::size_t(slot)], uv);
}

TEST(TextureJson, ParametersAndDetailNameTextures) {
  const Scene s = load(R"({"c": {"type": "constant", "value": 0.3}, "e": {"type": "constant", "value": 50},
                            "n": {"type": "constant", "value": [0.5, 0.5, 1]}, "h": {"type": "checkerboard"},
                            "o": {"type": "constant", "value": 0.5}})",
                       R"({"type": "phong", "kd": "c", "ks": "c", "exponent": "e", "normal_map": "n",
                           "bump_map": "h", "bump_scale": 0.02, "opacity": "o"})");
  const Material& m = s.materials.at(0);
  EXPECT_EQ(at(s, m.maps.reflectance), Rgb(0.3f));
  EXPECT_EQ(at(s, m.maps.specular), Rgb(0.3f));
  EXPECT_EQ(at(s, m.maps.exponent), Rgb(50));
  EXPECT_EQ(std::get<Phong>(m.bsdf).exponent, 50);  // the mean stands in
  EXPECT_EQ(at(s, m.maps.normal), Rgb(0.5f, 0.5f, 1));
  EXPECT_GE(m.maps.bump, 0);
  EXPECT_FLOAT_EQ(m.maps.bump_scale, 0.02f);
  EXPECT_EQ(at(s, m.maps.opacity), Rgb(0.5f));
  const Scene rough = load(R"({"r": {"type": "constant", "value": 0.4}})", R"({"type": "conductor", "preset": "gold", "roughness": "r"})");
  EXPECT_EQ(at(rough, rough.materials[0].maps.roughness), Rgb(0.4f));
  EXPECT_FLOAT_EQ(std::get<Conductor>(rough.materials[0].bsdf).roughness, 0.4f);
}

// "a" (alphabetically first) is made of textures defined after it.
TEST(TextureJson, ScaleAndMixAreMadeOfOtherTextures) {
  const Scene s = load(R"({"a": {"type": "mix", "a": "z", "b": [1, 1, 1], "amount": "y"},
                            "b": {"type": "scale", "a": "z", "b": 0.5},
                            "y": {"type": "constant", "value": 0.25}, "z": {"type": "constant", "value": [0.2, 0.4, 0.8]}})",
                       R"({"type": "lambert", "albedo": "a"})");
  const Material& m = s.materials.at(0);
  EXPECT_EQ(at(s, m.maps.reflectance), Rgb(0.2f, 0.4f, 0.8f) * 0.75f + Rgb(0.25f));
  EXPECT_EQ(eval_texture(s.textures.at(1), {0, 0}), Rgb(0.1f, 0.2f, 0.4f));
}

TEST(TextureJson, BadReferencesAreErrorsNamingThePlace) {
  const std::string cycle = error_of(R"({"a": {"type": "scale", "a": "b"}, "b": {"type": "mix", "amount": "a"}})",
                                     R"({"type": "lambert"})");
  EXPECT_NE(cycle.find("made of itself"), std::string::npos) << cycle;
  EXPECT_NE(cycle.find("t.json"), std::string::npos) << cycle;
  const std::string missing = error_of(R"({"a": {"type": "scale", "a": "nope"}})", R"({"type": "lambert"})");
  EXPECT_NE(missing.find("/textures/a/a"), std::string::npos) << missing;
  EXPECT_NE(missing.find("no texture named 'nope'"), std::string::npos) << missing;
  const std::string map = error_of(R"({})", R"({"type": "lambert", "normal_map": "gone"})");
  EXPECT_NE(map.find("/materials/m/normal_map"), std::string::npos) << map;
  const std::string scale = error_of(R"({})", R"({"type": "lambert", "bump_scale": 2})");
  EXPECT_NE(scale.find("needs a \"bump_map\""), std::string::npos) << scale;
  // A chain of textures each made three times of the one before would make 3^30 lookups per
  // evaluation: refused at load, as is a chain too deep to parse.
  std::string dag = R"({"t0": {"type": "checkerboard"})";
  for (int i = 1; i <= 30; ++i) {
    const std::string prev = "\"t" + std::to_string(i - 1) + "\"";
    dag.append(", \"t").append(std::to_string(i)).append("\": {\"type\": \"mix\", \"a\": ").append(prev);
    dag.append(", \"b\": ").append(prev).append(", \"amount\": ").append(prev).append("}");
  }
  dag += "}";
  const std::string exploding = error_of(dag, R"({"type": "lambert", "albedo": "t30"})");
  EXPECT_NE(exploding.find("more than 64 lookups"), std::string::npos) << exploding;
  std::string chain = R"({"c0": {"type": "constant", "value": 0.5})";
  for (int i = 1; i <= 5000; ++i)
    chain.append(", \"c").append(std::to_string(i)).append("\": {\"type\": \"scale\", \"a\": \"c").append(std::to_string(i - 1)).append("\"}");
  chain += "}";
  const std::string deep = error_of(chain, R"({"type": "lambert", "albedo": "c5000"})");
  EXPECT_NE(deep.find("more than 64"), std::string::npos) << deep;
  // A model without the parameter refuses the key as before.
  const std::string ks = error_of(R"({"c": {"type": "constant", "value": 0.3}})", R"({"type": "lambert", "ks": "c"})");
  EXPECT_NE(ks.find("ks"), std::string::npos) << ks;
}

}  // namespace

namespace {

// A texture whose values overflow single precision (here a product of two large constants)
// is refused with what is wrong, not as "number null", where its mean stands in for a
// parameter that is not clamped (a Phong exponent).
TEST(TextureJson, TexturesThatOverflowAreRefusedAsNotFinite) {
  const std::string huge = R"({"big": {"type": "constant", "value": 3e38}, "s": {"type": "scale", "a": "big", "b": 10}})";
  const std::string exponent = error_of(huge, R"({"type": "phong", "kd": 0.3, "ks": 0.3, "exponent": "s"})");
  EXPECT_NE(exponent.find("t.json: /materials/m/exponent: texture 's' is not finite (its values overflow"), std::string::npos)
      << exponent;
  EXPECT_EQ(exponent.find("null"), std::string::npos) << exponent;
  // Where the mean is clamped (a colour, clamped per lookup too) the texture still loads.
  EXPECT_EQ(error_of(huge, R"({"type": "lambert", "albedo": "s"})"), "");
}

// An emission texture or a light's image whose values overflow is called not finite, not
// negative.
TEST(TextureJson, EmissionAndLightImagesThatOverflowAreCalledNotFinite) {
  const std::string huge = R"({"big": {"type": "constant", "value": 3e38}, "s": {"type": "scale", "a": "big", "b": 10}})";
  auto scene_error = [&](const std::string& rest) {
    try {
      load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, "textures": )" + huge +
                          R"(, "materials": {"m": {"type": "lambert"}}, )" + rest + "}",
                      "t.json", "");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string emission = scene_error(R"("objects": [{"shape": "quad", "material": "m", "emission": "s"}])");
  EXPECT_NE(emission.find("/objects/0/emission: an emission texture is not finite (its values overflow"), std::string::npos)
      << emission;
  const std::string light = scene_error(R"("lights": [{"type": "projector", "position": [0, 0, 4], "direction": [0, 0, -1],
                                                        "image": "s"}], "objects": [])");
  EXPECT_NE(light.find("/lights/0/image: a light's image is not finite (its values overflow"), std::string::npos) << light;
}

TEST(TextureJson, EmissionNamesATexture) {
  const Scene s = load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "textures": {"glow": {"type": "checkerboard", "color0": 0, "color1": 3}},
      "materials": {"m": {"type": "lambert"}},
      "objects": [{"shape": "quad", "material": "m", "emission": "glow"}]})", "t.json", "");
  ASSERT_EQ(s.lights.size(), 1u);
  const auto& area = std::get<AreaLight>(s.lights[0]);
  ASSERT_NE(area.texture, nullptr);
  EXPECT_EQ(area.radiance_at({0.25f, 0.25f}), Rgb(0));
  EXPECT_EQ(area.radiance_at({0.75f, 0.25f}), Rgb(3));
  EXPECT_EQ(area.mean_radiance(), Rgb(1.5f));
  const std::string missing = error_of(R"({})", R"({"type": "lambert"})");
  EXPECT_EQ(missing, "");
  try {
    load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, "materials": {"m": {"type": "lambert"}},
        "objects": [{"shape": "quad", "material": "m", "emission": "nope"}]})", "t.json", "");
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("/objects/0/emission"), std::string::npos) << e.what();
  }
}

}  // namespace
