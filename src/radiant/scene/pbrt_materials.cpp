#include "radiant/scene/pbrt_materials.h"

#include <cmath>
#include <optional>

#include "radiant/material/conductor_ior.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const PbrtParam& p, const std::string& what) {
  throw SceneError(p.place.str(), "", "parameter \"" + p.declaration() + "\": " + what);
}

// A parameter given as a texture reference: counted, and the model's default stands in.
bool is_texture(const PbrtParams& params, const std::string& name, const std::string& material_type,
                PbrtUnsupported& unsupported) {
  if (!params.has(name)) return false;
  const PbrtParam* p = params.find(name);
  if (p->type != "texture") return false;
  unsupported.add("Material \"" + material_type + "\" texture-valued \"" + name + "\"");
  return true;
}

Rgb reflectance(const PbrtParams& params, const std::string& name, Rgb fallback, const std::string& type,
                PbrtUnsupported& unsupported) {
  if (is_texture(params, name, type, unsupported)) return fallback;
  if (params.has(name) && params.find(name)->type == "spectrum") {
    unsupported.add("Material \"" + type + "\" spectrum \"" + name + "\"");
    return fallback;
  }
  const auto c = params.rgb(name);
  if (!c) return fallback;
  const PbrtParam& p = *params.find(name);
  if (c->min_component() < 0 || c->max_component() > 1) fail(p, "reflectance must be in [0, 1]");
  return *c;
}

// pbrt's microfacet roughness: "roughness", or "uroughness"/"vroughness" (isotropic here: their
// geometric mean), remapped to the GGX alpha by sqrt when "remaproughness" is true (pbrt-v4's
// RoughnessToAlpha). Radiant's conductor and plastic take alpha directly.
float alpha(const PbrtParams& params, const std::string& type, PbrtUnsupported& unsupported) {
  for (const char* n : {"roughness", "uroughness", "vroughness"}) is_texture(params, n, type, unsupported);
  auto value = [&](const std::string& n, double fallback) {
    const PbrtParam* p = params.find(n);
    if (!p || p->type == "texture") return fallback;
    const double v = params.number(n, fallback);
    if (v < 0) fail(*p, "roughness must be >= 0");
    return v;
  };
  const double r = value("roughness", 0);
  double u = value("uroughness", r), v = value("vroughness", r);
  if (u != v) unsupported.add("Material \"" + type + "\" anisotropic roughness (geometric mean used)");
  const double rough = std::sqrt(u * v);
  const bool remap = params.boolean("remaproughness", true);
  const double a = remap ? std::sqrt(rough) : rough;
  return static_cast<float>(std::min(a, 1.0));
}

// pbrt's named metal spectra ("metal-Au-eta", "metal-Cu-k") as Radiant's RGB presets.
std::optional<ConductorIor> named_metal(const std::string& spectrum) {
  struct Name { const char* pbrt; const char* radiant; };
  static const Name kNames[] = {{"Au", "gold"}, {"Cu", "copper"}, {"Ag", "silver"}, {"Al", "aluminium"}};
  for (const Name& n : kNames)
    if (spectrum == std::string("metal-") + n.pbrt + "-eta" || spectrum == std::string("metal-") + n.pbrt + "-k")
      return find_conductor_ior(n.radiant);
  return std::nullopt;
}

// One of a conductor's eta or k: a named spectrum, an rgb, or a float.
Rgb conductor_term(const PbrtParams& params, const std::string& name, Rgb fallback, bool is_eta,
                   PbrtUnsupported& unsupported) {
  if (!params.has(name) || is_texture(params, name, "conductor", unsupported)) return fallback;
  const PbrtParam& p = *params.find(name);
  Rgb v = fallback;
  if (p.type == "spectrum") {
    if (p.strings.size() != 1) {
      unsupported.add("Material \"conductor\" tabulated spectrum \"" + name + "\"");
      return fallback;
    }
    const auto metal = named_metal(p.strings[0]);
    if (!metal) {
      unsupported.add("Material \"conductor\" spectrum \"" + p.strings[0] + "\" (copper used)");
      return fallback;
    }
    v = is_eta ? metal->eta : metal->k;
  } else {
    v = *params.rgb(name);
  }
  if (is_eta ? v.min_component() <= 0 : v.min_component() < 0) fail(p, is_eta ? "eta must be > 0" : "k must be >= 0");
  return v;
}

