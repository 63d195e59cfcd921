#include "radiant/light/light.h"

namespace radiant {

void fit_lights_to_scene(std::vector<Light>& lights, const SceneBounds& bounds) {
  // Every light that keeps the scene's bounds (those at infinity) is given them: by interface
  // (a `bounds` member), so a new light at infinity needs no line here.
  for (Light& light : lights)
    switch_visit([&](auto& l) {
      if constexpr (requires { l.bounds = bounds; }) l.bounds = bounds;
    }, light);
}

}  // namespace radiant
