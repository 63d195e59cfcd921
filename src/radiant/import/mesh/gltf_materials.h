#pragma once
// glTF 2.0 materials (pbrMetallicRoughness) on Radiant's models, until a glTF BSDF of its own
// (which blends metal and dielectric per texel) arrives:
//   metallicFactor < 0.5  -> plastic: diffuse = baseColor under a GGX coating of IOR 1.5
//                            (glTF's dielectric, F0 = 0.04), alpha = roughnessFactor^2
//   metallicFactor >= 0.5 -> glossy:  reflectance = baseColor (glTF's metal F0), same alpha
// glTF's roughness is perceptual: the GGX alpha is its square. The textures are attached by
// mesh_scene.cpp (metallicRoughnessTexture's green channel gives the roughness).

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/import/mesh/mtl_materials.h"
#include "radiant/material/material.h"

namespace radiant {

// m.pbr must be set. Base colours outside [0, 1] are clamped with a warning naming `source`
// and the material; a metallicFactor strictly between 0 and 1 is counted in `report`.
Material material_from_gltf(const FileMaterial& m, const std::string& source, ImportReport& report);

}  // namespace radiant
