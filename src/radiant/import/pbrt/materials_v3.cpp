#include "radiant/import/pbrt/materials_v3.h"

#include "radiant/material/conductor_ior.h"
#include "radiant/import/pbrt/material_params.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

constexpr auto kV3 = PbrtRoughnessRemap::kV3;

bool differs_from(const PbrtParams& params, const std::string& name, Rgb value, const std::string& type,
                  ImportReport& report) {
  if (!params.has(name)) return false;
  return pbrt_reflectance(params, name, value, type, report) != value;
}

}  // namespace

std::optional<Material> pbrt_v3_material(const std::string& name, const std::string& type, const PbrtParams& params,
                                         ImportReport& report) {
  Material m{name, Lambert{Rgb(0.5f)}, true};
  if (type == "matte") {
    const Rgb kd = pbrt_reflectance(params, "Kd", Rgb(0.5f), type, report);
    const PbrtParam* s = params.find("sigma");
    const double sigma = s && s->type != "texture" ? params.number("sigma", 0) : 0;
    if (s && s->type == "texture") report.count("Material \"matte\" texture-valued \"sigma\"");
    if (sigma < 0 || sigma > 90) throw SceneError(s->place.str(), "", "parameter \"float sigma\": must be in [0, 90] degrees");
    // pbrt-v3's matte is Oren-Nayar with sigma in degrees; sigma 0 is Lambert.
    if (sigma > 0) {
      m.bsdf = OrenNayar{kd, radians(static_cast<float>(sigma))};
    } else {
      m.bsdf = Lambert{kd};
    }
  } else if (type == "plastic") {
    // A Lambertian Kd under a rough dielectric specular lobe of weight Ks; Radiant's plastic
    // weights its coating by Fresnel (IOR 1.5, pbrt-v3's own choice) and has no Ks.
    const Rgb kd = pbrt_reflectance(params, "Kd", Rgb(0.25f), type, report);
    if (params.has("Ks")) params.find("Ks");
    report.count("Material \"plastic\" (pbrt-v3; Ks ignored, the coating's Fresnel weighs the gloss)");
    m.bsdf = Plastic{kd, pbrt_alpha(params, type, 0.1, kV3, report), 1.5f};
  } else if (type == "metal") {
    const ConductorIor copper = *find_conductor_ior("copper");
    m.bsdf = Conductor{pbrt_conductor_term(params, "eta", copper.eta, true, type, report),
                       pbrt_conductor_term(params, "k", copper.k, false, type, report),
                       pbrt_alpha(params, type, 0.01, kV3, report)};
  } else if (type == "glass") {
    const float eta = params.has("index") ? pbrt_ior(params, "index", type, report)
                                          : pbrt_ior(params, "eta", type, report);
    m.bsdf = Dielectric{eta};
    if (differs_from(params, "Kr", Rgb(1), type, report) || differs_from(params, "Kt", Rgb(1), type, report))
      report.count("Material \"glass\" Kr/Kt other than 1");
    if (pbrt_alpha(params, type, 0, kV3, report) > 0) report.count("Material \"glass\" roughness (rendered smooth)");
  } else if (type == "mirror") {
    m.bsdf = Mirror{pbrt_reflectance(params, "Kr", Rgb(0.9f), type, report)};
  } else {
    return std::nullopt;
  }
  return m;
}

}  // namespace radiant
