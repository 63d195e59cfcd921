#pragma once
// The lights of a scene, as a tagged union so that renderers dispatch without virtual calls.

#include <variant>

#include "radiant/light/area_light.h"
#include "radiant/light/distant_light.h"
#include "radiant/light/point_light.h"

namespace radiant {

using Light = std::variant<PointLight, DistantLight, AreaLight>;

}  // namespace radiant
