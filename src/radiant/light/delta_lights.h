#pragma once
// The scene's lights reduced to point, spot and distant sources, grouped by type so that
// shading loops run without dispatch: what the rasterizer lights with. Lights with extent
// become several delta sources that share their power equally.

#include <vector>

#include "radiant/light/light.h"

namespace radiant {

struct DeltaLights {
  std::vector<PointLight> points;
  std::vector<DistantLight> distants;
  std::vector<SpotLight> spots;

  // Calls fn(LightSample) with what every source sends towards `receiver` (normal n).
  template <class Fn>
  void for_each_sample(Vec3 receiver, Vec3 n, Fn&& fn) const {
    for (const PointLight& l : points) fn(l.sample_li(receiver, n));
    for (const DistantLight& l : distants) fn(l.sample_li(receiver, n));
    for (const SpotLight& l : spots) fn(l.sample_li(receiver, n));
  }
};

// Point, spot and distant lights pass through. With `samples` = N (>= 1):
//   area:  N cosine point sources on a stratified grid of the surface (N x N cells of a quad
//          when N is a square); N = 1 is one source at the centroid (as_point_light);
//   line:  N isotropic points at the centres of N equal pieces, I_l length / N each;
//   sky, environment: N distant sources (sky: cells of equal solid angle; environment:
//          stratified importance samples).
DeltaLights delta_lights_of(const std::vector<Light>& lights, int samples = 1);

// A line light as n isotropic points of equal intensity I_l length / n.
std::vector<PointLight> points_along(const LineLight& line, int n);

}  // namespace radiant
