// Every material model and preset from JSON, and the errors for bad material parameters:
// each names the file, the material (in the JSON pointer) and the key.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <variant>

#include "radiant/material/albedo_estimate.h"
#include "radiant/material/conductor_ior.h"
#include "radiant/material/fresnel.h"
#include "radiant/material/presets.h"
#include "radiant/scene/scene_error.h"
#include "radiant/import/scene_loader.h"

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
  EXPECT_FALSE(ck.beckmann);
  EXPECT_TRUE(std::get<Conductor>(load_material(R"({"type": "conductor", "preset": "gold", "roughness": 0.2, "distribution": "beckmann"})").bsdf).beckmann);
  const Material glass = load_material(R"({"type": "dielectric", "ior": 1.33})");
  EXPECT_FLOAT_EQ(std::get<Dielectric>(glass.bsdf).eta, 1.33f);
  EXPECT_TRUE(handles_both_sides(glass.bsdf));
  const auto rough = std::get<RoughDielectric>(load_material(R"({"type": "dielectric", "ior": 1.4, "roughness": 0.25})").bsdf);
  EXPECT_FLOAT_EQ(rough.eta, 1.4f);
  EXPECT_FLOAT_EQ(rough.roughness, 0.25f);
  EXPECT_TRUE(std::holds_alternative<Dielectric>(load_material(R"({"type": "dielectric", "roughness": 0})").bsdf));
  // Index-matched: light passes straight through, which only the smooth model does.
  EXPECT_TRUE(std::holds_alternative<Dielectric>(load_material(R"({"type": "dielectric", "ior": 1, "roughness": 0.3})").bsdf));
  EXPECT_FLOAT_EQ(std::get<ThinDielectric>(load_material(R"({"type": "dielectric", "ior": 1.4, "thin": true})").bsdf).eta, 1.4f);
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

// The directional albedo by its definition, the integral of f |cos| over incident directions:
// the mean of sample().value over many low-discrepancy points (delta lobes included).
Rgb estimated_albedo(const Bsdf& bsdf, Vec3 wo) {
  return std::visit([&](const auto& model) { return estimate_albedo_uncached(model, wo, 4096); }, bsdf);
}

// Twice the cosine-weighted hemispherical mean of the unpolarised Fresnel reflectance:
// 2 int_0^1 F(mu) mu dmu, the fraction of diffuse light a smooth interface reflects.
double hemispherical_fresnel(float eta) {
  const int n = 1 << 14;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double mu = (i + 0.5) / n;
    sum += double(fresnel_dielectric(float(mu), eta)) * mu;
  }
  return 2 * sum / n;
}

// The single-scattering albedo at normal incidence of a white GGX lobe of roughness alpha
// (docs/materials.md: D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2), Smith's height-correlated
// G = 1 / (1 + L(wo) + L(wi)), L(w) = (sqrt(1 + a^2 tan^2 theta) - 1) / 2, L(normal) = 0):
// with wo the normal, h lies halfway to wi, and int f cos dwi = (pi / 2) int D G sin theta_i.
// What masking loses: 0.7% at alpha 0.08, 5.2% at 0.2.
double ggx_albedo_at_normal_incidence(double alpha) {
  const int n = 1 << 14;
  const double a2 = alpha * alpha, dt = M_PI / 2 / n;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double t = (i + 0.5) * dt, hz = std::cos(t / 2), tan_t = std::tan(t);
    const double d = a2 / (M_PI * std::pow(hz * hz * (a2 - 1) + 1, 2));
    const double g = 1 / (1 + (std::sqrt(1 + a2 * tan_t * tan_t) - 1) / 2);
    sum += d * g * std::sin(t);
  }
  return M_PI / 2 * sum * dt;
}

