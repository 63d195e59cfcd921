#include "radiant/import/pbrt/coated_materials.h"

#include <algorithm>
#include <cmath>

#include "radiant/import/pbrt/material_params.h"
#include "radiant/material/conductor_ior.h"
#include "radiant/scene/scene_error.h"

namespace radiant {

namespace {

[[noreturn]] void fail(const PbrtParam& p, const std::string& what) {
  throw SceneError(p.place.str(), "", "parameter \"" + p.declaration() + "\": " + what);
}

constexpr auto kV4 = PbrtRoughnessRemap::kV4;

// pbrt treats an alpha below 1e-3 as a smooth surface.
float coat_alpha(const PbrtAlphas& a, const std::string& type, const std::string& what, ImportReport& report) {
  if (a.u != a.v) report.count("Material \"" + type + "\" anisotropic " + what + " roughness (geometric mean used)");
  const float alpha = std::sqrt(a.u * a.v);
  return alpha < 1e-3f ? 0 : alpha;
}

// The slab between coat and base, and the random walk's controls, shared by both.
template <class Coated>
void read_layer(const PbrtParams& params, const std::string& type, Coated& c, ImportReport& report) {
  if (pbrt_is_texture(params, "thickness", type, report)) params.find("thickness");
  c.thickness = float(params.number("thickness", 0.01));
  if (!(c.thickness > 0)) fail(*params.find("thickness"), "thickness must be > 0");
  c.g = float(std::clamp(params.number("g", 0), -1.0, 1.0));
  c.medium_albedo = pbrt_reflectance(params, "albedo", Rgb(0), type, report);
  c.max_depth = static_cast<std::uint8_t>(params.integer("maxdepth", 10, 1, 255));
  c.samples = static_cast<std::uint8_t>(params.integer("nsamples", 1, 1, 255));
}

}  // namespace

Bsdf pbrt_coated_diffuse(const PbrtParams& params, ImportReport& report) {
  const std::string type = "coateddiffuse";
  CoatedDiffuse c;
  c.reflectance = pbrt_reflectance(params, "reflectance", Rgb(0.5f), type, report);
  c.roughness = coat_alpha(pbrt_alphas(params, type, 0, kV4, report), type, "coat", report);
  c.eta = pbrt_ior(params, "eta", type, report);
  read_layer(params, type, c, report);
  return c;
}

Bsdf pbrt_coated_conductor(const PbrtParams& params, ImportReport& report) {
  const std::string type = "coatedconductor";
  CoatedConductor c;
  c.interface_eta = pbrt_ior(params, "interface.eta", type, report);
  c.interface_roughness = coat_alpha(pbrt_alphas(params, type, 0, kV4, report, "interface."), type, "interface", report);
  const PbrtAlphas metal = pbrt_alphas(params, type, 0, kV4, report, "conductor.");
  const float metal_u = metal.u < 1e-3f ? 0 : metal.u;
  const ConductorIor copper = *find_conductor_ior("copper");  // pbrt's default metal
  if (params.has("reflectance") && !pbrt_is_texture(params, "reflectance", type, report)) {
    if (params.has("conductor.eta") || params.has("conductor.k"))
      fail(*params.find("reflectance"), "give either \"reflectance\" or \"conductor.eta\" and \"conductor.k\", not both");
    c.conductor = CoatedConductor::from_reflectance(pbrt_reflectance(params, "reflectance", Rgb(0), type, report), metal_u);
  } else {
    c.conductor = Conductor{pbrt_conductor_term(params, "conductor.eta", copper.eta, true, type, report),
                            pbrt_conductor_term(params, "conductor.k", copper.k, false, type, report), metal_u};
  }
  if (metal.u != metal.v) c.conductor.roughness_v = metal.v < 1e-3f ? 1e-3f : metal.v;
  read_layer(params, type, c, report);
  return c;
}

}  // namespace radiant
