#pragma once
// pbrt-v4's layered materials, "coateddiffuse" and "coatedconductor", as Radiant's
// CoatedDiffuse and CoatedConductor (material/layered.h: the same stochastic evaluation).

#include <string>

#include "radiant/import/common/import_report.h"
#include "radiant/import/pbrt/params.h"
#include "radiant/material/material.h"

namespace radiant {

Bsdf pbrt_coated_diffuse(const PbrtParams& params, ImportReport& report);
Bsdf pbrt_coated_conductor(const PbrtParams& params, ImportReport& report);

}  // namespace radiant