// "model": "mitsuba" is Mitsuba's plastic (coated_plastic.h) with its own keys; rough it
// carries the transmittance table of its alpha, ior and distribution.
TEST(MaterialJson, MitsubaPlasticAndAnisotropicConductor) {
  const Material smooth = load_material(R"({"type": "plastic", "model": "mitsuba", "albedo": [0.2, 0.4, 0.6]})");
  const auto& s = std::get<CoatedPlastic>(smooth.bsdf);
  EXPECT_TRUE(s.smooth());
  EXPECT_EQ(s.diffuse, Rgb(0.2f, 0.4f, 0.6f));
  EXPECT_FLOAT_EQ(s.eta, CoatedPlastic{}.eta);
  const Material rough = load_material(R"({"type": "plastic", "model": "mitsuba", "roughness": 0.3, "ior": 1.6,
      "distribution": "beckmann", "nonlinear": true, "specular": 0.5})");
  const auto& r = std::get<CoatedPlastic>(rough.bsdf);
  ASSERT_FALSE(r.smooth());
  EXPECT_FLOAT_EQ(r.rough->alpha, 0.3f);
  EXPECT_FLOAT_EQ(r.rough->eta, 1.6f);
  EXPECT_TRUE(r.rough->beckmann);
  EXPECT_TRUE(r.nonlinear);
  EXPECT_EQ(r.specular_reflectance, Rgb(0.5f));
  EXPECT_TRUE(std::holds_alternative<Plastic>(load_material(R"({"type": "plastic", "model": "radiant"})").bsdf));
  const Material metal = load_material(R"({"type": "conductor", "preset": "gold", "roughness": 0.1, "roughness_v": 0.3})");
  const auto& c = std::get<Conductor>(metal.bsdf);
  EXPECT_FLOAT_EQ(c.roughness, 0.1f);
  EXPECT_FLOAT_EQ(c.roughness_v, 0.3f);
  EXPECT_TRUE(c.anisotropic());
  EXPECT_FALSE(std::get<Conductor>(load_material(R"({"type": "conductor", "preset": "gold"})").bsdf).anisotropic());
}

TEST(MaterialJson, PrincipledAndItsThinSheet) {
  const Material m = load_material(R"({"type": "principled", "base_color": [0.9, 0.5, 0.1], "roughness": 0.2,
      "metallic": 1, "anisotropic": 0.5, "clearcoat": 0.3, "specular": 1})");
  const auto& p = std::get<Principled>(m.bsdf);
  EXPECT_EQ(p.base_color, Rgb(0.9f, 0.5f, 0.1f));
  EXPECT_FLOAT_EQ(p.metallic, 1);
  EXPECT_FLOAT_EQ(p.anisotropy, 0.5f);
  EXPECT_FLOAT_EQ(p.clearcoat, 0.3f);
  EXPECT_NEAR(p.eta, principled_eta_from_specular(1), 1e-6f);
  EXPECT_TRUE(p.anisotropic());
  const Material thin = load_material(R"({"type": "principled", "thin": true, "spec_trans": 1, "ior": 1, "diff_trans": 2})");
  const auto& t = std::get<PrincipledThin>(thin.bsdf);
  EXPECT_FLOAT_EQ(t.eta, 1.001f);  // an index-matched sheet cannot refract: Mitsuba's nudge
  EXPECT_FLOAT_EQ(t.diff_trans, 2);
  EXPECT_NE(error_of(R"({"type": "principled", "thin": true, "metallic": 1})").find("unknown key"), std::string::npos);
  EXPECT_NE(error_of(R"({"type": "principled", "ior": 1.4, "specular": 0.5})").find("not both"), std::string::npos);
}

// "mix" and "two_sided" name other materials of the file, in any order; cycles are errors.
TEST(MaterialJson, MixAndTwoSidedNameTheirParts) {
  const std::string text = R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "materials": {"blend": {"type": "mix", "materials": ["red", "gold"], "weight": 0.25},
                    "red": {"type": "lambert", "albedo": [0.8, 0.1, 0.1]}, "gold": {"type": "preset", "name": "gold"},
                    "card": {"type": "two_sided", "front": "red", "back": "blend"}},
      "objects": [{"shape": "quad", "material": "blend"}, {"shape": "quad", "material": "card"}]})";
  const Scene s = load_scene_json(text, "m.json", "");
  const Material& blend = s.materials.at(s.meshes.at(0).face_material[0]);
  ASSERT_EQ(blend.parts.kind, MaterialParts::Kind::kBlend);
  EXPECT_EQ(s.materials.at(std::size_t(blend.parts.a)).name, "red");
  EXPECT_EQ(s.materials.at(std::size_t(blend.parts.b)).name, "gold");
  EXPECT_FLOAT_EQ(blend.parts.weight, 0.25f);
  const Material& card = s.materials.at(s.meshes.at(1).face_material[0]);
  ASSERT_EQ(card.parts.kind, MaterialParts::Kind::kSides);
  EXPECT_EQ(s.materials.at(std::size_t(card.parts.b)).name, "blend");
  auto error = [](const std::string& materials) {
    try {
      load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}, "materials": )" + materials +
                          R"(, "objects": [{"shape": "quad", "material": "a"}]})",
                      "m.json", "");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(R"({"a": {"type": "mix", "materials": ["a", "b"]}, "b": {"type": "lambert"}})").find("contains itself"),
            std::string::npos);
  EXPECT_NE(error(R"({"a": {"type": "mix", "materials": ["b", "nope"]}, "b": {"type": "lambert"}})").find("no material named 'nope'"),
            std::string::npos);
  EXPECT_NE(error(R"({"a": {"type": "mix", "materials": ["a"]}})").find("m.json: /materials/a/materials"), std::string::npos);
}

