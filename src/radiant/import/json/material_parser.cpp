// The "materials" section: name -> {"type": MODEL, parameters...}, or {"type": "preset",
// "name": PRESET}. Every model's keys and ranges are in docs/scene-format.md and
// docs/materials.md; an unknown key or an out-of-range value fails naming the material.

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "radiant/material/conductor_ior.h"
#include "radiant/material/material_choice.h"
#include "radiant/material/presets.h"
#include "radiant/import/json/scene_parsers.h"

namespace radiant {

namespace {

constexpr Bounds kSigmaDegrees{0, 90, false, false};

// Surface detail, for every model: the values name textures (bump_scale is a number,
// vertex_colors a boolean: the main colour comes from the mesh's vertex colours).
constexpr const char* kDetailKeys[] = {"normal_map", "bump_map", "bump_scale", "opacity", "vertex_colors"};

// A model's keys and the detail keys: an unknown key's error lists every key that is read.
void allow_keys(const JsonNode& node, std::vector<std::string_view> keys) {
  keys.insert(keys.end(), std::begin(kDetailKeys), std::end(kDetailKeys));
  node.allow_only(keys);
}

Lambert parse_lambert(const JsonNode& node) {
  allow_keys(node, {"type", "albedo", "two_sided"});
  return Lambert{node.rgb_or("albedo", Lambert{}.reflectance, kUnitInterval)};
}

// kd + ks above 1 would reflect more energy than arrives. The slack absorbs decimal rounding
// (0.7 + 0.3 need not be exactly 1 in float).
void check_energy(const JsonNode& node, Rgb kd, Rgb ks) {
  constexpr float kSlack = 1e-6f;
  for (int c = 0; c < 3; ++c)
    if (kd[c] + ks[c] > 1 + kSlack)
      node.fail("kd + ks = " + format_number(kd[c] + ks[c]) + " in channel " + "rgb"[c] +
                " exceeds 1 (the material would create energy)");
}

// "phong" with "lobe": "blinn" is the older spelling of "blinn".
Bsdf parse_phong_or_blinn(const JsonNode& node, bool blinn) {
  allow_keys(node, {"type", "kd", "ks", "exponent", "lobe", "two_sided"});
  if (const auto lobe = node.find("lobe")) blinn = lobe->choice({"phong", "blinn"}) == 1;
  const Rgb kd = node.rgb_or("kd", Rgb(0.5f), kUnitInterval);
  const Rgb ks = node.rgb_or("ks", Rgb(0.5f), kUnitInterval);
  const float exponent = node.number_or("exponent", 32, kNonNegative);
  check_energy(node, kd, ks);
  if (blinn) return Blinn{kd, ks, exponent};
  return Phong{kd, ks, exponent};
}

Mirror parse_mirror(const JsonNode& node) {
  allow_keys(node, {"type", "reflectance", "two_sided"});
  return Mirror{node.rgb_or("reflectance", Mirror{}.reflectance, kUnitInterval)};
}

Glossy parse_glossy(const JsonNode& node) {
  allow_keys(node, {"type", "reflectance", "roughness", "two_sided"});
  const Glossy d;
  return Glossy{node.rgb_or("reflectance", d.reflectance, kUnitInterval),
                node.number_or("roughness", d.roughness, kUnitInterval)};
}

// "model": "radiant" (the default, plastic.h) or "mitsuba" (Mitsuba 3's plastic and
// roughplastic, coated_plastic.h: brighter when smooth, darker when rough, and with
// "nonlinear", "distribution" and a "specular" tint).
// pbrt-v4's layer between coat and base (layered.h): "thickness" (0.01 mean free paths),
// "medium_albedo" (0: absorbing), "g" (0), "max_depth" (10) and "samples" (1) of the walks.
template <class Coated>
void parse_layer(const JsonNode& node, Coated& c) {
  c.thickness = node.number_or("thickness", c.thickness, {0, std::numeric_limits<float>::infinity(), true, false});
  c.medium_albedo = node.rgb_or("medium_albedo", c.medium_albedo, kUnitInterval);
  c.g = node.number_or("g", c.g, {-1, 1, false, false});
  if (node.has("max_depth")) c.max_depth = static_cast<std::uint8_t>(node.at("max_depth").integer(1, 255));
  if (node.has("samples")) c.samples = static_cast<std::uint8_t>(node.at("samples").integer(1, 255));
}
constexpr std::string_view kLayerKeys[] = {"thickness", "medium_albedo", "g", "max_depth", "samples"};

Bsdf parse_plastic(const JsonNode& node) {
  const std::size_t model = node.has("model") ? node.at("model").choice({"radiant", "mitsuba", "pbrt"}) : 0;
  const bool mitsuba = model == 1;
  if (model == 2) {  // pbrt-v4's coateddiffuse: every bounce between coat and body kept
    std::vector<std::string_view> keys = {"type", "model", "albedo", "roughness", "ior", "two_sided"};
    keys.insert(keys.end(), std::begin(kLayerKeys), std::end(kLayerKeys));
    allow_keys(node, keys);
    CoatedDiffuse c;
    c.reflectance = node.rgb_or("albedo", c.reflectance, kUnitInterval);
    c.roughness = node.number_or("roughness", 0, kUnitInterval);
    c.eta = node.number_or("ior", c.eta, kPositive);
    parse_layer(node, c);
    return c;
  }
  if (!mitsuba) {
    allow_keys(node, {"type", "model", "albedo", "roughness", "ior", "two_sided"});
    const Plastic d;
    return Plastic{node.rgb_or("albedo", d.diffuse, kUnitInterval), node.number_or("roughness", d.roughness, kUnitInterval),
                   node.number_or("ior", d.eta, kPositive)};
  }
  allow_keys(node, {"type", "model", "albedo", "roughness", "ior", "nonlinear", "distribution", "specular", "two_sided"});
  const CoatedPlastic d;
  const Rgb diffuse = node.rgb_or("albedo", d.diffuse, kUnitInterval);
  const float roughness = node.number_or("roughness", 0, kUnitInterval);
  const float eta = node.number_or("ior", d.eta, kPositive);
  if (eta == 1) node.at("ior").fail("the coating's ior must differ from 1");
  const bool nonlinear = node.boolean_or("nonlinear", false);
  const bool beckmann = node.has("distribution") && node.at("distribution").choice({"ggx", "beckmann"}) == 1;
  const Rgb specular = node.rgb_or("specular", Rgb(1), kUnitInterval);
  if (roughness <= 0) return mitsuba_plastic(diffuse, eta, nonlinear, specular);
  return mitsuba_rough_plastic(diffuse, std::max(roughness, kMinAlpha), eta, beckmann, nonlinear, specular);
}

// Either a named metal ("preset") or an explicit complex IOR ("eta" and "k"), not both.
Conductor parse_conductor(const JsonNode& node) {
  allow_keys(node, {"type", "preset", "eta", "k", "roughness", "roughness_v", "distribution", "coating", "two_sided"});
  Conductor c;
  if (const auto preset = node.find("preset")) {
    if (node.has("eta") || node.has("k")) node.fail("give either \"preset\" or \"eta\" and \"k\", not both");
    const ConductorIor ior = kConductorIors[preset->choice({"gold", "copper", "silver", "aluminium"})];
    c.eta = ior.eta;
    c.k = ior.k;
  } else {
    c.eta = node.at("eta").rgb(kPositive);
    c.k = node.at("k").rgb(kNonNegative);
  }
  c.roughness = node.number_or("roughness", c.roughness, kUnitInterval);
  // Anisotropic: "roughness" is then the alpha along the surface's u direction (dpdu).
  if (node.has("roughness_v")) c.roughness_v = node.number_or("roughness_v", 0, kUnitInterval);
  if (const auto d = node.find("distribution")) c.beckmann = d->choice({"ggx", "beckmann"}) == 1;
  return c;
}

// Glass tells its two sides apart itself, so "two_sided" means nothing here and is refused.
// Smooth glass, rough glass (GGX) when "roughness" is above 0, or a thin sheet ("thin").
Bsdf parse_dielectric(const JsonNode& node) {
  allow_keys(node, {"type", "ior", "roughness", "roughness_v", "thin"});
  const float eta = node.number_or("ior", Dielectric{}.eta, kPositive);
  const float roughness = node.number_or("roughness", 0, kUnitInterval);
  if (node.boolean_or("thin", false)) {
    if (roughness > 0) node.at("roughness").fail("a thin sheet is smooth: give roughness 0 or no thin");
    return ThinDielectric{eta};
  }
  Bsdf b = glass(eta, roughness);
  // Anisotropic, as a conductor's: "roughness" along the surface's u, "roughness_v" along v.
  if (auto* rough = std::get_if<RoughDielectric>(&b); rough && node.has("roughness_v"))
    rough->roughness_v = std::max(node.number_or("roughness_v", 0, kUnitInterval), kMinAlpha);
  return b;
}

// Mitsuba 3's principled BSDF (Disney 2012/2015), or with "thin" its principledthin. The
// IOR comes from "ior" or from "specular" (F0 = 0.08 specular), not both.
Bsdf parse_principled(const JsonNode& node) {
  const bool thin = node.boolean_or("thin", false);
  std::vector<std::string_view> keys = {"type", "thin", "base_color", "roughness", "anisotropic", "spec_trans",
                                        "ior", "spec_tint", "sheen", "sheen_tint", "flatness", "two_sided"};
  if (thin) keys.push_back("diff_trans");
  else keys.insert(keys.end(), {"metallic", "specular", "clearcoat", "clearcoat_gloss"});
  allow_keys(node, keys);
  auto unit = [&](const char* key, float fallback) { return node.number_or(key, fallback, kUnitInterval); };
  if (node.has("ior") && node.has("specular")) node.fail("give either \"ior\" or \"specular\", not both");
  float eta = node.number_or("ior", 1.5f, kPositive);
  if (node.has("specular")) eta = principled_eta_from_specular(unit("specular", 0.5f));
  const float spec_trans = unit("spec_trans", 0);
  if (spec_trans > 0 && eta == 1) eta = 1.001f;  // as Mitsuba: an index-matched boundary cannot refract
  const Rgb base = node.rgb_or("base_color", Rgb(0.5f), kUnitInterval);
  const float roughness = unit("roughness", 0.5f), anisotropic = unit("anisotropic", 0);
  const float spec_tint = unit("spec_tint", 0), sheen = unit("sheen", 0), sheen_tint = unit("sheen_tint", 0);
  const float flatness = unit("flatness", 0);
  if (thin) {
    return PrincipledThin{base, roughness, anisotropic, spec_trans, eta, spec_tint, sheen, sheen_tint, flatness,
                          node.number_or("diff_trans", 0, {0, 2, false, false})};
  }
  return Principled{base, roughness, anisotropic, unit("metallic", 0), spec_trans, eta, spec_tint, sheen, sheen_tint,
                    unit("clearcoat", 0), unit("clearcoat_gloss", 0), flatness};
}

OrenNayar parse_oren_nayar(const JsonNode& node) {
  allow_keys(node, {"type", "albedo", "sigma", "two_sided"});
  const OrenNayar d;
  return OrenNayar{node.rgb_or("albedo", d.reflectance, kUnitInterval),
                   radians(node.number_or("sigma", 20, kSigmaDegrees))};
}

Lunar parse_lunar(const JsonNode& node) {
  allow_keys(node, {"type", "albedo", "model", "opposition_amplitude", "opposition_width", "two_sided"});
  Lunar l;
  l.single_scattering_albedo = node.rgb_or("albedo", l.single_scattering_albedo, kUnitInterval);
  if (const auto model = node.find("model")) l.hapke = model->choice({"lommel_seeliger", "hapke"}) == 1;
  if (!l.hapke) {
    for (const char* key : {"opposition_amplitude", "opposition_width"})
      if (const auto k = node.find(key)) k->fail("only the \"hapke\" model has an opposition surge");
    return l;
  }
  l.opposition_amplitude = node.number_or("opposition_amplitude", l.opposition_amplitude, kNonNegative);
  l.opposition_width = node.number_or("opposition_width", l.opposition_width, kPositive);
  return l;
}

Bsdf parse_preset(const JsonNode& node) {
  allow_keys(node, {"type", "name", "two_sided"});
  const JsonNode name = node.at("name");
  if (const auto bsdf = material_preset(name.string())) return *bsdf;
  std::string list;
  for (std::string_view n : material_preset_names()) list += (list.empty() ? "" : ", ") + std::string(n);
  name.fail("unknown preset \"" + name.string() + "\" (expected one of: " + list + ")");
}

Bsdf parse_bsdf(const JsonNode& m) {
  switch (m.at("type").choice({"lambert", "phong", "blinn", "mirror", "glossy", "plastic", "conductor",
                               "dielectric", "oren_nayar", "lunar", "principled", "preset", "mix", "two_sided"})) {
    case 0: return parse_lambert(m);
    case 1: return parse_phong_or_blinn(m, false);
    case 2: return parse_phong_or_blinn(m, true);
    case 3: return parse_mirror(m);
    case 4: return parse_glossy(m);
    case 5: return parse_plastic(m);
    case 6: {
      const Conductor metal = parse_conductor(m);
      const auto coat = m.find("coating");
      if (!coat) return metal;
      // pbrt-v4's coatedconductor: a dielectric coat over the metal, with a layer between.
      coat->expect_object();
      std::vector<std::string_view> keys = {"ior", "roughness"};
      keys.insert(keys.end(), std::begin(kLayerKeys), std::end(kLayerKeys));
      coat->allow_only(keys);
      CoatedConductor c;
      c.conductor = metal;
      c.interface_eta = coat->number_or("ior", c.interface_eta, kPositive);
      c.interface_roughness = coat->number_or("roughness", 0, kUnitInterval);
      parse_layer(*coat, c);
      return c;
    }
    case 7: return parse_dielectric(m);
    case 8: return parse_oren_nayar(m);
    case 9: return parse_lunar(m);
    case 10: return parse_principled(m);
    default: return parse_preset(m);
  }
}

}  // namespace

namespace {

// The keys whose value may name a texture instead (textured_bsdf.h), for the model `type`.
struct TexturedKey {
  const char* key;
  int TextureSlots::*slot;
  bool colour;  // else a number, given by the texture's mean channel
};
std::vector<TexturedKey> textured_keys(const std::string& type) {
  std::vector<TexturedKey> keys;
  if (type == "lambert" || type == "plastic" || type == "oren_nayar" || type == "lunar")
    keys.push_back({"albedo", &TextureSlots::reflectance, true});
  if (type == "phong" || type == "blinn") {
    keys.push_back({"kd", &TextureSlots::reflectance, true});
    keys.push_back({"ks", &TextureSlots::specular, true});
    keys.push_back({"exponent", &TextureSlots::exponent, false});
  }
  if (type == "mirror" || type == "glossy") keys.push_back({"reflectance", &TextureSlots::reflectance, true});
  if (type == "glossy" || type == "plastic" || type == "conductor" || type == "principled")
    keys.push_back({"roughness", &TextureSlots::roughness, false});
  if (type == "principled") {
    keys.push_back({"base_color", &TextureSlots::reflectance, true});
    keys.push_back({"metallic", &TextureSlots::metallic, false});
  }
  return keys;
}


std::uint32_t texture_named(const JsonNode& ref, const TextureIndex& textures) {
  const auto t = textures.find(ref.string());
  if (t == textures.end()) ref.fail("no texture named '" + ref.string() + "' in \"textures\"");
  return t->second;
}

void parse_detail(const JsonNode& m, TextureSlots& maps, const TextureIndex& textures) {
  if (const auto n = m.find("normal_map")) maps.normal = int(texture_named(*n, textures));
  if (const auto b = m.find("bump_map")) maps.bump = int(texture_named(*b, textures));
  if (const auto scale = m.find("bump_scale")) {
    if (maps.bump < 0) scale->fail("\"bump_scale\" needs a \"bump_map\"");
    maps.bump_scale = scale->number({-1e6, 1e6, false, false});
  }
  if (const auto o = m.find("opacity")) maps.opacity = int(texture_named(*o, textures));
  maps.vertex_colors = m.boolean_or("vertex_colors", false);
}

}  // namespace

namespace {

// "mix": {"materials": [a, b], "weight": w or a texture name} (b's weight, 0.5), and
// "two_sided": {"front": a, "back": b}, naming materials of the same file in any order.
// `first`: the index the file's first material gets.
MaterialParts parse_parts(const JsonNode& m, const std::string& type, const JsonNode& all, std::size_t first,
                          const TextureIndex& textures) {
  auto index_of = [&](const JsonNode& ref) {
    std::size_t i = first;
    for (const auto& [other, unused] : all.members()) {
      if (other == ref.string()) return int(i);
      ++i;
    }
    ref.fail("no material named '" + ref.string() + "' in \"materials\"");
  };
  MaterialParts p;
  if (type == "two_sided") {
    allow_keys(m, {"type", "front", "back"});
    p.kind = MaterialParts::Kind::kSides;
    p.a = index_of(m.at("front"));
    p.b = index_of(m.at("back"));
    return p;
  }
  allow_keys(m, {"type", "materials", "weight"});
  const std::vector<JsonNode> parts = m.at("materials").elements(2);
  p.kind = MaterialParts::Kind::kBlend;
  p.a = index_of(parts[0]);
  p.b = index_of(parts[1]);
  if (m.has("weight") && m.at("weight").json().is_string()) p.weight_texture = int(texture_named(m.at("weight"), textures));
  else p.weight = m.number_or("weight", 0.5f, kUnitInterval);
  return p;
}

}  // namespace

MaterialIndex parse_materials(const JsonNode& node, std::vector<Material>& out, const TextureIndex& textures,
                              const std::vector<Texture>& texture_values) {
  MaterialIndex index;
  const std::size_t first = out.size();
  for (const auto& [name, m] : node.members()) {
    m.expect_object();
    Material material;
    material.name = name;
    const std::string kind = m.has("type") && m.at("type").json().is_string() ? m.at("type").json().get<std::string>() : "";
    if (kind == "mix" || kind == "two_sided") {
      material.parts = parse_parts(m, kind, node, first, textures);
      material.two_sided = true;
      index[name] = static_cast<std::uint32_t>(out.size());
      out.push_back(std::move(material));
      continue;
    }
    // A parameter that names a texture: the BSDF is parsed with the texture's mean (clamped
    // to [0, 1]) standing in, and the texture gives the value at each point. The detail keys
    // are read here, not by the model's parser.
    const std::string type = m.has("type") && m.at("type").json().is_string() ? m.at("type").json().get<std::string>() : "";
    nlohmann::json stand_in = m.json();  // the detail keys stay: the models allow them
    for (const TexturedKey& k : textured_keys(type)) {
      if (!m.has(k.key) || !m.at(k.key).json().is_string()) continue;
      const std::uint32_t t = texture_named(m.at(k.key), textures);
      material.maps.*k.slot = int(t);
      const Rgb mean = texture_mean(texture_values[t]);
      auto unit = [](float x) { return std::clamp(x, 0.0f, 1.0f); };
      // A mean that overflows (huge texels, or a product of textures beyond the float range)
      // cannot stand in where it is not clamped (the exponent), nor a NaN anywhere.
      const float channels = (mean.r + mean.g + mean.b) / 3;
      const bool clamped = k.colour || k.slot != &TextureSlots::exponent;
      if (std::isnan(mean.r) || std::isnan(mean.g) || std::isnan(mean.b) || (!clamped && !std::isfinite(channels)))
        m.at(k.key).fail("texture '" + m.at(k.key).string() + "' is not finite (its values overflow single precision)");
      if (k.colour) stand_in[k.key] = {unit(mean.r), unit(mean.g), unit(mean.b)};
      else if (k.slot == &TextureSlots::exponent) stand_in[k.key] = std::max(0.0f, channels);
      else stand_in[k.key] = unit(channels);
    }
    material.bsdf = parse_bsdf(JsonNode(stand_in, m.pointer(), m.file(), m.report()));
    if (std::holds_alternative<CoatedPlastic>(material.bsdf) && material.maps.roughness >= 0)
      m.at("roughness").fail("a Mitsuba plastic's roughness cannot be a texture (its tables are for one alpha)");
    parse_detail(m, material.maps, textures);
    material.two_sided = m.boolean_or("two_sided", true);
    index[name] = static_cast<std::uint32_t>(out.size());
    out.push_back(std::move(material));
  }
  if (const std::string problem = composite_problem(out); !problem.empty()) node.fail(problem);
  return index;
}

}  // namespace radiant
