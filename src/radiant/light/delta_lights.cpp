#include "radiant/light/delta_lights.h"

#include <algorithm>
#include <type_traits>

#include "radiant/light/light_queries.h"

namespace radiant {

namespace {
template <class>
inline constexpr bool kHasNoDeltaForm = false;
}  // namespace

std::vector<PointLight> points_along(const LineLight& line, int n) {
  n = std::max(1, n);
  std::vector<PointLight> out;
  out.reserve(std::size_t(n));
  const Rgb share = line.intensity * (line.length() / float(n));
  for (int i = 0; i < n; ++i)
    out.push_back({lerp((float(i) + 0.5f) / float(n), line.p0, line.p1), share, std::nullopt, false});
  return out;
}

DeltaLights delta_lights_of(const std::vector<Light>& lights, int samples) {
  DeltaLights out;
  auto append = [](auto& to, const auto& from) { to.insert(to.end(), from.begin(), from.end()); };
  for (const Light& light : lights) {
    switch_visit([&](const auto& l) {
      using L = std::decay_t<decltype(l)>;
      if constexpr (std::is_same_v<L, PointLight>) out.points.push_back(l);
      else if constexpr (std::is_same_v<L, DistantLight>) out.distants.push_back(l);
      else if constexpr (std::is_same_v<L, SpotLight>) out.spots.push_back(l);
      else if constexpr (std::is_same_v<L, AreaLight>) append(out.points, l.as_point_lights(samples));
      else if constexpr (std::is_same_v<L, LineLight>) append(out.points, points_along(l, samples));
      else if constexpr (InfiniteLight<L>) append(out.distants, l.as_distant_lights(samples));
      // A new light type must say how the rasterizer and Whitted see it, or fail to compile.
      else static_assert(kHasNoDeltaForm<L>, "every light type needs a delta form (points, distants or spots)");
    }, light);
  }
  return out;
}

}  // namespace radiant
