#include "radiant/light/delta_lights.h"

namespace radiant {

DeltaLights delta_lights_of(const std::vector<Light>& lights, int samples) {
  DeltaLights out;
  for (const Light& light : lights) {
    if (const auto* p = std::get_if<PointLight>(&light)) out.points.push_back(*p);
    else if (const auto* d = std::get_if<DistantLight>(&light)) out.distants.push_back(*d);
    else if (const auto* a = std::get_if<AreaLight>(&light)) {
      for (const PointLight& q : a->as_point_lights(samples)) out.points.push_back(q);
    }
  }
  return out;
}

}  // namespace radiant
