#pragma once
// The lights of a scene, as a tagged union of value types so that renderers dispatch without
// virtual calls. Every alternative L provides
//   LightSample L::sample_li(Vec3 receiver, Vec3 receiver_normal, Vec2 u) const;
//   Rgb L::power() const;   // radiant flux, W per channel
//   bool L::is_delta() const;
// Lights with extent add pdf_li(): AreaLight::pdf_li(receiver, EmitterPoint hit); the infinite
// ones (sky, environment) le(direction) and pdf_li(receiver, receiver_normal, wi). Renderers
// reach them through light_queries.h, so that a light type no renderer handles is a compile
// error, not a light silently dropped. See docs/lights.md.

#include <variant>
#include <vector>

#include "radiant/light/area_light.h"
#include "radiant/light/distant_light.h"
#include "radiant/light/environment_light.h"
#include "radiant/light/line_light.h"
#include "radiant/light/point_light.h"
#include "radiant/light/sky_light.h"
#include "radiant/light/spot_light.h"
#include "radiant/util/visit.h"

namespace radiant {

using Light = std::variant<PointLight, DistantLight, AreaLight, SpotLight, LineLight, SkyLight, EnvironmentLight>;

// Named apart from the members so they never compete with other overloads (is_delta(Bsdf)).
inline Rgb light_power(const Light& light) {
  return switch_visit([](const auto& l) { return l.power(); }, light);
}
inline bool light_is_delta(const Light& light) {
  return switch_visit([](const auto& l) { return l.is_delta(); }, light);
}

// Gives the lights at infinity the scene's bounds, on which their power() depends.
void fit_lights_to_scene(std::vector<Light>& lights, const SceneBounds& bounds);

}  // namespace radiant
