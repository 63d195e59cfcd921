// Mitsuba BSDF plugins -> Radiant materials (mapping table: docs/import-mitsuba.md).
// Mitsuba's plain BSDFs reflect from the front only; the "twosided" wrapper makes them
// two-sided, which is Radiant's Material::two_sided.

#include <algorithm>
#include <array>
#include <cctype>
#include <map>
#include <string_view>

#include "radiant/material/coated_plastic.h"
#include "radiant/material/conductor_ior.h"
#include "radiant/import/mitsuba/context.h"
#include "radiant/import/mitsuba/principled_bsdf.h"
#include "radiant/import/mitsuba/textures.h"

namespace radiant {

namespace {

// Mitsuba's named indices of refraction (its documentation's table).
struct NamedIor {
  std::string_view name;
  float ior;
};
constexpr std::array<NamedIor, 24> kNamedIors{{
    {"vacuum", 1.0f},          {"helium", 1.000036f},      {"hydrogen", 1.000132f},
    {"air", 1.000277f},        {"carbon dioxide", 1.00045f}, {"water", 1.3330f},
    {"acetone", 1.36f},        {"ethanol", 1.361f},        {"carbon tetrachloride", 1.461f},
    {"glycerol", 1.4729f},     {"benzene", 1.501f},        {"silicone oil", 1.52045f},
    {"bromine", 1.661f},       {"water ice", 1.31f},       {"fused quartz", 1.458f},
    {"pyrex", 1.470f},         {"acrylic glass", 1.49f},   {"polypropylene", 1.49f},
    {"bk7", 1.5046f},          {"sodium chloride", 1.544f}, {"amber", 1.55f},
    {"pet", 1.5750f},          {"diamond", 2.419f},        {"glass", 1.5046f},
}};

// An IOR given as a number or by name; fails on an unknown name or a value <= 0.
float ior_parameter(const MitsubaElement& bsdf, std::string_view name, float fallback) {
  const MitsubaElement* p = find_parameter(bsdf, name);
  if (!p) return fallback;
  if (p->tag == "string") {
    std::string v = p->attribute("value");
    for (char& c : v) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const NamedIor& n : kNamedIors)
      if (n.name == v) return n.ior;
    p->fail("unknown material \"" + v + "\" (known: vacuum, air, water, bk7, diamond, ... see docs/import-mitsuba.md)");
  }
  if (p->tag != "float" && p->tag != "integer") p->fail("expected <float> or <string>");
  const float ior = parse_mitsuba_float(p->attribute("value"), *p);
  if (!(ior > 0)) p->fail("the index of refraction must be > 0");
  return ior;
}

// Microfacet roughness: alpha, or alpha_u and alpha_v. A model that takes anisotropy gets
// alpha_u returned and alpha_v in *alpha_v (negative when isotropic); others get their mean
// (noted). An alpha given as a texture becomes m's roughness texture; its mean stands in.
float alpha_parameter(const MitsubaElement& bsdf, MitsubaContext& ctx, Material& m, bool* beckmann = nullptr,
                      float* alpha_v = nullptr) {
  if (alpha_v) *alpha_v = -1;
  if (const MitsubaElement* p = find_parameter(bsdf, "alpha"); p && (p->tag == "texture" || p->tag == "ref")) {
    m.maps.roughness = texture_slot(bsdf, "alpha", ctx);
    if (m.maps.roughness >= 0) {
      const Rgb mean = texture_mean(ctx.scene.textures[std::size_t(m.maps.roughness)]);
      return std::clamp((mean.r + mean.g + mean.b) / 3, 0.0f, 1.0f);
    }
    return 0.1f;
  }
  float alpha = float_parameter(bsdf, "alpha", 0.1f);
  if (find_parameter(bsdf, "alpha_u") || find_parameter(bsdf, "alpha_v")) {
    const float u = float_parameter(bsdf, "alpha_u", alpha), v = float_parameter(bsdf, "alpha_v", alpha);
    if (!(u >= 0 && v >= 0)) bsdf.fail("alpha must be >= 0 (alpha_u, alpha_v)");
    if (u != v && alpha_v) {
      if (u > 1 || v > 1) ctx.report.count(plugin_name(bsdf) + ": alpha above 1 clamped");
      *alpha_v = std::min(v, 1.0f);
      alpha = u;
    } else {
      if (u != v) ctx.report.count(plugin_name(bsdf) + ": anisotropic alpha_u/alpha_v (their mean is used)");
      alpha = 0.5f * (u + v);
    }
  }
  // Mitsuba's rough plugins default to Beckmann.
  const std::string distribution = string_parameter(bsdf, "distribution", "beckmann");
  if (beckmann && distribution == "beckmann") *beckmann = true;
  else if (distribution != "ggx") ctx.report.count(plugin_name(bsdf) + ": distribution '" + distribution + "' (GGX is used)");
  if (!(alpha >= 0)) bsdf.fail("alpha must be >= 0");
  if (alpha > 1) ctx.report.count(plugin_name(bsdf) + ": alpha above 1 clamped");
  return std::min(alpha, 1.0f);
}

void note_if_not_white(const MitsubaElement& bsdf, std::string_view name, MitsubaContext& ctx) {
  if (!find_parameter(bsdf, name)) return;
  if (color_parameter(bsdf, name, Rgb(1), ColorKind::kUnbounded, ctx.report) != Rgb(1))
    ctx.report.count(plugin_name(bsdf) + ": parameter '" + std::string(name) + "' other than 1");
}

// The nested bsdf of a wrapper (twosided, mask, bumpmap, normalmap), resolved through refs.
std::vector<const MitsubaElement*> nested_bsdfs(const MitsubaElement& wrapper, const MitsubaContext& ctx) {
  std::vector<const MitsubaElement*> out;
  for (const MitsubaElement& c : wrapper.children) {
    if (c.tag != "bsdf" && c.tag != "ref") continue;
    const MitsubaElement& target = ctx.resolve(c);
    if (target.tag != "bsdf") continue;
    c.used = true;
    out.push_back(&target);
  }
  return out;
}

Material convert(const MitsubaElement& e, MitsubaContext& ctx, int depth);

Material conductor(const MitsubaElement& e, bool rough, MitsubaContext& ctx) {
  Material m;
  m.two_sided = false;
  bool beckmann = false;
  const bool explicit_ior = find_parameter(e, "eta") || find_parameter(e, "k");
  const std::string material = string_parameter(e, "material", "none");
  float alpha_v = -1;
  const float alpha = rough ? alpha_parameter(e, ctx, m, &beckmann, &alpha_v) : 0;
  if (!explicit_ior && material == "none") {  // Mitsuba's ideal mirror (eta 0, k 1: R = 1)
    const Rgb r = color_parameter(e, "specular_reflectance", Rgb(1), ColorKind::kReflectance, ctx.report);
    // Glossy is isotropic GGX; Beckmann and anisotropy need the conductor (white only).
    if (rough && ((beckmann && r == Rgb(1)) || alpha_v >= 0)) {
      if (r != Rgb(1)) ctx.report.count(plugin_name(e) + ": anisotropic with a specular_reflectance (white is used)");
      // eta ~0 + 1i reflects all
      m.bsdf = Conductor{Rgb(1e-4f), Rgb(1), std::max(alpha, kMinAlpha), beckmann, alpha_v};
    } else if (rough) {
      if (beckmann) ctx.report.count(plugin_name(e) + ": distribution 'beckmann' with a specular_reflectance (GGX is used)");
      m.bsdf = Glossy{r, std::max(alpha, kMinAlpha)};
    } else {
      m.bsdf = Mirror{r};
    }
    return m;
  }
  note_if_not_white(e, "specular_reflectance", ctx);
  Conductor c;
  c.roughness = alpha;
  c.roughness_v = alpha_v;
  c.beckmann = beckmann;
  if (explicit_ior) {
    c.eta = color_parameter(e, "eta", Rgb(0), ColorKind::kUnbounded, ctx.report);
    c.k = color_parameter(e, "k", Rgb(0), ColorKind::kUnbounded, ctx.report);
    // Radiant's conductor Fresnel needs eta > 0; an eta of 0 is the limit of a tiny one.
    c.eta = {std::max(c.eta.r, 1e-4f), std::max(c.eta.g, 1e-4f), std::max(c.eta.b, 1e-4f)};
  } else {
    static constexpr std::array<std::pair<std::string_view, std::string_view>, 4> kMetals{
        {{"Au", "gold"}, {"Cu", "copper"}, {"Ag", "silver"}, {"Al", "aluminium"}}};
    std::string_view preset;
    for (const auto& [symbol, name] : kMetals)
      if (symbol == material) preset = name;
    if (preset.empty()) {
      ctx.report.count(plugin_name(e) + ": material '" + material + "' (aluminium stands in)");
      preset = "aluminium";
    }
    const ConductorIor ior = *find_conductor_ior(preset);
    c.eta = ior.eta;
    c.k = ior.k;
  }
  m.bsdf = c;
  return m;
}

Material dielectric(const MitsubaElement& e, MitsubaContext& ctx) {
  const std::string type = e.type();
  const float int_ior = ior_parameter(e, "int_ior", 1.5046f), ext_ior = ior_parameter(e, "ext_ior", 1.000277f);
  Material m;
  if (type == "roughdielectric" && int_ior != ext_ior) {
    find_parameter(e, "sample_visible");  // Radiant always samples the visible normals
    bool beckmann = false;
    float alpha_v = -1;
    RoughDielectric g{int_ior / ext_ior, std::max(alpha_parameter(e, ctx, m, &beckmann, &alpha_v), kMinAlpha)};
    g.beckmann = beckmann;
    g.roughness_v = alpha_v;
    g.specular_reflectance = color_parameter(e, "specular_reflectance", Rgb(1), ColorKind::kUnbounded, ctx.report);
    g.specular_transmittance = color_parameter(e, "specular_transmittance", Rgb(1), ColorKind::kUnbounded, ctx.report);
    m.bsdf = g;
    return m;
  }
  // An index-matched rough boundary passes light straight through, as the smooth one does.
  if (type == "roughdielectric") alpha_parameter(e, ctx, m);
  note_if_not_white(e, "specular_reflectance", ctx);
  note_if_not_white(e, "specular_transmittance", ctx);
  if (type == "thindielectric") m.bsdf = ThinDielectric{int_ior / ext_ior};
  else m.bsdf = Dielectric{int_ior / ext_ior};
  return m;
}

// Mitsuba's own plastic model (coated_plastic.h): its 1/eta^2, internal reflections, rough
// transmittance table and lobe choice, so that the scene renders as bright as in Mitsuba.
Material plastic(const MitsubaElement& e, bool rough, MitsubaContext& ctx) {
  Material m;
  const Rgb diffuse = colour_or_texture(e, "diffuse_reflectance", Rgb(0.5f), ctx, m);
  const float eta = ior_parameter(e, "int_ior", 1.49f) / ior_parameter(e, "ext_ior", 1.000277f);
  if (eta == 1) e.fail("int_ior and ext_ior must differ");
  const bool nonlinear = boolean_parameter(e, "nonlinear", false);
  const Rgb specular = color_parameter(e, "specular_reflectance", Rgb(1), ColorKind::kReflectance, ctx.report);
  bool beckmann = false;
  const float alpha = rough ? alpha_parameter(e, ctx, m, &beckmann) : 0;
  if (m.maps.roughness >= 0) {  // the table is for one alpha
    ctx.report.count(plugin_name(e) + ": textured alpha (its mean is used)");
    m.maps.roughness = -1;
  }
  CoatedPlastic p = rough ? mitsuba_rough_plastic(diffuse, std::max(alpha, kMinAlpha), eta, beckmann, nonlinear, specular)
                          : mitsuba_plastic(diffuse, eta, nonlinear, specular);
  // Mitsuba steers its samples by the whole texture's channel mean, which colour_or_texture
  // gave (mitsuba_plastic took it from `diffuse` already).
  m.bsdf = p;
  m.two_sided = false;
  return m;
}

// A composite's part, added to the scene's materials (two-sided: a part of twosided is seen
// from its own side, and the front of a blend reflects as the blend does).
int part_of(const MitsubaElement& bsdf, MitsubaContext& ctx, int depth, bool two_sided) {
  Material part = convert(bsdf, ctx, depth + 1);
  if (two_sided) part.two_sided = true;
  const std::string id = bsdf.attribute_or("id", "");
  part.name = (id.empty() ? bsdf.type() + "@" + std::to_string(bsdf.line) : id) + " (part)";
  ctx.scene.materials.push_back(std::move(part));
  return static_cast<int>(ctx.scene.materials.size() - 1);
}

// One nested bsdf on both sides; two: the first in front, the second behind.
Material twosided(const MitsubaElement& e, MitsubaContext& ctx, int depth) {
  const auto inner = nested_bsdfs(e, ctx);
  if (inner.empty()) e.fail("twosided needs a nested <bsdf>");
  if (inner.size() > 2) e.fail("twosided takes one or two nested bsdfs");
  if (inner.size() == 1) {
    Material m = convert(*inner.front(), ctx, depth + 1);
    m.two_sided = true;
    return m;
  }
  Material m;
  m.parts = {MaterialParts::Kind::kSides, part_of(*inner[0], ctx, depth, true), part_of(*inner[1], ctx, depth, true)};
  m.two_sided = true;
  return m;
}

// blendbsdf: its two nested bsdfs, the second with `weight` (0.5; a value or a texture).
Material blendbsdf(const MitsubaElement& e, MitsubaContext& ctx, int depth) {
  const auto inner = nested_bsdfs(e, ctx);
  if (inner.size() != 2) e.fail("blendbsdf takes two nested bsdfs");
  Material m;
  m.parts.kind = MaterialParts::Kind::kBlend;
  if (const MitsubaElement* w = find_parameter(e, "weight"); w && (w->tag == "texture" || w->tag == "ref")) {
    m.parts.weight_texture = texture_slot(e, "weight", ctx);
  } else {
    m.parts.weight = float_parameter(e, "weight", 0.5f);
    if (!(m.parts.weight >= 0 && m.parts.weight <= 1)) e.fail("weight must be in [0, 1]");
  }
  m.parts.a = part_of(*inner[0], ctx, depth, false);
  m.parts.b = part_of(*inner[1], ctx, depth, false);
  // Each part keeps its own sidedness: the blend's is what the integrator sees first.
  m.two_sided = ctx.scene.materials[std::size_t(m.parts.a)].two_sided && ctx.scene.materials[std::size_t(m.parts.b)].two_sided;
  return m;
}

Material diffuse(const MitsubaElement& e, MitsubaContext& ctx, int) {
  Material m;
  m.bsdf = Lambert{colour_or_texture(e, "reflectance", Rgb(0.5f), ctx, m)};
  m.two_sided = false;
  return m;
}

Material unknown(const MitsubaElement& e, MitsubaContext& ctx, int) {
  ctx.report.count(plugin_name(e) + " (a grey diffuse stands in)");
  for (const MitsubaElement& c : e.children) c.used = true;
  Material m;
  m.bsdf = Lambert{Rgb(0.5f)};
  m.two_sided = true;
  return m;
}

// normalmap (texture "normalmap"), bumpmap (its one texture, times "scale") and mask (texture
// or value "opacity") wrap a nested bsdf and add their map to its material.
Material wrapper(const MitsubaElement& e, MitsubaContext& ctx, int depth) {
  const auto inner = nested_bsdfs(e, ctx);
  if (inner.empty()) return unknown(e, ctx, depth);
  Material m = convert(*inner.front(), ctx, depth + 1);
  const std::string type = e.type();
  if (type == "normalmap") {
    if (!find_parameter(e, "normalmap")) e.fail("normalmap needs a texture named \"normalmap\"");
    m.maps.normal = texture_slot(e, "normalmap", ctx);
    m.maps.bitangent_from_uv = false;  // Mitsuba's shading frame: t = n x s
  } else if (type == "mask") {
    m.maps.opacity = find_parameter(e, "opacity") ? texture_slot(e, "opacity", ctx) : -1;
    if (m.maps.opacity < 0) {  // Mitsuba's default opacity is 0.5
      ctx.scene.textures.push_back(ConstantTexture{Rgb(0.5f)});
      m.maps.opacity = static_cast<int>(ctx.scene.textures.size() - 1);
    }
  } else {  // bumpmap: its height texture, whatever its name
    for (const MitsubaElement& c : e.children) {
      if (c.tag != "texture" && c.tag != "ref") continue;
      const MitsubaElement* texture = texture_element(c, ctx);
      if (!texture) continue;
      c.used = texture->used = true;
      m.maps.bump = texture_index(*texture, ctx);
      if (m.maps.bump < 0) ctx.report.count("bumpmap texture '" + texture->type() + "'");
      break;
    }
    if (m.maps.bump < 0 && !std::any_of(e.children.begin(), e.children.end(), [](const MitsubaElement& c) { return c.used; }))
      e.fail("bumpmap needs a nested <texture>");
    m.maps.bump_scale = float_parameter(e, "scale", 1);
  }
  return m;
}

// Every bsdf plugin Radiant reads, by type; others become a grey diffuse, noted.
using BsdfPlugin = Material (*)(const MitsubaElement& e, MitsubaContext& ctx, int depth);
const std::map<std::string, BsdfPlugin, std::less<>>& bsdf_plugins() {
  static const std::map<std::string, BsdfPlugin, std::less<>> table = {
      {"diffuse", diffuse},
      {"twosided", twosided},
      {"blendbsdf", blendbsdf},
      {"conductor", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return conductor(e, false, ctx); }},
      {"roughconductor", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return conductor(e, true, ctx); }},
      {"dielectric", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return dielectric(e, ctx); }},
      {"roughdielectric", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return dielectric(e, ctx); }},
      {"thindielectric", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return dielectric(e, ctx); }},
      {"plastic", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return plastic(e, false, ctx); }},
      {"roughplastic", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return plastic(e, true, ctx); }},
      {"mask", wrapper},
      {"bumpmap", wrapper},
      {"normalmap", wrapper},
      {"principled", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return principled_material(e, ctx, false); }},
      {"principledthin", [](const MitsubaElement& e, MitsubaContext& ctx, int) { return principled_material(e, ctx, true); }},
  };
  return table;
}

