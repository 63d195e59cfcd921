#pragma once
// Reading material parameters the way pbrt does: reflectances, microfacet roughness and its
// remapping, conductor and dielectric indices (numbers, RGB or pbrt's named spectra). Shared
// by the pbrt-v4 materials and the pbrt-v3 names (materials.cpp, materials_v3.cpp).

#include <string>

#include "radiant/color/rgb.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/import/pbrt/unsupported.h"

namespace radiant {

// True (and counted) when the parameter is given as a texture reference.
bool pbrt_is_texture(const PbrtParams& params, const std::string& name, const std::string& material_type,
                     ImportReport& report);

// An RGB reflectance in [0, 1] (an error otherwise); textures and spectra are counted and
// `fallback` stands in.
Rgb pbrt_reflectance(const PbrtParams& params, const std::string& name, Rgb fallback, const std::string& material_type,
                     ImportReport& report);

// How "remaproughness" turns pbrt's roughness into the GGX alpha Radiant takes.
enum class PbrtRoughnessRemap {
  kV4,  // pbrt-v4: alpha = sqrt(roughness)
  kV3,  // pbrt-v3: a quartic polynomial in ln(roughness)
};

// "roughness", or "uroughness"/"vroughness", each remapped when "remaproughness" is true (the
// default); at most 1. pbrt_alphas gives both (alpha along dpdu, then dpdv); pbrt_alpha is
// for isotropic models: their geometric mean, counted when they differ.
struct PbrtAlphas {
  float u = 0, v = 0;
};
// `prefix`: the names' prefix ("interface." and "conductor." in pbrt-v4's coatedconductor).
PbrtAlphas pbrt_alphas(const PbrtParams& params, const std::string& material_type, double default_roughness,
                       PbrtRoughnessRemap remap, ImportReport& report, const std::string& prefix = "");
float pbrt_alpha(const PbrtParams& params, const std::string& material_type, double default_roughness,
                 PbrtRoughnessRemap remap, ImportReport& report);

// A conductor's eta or k: a float, an rgb, or a named spectrum ("metal-Au-eta", or a pbrt-v3
// file name such as "spds/metals/Au.eta.spd") mapped to Radiant's measured presets.
Rgb pbrt_conductor_term(const PbrtParams& params, const std::string& name, Rgb fallback, bool is_eta,
                        const std::string& material_type, ImportReport& report);

// A dielectric's index of refraction (parameter `name`, 1.5 by default): a float or a named
// glass spectrum ("glass-BK7") at its d-line index.
float pbrt_ior(const PbrtParams& params, const std::string& name, const std::string& material_type,
               ImportReport& report);

}  // namespace radiant
