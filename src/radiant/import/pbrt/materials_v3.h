#pragma once
// pbrt-v3's material names, still met in many published scenes (pbrt-v4 renamed them):
// "matte", "plastic", "metal", "glass" and "mirror" (mapping table: docs/import-pbrt.md).

#include <optional>
#include <string>

#include "radiant/material/material.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/import/pbrt/unsupported.h"

namespace radiant {

// The Radiant material for a pbrt-v3 type, or nullopt if `type` is none of them.
std::optional<Material> pbrt_v3_material(const std::string& name, const std::string& type, const PbrtParams& params,
                                         ImportReport& report);

}  // namespace radiant
