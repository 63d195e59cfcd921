#pragma once
// The scene's lights reduced to point and distant sources, grouped by type so that shading
// loops run without dispatch. Area lights enter as their point-source approximation
// (AreaLight::as_point_light): what the rasterizer lights with.

#include <vector>

#include "radiant/light/light.h"

namespace radiant {

struct DeltaLights {
  std::vector<PointLight> points;
  std::vector<DistantLight> distants;
};

inline DeltaLights delta_lights_of(const std::vector<Light>& lights) {
  DeltaLights out;
  for (const Light& light : lights) {
    if (const auto* p = std::get_if<PointLight>(&light)) out.points.push_back(*p);
    else if (const auto* d = std::get_if<DistantLight>(&light)) out.distants.push_back(*d);
    else if (const auto* a = std::get_if<AreaLight>(&light)) out.points.push_back(a->as_point_light());
  }
  return out;
}

}  // namespace radiant
