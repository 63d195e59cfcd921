// Every material model and preset from JSON, and the errors for bad material parameters:
// each names the file, the material (in the JSON pointer) and the key.

#include <gtest/gtest.h>

#include <string>

#include "radiant/material/conductor_ior.h"
#include "radiant/material/presets.h"
#include "radiant/scene/scene_error.h"
#include "radiant/scene/scene_loader.h"

using namespace radiant;

namespace {

// The material `m` of a one-object scene whose only material is {"m": <json>}.
Material load_material(const std::string& json) {
  const std::string text = R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"m": )" + json + R"(}, "objects": [{"shape": "quad", "material": "m"}]})";
  const Scene s = load_scene_json(text, "m.json", "");
  return s.materials.at(0);
}

std::string error_of(const std::string& json) {
  try {
    load_material(json);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(MaterialJson, EveryModelLoadsWithItsParameters) {
  EXPECT_EQ(std::get<Mirror>(load_material(R"({"type": "mirror", "reflectance": 0.8})").bsdf).reflectance, Rgb(0.8f));
  const auto g = std::get<Glossy>(load_material(R"({"type": "glossy", "reflectance": [1, 0.9, 0.8], "roughness": 0.05})").bsdf);
  EXPECT_EQ(g.reflectance, Rgb(1, 0.9f, 0.8f));
  EXPECT_FLOAT_EQ(g.roughness, 0.05f);
  const auto p = std::get<Plastic>(load_material(R"({"type": "plastic", "albedo": [0.1, 0.2, 0.7], "roughness": 0.1, "ior": 1.4})").bsdf);
  EXPECT_EQ(p.diffuse, Rgb(0.1f, 0.2f, 0.7f));
  EXPECT_FLOAT_EQ(p.roughness, 0.1f);
  EXPECT_FLOAT_EQ(p.eta, 1.4f);
  const auto c = std::get<Conductor>(load_material(R"({"type": "conductor", "preset": "copper", "roughness": 0.2})").bsdf);
  EXPECT_EQ(c.eta, find_conductor_ior("copper")->eta);
  EXPECT_EQ(c.k, find_conductor_ior("copper")->k);
  EXPECT_FLOAT_EQ(c.roughness, 0.2f);
  const auto ck = std::get<Conductor>(load_material(R"({"type": "conductor", "eta": [0.2, 0.9, 1.1], "k": 3})").bsdf);
  EXPECT_EQ(ck.k, Rgb(3));
  EXPECT_TRUE(ck.smooth());
  const Material glass = load_material(R"({"type": "dielectric", "ior": 1.33})");
  EXPECT_FLOAT_EQ(std::get<Dielectric>(glass.bsdf).eta, 1.33f);
  EXPECT_TRUE(handles_both_sides(glass.bsdf));
  const auto on = std::get<OrenNayar>(load_material(R"({"type": "oren_nayar", "albedo": 0.7, "sigma": 20})").bsdf);
  EXPECT_NEAR(on.sigma, 0.349066f, 1e-6f);  // degrees in the file, radians inside
  const auto ls = std::get<Lunar>(load_material(R"({"type": "lunar", "albedo": 0.9})").bsdf);
  EXPECT_FALSE(ls.hapke);
  const auto h = std::get<Lunar>(load_material(
      R"({"type": "lunar", "model": "hapke", "albedo": 0.5, "opposition_amplitude": 0.8, "opposition_width": 0.1})").bsdf);
  EXPECT_TRUE(h.hapke);
  EXPECT_FLOAT_EQ(h.opposition_amplitude, 0.8f);
  EXPECT_FLOAT_EQ(h.opposition_width, 0.1f);
  EXPECT_TRUE(std::holds_alternative<Blinn>(load_material(R"({"type": "blinn", "kd": 0.3, "ks": 0.3})").bsdf));
}

TEST(MaterialJson, EveryPresetLoadsAsTheLibraryDefinesIt) {
  for (std::string_view name : material_preset_names()) {
    const Material m = load_material(R"({"type": "preset", "name": ")" + std::string(name) + R"("})");
    EXPECT_EQ(m.bsdf.index(), material_preset(name)->index()) << name;
    EXPECT_GT(albedo(m.bsdf, {0, 0, 1}).max_component(), 0.1f) << name;
  }
  EXPECT_TRUE(std::holds_alternative<Mirror>(*material_preset("mirror")));
  EXPECT_TRUE(std::holds_alternative<Conductor>(*material_preset("gold")));
  EXPECT_TRUE(std::holds_alternative<Plastic>(*material_preset("plastic")));
  EXPECT_FALSE(material_preset("unobtainium"));
}

struct BadMaterial {
  const char* json;
  const char* place;  // the JSON pointer the message must name
  const char* what;
};

class MaterialJsonErrors : public ::testing::TestWithParam<BadMaterial> {};

TEST_P(MaterialJsonErrors, NameTheMaterialAndTheKey) {
  const BadMaterial& c = GetParam();
  const std::string message = error_of(c.json);
  EXPECT_EQ(message.rfind(std::string("m.json: ") + c.place + ": ", 0), 0u) << message;
  EXPECT_NE(message.find(c.what), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    All, MaterialJsonErrors,
    ::testing::Values(
        BadMaterial{R"({"type": "glossy", "roughnes": 0.1})", "/materials/m/roughnes", "unknown key"},
        BadMaterial{R"({"type": "mirror", "albedo": 0.5})", "/materials/m/albedo", "unknown key"},
        BadMaterial{R"({"type": "dielectric", "two_sided": true})", "/materials/m/two_sided", "unknown key"},
        BadMaterial{R"({"type": "lambert", "albedo": 1.2})", "/materials/m/albedo", "must be in [0, 1]"},
        BadMaterial{R"({"type": "plastic", "albedo": [0.5, 1.01, 0.5]})", "/materials/m/albedo/1", "must be in [0, 1]"},
        BadMaterial{R"({"type": "glossy", "roughness": -0.1})", "/materials/m/roughness", "must be in [0, 1]"},
        BadMaterial{R"({"type": "conductor", "preset": "gold", "roughness": -1})", "/materials/m/roughness", "must be in [0, 1]"},
        BadMaterial{R"({"type": "dielectric", "ior": 0})", "/materials/m/ior", "must be > 0"},
        BadMaterial{R"({"type": "plastic", "ior": -1.5})", "/materials/m/ior", "must be > 0"},
        BadMaterial{R"({"type": "conductor", "eta": [0, 1, 1], "k": 2})", "/materials/m/eta/0", "must be > 0"},
        BadMaterial{R"({"type": "conductor", "eta": 1, "k": -2})", "/materials/m/k", "must be >= 0"},
        BadMaterial{R"({"type": "conductor", "eta": 1})", "/materials/m/k", "missing required key"},
        BadMaterial{R"({"type": "conductor", "preset": "gold", "k": 2})", "/materials/m", "not both"},
        BadMaterial{R"({"type": "conductor", "preset": "brass"})", "/materials/m/preset", "unknown value \"brass\""},
        BadMaterial{R"({"type": "phong", "kd": 0.6, "ks": 0.5})", "/materials/m", "exceeds 1"},
        BadMaterial{R"({"type": "blinn", "kd": [0.5, 0.9, 0.5], "ks": 0.2})", "/materials/m", "channel g"},
        BadMaterial{R"({"type": "oren_nayar", "sigma": 95})", "/materials/m/sigma", "must be in [0, 90]"},
        BadMaterial{R"({"type": "lunar", "opposition_width": 0.1})", "/materials/m/opposition_width", "only the \"hapke\""},
        BadMaterial{R"({"type": "lunar", "model": "hapke", "opposition_width": 0})", "/materials/m/opposition_width", "must be > 0"},
        BadMaterial{R"({"type": "preset", "name": "unobtainium"})", "/materials/m/name", "unknown preset \"unobtainium\""},
        BadMaterial{R"({"type": "preset"})", "/materials/m/name", "missing required key"},
        BadMaterial{R"({"type": "preset", "name": "gold", "roughness": 0.1})", "/materials/m/roughness", "unknown key"},
        BadMaterial{R"({"type": "velvet"})", "/materials/m/type", "unknown value \"velvet\""}));

}  // namespace
