#include "radiant/import/pbrt/materials.h"

#include <algorithm>
#include <cmath>

#include "radiant/material/conductor_ior.h"
#include "radiant/import/pbrt/coated_materials.h"
#include "radiant/import/pbrt/material_params.h"
#include "radiant/import/pbrt/materials_v3.h"

namespace radiant {

namespace {

Conductor conductor(const PbrtParams& params, ImportReport& report) {
  const ConductorIor copper = *find_conductor_ior("copper");  // pbrt's default metal
  const PbrtAlphas alpha = pbrt_alphas(params, "conductor", 0, PbrtRoughnessRemap::kV4, report);
  Conductor c{copper.eta, copper.k, alpha.u};
  if (alpha.u != alpha.v) c.roughness_v = alpha.v;  // along dpdv
  if (params.has("reflectance") && !pbrt_is_texture(params, "reflectance", "conductor", report)) {
    // pbrt-v4's artist-friendly form: eta = 1 and the k that gives normal-incidence
    // reflectance r, k = 2 sqrt(r) / sqrt(1 - r).
    const Rgb r = pbrt_reflectance(params, "reflectance", Rgb(0), "conductor", report);
    auto k = [](float x) { return 2 * std::sqrt(x) / std::sqrt(std::max(1 - x, 1e-6f)); };
    c.eta = Rgb(1);
    c.k = Rgb(k(r.r), k(r.g), k(r.b));
    return c;
  }
  c.eta = pbrt_conductor_term(params, "eta", copper.eta, true, "conductor", report);
  c.k = pbrt_conductor_term(params, "k", copper.k, false, "conductor", report);
  return c;
}

}  // namespace

Material pbrt_default_material() { return {"pbrt-default", Lambert{Rgb(0.5f)}, true}; }

Material pbrt_material(const std::string& name, const std::string& type, const PbrtParams& params,
                       ImportReport& report) {
  // pbrt-v4's BSDFs reflect from both sides of a surface, so every opaque material is two-sided.
  Material m{name, Lambert{Rgb(0.5f)}, true};
  constexpr auto kV4 = PbrtRoughnessRemap::kV4;
  if (type == "diffuse") {
    m.bsdf = Lambert{pbrt_reflectance(params, "reflectance", Rgb(0.5f), type, report)};
  } else if (type == "coateddiffuse") {
    m.bsdf = pbrt_coated_diffuse(params, report);
  } else if (type == "coatedconductor") {
    m.bsdf = pbrt_coated_conductor(params, report);
  } else if (type == "conductor") {
    m.bsdf = conductor(params, report);
  } else if (type == "dielectric") {
    const float eta = pbrt_ior(params, "eta", type, report);
    const PbrtAlphas a = pbrt_alphas(params, type, 0, kV4, report);
    const float alpha = std::max(a.u, a.v);  // rough if either is
    m.bsdf = glass(eta, alpha > 0 ? std::max(a.u, kMinAlpha) : 0);
    if (auto* rough = std::get_if<RoughDielectric>(&m.bsdf); rough && a.u != a.v) rough->roughness_v = std::max(a.v, kMinAlpha);
  } else if (type == "thindielectric") {
    m.bsdf = ThinDielectric{pbrt_ior(params, "eta", type, report)};
  } else if (type == "interface") {
    // Shapes wearing it are left out by the importer; the material itself is never drawn.
    for (const PbrtParam* p : params.unused()) p->used = true;
  } else if (auto v3 = pbrt_v3_material(name, type, params, report)) {
    m = std::move(*v3);
  } else {
    report.count("Material \"" + type + "\" (grey diffuse used)");
    for (const PbrtParam* p : params.unused()) p->used = true;  // the type itself is what is missing
  }
  count_unused(report, "Material \"" + type + "\"", params);
  return m;
}

}  // namespace radiant
