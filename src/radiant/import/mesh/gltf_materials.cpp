#include "radiant/import/mesh/gltf_materials.h"

#include <algorithm>
#include <cmath>

namespace radiant {

Material material_from_gltf(const FileMaterial& m, const std::string& source, ImportReport& report) {
  Material out;
  out.name = m.name;
  const FileMaterial::MetallicRoughness pbr = m.pbr.value_or(FileMaterial::MetallicRoughness{});
  bool clamped = false;
  auto unit = [&](float v) {
    const float w = std::isnan(v) ? 0 : std::clamp(v, 0.0f, 1.0f);
    if (w != v) clamped = true;
    return w;
  };
  const Rgb base{unit(m.diffuse.r), unit(m.diffuse.g), unit(m.diffuse.b)};
  if (clamped) report.warn(source, "material '" + m.name + "': base colour outside [0, 1] clamped");
  Principled p;
  p.base_color = base;
  p.roughness = pbr.roughness;  // perceptual, as glTF's: alpha = roughness^2
  p.metallic = pbr.metallic;
  p.spec_trans = pbr.transmission;
  // An index-matched boundary cannot refract (Mitsuba's nudge); glTF's 1.0 means "no Fresnel".
  p.eta = pbr.transmission > 0 && pbr.ior <= 1 ? 1.001f : std::max(pbr.ior, 1.0f);
  p.sheen = pbr.sheen;
  p.clearcoat = pbr.clearcoat;
  p.clearcoat_gloss = 1 - pbr.clearcoat_roughness;
  p.anisotropy = pbr.anisotropy;
  out.bsdf = p;
  return out;
}

}  // namespace radiant