Conductor conductor(const PbrtParams& params, PbrtUnsupported& unsupported) {
  const ConductorIor copper = *find_conductor_ior("copper");  // pbrt's default metal
  Conductor c{copper.eta, copper.k, alpha(params, "conductor", unsupported)};
  if (params.has("reflectance") && !is_texture(params, "reflectance", "conductor", unsupported)) {
    // pbrt-v4's artist-friendly form: eta = 1 and the k that gives normal-incidence
    // reflectance r, k = 2 sqrt(r) / sqrt(1 - r).
    const Rgb r = reflectance(params, "reflectance", Rgb(0), "conductor", unsupported);
    auto k = [](float x) { return 2 * std::sqrt(x) / std::sqrt(std::max(1 - x, 1e-6f)); };
    c.eta = Rgb(1);
    c.k = Rgb(k(r.r), k(r.g), k(r.b));
    return c;
  }
  c.eta = conductor_term(params, "eta", copper.eta, true, unsupported);
  c.k = conductor_term(params, "k", copper.k, false, unsupported);
  return c;
}

// pbrt's named glasses, by their index at the helium d line (587.6 nm; Schott catalogue).
std::optional<float> named_glass(const std::string& name) {
  struct Glass { const char* name; float n_d; };
  static const Glass kGlasses[] = {{"glass-BK7", 1.5168f},  {"glass-BAF10", 1.6700f}, {"glass-FK51A", 1.4866f},
                                   {"glass-LASF9", 1.8503f}, {"glass-F5", 1.6727f},    {"glass-F10", 1.7283f},
                                   {"glass-F11", 1.7847f}};
  for (const Glass& g : kGlasses)
    if (name == g.name) return g.n_d;
  return std::nullopt;
}

// A dielectric's (or coating's) IOR: a float, or a named glass spectrum.
float ior(const PbrtParams& params, const std::string& type, PbrtUnsupported& unsupported) {
  if (!params.has("eta") || is_texture(params, "eta", type, unsupported)) return 1.5f;
  const PbrtParam& p = *params.find("eta");
  float eta = 1.5f;
  if (p.type == "spectrum") {
    const auto glass = p.strings.size() == 1 ? named_glass(p.strings[0]) : std::nullopt;
    if (!glass) {
      unsupported.add("Material \"" + type + "\" spectrum \"eta\" (1.5 used)");
      return 1.5f;
    }
    eta = *glass;
  } else {
    eta = static_cast<float>(params.number("eta", 1.5));
  }
  if (eta <= 0) fail(p, "eta must be > 0");
  return eta;
}

}  // namespace

Material pbrt_default_material() { return {"pbrt-default", Lambert{Rgb(0.5f)}, true}; }

Material pbrt_material(const std::string& name, const std::string& type, const PbrtParams& params,
                       PbrtUnsupported& unsupported) {
  // pbrt-v4's BSDFs reflect from both sides of a surface, so every opaque material is two-sided.
  Material m{name, Lambert{Rgb(0.5f)}, true};
  if (type == "diffuse") {
    m.bsdf = Lambert{reflectance(params, "reflectance", Rgb(0.5f), type, unsupported)};
  } else if (type == "coateddiffuse") {
    const Rgb body = reflectance(params, "reflectance", Rgb(0.5f), type, unsupported);
    m.bsdf = Plastic{body, alpha(params, type, unsupported), ior(params, type, unsupported)};
    // The stochastic layer evaluation's controls: Radiant's plastic is evaluated in closed form.
    params.find("maxdepth");
    params.find("nsamples");
  } else if (type == "conductor") {
    m.bsdf = conductor(params, unsupported);
  } else if (type == "dielectric") {
    m.bsdf = Dielectric{ior(params, type, unsupported)};
    if (alpha(params, type, unsupported) > 0) unsupported.add("Material \"dielectric\" roughness (rendered smooth)");
  } else if (type == "interface") {
    // Shapes wearing it are left out by the importer; the material itself is never drawn.
    for (const PbrtParam* p : params.unused()) p->used = true;
  } else {
    unsupported.add("Material \"" + type + "\" (grey diffuse used)");
    for (const PbrtParam* p : params.unused()) p->used = true;  // the type itself is what is missing
  }
  unsupported.add_unused("Material \"" + type + "\"", params);
  return m;
}

}  // namespace radiant
