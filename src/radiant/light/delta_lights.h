#pragma once
// The scene's lights reduced to point, spot and distant sources, grouped by type so that
// shading loops run without dispatch: what the rasterizer lights with. Lights with extent
// become several delta sources that share their power equally.

#include <cstddef>
#include <type_traits>
#include <vector>

#include "radiant/light/light.h"

namespace radiant {

struct DeltaLights {
  std::vector<PointLight> points;
  std::vector<DistantLight> distants;
  std::vector<SpotLight> spots;

  std::size_t size() const { return points.size() + distants.size() + spots.size(); }

  // Calls fn(LightSample) with what every source sends towards `receiver` (normal n), or
  // fn(LightSample, index) with the source's index in the order points, distants, spots.
  template <class Fn>
  void for_each_sample(Vec3 receiver, Vec3 n, Fn&& fn) const {
    std::size_t index = 0;
    auto call = [&](const LightSample& ls) {
      if constexpr (std::is_invocable_v<Fn&, const LightSample&, std::size_t>) fn(ls, index++);
      else fn(ls);
    };
    for (const PointLight& l : points) call(l.sample_li(receiver, n));
    for (const DistantLight& l : distants) call(l.sample_li(receiver, n));
    for (const SpotLight& l : spots) call(l.sample_li(receiver, n));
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
