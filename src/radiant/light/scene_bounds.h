#pragma once
// The sphere that bounds a scene's geometry. Lights at infinity (distant, sky, environment)
// need it only to state a finite power: the flux they send through the scene's cross-section,
// which is all that choosing lights in proportion to their power asks for.

#include "radiant/math/vec.h"

namespace radiant {

struct SceneBounds {
  Vec3 center;
  float radius = 1;
  // pi r^2: the cross-section that parallel light must cross to reach the scene.
  float cross_section() const { return kPi * radius * radius; }
};

}  // namespace radiant