// pbrt-v4's layered models: plastic "model": "pbrt", and a conductor's "coating".
TEST(MaterialJson, LayeredModels) {
  const Material d = load_material(R"({"type": "plastic", "model": "pbrt", "albedo": [0.1, 0.5, 0.2], "roughness": 0.1,
      "ior": 1.4, "thickness": 0.3, "medium_albedo": 0.5, "g": -0.2, "max_depth": 20, "samples": 3})");
  const auto& c = std::get<CoatedDiffuse>(d.bsdf);
  EXPECT_EQ(c.reflectance, Rgb(0.1f, 0.5f, 0.2f));
  EXPECT_FLOAT_EQ(c.roughness, 0.1f);
  EXPECT_FLOAT_EQ(c.eta, 1.4f);
  EXPECT_FLOAT_EQ(c.thickness, 0.3f);
  EXPECT_EQ(c.medium_albedo, Rgb(0.5f));
  EXPECT_FLOAT_EQ(c.g, -0.2f);
  EXPECT_EQ(c.max_depth, 20);
  EXPECT_EQ(c.samples, 3);
  const Material m = load_material(R"({"type": "conductor", "preset": "copper", "roughness": 0.2,
      "coating": {"ior": 1.6, "roughness": 0.05}})");
  const auto& k = std::get<CoatedConductor>(m.bsdf);
  EXPECT_EQ(k.conductor.k, kConductorIors[1].k);
  EXPECT_FLOAT_EQ(k.conductor.roughness, 0.2f);
  EXPECT_FLOAT_EQ(k.interface_eta, 1.6f);
  EXPECT_FLOAT_EQ(k.interface_roughness, 0.05f);
  EXPECT_FLOAT_EQ(k.thickness, 0.01f);
  EXPECT_NE(error_of(R"({"type": "plastic", "model": "pbrt", "thickness": 0})").find("must be > 0"), std::string::npos);
  EXPECT_NE(error_of(R"({"type": "conductor", "preset": "gold", "coating": {"eta": 1.5}})").find("unknown key"), std::string::npos);
}

TEST(MaterialJson, EveryPresetLoadsAsTheLibraryDefinesIt) {
  // Each preset's albedo at normal incidence from what docs/materials.md says it is:
  struct Expected {
    std::string_view name;
    Rgb albedo;
    float tolerance;
  };
  const float r0 = (1.5f - 1) * (1.5f - 1) / ((1.5f + 1) * (1.5f + 1));  // IOR 1.5 at normal incidence: 0.04
  const float sigma = radians(20), on_a = 1 - 0.5f * sigma * sigma / (sigma * sigma + 0.33f);
  const auto fresnel_mean = float(hemispherical_fresnel(1.5f));  // ~0.092
  auto ggx = [](double alpha) { return float(ggx_albedo_at_normal_incidence(alpha)); };
  // The estimates sum 4096 floats: up to 4096 * 2^-24 = 2.4e-4 relative error from rounding
  // alone, the tolerance where each sample carries exactly the albedo.
  const Expected expected[] = {
      // Reflectance 0.9 and Lambert 0.9: every sample carries exactly that.
      {"mirror", Rgb(0.9f), 2.5e-4f},
      {"styrofoam", Rgb(0.9f), 2.5e-4f},
      // Oren-Nayar seen from the normal: beta = min(theta_i, theta_o) = 0 drops the B term, so
      // f = rho A / pi and the albedo is rho A, A = 1 - 0.5 s^2 / (s^2 + 0.33) = 0.865 at 20 degrees.
      {"construction_paper", Rgb(0.60f, 0.10f, 0.08f) * on_a, 2.5e-4f},
      // The coating (GGX, roughness 0.08) reflects R0 less what masking loses, the body gets
      // rho (1 - R0) in and (1 - F_mean) of it out. F(wo.h) ~ R0 across so narrow a lobe.
      {"plastic", Rgb(0.05f, 0.15f, 0.55f) * ((1 - r0) * (1 - fresnel_mean)) + Rgb(r0 * ggx(0.08)), 2e-3f},
      // Metals: the table's R at normal incidence (to 3 decimals) times the GGX lobe's
      // single-scattering albedo at the preset's roughness; F(wo.h) differs from F(1) by < 0.1%
      // over lobes this narrow, the estimate (importance sampled, smooth) by less than 1e-3.
      {"gold", Rgb(0.967f, 0.802f, 0.324f) * ggx(0.2), 3e-3f},
      {"copper", Rgb(0.952f, 0.620f, 0.511f) * ggx(0.15), 3e-3f},
      {"silver", Rgb(0.975f, 0.958f, 0.906f) * ggx(0.06), 3e-3f},
      {"aluminium", Rgb(0.928f, 0.918f, 0.919f) * ggx(0.2), 3e-3f},
      // Smooth glass from outside: reflected R0, refracted 1 - R0 carried as radiance, / eta^2.
      // The estimate picks reflection for a fraction ~R0 of 4096 base-3 points: within 1e-3.
      {"glass", Rgb(r0 + (1 - r0) / (1.5f * 1.5f)), 1e-3f},
  };
  ASSERT_EQ(std::size(expected), material_preset_names().size());
  const Vec3 normal{0, 0, 1};
  for (std::string_view name : material_preset_names()) {
    const Material m = load_material(R"({"type": "preset", "name": ")" + std::string(name) + R"("})");
    EXPECT_EQ(m.bsdf.index(), material_preset(name)->index()) << name;
    const auto e = std::find_if(std::begin(expected), std::end(expected), [&](const Expected& x) { return x.name == name; });
    ASSERT_NE(e, std::end(expected)) << name << " has no documented albedo here";
    const Rgb estimate = estimated_albedo(m.bsdf, normal), reported = albedo(m.bsdf, normal);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(estimate[c], e->albedo[c], e->tolerance) << name << " channel " << c;
      // And what the renderers use (closed form or the 256-point estimate) agrees with it.
      EXPECT_NEAR(reported[c], estimate[c], std::max(e->tolerance, 5e-3f)) << name << " channel " << c;
    }
  }
  EXPECT_TRUE(std::holds_alternative<Mirror>(*material_preset("mirror")));
  EXPECT_TRUE(std::holds_alternative<Conductor>(*material_preset("gold")));
  EXPECT_TRUE(std::holds_alternative<Plastic>(*material_preset("plastic")));
  EXPECT_FALSE(material_preset("unobtainium"));
}

