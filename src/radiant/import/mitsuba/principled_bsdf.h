#pragma once
// Mitsuba's `principled` and `principledthin` BSDFs -> Radiant's Principled and
// PrincipledThin (material/principled.h), parameter for parameter.

#include "radiant/import/mitsuba/context.h"

namespace radiant {

Material principled_material(const MitsubaElement& e, MitsubaContext& ctx, bool thin);

}  // namespace radiant
