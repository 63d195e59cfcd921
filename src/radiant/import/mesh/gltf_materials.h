#pragma once
// glTF 2.0 materials (pbrMetallicRoughness, KHR_materials_transmission, KHR_materials_ior)
// and MTL's PBR extension on the principled model (principled.h): base colour, metallic and
// perceptual roughness (alpha = roughness^2) as glTF defines them, transmission as spec_trans,
// the IOR as eta (1.5: glTF's F0 of 0.04); MTL's Ps, Pc, Pcr and aniso as sheen, clearcoat,
// 1 - clearcoat_gloss and anisotropic. Where it differs from glTF's reference BRDF (Burley's
// diffuse, not reduced by the specular; separable Smith): docs/materials.md. The textures are
// attached by mesh_scene.cpp (metallicRoughnessTexture: roughness in green, metalness in blue).

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/import/mesh/mtl_materials.h"
#include "radiant/material/material.h"

namespace radiant {

// m.pbr must be set. Base colours outside [0, 1] are clamped with a warning naming `source`
// and the material.
Material material_from_gltf(const FileMaterial& m, const std::string& source, ImportReport& report);

}  // namespace radiant
