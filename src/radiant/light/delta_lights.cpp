#include "radiant/light/delta_lights.h"

#include <algorithm>

namespace radiant {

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
    if (const auto* p = std::get_if<PointLight>(&light)) out.points.push_back(*p);
    else if (const auto* d = std::get_if<DistantLight>(&light)) out.distants.push_back(*d);
    else if (const auto* s = std::get_if<SpotLight>(&light)) out.spots.push_back(*s);
    else if (const auto* a = std::get_if<AreaLight>(&light)) append(out.points, a->as_point_lights(samples));
    else if (const auto* l = std::get_if<LineLight>(&light)) append(out.points, points_along(*l, samples));
    else if (const auto* sky = std::get_if<SkyLight>(&light)) append(out.distants, sky->as_distant_lights(samples));
    else if (const auto* e = std::get_if<EnvironmentLight>(&light)) append(out.distants, e->as_distant_lights(samples));
  }
  return out;
}

}  // namespace radiant
