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
  if (clamped) report.warn(source, "material '" + m.name + "': baseColorFactor outside [0, 1] clamped");
  const float alpha = alpha_of(RoughnessMap::kSquare, pbr.roughness);
  if (pbr.metallic > 0 && pbr.metallic < 1)
    report.count("metallicFactor between 0 and 1 (the nearer of dielectric and metal is used)");
  if (pbr.metallic >= 0.5f) {
    out.bsdf = Glossy{base, alpha};
  } else {
    out.bsdf = Plastic{base, alpha, 1.5f};
  }
  return out;
}

}  // namespace radiant
