#include "radiant/import/pbrt/material_params.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "radiant/material/conductor_ior.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const PbrtParam& p, const std::string& what) {
  throw SceneError(p.place.str(), "", "parameter \"" + p.declaration() + "\": " + what);
}

// pbrt's metal spectra as Radiant's RGB presets: "metal-Au-eta" (pbrt-v4) or a file such as
// "spds/metals/Au.eta.spd" (pbrt-v3's scenes), told apart by the element's symbol.
std::optional<ConductorIor> named_metal(const std::string& spectrum) {
  struct Name { const char* symbol; const char* radiant; };
  static const Name kNames[] = {{"Au", "gold"}, {"Cu", "copper"}, {"Ag", "silver"}, {"Al", "aluminium"}};
  const std::string file = std::filesystem::path(spectrum).filename().string();
  for (const Name& n : kNames) {
    const std::string s = n.symbol;
    if (spectrum == "metal-" + s + "-eta" || spectrum == "metal-" + s + "-k" || file == s + ".eta.spd" ||
        file == s + ".k.spd")
      return find_conductor_ior(n.radiant);
  }
  return std::nullopt;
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

// pbrt-v3's TrowbridgeReitzDistribution::RoughnessToAlpha, a fit in x = ln(roughness).
double v3_alpha(double roughness) {
  const double x = std::log(std::max(roughness, 1e-3));
  return 1.62142 + 0.819955 * x + 0.1734 * x * x + 0.0171201 * x * x * x + 0.000640711 * x * x * x * x;
}

}  // namespace

bool pbrt_is_texture(const PbrtParams& params, const std::string& name, const std::string& material_type,
                     ImportReport& report) {
  if (!params.has(name)) return false;
  const PbrtParam* p = params.find(name);
  if (p->type != "texture") return false;
  if (p->bound) return true;
  report.count("Material \"" + material_type + "\" texture-valued \"" + name + "\"");
  return true;
}

Rgb pbrt_reflectance(const PbrtParams& params, const std::string& name, Rgb fallback, const std::string& material_type,
                     ImportReport& report) {
  if (pbrt_is_texture(params, name, material_type, report)) return fallback;
  if (params.has(name) && params.find(name)->type == "spectrum") {
    report.count("Material \"" + material_type + "\" spectrum \"" + name + "\"");
    return fallback;
  }
  const auto c = params.rgb(name);
  if (!c) return fallback;
  if (c->min_component() < 0 || c->max_component() > 1) fail(*params.find(name), "reflectance must be in [0, 1]");
  return *c;
}

PbrtAlphas pbrt_alphas(const PbrtParams& params, const std::string& material_type, double default_roughness,
                       PbrtRoughnessRemap remap, ImportReport& report, const std::string& prefix) {
  for (const char* n : {"roughness", "uroughness", "vroughness"}) pbrt_is_texture(params, prefix + n, material_type, report);
  auto value = [&](const std::string& n, double fallback) {
    const PbrtParam* p = params.find(n);
    if (!p || p->type == "texture") return fallback;
    const double v = params.number(n, fallback);
    if (v < 0) fail(*p, "roughness must be >= 0");
    return v;
  };
  const double r = value(prefix + "roughness", default_roughness);
  const bool remapped = params.boolean("remaproughness", true);
  auto alpha = [&](double rough) {
    double a = rough;
    // Zero stays zero (a smooth surface) under either remapping, as in pbrt.
    if (remapped && rough > 0) a = remap == PbrtRoughnessRemap::kV4 ? std::sqrt(rough) : v3_alpha(rough);
    return static_cast<float>(std::clamp(a, 0.0, 1.0));
  };
  return {alpha(value(prefix + "uroughness", r)), alpha(value(prefix + "vroughness", r))};
}

float pbrt_alpha(const PbrtParams& params, const std::string& material_type, double default_roughness,
                 PbrtRoughnessRemap remap, ImportReport& report) {
  const PbrtAlphas a = pbrt_alphas(params, material_type, default_roughness, remap, report);
  if (a.u != a.v) report.count("Material \"" + material_type + "\" anisotropic roughness (geometric mean used)");
  return std::sqrt(a.u * a.v);
}

Rgb pbrt_conductor_term(const PbrtParams& params, const std::string& name, Rgb fallback, bool is_eta,
                        const std::string& material_type, ImportReport& report) {
  if (!params.has(name) || pbrt_is_texture(params, name, material_type, report)) return fallback;
  const PbrtParam& p = *params.find(name);
  Rgb v = fallback;
  if (p.type == "spectrum") {
    if (p.strings.size() != 1) {
      report.count("Material \"" + material_type + "\" tabulated spectrum \"" + name + "\"");
      return fallback;
    }
    const auto metal = named_metal(p.strings[0]);
    if (!metal) {
      report.count("Material \"" + material_type + "\" spectrum \"" + p.strings[0] + "\" (copper used)");
      return fallback;
    }
    v = is_eta ? metal->eta : metal->k;
  } else {
    v = *params.rgb(name);
  }
  if (is_eta ? v.min_component() <= 0 : v.min_component() < 0) fail(p, is_eta ? "eta must be > 0" : "k must be >= 0");
  return v;
}

float pbrt_ior(const PbrtParams& params, const std::string& name, const std::string& material_type,
               ImportReport& report) {
  if (!params.has(name) || pbrt_is_texture(params, name, material_type, report)) return 1.5f;
  const PbrtParam& p = *params.find(name);
  float eta = 1.5f;
  if (p.type == "spectrum") {
    const auto glass = p.strings.size() == 1 ? named_glass(p.strings[0]) : std::nullopt;
    if (!glass) {
      report.count("Material \"" + material_type + "\" spectrum \"" + name + "\" (1.5 used)");
      return 1.5f;
    }
    eta = *glass;
  } else {
    eta = static_cast<float>(params.number(name, 1.5));
  }
  if (eta <= 0) fail(p, name + " must be > 0");
  return eta;
}

}  // namespace radiant