// A mistyped key names every key the model reads, its own and the surface detail keys that
// every model takes (a user who mistypes "opacity" must not be told there is none).
TEST(MaterialJson, AnUnknownKeyListsEveryKeyTheModelReads) {
  for (const char* type : {"lambert", "phong", "blinn", "mirror", "glossy", "plastic", "conductor", "dielectric",
                           "oren_nayar", "lunar", "preset"}) {
    std::string json = std::string(R"({"type": ")") + type + R"(", "opactiy": "t")";
    if (std::string(type) == "conductor") json += R"(, "preset": "gold")";
    if (std::string(type) == "preset") json += R"(, "name": "gold")";
    const std::string message = error_of(json + "}");
    EXPECT_NE(message.find("/materials/m/opactiy: unknown key"), std::string::npos) << type << ": " << message;
    for (const char* key : {"normal_map", "bump_map", "bump_scale", "opacity", "vertex_colors"})
      EXPECT_NE(message.find(key), std::string::npos) << type << " lists no " << key << ": " << message;
  }
  // And those keys are read: a lambert with an opacity and vertex colours loads.
  const Scene s = load_scene_json(R"({"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]},
      "textures": {"t": {"type": "constant", "value": 0.5}},
      "materials": {"m": {"type": "lambert", "opacity": "t", "vertex_colors": true}},
      "objects": [{"shape": "quad", "material": "m"}]})", "m.json", "");
  EXPECT_GE(s.materials.at(0).maps.opacity, 0);
  EXPECT_TRUE(s.materials.at(0).maps.vertex_colors);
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
        BadMaterial{R"({"type": "dielectric", "thin": true, "roughness": 0.2})", "/materials/m/roughness", "a thin sheet is smooth"},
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
        BadMaterial{R"({"type": "plastic", "nonlinear": true})", "/materials/m/nonlinear", "unknown key"},
        BadMaterial{R"({"type": "plastic", "model": "mitsuba", "ior": 1})", "/materials/m/ior", "must differ from 1"},
        BadMaterial{R"({"type": "plastic", "model": "cycles"})", "/materials/m/model", "unknown value \"cycles\""},
        BadMaterial{R"({"type": "conductor", "preset": "gold", "roughness_v": 2})", "/materials/m/roughness_v", "must be in [0, 1]"},
        BadMaterial{R"({"type": "velvet"})", "/materials/m/type", "unknown value \"velvet\""}));

}  // namespace
