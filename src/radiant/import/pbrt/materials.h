#pragma once
// pbrt-v4 materials as Radiant materials (mapping table: docs/import-pbrt.md).

#include <string>

#include "radiant/material/material.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/import/pbrt/unsupported.h"

namespace radiant {

// The Radiant material for a pbrt material of the given type. Types without a counterpart
// (mix, interface, measured, ...) and parameters that are not mapped (textures, normal maps,
// anisotropy) are counted in `unsupported`; a grey diffuse stands in for an unknown type.
// Values out of range (a reflectance above 1, an IOR <= 0) throw SceneError at the parameter.
Material pbrt_material(const std::string& name, const std::string& type, const PbrtParams& params,
                       ImportReport& report);

// pbrt's default material: "diffuse" with reflectance 0.5.
Material pbrt_default_material();

}  // namespace radiant
