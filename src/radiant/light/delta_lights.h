#pragma once
// The scene's lights reduced to point, spot and distant sources, grouped by type so that
// shading loops run without dispatch: what the rasterizer lights with. Lights with extent
// become several delta sources that share their power equally (see delta_lights.cpp).

#include <vector>

#include "radiant/light/light.h"

namespace radiant {

struct DeltaLights {
  std::vector<PointLight> points;
  std::vector<DistantLight> distants;
};

// `samples` (>= 1) is how many point sources stand for each area light; 1 is a single cosine
// source at the centroid (AreaLight::as_point_light).
DeltaLights delta_lights_of(const std::vector<Light>& lights, int samples = 1);

}  // namespace radiant