Material convert(const MitsubaElement& e, MitsubaContext& ctx, int depth) {
  if (depth > 8) e.fail("bsdfs nested more than 8 deep");
  const auto it = bsdf_plugins().find(e.type());
  Material m = (it == bsdf_plugins().end() ? unknown : it->second)(e, ctx, depth);
  note_unused(e, ctx.report);
  return m;
}

}  // namespace

std::uint32_t mitsuba_material(const MitsubaElement& element, MitsubaContext& ctx) {
  const MitsubaElement& bsdf = ctx.resolve(element);
  if (bsdf.tag != "bsdf") element.fail("expected a <bsdf>, found " + bsdf.describe());
  bsdf.used = true;
  if (const auto it = ctx.materials.find(&bsdf); it != ctx.materials.end()) return it->second;
  Material m = convert(bsdf, ctx, 0);
  const std::string id = bsdf.attribute_or("id", "");
  m.name = id.empty() ? bsdf.type() + "@" + std::to_string(bsdf.line) : id;
  const auto index = static_cast<std::uint32_t>(ctx.scene.materials.size());
  ctx.scene.materials.push_back(std::move(m));
  ctx.materials.emplace(&bsdf, index);
  return index;
}

std::uint32_t mitsuba_default_material(MitsubaContext& ctx) {
  if (!ctx.default_material) {
    Material m;
    m.name = "mitsuba-default-diffuse";
    m.bsdf = Lambert{Rgb(0.5f)};
    m.two_sided = false;
    ctx.default_material = static_cast<std::uint32_t>(ctx.scene.materials.size());
    ctx.scene.materials.push_back(std::move(m));
  }
  return *ctx.default_material;
}

}  // namespace radiant
